//! Scoring a reading against the truth: edit distance between the sequence
//! of gestures drawn and the sequence read, with the alignment, so a test
//! can list every confusion.

use doodle_sketch::{Direction, MotionKind};

/// A gesture's label: what must be read right.
pub type Label = (MotionKind, Direction);

/// One step of the alignment of truth against reading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// Same label: (truth index, read index).
    Match(usize, usize),
    /// Another label read for this gesture.
    Substitute(usize, usize),
    /// A gesture that was not read.
    Miss(usize),
    /// A gesture read that was not drawn.
    Extra(usize),
}

/// Levenshtein distance with its alignment (Wagner and Fischer 1974).
pub fn align(truth: &[Label], read: &[Label]) -> (usize, Vec<Step>) {
    let (n, m) = (truth.len(), read.len());
    let mut d = vec![vec![0usize; m + 1]; n + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=n {
        for j in 1..=m {
            let sub = d[i - 1][j - 1] + usize::from(truth[i - 1] != read[j - 1]);
            d[i][j] = sub.min(d[i - 1][j] + 1).min(d[i][j - 1] + 1);
        }
    }
    let mut steps = Vec::new();
    let (mut i, mut j) = (n, m);
    while i > 0 || j > 0 {
        if i > 0 && j > 0 && d[i][j] == d[i - 1][j - 1] + usize::from(truth[i - 1] != read[j - 1]) {
            steps.push(if truth[i - 1] == read[j - 1] {
                Step::Match(i - 1, j - 1)
            } else {
                Step::Substitute(i - 1, j - 1)
            });
            i -= 1;
            j -= 1;
        } else if i > 0 && d[i][j] == d[i - 1][j] + 1 {
            steps.push(Step::Miss(i - 1));
            i -= 1;
        } else {
            steps.push(Step::Extra(j - 1));
            j -= 1;
        }
    }
    steps.reverse();
    (d[n][m], steps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use MotionKind::*;

    #[test]
    fn distance_and_alignment() {
        let f = Direction::Forward;
        let truth = [(Walk, f), (Jump, f), (Walk, f)];
        let read = [(Walk, f), (Hop, f), (Walk, f), (Walk, f)];
        let (d, steps) = align(&truth, &read);
        assert_eq!(d, 2);
        let count = |f: fn(&Step) -> bool| steps.iter().filter(|s| f(s)).count();
        assert_eq!(count(|s| matches!(s, Step::Substitute(..))), 1);
        assert_eq!(count(|s| matches!(s, Step::Extra(_))), 1);
        assert_eq!(count(|s| matches!(s, Step::Match(..))), 2);
    }
}
