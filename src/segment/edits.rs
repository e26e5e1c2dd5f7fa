//! The file's `edits`: the person's corrections of what was read.

use super::Motion;
use crate::sketch::Edit;

/// Which edits found their motion, and which did not.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EditReport {
    /// Indices into the edits that were applied.
    pub applied: Vec<usize>,
    /// Indices of edits whose motion no longer exists: kept in the file,
    /// reported, not applied.
    pub orphans: Vec<usize>,
}

/// How close an edit's `at` must be to a motion's `t0`: sketch times are
/// stored exactly, so this only absorbs decimal rounding by hand.
const SAME_TIME: f64 = 1e-4;

/// Applies each edit to the motion whose `t0` it names.
pub fn apply_edits(motions: &mut [Motion], edits: &[Edit]) -> EditReport {
    let mut report = EditReport::default();
    for (i, e) in edits.iter().enumerate() {
        let Some(m) = motions.iter_mut().find(|m| (m.t0 - e.at).abs() < SAME_TIME) else {
            report.orphans.push(i);
            continue;
        };
        if let Some(kind) = e.kind {
            m.kind = kind;
        }
        if let Some(direction) = e.direction {
            m.direction = direction;
        }
        if let Some(height) = e.height {
            m.height = height;
        }
        if let Some(distance) = e.distance {
            let travel = if m.x1 >= m.x0 { 1.0 } else { -1.0 };
            m.distance = distance;
            m.x1 = m.x0 + travel * distance;
        }
        if let Some(duration) = e.duration {
            m.t1 = m.t0 + duration;
        }
        m.edited = true;
        report.applied.push(i);
    }
    report
}
