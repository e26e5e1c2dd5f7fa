//! The file's `edits`: the person's corrections of what was read.

use super::Motion;
use doodle_sketch::Edit;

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

/// Applies each edit to the motion whose `t0` it names (as read, before
/// any edit moved it). Later motions follow: an edited distance moves every
/// later take-off and landing by as much, an edited duration every later
/// time; the edited motion's pen progress is stretched to its new duration.
pub fn apply_edits(motions: &mut [Motion], edits: &[Edit]) -> EditReport {
    let mut report = EditReport::default();
    let read_t0: Vec<f64> = motions.iter().map(|m| m.t0).collect();
    for (i, e) in edits.iter().enumerate() {
        let Some(at) = read_t0.iter().position(|t| (t - e.at).abs() < SAME_TIME) else {
            report.orphans.push(i);
            continue;
        };
        let m = &mut motions[at];
        if let Some(kind) = e.kind {
            m.kind = kind;
        }
        if let Some(direction) = e.direction {
            m.direction = direction;
        }
        if let Some(height) = e.height {
            m.height = height;
        }
        let (x1, t1) = (m.x1, m.t1);
        if let Some(distance) = e.distance {
            let travel = if m.x1 >= m.x0 { 1.0 } else { -1.0 };
            m.distance = distance;
            m.x1 = m.x0 + travel * distance;
        }
        if let Some(duration) = e.duration {
            let (t0, old) = (m.t0, (m.t1 - m.t0).max(1e-9));
            let scale = duration / old;
            for p in &mut m.progress {
                p.0 = t0 + (p.0 - t0) * scale;
            }
            m.apex.0 = t0 + (m.apex.0 - t0) * scale;
            m.t1 = t0 + duration;
        }
        m.edited = true;
        let (dx, dt) = (m.x1 - x1, m.t1 - t1);
        for later in &mut motions[at + 1..] {
            later.x0 += dx;
            later.x1 += dx;
            later.apex.1 += dx;
            if let Some(c) = &mut later.loop_centre {
                c.x += dx;
            }
            later.t0 += dt;
            later.t1 += dt;
            later.apex.0 += dt;
            for p in &mut later.progress {
                p.0 += dt;
            }
        }
        report.applied.push(i);
    }
    report
}
