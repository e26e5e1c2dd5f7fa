//! An ordered map over all cores, for work whose items are independent
//! (a motion's poses, a clip's tracks): each item gets the same operations
//! on whichever thread takes it, so the results are the same bits as a
//! sequential map's, in the same order.
//!
//! Scoped threads of the standard library (no thread pool: the build is
//! offline and carries no rayon), started once per map and taking chunks
//! of items from a shared counter, so a thread held up by a costlier chunk
//! (a flip's keys) leaves the rest to the others.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

/// Below this much work (items times their `weight`, in items about a
/// pose's cost, ~10 k instructions, 3 µs) a map runs on the calling
/// thread: starting and joining a thread costs some 20–50 µs on the 2-core
/// VM, a sixth of a step's 20 keys.
const MIN_PARALLEL_WORK: usize = 48;

/// Items of a batch a thread takes at a time in a [`stream`]: a motion of
/// 20 keys shared out in five, the shared counter touched once a few poses.
const STREAM_CHUNK: usize = 4;

/// Chunks per thread a map aims at: several, so a thread that drew the
/// costlier ones (a flip's keys, the rotation track) leaves the rest to
/// the others.
const CHUNKS_PER_THREAD: usize = 4;

/// The most items a thread takes at a time: enough that the shared
/// counter is touched rarely next to the poses' microseconds.
const MAX_CHUNK: usize = 8;

/// The threads a map uses, the calling one included (read once: the
/// standard library reads the cgroup's quota each time it is asked).
fn threads() -> usize {
    static THREADS: OnceLock<usize> = OnceLock::new();
    *THREADS.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// `items.iter().map(f).collect()`, shared out over the cores when the
/// work is worth it: `weight` is an item's cost in poses (see
/// [`MIN_PARALLEL_WORK`]).
pub(crate) fn map<T, R, F>(items: &[T], weight: usize, f: F) -> Vec<R>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync,
{
    let threads = threads().min(items.len());
    if threads < 2 || items.len() * weight < MIN_PARALLEL_WORK {
        return items.iter().map(f).collect();
    }
    let size = (items.len() / (threads * CHUNKS_PER_THREAD)).clamp(1, MAX_CHUNK);
    let next = AtomicUsize::new(0);
    let work = || {
        let mut done = Vec::new();
        loop {
            let start = next.fetch_add(size, Ordering::Relaxed);
            if start >= items.len() {
                return done;
            }
            let chunk = &items[start..(start + size).min(items.len())];
            done.push((start, chunk.iter().map(&f).collect::<Vec<R>>()));
        }
    };
    let mut chunks = std::thread::scope(|s| {
        let helpers: Vec<_> = (1..threads).map(|_| s.spawn(work)).collect();
        let mut chunks = work();
        for h in helpers {
            // A helper panics only where `f` does; pass that on.
            chunks.extend(h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)));
        }
        chunks
    });
    chunks.sort_unstable_by_key(|c| c.0);
    let mut out = Vec::with_capacity(items.len());
    for (_, c) in chunks {
        out.extend(c);
    }
    out
}

/// One batch of a [`stream`], published: its items' results, each kept by
/// whichever thread worked it out first.
struct Published<B, R> {
    batch: B,
    /// The next item no thread has taken yet.
    next: AtomicUsize,
    done: Vec<OnceLock<R>>,
}

impl<B, R> Published<B, R> {
    /// Works out the items no thread has taken yet, [`STREAM_CHUNK`] at a
    /// time.
    fn take<I>(&self, items: &[I], work: &impl Fn(&B, &I) -> R) {
        loop {
            let start = self.next.fetch_add(STREAM_CHUNK, Ordering::Relaxed);
            if start >= items.len() {
                return;
            }
            for (i, item) in items.iter().enumerate().skip(start).take(STREAM_CHUNK) {
                if self.done[i].get().is_none() {
                    // (Another thread may have set it meanwhile: the same
                    // result, dropped.)
                    let _ = self.done[i].set(work(&self.batch, item));
                }
            }
        }
    }
}

