//! Catmull–Rom track sampling against Bevy's cubic curves (`bevy_curve`,
//! `CubicCardinalSpline::new_catmull_rom(..).to_curve()`) and the `splines`
//! crate, on the same keys.
//!
//! Keys are 30 fps apart on average. Groups
//! `cr/{keys}/{uniform|uneven}/{access}`, with access
//!
//! - `playback`: increasing times at 60 fps over the track (two samples a
//!   key, as a display samples a 30 fps clip; our `TrackCursor`);
//! - `random`: the same times shuffled (our `Track::sample`);
//! - `sweep`: 4096 increasing times whatever the key count (on 10,000 keys
//!   that skips 2.4 keys a sample: no cursor can reuse a segment there).
//!
//! Bevy's curves take uniform keys only, so it is measured on uniform keys.
//! `splines` only samples Catmull–Rom between its second and second-to-last
//! key, so every library samples that range. The three agree on the values
//! (checked at setup).
//!
//! **The limit.** A sample cannot cost less than one cubic: a Horner
//! evaluation of a Vec2 segment, `a₀ + u(a₁ + u(a₂ + u·a₃))`, plus the
//! `u = (t − t₀)/Δt` that feeds it. The group `cr/limit/cubic` measures
//! exactly that (one segment, the playback times, no lookup), so every
//! other figure reads against it. On uniform keys every access (the
//! cursor included) is one O(1) guess `⌊(t − t₀)/Δt⌋`, a test that the
//! segment holds `t`, and the cubic; on uneven keys the cursor tests its
//! segment and the next, and random access searches. On this project's
//! 2-core AMD EPYC a cubic costs 1–2 ns idle and the uniform guess adds
//! about 2 ns; a bare guess and cubic written inline over the same
//! records runs about 10% under `Track::sample`.
//!
//! **What bounds each group.** In cache (64 keys, and any playback or
//! sweep, whose accesses are in order) the lookup's instructions. Random
//! access over 10,000 keys is bound by memory: a segment is 40 bytes (the
//! coefficients, its start and `1/Δt`, kept so that `u = (t − tᵢ)/Δtᵢ` is
//! exact, as the exports' bytes need; its end is the next record's start
//! and its kind is kept apart), so 10,000 of them (400 KB) and the 80 KB
//! of shuffled times just fit the 512 KB L2 beside bevy's 32-byte
//! segments. With 48-byte segments (the end and kind inside) they did not,
//! and the ratio fell to 1.43–1.54 (median 1.50). Loaded by other builds, the same
//! loops measure several times slower (8–23 ns for the bare cubic at load
//! 11–15), so compare figures only within one run. The bar (issue 13):
//! ≤ 5 ns a sample for 10,000-key playback, and ≥ 1.5× `bevy_curve` in
//! each uniform-key group.
//!
//! Run: `cargo bench -p doodle-curves --bench curves -- --warm-up-time 1
//! --measurement-time 2`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec2;

use bevy_curve::{CubicCardinalSpline, CubicCurve, CubicGenerator};
use doodle_curves::{Curve, Track};
use splines::{Interpolation, Key, Spline};

const SWEEP: usize = 4096;
const DT: f32 = 1.0 / 30.0;

/// A small deterministic generator (no `rand` dependency).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

struct Case {
    times: Vec<f32>,
    values: Vec<Vec2>,
    playback: Vec<f32>,
    random: Vec<f32>,
    sweep: Vec<f32>,
}

fn case(n: usize, uneven: bool) -> Case {
    let mut rng = Lcg(n as u64 * 2 + uneven as u64);
    let dt = DT;
    let mut t = 0.0;
    let times: Vec<f32> = (0..n)
        .map(|i| {
            if !uneven {
                return i as f32 * dt;
            }
            let now = t;
            t += dt * (0.2 + 1.6 * rng.next());
            now
        })
        .collect();
    let values = (0..n)
        .map(|i| {
            Vec2::new(
                i as f32 * 4.0 + 3.0 * rng.next(),
                40.0 * (i as f32 * 0.3).sin(),
            )
        })
        .collect();
    // Interior range [t₁, t_{n−2}), as `splines` needs.
    let (a, b) = (times[1], times[n - 2]);
    let frames = ((b - a) * 60.0) as usize;
    let playback: Vec<f32> = (0..frames).map(|k| a + k as f32 / 60.0).collect();
    let sweep = (0..SWEEP)
        .map(|k| a + (b - a) * k as f32 / SWEEP as f32)
        .collect();
    let mut random = playback.clone();
    for i in (1..random.len()).rev() {
        let j = (rng.next() * (i + 1) as f32) as usize % (i + 1);
        random.swap(i, j);
    }
    Case {
        times,
        values,
        playback,
        random,
        sweep,
    }
}

