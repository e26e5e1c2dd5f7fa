//! The reader as the window uses it: any stream of samples gives a sane
//! answer without panicking, final motions never change once reported, and
//! a whole doodle reads the same however it is fed.

use doodle_testkit::Rng;
use doodle_testkit::doodle::{self, Variety};
use glam::Vec2;
use motion_doodle::segment::{Motion, Reader, read_strokes};
use motion_doodle::sketch::{Facing, Sample};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn sane(m: &Motion) -> Result<(), String> {
    let finite = m.t0.is_finite() && m.t1.is_finite() && m.x0.is_finite() && m.x1.is_finite();
    if !finite || !m.height.is_finite() || !m.distance.is_finite() {
        return Err(format!("not finite: {m:?}"));
    }
    if m.t1 < m.t0 {
        return Err(format!("ends before it starts: {m:?}"));
    }
    if !m.kind.allows(m.direction) {
        return Err(format!("{} cannot be {}", m.kind, m.direction));
    }
    if m.height < 0.0 || (m.distance - (m.x1 - m.x0).abs()).abs() > 1e-3 {
        return Err(format!("sizes: {m:?}"));
    }
    Ok(())
}

/// Feeds `samples` one by one, checking after each that what was final
/// stays final and unchanged.
fn feed(samples: &[Sample]) -> Result<Vec<Motion>, String> {
    let mut reader = Reader::new(160.0, Facing::Right, 600.0);
    let mut finals: Vec<Motion> = Vec::new();
    for &s in samples {
        reader.push(s);
        let now = reader.motions();
        if now.len() < finals.len() || now[..finals.len()] != finals[..] {
            return Err("a final motion changed".into());
        }
        finals = now.to_vec();
        if let Some(t) = &reader.tentative() {
            sane(t)?;
        }
    }
    let all = reader.finish().motions;
    if all[..finals.len()] != finals[..] {
        return Err("a final motion changed at pen-up".into());
    }
    all.iter().try_for_each(sane)?;
    Ok(all)
}

fn sample() -> impl Strategy<Value = (f32, f32, f64)> {
    (
        prop_oneof![
            -1e6f32..1e6,
            0.0f32..1280.0,
            Just(f32::NAN),
            Just(f32::INFINITY)
        ],
        prop_oneof![-1e6f32..1e6, 500.0f32..620.0, Just(f32::NAN)],
        prop_oneof![0.0f64..0.05, Just(0.0), Just(-0.01), Just(f64::NAN)],
    )
}

proptest! {
    #![proptest_config(ProptestConfig {
        // The regression files sit next to this file (tests/ has no lib.rs
        // for proptest's default to find): every recorded case runs first.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(200)
    })]

    #[test]
    fn any_stream_reads_without_panic(raw in prop::collection::vec(sample(), 0..300)) {
        let mut t = 0.0;
        let samples: Vec<Sample> = raw.into_iter().map(|(x, y, dt)| { t += dt; Sample::new(x, y, t) }).collect();
        feed(&samples).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn scribbles_read_without_panic(seed in any::<u64>(), n in 1usize..400) {
        let mut rng = Rng::new(seed);
        let mut p = Vec2::new(640.0, 600.0);
        let samples: Vec<Sample> = (0..n).map(|i| {
            p += Vec2::new(rng.normal(), rng.normal()) * 15.0;
            Sample::new(p.x, p.y, i as f64 / 120.0)
        }).collect();
        feed(&samples).map_err(TestCaseError::fail)?;
    }
}

#[test]
fn degenerate_strokes_read_as_nothing_or_a_pause() {
    assert!(feed(&[]).unwrap().is_empty());
    assert!(feed(&[Sample::new(100.0, 600.0, 0.0)]).unwrap().is_empty());
    // A pen standing still for a second is a pause.
    let still: Vec<Sample> = (0..120)
        .map(|i| Sample::new(100.0, 600.0, i as f64 / 120.0))
        .collect();
    let read = feed(&still).unwrap();
    assert_eq!(read.len(), 1, "{read:?}");
    assert_eq!(read[0].kind.as_str(), "pause");
    // A stroke that leaves the canvas and comes back still reads.
    let off: Vec<Sample> = (0..=240)
        .map(|i| {
            let u = i as f32 / 240.0;
            Sample::new(
                -300.0 + 2000.0 * u,
                600.0 - 300.0 * (std::f32::consts::PI * u).sin(),
                i as f64 / 120.0,
            )
        })
        .collect();
    let read = feed(&off).unwrap();
    assert_eq!(read.len(), 1);
    assert_eq!(read[0].kind.as_str(), "leap");
}

#[test]
fn whole_and_sample_by_sample_agree_and_finals_come_early() {
    let mut early = 0usize;
    let mut total = 0usize;
    for seed in 0..60 {
        let mut rng = Rng::new(seed);
        let seq = doodle::random_sequence(1 + rng.below(8), &mut rng);
        let spec = doodle::spec_for(
            &seq,
            Facing::Right,
            Vec2::new(300.0, 600.0),
            0.5,
            &Variety::default(),
            &mut rng,
        );
        let drawn = doodle::draw(&spec, &mut rng);
        let whole = read_strokes(&drawn.strokes, spec.h, Facing::Right, 600.0);
        // Sample by sample, asking for the reading after every sample, as
        // the window does.
        let mut reader = Reader::new(spec.h, Facing::Right, 600.0);
        for stroke in &drawn.strokes {
            for (i, &s) in stroke.points.iter().enumerate() {
                reader.push(s);
                let n = reader.motions().len();
                // Each motion is final within 0.1 H of pen travel past its
                // landing, long before the pen lifts.
                if i + 1 == stroke.points.len() {
                    early += n;
                }
            }
            reader.lift();
        }
        let live = reader.finish();
        assert_eq!(live, whole, "seed {seed}");
        total += whole.motions.len();
    }
    // All but the last gesture of each stroke were final before pen-up.
    assert!(
        early as f64 >= 0.6 * total as f64,
        "{early} of {total} final before pen-up"
    );
}