/// Batches made one after another on the calling thread (`produce(i)`, each
/// from where the last left off: a motion's plan), their items worked out
/// on all the cores (`work`: the poses at its keys) as soon as their batch
/// is made, and each batch with its results handed to `consume` in order
/// on the calling thread (the keys pushed), while the other cores still
/// work on later batches. The same calls in the same order as
/// `for i in 0..count { b = produce(i); consume(&b, items(&b).map(work)) }`,
/// which it is when `parallel` is false or there is one core.
pub(crate) fn stream<B, I, R>(
    count: usize,
    parallel: bool,
    mut produce: impl FnMut(usize) -> B,
    items: impl Fn(&B) -> &[I] + Sync,
    work: impl Fn(&B, &I) -> R + Sync,
    mut consume: impl FnMut(&B, Vec<R>),
) where
    B: Send + Sync,
    I: Sync,
    R: Clone + Send + Sync,
{
    if !parallel || threads() < 2 {
        for i in 0..count {
            let batch = produce(i);
            let results = items(&batch).iter().map(|i| work(&batch, i)).collect();
            consume(&batch, results);
        }
        return;
    }
    let slots: Vec<OnceLock<Published<B, R>>> = (0..count).map(|_| OnceLock::new()).collect();
    std::thread::scope(|s| {
        // The other cores learn of each batch as it is made; a sender
        // dropped (all made, or the calling thread unwinding) ends them.
        let mut senders = Vec::new();
        for _ in 1..threads() {
            let (tx, rx) = mpsc::channel::<usize>();
            senders.push(tx);
            let (slots, items, work) = (&slots, &items, &work);
            s.spawn(move || {
                while let Ok(i) = rx.recv() {
                    if let Some(p) = slots[i].get() {
                        p.take(items(&p.batch), work);
                    }
                }
            });
        }
        for (i, slot) in slots.iter().enumerate() {
            let batch = produce(i);
            let done = (0..items(&batch).len()).map(|_| OnceLock::new()).collect();
            let published = Published {
                batch,
                next: AtomicUsize::new(0),
                done,
            };
            if slot.set(published).is_err() {
                unreachable!("each slot is published once");
            }
            for tx in &senders {
                // (A helper that is gone has panicked; the scope passes
                // that on, and this thread works out its share.)
                let _ = tx.send(i);
            }
        }
        drop(senders);
        for slot in &slots {
            let Some(p) = slot.get() else {
                unreachable!("every slot was published");
            };
            let items = items(&p.batch);
            p.take(items, &work);
            // What another core took but has not finished is worked out
            // here as well, never waited for: a core descheduled in the
            // middle of a pose (another build running) does not hold up
            // the keys.
            let results = p
                .done
                .iter()
                .zip(items)
                .map(|(d, i)| d.get().cloned().unwrap_or_else(|| work(&p.batch, i)))
                .collect();
            consume(&p.batch, results);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stream_hands_on_every_batch_in_order_with_its_results() {
        for parallel in [false, true] {
            let mut made = 0;
            let mut seen = Vec::new();
            stream(
                50,
                parallel,
                |_| {
                    made += 1;
                    (0..made % 13).map(|i| i * made).collect::<Vec<usize>>()
                },
                |b| b,
                |_, &i| i + 1,
                |b, r| seen.push((b.clone(), r)),
            );
            assert_eq!(seen.len(), 50);
            for (b, r) in &seen {
                assert_eq!(*r, b.iter().map(|i| i + 1).collect::<Vec<_>>());
            }
        }
    }

    #[test]
    fn a_map_keeps_the_order_of_its_items_small_or_large() {
        for n in [0, 1, 7, 8, 9, 100, 1001] {
            let items: Vec<usize> = (0..n).collect();
            for weight in [1, 100] {
                let out = map(&items, weight, |&i| i * 3);
                assert_eq!(out, items.iter().map(|i| i * 3).collect::<Vec<_>>());
            }
        }
    }
}