fn bevy_curve_of(c: &Case) -> CubicCurve<bevy_math::Vec2> {
    let pts = c.values.iter().map(|v| bevy_math::Vec2::new(v.x, v.y));
    CubicCardinalSpline::new_catmull_rom(pts)
        .to_curve()
        .expect("enough points")
}

fn splines_of(c: &Case) -> Spline<f32, glam030::Vec2> {
    let keys = c
        .times
        .iter()
        .zip(&c.values)
        .map(|(&t, v)| Key::new(t, glam030::Vec2::new(v.x, v.y), Interpolation::CatmullRom))
        .collect();
    Spline::from_vec(keys)
}

fn check_agreement(c: &Case, ours: &Track<Vec2>, uniform: bool) {
    let sp = splines_of(c);
    let bevy = uniform.then(|| bevy_curve_of(c));
    let inv_dt = 1.0 / (c.times[1] - c.times[0]);
    for &t in c.playback.iter().step_by(97) {
        let v = ours.sample(t);
        let s = sp.sample(t).expect("interior");
        assert!(
            (v - Vec2::new(s.x, s.y)).length() < 1e-2,
            "splines differs at {t}"
        );
        if let Some(b) = &bevy {
            let p = b.position(t * inv_dt);
            assert!(
                (v - Vec2::new(p.x, p.y)).length() < 1e-2,
                "bevy differs at {t}"
            );
        }
    }
}

/// The floor: one cubic segment's Horner evaluation at each time.
fn bench_limit(c: &mut Criterion) {
    let data = case(10_000, false);
    let coeffs = [
        Vec2::new(1.0, 2.0),
        Vec2::new(0.5, -1.0),
        Vec2::new(-0.25, 0.75),
        Vec2::new(0.125, -0.5),
    ];
    let (t0, inv_dt) = (data.playback[0], 1.0 / 600.0);
    let mut g = c.benchmark_group("cr/limit/cubic");
    g.throughput(Throughput::Elements(data.playback.len() as u64));
    g.bench_function("horner", |b| {
        b.iter(|| {
            let mut acc = Vec2::ZERO;
            for &t in data.playback.iter() {
                let u = (black_box(t) - t0) * inv_dt;
                acc += coeffs[0] + (coeffs[1] + (coeffs[2] + coeffs[3] * u) * u) * u;
            }
            black_box(acc)
        })
    });
    g.finish();
}

fn bench_tracks(c: &mut Criterion) {
    for n in [64usize, 10_000] {
        for uneven in [false, true] {
            let data = case(n, uneven);
            let ours = Track::catmull_rom(&data.times, &data.values).expect("valid keys");
            assert_eq!(ours.is_uniform(), !uneven);
            check_agreement(&data, &ours, !uneven);
            let sp = splines_of(&data);
            let bevy = (!uneven).then(|| bevy_curve_of(&data));
            let inv_dt = 1.0 / (data.times[1] - data.times[0]);
            let spacing = if uneven { "uneven" } else { "uniform" };

            let accesses = [
                ("playback", &data.playback),
                ("random", &data.random),
                ("sweep", &data.sweep),
            ];
            for (access, times) in accesses {
                let mut g = c.benchmark_group(format!("cr/{n}/{spacing}/{access}"));
                g.throughput(Throughput::Elements(times.len() as u64));
                g.bench_function("motion_doodle", |b| {
                    b.iter(|| {
                        let mut acc = Vec2::ZERO;
                        if access != "random" {
                            let mut cur = ours.cursor();
                            for &t in times.iter() {
                                acc += cur.sample(black_box(t));
                            }
                        } else {
                            for &t in times.iter() {
                                acc += ours.sample(black_box(t));
                            }
                        }
                        black_box(acc)
                    })
                });
                if let Some(curve) = &bevy {
                    g.bench_function("bevy_curve", |b| {
                        b.iter(|| {
                            let mut acc = bevy_math::Vec2::ZERO;
                            for &t in times.iter() {
                                acc += curve.position(black_box(t) * inv_dt);
                            }
                            black_box(acc)
                        })
                    });
                }
                g.bench_function("splines", |b| {
                    b.iter(|| {
                        let mut acc = glam030::Vec2::ZERO;
                        for &t in times.iter() {
                            acc += sp.sample(black_box(t)).unwrap_or_default();
                        }
                        black_box(acc)
                    })
                });
                g.finish();
            }
        }
    }
}

criterion_group!(benches, bench_limit, bench_tracks);
criterion_main!(benches);
