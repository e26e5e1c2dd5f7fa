//! Key-to-key spikes (issue 14): a key step of an angle track over
//! [`MIN_STEP_DEG`] and more than [`RATIO`] times both of its neighbouring
//! steps, a snap and not a fast but smooth turn. The synthesizer bar counts
//! them over [`samples::tuning_corpus`](crate::samples::tuning_corpus) (`tests/synth_bar.rs`), and the motion probe
//! (`examples/motion_probe.rs`) breaks them down.

use doodle_curves::{AnyTrack, Clip};
use doodle_synth::Span;

/// A spike's step is over this many degrees in one key (1/60 s)…
pub const MIN_STEP_DEG: f32 = 30.0;
/// …and more than this many times each of the steps beside it.
pub const RATIO: f32 = 2.5;

/// One spike: the track, the key it lands on, and the three steps around
/// it in degrees (before, the spike's own, after).
#[derive(Debug, Clone, PartialEq)]
pub struct Spike {
    pub track: String,
    pub time: f32,
    pub steps: [f32; 3],
    /// The index in `spans` of the motion that holds the key, if any.
    pub span: Option<usize>,
}

/// Every spike in `clip`'s angle tracks, each placed in its motion.
pub fn spikes(clip: &Clip, spans: &[Span]) -> Vec<Spike> {
    let mut out = Vec::new();
    for (name, track) in &clip.tracks {
        let AnyTrack::Scalar(track) = track else {
            continue;
        };
        let keys = track.keys();
        let steps: Vec<f32> = keys
            .windows(2)
            .map(|w| (w[1].value - w[0].value).abs().to_degrees())
            .collect();
        for k in 1..steps.len().saturating_sub(1) {
            let (before, at, after) = (steps[k - 1], steps[k], steps[k + 1]);
            if at > MIN_STEP_DEG && at > RATIO * before.max(after) {
                let time = keys[k].time;
                out.push(Spike {
                    track: name.clone(),
                    time,
                    steps: [before, at, after],
                    span: spans
                        .iter()
                        .position(|s| time >= s.start - 1e-4 && time <= s.end + 1e-4),
                });
            }
        }
    }
    out
}
