//! Tallies of readings against the truth over a corpus: accuracy (1 − edit
//! distance / gestures drawn), per kind, the confusion table, and the
//! median height and distance errors, printed as the corpus test reports
//! them.

use super::doodle::GestureTruth;
use super::score::{Step, align};
use doodle_segment::Motion;
use doodle_sketch::MotionKind;
use std::collections::BTreeMap;
use std::fmt::Write;

/// A column or row of the confusion table: a kind, or nothing (a gesture
/// missed, or read where none was drawn).
type Cell = Option<MotionKind>;

/// What a corpus read gave.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    pub gestures: usize,
    pub errors: usize,
    /// Per kind drawn: (gestures, errors charged to them).
    pub per_kind: BTreeMap<MotionKind, (usize, usize)>,
    /// (drawn, read) → count, kinds only; a wrong direction of the right
    /// kind counts in `wrong_direction`.
    pub confusion: BTreeMap<(Cell, Cell), usize>,
    pub wrong_direction: BTreeMap<MotionKind, usize>,
    pub height_err: Vec<f32>,
    pub distance_err: Vec<f32>,
}

impl Tally {
    /// Scores one doodle's reading.
    pub fn add(&mut self, truth: &[GestureTruth], read: &[Motion], h: f32) {
        let tl: Vec<_> = truth.iter().map(|g| (g.kind, g.direction)).collect();
        let rl: Vec<_> = read.iter().map(|m| (m.kind, m.direction)).collect();
        let (d, steps) = align(&tl, &rl);
        self.gestures += tl.len();
        self.errors += d;
        for g in truth {
            self.per_kind.entry(g.kind).or_default().0 += 1;
        }
        for s in steps {
            let (drawn, got) = match s {
                Step::Match(i, j) => {
                    let (g, m) = (&truth[i], &read[j]);
                    if g.height > 0.0 {
                        self.height_err.push((m.height - g.height).abs() / g.height);
                    }
                    // Distances too short to travel are in place: their
                    // relative error means nothing.
                    if g.distance() > 0.2 * h {
                        self.distance_err
                            .push((m.distance - g.distance()).abs() / g.distance());
                    }
                    (Some(g.kind), Some(m.kind))
                }
                Step::Substitute(i, j) => (Some(tl[i].0), Some(rl[j].0)),
                Step::Miss(i) => (Some(tl[i].0), None),
                Step::Extra(j) => (None, Some(rl[j].0)),
            };
            if let (Step::Substitute(..), Some(k)) = (s, drawn)
                && drawn == got
            {
                *self.wrong_direction.entry(k).or_default() += 1;
            }
            if !matches!(s, Step::Match(..))
                && let Some(k) = drawn
            {
                self.per_kind.entry(k).or_default().1 += 1;
            }
            *self.confusion.entry((drawn, got)).or_default() += 1;
        }
    }

    pub fn accuracy(&self) -> f64 {
        1.0 - self.errors as f64 / self.gestures.max(1) as f64
    }

    /// Accuracy over the gestures of one kind (errors charged to them; an
    /// extra motion is charged to no kind).
    pub fn kind_accuracy(&self, kind: MotionKind) -> Option<f64> {
        let &(n, e) = self.per_kind.get(&kind)?;
        Some(1.0 - e as f64 / n.max(1) as f64)
    }

    pub fn extras(&self) -> usize {
        self.confusion
            .iter()
            .filter(|((d, _), _)| d.is_none())
            .map(|(_, n)| n)
            .sum()
    }

    pub fn median_height_err(&self) -> f32 {
        median(&self.height_err)
    }

    pub fn median_distance_err(&self) -> f32 {
        median(&self.distance_err)
    }

    /// The report: accuracy, per kind, the confusions and the sizes.
    pub fn report(&self, name: &str) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{name}: {} gestures, accuracy {:.2}% (1 - edit distance / gestures drawn); \
             median height error {:.1}%, median distance error {:.1}%",
            self.gestures,
            self.accuracy() * 100.0,
            self.median_height_err() * 100.0,
            self.median_distance_err() * 100.0
        );
        let _ = write!(out, "  per kind:");
        for (k, (n, e)) in &self.per_kind {
            let _ = write!(
                out,
                " {}={:.1}%({n})",
                k.as_str(),
                100.0 * (1.0 - *e as f64 / (*n).max(1) as f64)
            );
        }
        let _ = writeln!(out, "; extra motions {}", self.extras());
        let mut off: Vec<_> = self.confusion.iter().filter(|((d, r), _)| d != r).collect();
        off.sort_by(|a, b| b.1.cmp(a.1));
        for ((d, r), n) in off {
            let _ = writeln!(out, "  {n:4} × {} read as {}", name_of(*d), name_of(*r));
        }
        for (k, n) in &self.wrong_direction {
            let _ = writeln!(out, "  {n:4} × {k} read in the wrong direction");
        }
        out
    }

    /// The confusion table, kinds drawn down, kinds read across ("—": none).
    pub fn table(&self) -> String {
        let mut kinds: Vec<Cell> = MotionKind::ALL.into_iter().map(Some).collect();
        kinds.push(None);
        let short = |c: Cell| match c {
            Some(k) => k.as_str().chars().take(6).collect::<String>(),
            None => "—".into(),
        };
        let mut out = format!("{:>8} |", "drawn");
        for &c in &kinds {
            let _ = write!(out, "{:>7}", short(c));
        }
        out.push('\n');
        for &d in &kinds {
            let row: Vec<usize> = kinds
                .iter()
                .map(|&r| self.confusion.get(&(d, r)).copied().unwrap_or(0))
                .collect();
            if row.iter().all(|&n| n == 0) {
                continue;
            }
            let _ = write!(out, "{:>8} |", short(d));
            for n in row {
                if n == 0 {
                    let _ = write!(out, "{:>7}", ".");
                } else {
                    let _ = write!(out, "{n:>7}");
                }
            }
            out.push('\n');
        }
        out
    }
}

fn name_of(c: Cell) -> String {
    c.map_or("nothing".into(), |k| k.to_string())
}

fn median(v: &[f32]) -> f32 {
    let mut v = v.to_vec();
    v.sort_by(f32::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(0.0)
}

/// What was drawn and what was read, a line a gesture, for a person
/// looking at one case.
pub fn side_by_side(drawn: &[GestureTruth], read: &[Motion]) -> String {
    let mut out = String::new();
    let rows = drawn
        .iter()
        .map(|g| {
            (
                "drawn",
                g.kind,
                g.direction,
                g.x0,
                g.x1,
                g.height,
                g.t0,
                g.t1,
            )
        })
        .chain(read.iter().map(|m| {
            (
                "read ",
                m.kind,
                m.direction,
                m.x0,
                m.x1,
                m.height,
                m.t0,
                m.t1,
            )
        }));
    for (what, kind, direction, x0, x1, h, t0, t1) in rows {
        let _ = writeln!(
            out,
            "  {what} {:<15} {:<9} x {x0:7.1} → {x1:7.1}  h {h:5.1}  t {t0:.2}–{t1:.2}",
            kind.as_str(),
            direction.as_str(),
        );
    }
    out
}
