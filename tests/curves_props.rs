//! Property tests for the curves layer: each curve's defining properties on
//! random input (256 cases each, fewer for the heavier ones).

use std::f64::consts::FRAC_1_SQRT_2;

use glam::{DVec2, Quat, Vec2, Vec3};
use motion_doodle::curves::planar::{
    MAX_KEY_STEP, planar_quat_keys, planar_track_to_quat, unwrap_angles,
};
use motion_doodle::curves::rotation::{euler_from_quat, nlerp, quat_from_euler, slerp};
use motion_doodle::curves::{
    ArcLength, AxisAngle, BSpline, CatmullRom, CubicBez, CubicBezierEasing, CubicHermite, Curve,
    CurveDeriv, DualQuat, EaseFamily, EaseMode, Easing, Interp, Key, Nurbs, Parameterization,
    SlerpPath, TimingCurve, Track,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

fn coord() -> impl Strategy<Value = f64> {
    -100.0..100.0_f64
}

fn dvec2() -> impl Strategy<Value = DVec2> {
    (coord(), coord()).prop_map(|(x, y)| DVec2::new(x, y))
}

/// Points with consecutive ones at least 0.5 apart (a doodle's samples
/// after the sketch layer drops repeats), unevenly spaced.
fn doodle(min: usize, max: usize) -> impl Strategy<Value = Vec<DVec2>> {
    prop::collection::vec((0.5..40.0_f64, -3.2..3.2_f64), min..max).prop_map(|steps| {
        let mut p = DVec2::ZERO;
        let mut out = vec![p];
        for (len, ang) in steps {
            p += DVec2::from_angle(ang) * len;
            out.push(p);
        }
        out
    })
}

fn unit_quat() -> impl Strategy<Value = Quat> {
    (-1.0..1.0_f32, -1.0..1.0_f32, -1.0..1.0_f32, -1.0..1.0_f32)
        .prop_filter("not tiny", |(x, y, z, w)| {
            x * x + y * y + z * z + w * w > 0.01
        })
        .prop_map(|(x, y, z, w)| Quat::from_xyzw(x, y, z, w).normalize())
}

fn close(a: DVec2, b: DVec2, tol: f64) -> bool {
    (a - b).length() <= tol * (1.0 + a.length().max(b.length()))
}

/// Central difference of `f` at `t` with step `h`.
fn fd<C: Curve<Param = f64, Point = DVec2>>(c: &C, t: f64, h: f64) -> DVec2 {
    (c.sample(t + h) - c.sample(t - h)) / (2.0 * h)
}

proptest! {
    #![proptest_config(ProptestConfig {
        // The regression files sit next to this file (tests/ has no lib.rs
        // for proptest's default to find): every recorded case runs first.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(256)
    })]

    #[test]
    fn hermite_hits_its_ends(p0 in dvec2(), p1 in dvec2(), m0 in dvec2(), m1 in dvec2()) {
        let h = CubicHermite::new(p0, p1, m0, m1);
        prop_assert!(close(h.sample(0.0), p0, 1e-12));
        prop_assert!(close(h.sample(1.0), p1, 1e-12));
        prop_assert!(close(h.deriv(0.0), m0, 1e-12));
        prop_assert!(close(h.deriv(1.0), m1, 1e-12));
    }

    #[test]
    fn catmull_rom_interpolates_and_is_c1(pts in doodle(2, 12), centripetal in any::<bool>()) {
        let param = if centripetal { Parameterization::Centripetal } else { Parameterization::Uniform };
        let c = CatmullRom::new(&pts, param).unwrap();
        for (i, p) in pts.iter().enumerate() {
            prop_assert!(close(c.sample(c.knot(i)), *p, 1e-9), "misses key {}", i);
        }
        for i in 1..pts.len() - 1 {
            // dC/dt from each side of the knot, in the knot parameter.
            let left = c.segment(i - 1).deriv(1.0) / (c.knot(i) - c.knot(i - 1));
            let right = c.segment(i).deriv(0.0) / (c.knot(i + 1) - c.knot(i));
            prop_assert!(close(left, right, 1e-9), "tangent jumps at key {}", i);
            prop_assert!(close(c.deriv(c.knot(i)), right, 1e-9));
        }
        // The Hermite form is Barry & Goldman's pyramid.
        let hi = c.domain().end();
        for k in 0..=40 {
            let t = hi * k as f64 / 40.0;
            prop_assert!(close(c.sample(t), c.eval_pyramid(t), 1e-9));
        }
    }

    #[test]
    fn centripetal_has_no_cusps(pts in doodle(4, 10)) {
        // Yuksel et al. 2011: with α = ½ the speed never vanishes inside a
        // segment (a cusp would need it to). At a key it may: where the
        // doodle turns back on itself (the key after next on the key
        // before), the tangent there is zero, and rightly so.
        let c = CatmullRom::new(&pts, Parameterization::Centripetal).unwrap();
        for i in 0..pts.len() - 1 {
            let chord = pts[i].distance(pts[i + 1]);
            for k in 1..50 {
                let v = c.segment(i).deriv(k as f64 / 50.0).length();
                prop_assert!(v > 1e-6 * chord, "speed {} in segment {}", v, i);
            }
        }
    }

    #[test]
    fn bezier_halves_are_the_curve(p in prop::array::uniform4(dvec2()), t in 0.0..1.0_f64, u in 0.0..1.0_f64) {
        let c = CubicBez::new(p[0], p[1], p[2], p[3]);
        prop_assert!(close(c.sample(0.0), p[0], 1e-12) && close(c.sample(1.0), p[3], 1e-12));
        let (l, r) = c.subdivide(t);
        prop_assert!(close(l.sample(u), c.sample(t * u), 1e-9));
        prop_assert!(close(r.sample(u), c.sample(t + (1.0 - t) * u), 1e-9));
        // C1 at the split: the halves' tangents agree, scaled by their lengths.
        if (1e-6..=1.0 - 1e-6).contains(&t) {
            prop_assert!(close(l.deriv(1.0) / t, r.deriv(0.0) / (1.0 - t), 1e-6));
        }
    }

    #[test]
    fn bspline_stays_in_its_convex_hull(
        pts in prop::collection::vec(dvec2(), 4..12),
        degree in 1usize..4,
        gaps in prop::collection::vec(0.0..2.0_f64, 16),
        u in 0.0..1.0_f64,
    ) {
        prop_assume!(pts.len() > degree);
        // A random nondecreasing knot vector with a nonempty domain.
        let mut knots = vec![0.0];
        for i in 0..pts.len() + degree {
            knots.push(knots[i] + gaps[i % gaps.len()]);
        }
        let s = match BSpline::new(degree, knots, pts.clone()) {
            Ok(s) => s,
            Err(_) => return Ok(()), // empty domain drawn: nothing to test
        };
        let (lo, hi) = (s.domain().start(), s.domain().end());
        let x = lo + (hi - lo) * u;
        let k = s.find_span(x);
        let n = s.basis_funs(k, x);
        let sum: f64 = n[..=degree].iter().sum();
        prop_assert!((sum - 1.0).abs() < 1e-9, "partition of unity: {}", sum);
        prop_assert!(n[..=degree].iter().all(|&w| w >= -1e-12), "negative basis {:?}", n);
        // The point is that convex combination of P_{k-p}..P_k.
        let comb: DVec2 = (0..=degree).map(|j| pts[k - degree + j] * n[j]).sum();
        let p = s.sample(x);
        prop_assert!(close(p, comb, 1e-9));
        let local = &pts[k - degree..=k];
        let (mn, mx) = local.iter().fold((DVec2::MAX, DVec2::MIN), |(a, b), q| (a.min(*q), b.max(*q)));
        prop_assert!(p.cmpge(mn - 1e-9).all() && p.cmple(mx + 1e-9).all());
    }

    #[test]
    fn uniform_cubic_bspline_is_c2(pts in prop::collection::vec(dvec2(), 5..10)) {
        let s = BSpline::uniform(3, &pts).unwrap();
        let (lo, hi) = (s.domain().start(), s.domain().end());
        let mut knot = lo + 1.0;
        while knot < hi {
            let h = 1e-5;
            prop_assert!(close(s.sample(knot - 1e-12), s.sample(knot + 1e-12), 1e-9));
            prop_assert!(close(s.deriv(knot - 1e-10), s.deriv(knot + 1e-10), 1e-6));
            let acc_l = (s.deriv(knot - h) - s.deriv(knot - 2.0 * h)) / h;
            let acc_r = (s.deriv(knot + 2.0 * h) - s.deriv(knot + h)) / h;
            prop_assert!(close(acc_l, acc_r, 1e-2));
            knot += 1.0;
        }
        // The derivative is the derivative.
        let mid = 0.5 * (lo + hi) + 0.123;
        prop_assert!(close(s.deriv(mid), fd(&s, mid, 1e-6), 1e-5));
    }

    #[test]
    fn nurbs_with_unit_weights_is_the_bspline(
        pts in prop::collection::vec(dvec2(), 3..10),
        degree in 1usize..4,
        u in 0.0..1.0_f64,
    ) {
        prop_assume!(pts.len() > degree);
        let b = BSpline::clamped_uniform(degree, &pts).unwrap();
        let n = Nurbs::new(degree, b.knots().to_vec(), &pts, &vec![1.0; pts.len()]).unwrap();
        let m = Nurbs::from_bspline(&b);
        let (lo, hi) = (b.domain().start(), b.domain().end());
        let x = lo + (hi - lo) * u;
        prop_assert!(close(n.sample(x), b.sample(x), 1e-12));
        prop_assert!(close(m.sample(x), b.sample(x), 1e-12));
        prop_assert!(close(n.deriv(x), b.deriv(x), 1e-9));
    }

    #[test]
    fn slerp_is_unit_and_constant_speed(a in unit_quat(), b in unit_quat(), t in 0.0..1.0_f32, long in any::<bool>()) {
        let path = if long { SlerpPath::AsGiven } else { SlerpPath::Shortest };
        let q = slerp(a, b, t, path);
        prop_assert!((q.length() - 1.0).abs() < 1e-6);
        // Angle travelled is t × the whole angle (4-D angle between the
        // quaternions, which is half the rotation angle).
        let b2 = if !long && a.dot(b) < 0.0 { -b } else { b };
        let ang = |x: Quat, y: Quat| 2.0 * ((x - y).length()).atan2((x + y).length());
        let whole = ang(a, b2);
        prop_assume!(whole < std::f32::consts::PI - 1e-2); // antipodes: any circle
        prop_assert!((ang(a, q) - t * whole).abs() < 2e-4, "{} vs {}", ang(a, q), t * whole);
        prop_assert!((ang(q, b2) - (1.0 - t) * whole).abs() < 2e-4);
        let n = nlerp(a, b, t, path);
        prop_assert!((n.length() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn axis_angle_recovers_the_rotation(axis in (-1.0..1.0_f32, -1.0..1.0_f32, -1.0..1.0_f32), angle in 0.0..std::f32::consts::PI, snap in 0u8..4) {
        let axis = Vec3::new(axis.0, axis.1, axis.2);
        prop_assume!(axis.length() > 0.1);
        let axis = axis.normalize();
        // Also test the singular ends exactly.
        let angle = match snap { 0 => 0.0, 1 => std::f32::consts::PI, _ => angle };
        let m = glam::Mat3::from_axis_angle(axis, angle);
        let aa = AxisAngle::from_matrix(&m);
        prop_assert!((aa.axis.length() - 1.0).abs() < 1e-5);
        prop_assert!((aa.angle - angle).abs() < 2e-3, "{} vs {}", aa.angle, angle);
        prop_assert!(aa.to_quat().angle_between(Quat::from_mat3(&m)) < 3e-3);
        if angle > 1e-3 {
            let same = (aa.axis - axis).length() < 2e-3;
            let flipped_at_pi = (std::f32::consts::PI - angle) < 1e-3 && (aa.axis + axis).length() < 2e-3;
            prop_assert!(same || flipped_at_pi, "{:?} vs {:?}", aa.axis, axis);
        }
    }

    #[test]
    fn euler_round_trips(a in -3.1..3.1_f32, b in -1.5..1.5_f32, c in -3.1..3.1_f32) {
        let q = quat_from_euler(a, b, c);
        let (a2, b2, c2) = euler_from_quat(q);
        prop_assert!(quat_from_euler(a2, b2, c2).abs_diff_eq(q, 1e-5) || quat_from_euler(a2, b2, c2).abs_diff_eq(-q, 1e-5));
    }

    #[test]
    fn dual_quaternions_round_trip(r in unit_quat(), t in (coord(), coord(), coord()), p in (coord(), coord(), coord())) {
        let t = Vec3::new(t.0 as f32, t.1 as f32, t.2 as f32);
        let p = Vec3::new(p.0 as f32, p.1 as f32, p.2 as f32);
        let dq = DualQuat::from_rotation_translation(r, t);
        let (r2, t2) = dq.to_rotation_translation();
        prop_assert!(r2.abs_diff_eq(r, 1e-6));
        prop_assert!((t2 - t).length() < 1e-4 * (1.0 + t.length()));
        prop_assert!((dq.transform_point(p) - (r * p + t)).length() < 1e-3);
        let back = DualQuat::from_mat4(&dq.to_mat4());
        prop_assert!((back.transform_point(p) - dq.transform_point(p)).length() < 1e-3);
        prop_assert!(((dq * dq.conjugate()).transform_point(p) - p).length() < 1e-3);
        let n = dq.normalize().unwrap();
        prop_assert!((n.transform_point(p) - dq.transform_point(p)).length() < 1e-3);
    }

    #[test]
    fn sclerp_and_dlb_are_rigid(a in unit_quat(), b in unit_quat(), ta in (coord(), coord(), coord()), tb in (coord(), coord(), coord()), s in 0.0..1.0_f32) {
        let v = |t: (f64, f64, f64)| Vec3::new(t.0 as f32, t.1 as f32, t.2 as f32);
        let qa = DualQuat::from_rotation_translation(a, v(ta));
        let qb = DualQuat::from_rotation_translation(b, v(tb));
        let m = qa.sclerp(&qb, s, SlerpPath::Shortest);
        prop_assert!((m.real.length() - 1.0).abs() < 1e-4);
        prop_assert!(m.real.dot(m.dual).abs() < 1e-2 * (1.0 + v(ta).length() + v(tb).length()));
        // Its rotation is the slerp of the rotations.
        prop_assert!(m.rotation().angle_between(slerp(a, b, s, SlerpPath::Shortest)) < 5e-3);
        let bl = DualQuat::blend(&[(1.0 - s, qa), (s, qb)]).unwrap();
        prop_assert!((bl.real.length() - 1.0).abs() < 1e-5);
        prop_assert!(bl.real.dot(bl.dual).abs() < 1e-3 * (1.0 + v(ta).length() + v(tb).length()));
    }
}

/// Random keys: strictly increasing times, values in ±50.
fn scalar_keys(min: usize, max: usize) -> impl Strategy<Value = (Vec<f32>, Vec<f32>)> {
    prop::collection::vec((0.01..1.0_f32, -50.0..50.0_f32), min..max).prop_map(|v| {
        let mut t = 0.0;
        v.into_iter()
            .map(|(dt, x)| {
                t += dt;
                (t, x)
            })
            .unzip()
    })
}

proptest! {
    #![proptest_config(ProptestConfig {
        // The regression files sit next to this file (tests/ has no lib.rs
        // for proptest's default to find): every recorded case runs first.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(256)
    })]

    #[test]
    fn auto_clamped_tracks_never_overshoot((times, values) in scalar_keys(2, 16)) {
        let track = Track::from_values(&times, &values, Interp::Hermite).unwrap();
        for i in 0..times.len() {
            prop_assert_eq!(track.sample(times[i]), values[i]);
        }
        for i in 0..times.len() - 1 {
            let (lo, hi) = (values[i].min(values[i + 1]), values[i].max(values[i + 1]));
            let eps = 1e-4 * (1.0 + lo.abs().max(hi.abs()));
            for k in 1..32 {
                let t = times[i] + (times[i + 1] - times[i]) * k as f32 / 32.0;
                let v = track.sample(t);
                prop_assert!(v >= lo - eps && v <= hi + eps, "{} outside [{}, {}] at {}", v, lo, hi, t);
            }
        }
        // C1 at interior keys: the stored tangent is both sides' slope.
        for (i, key) in track.keys().iter().enumerate().skip(1).take(times.len().saturating_sub(2)) {
            let h = 1e-3 * (times[i] - times[i - 1]).min(times[i + 1] - times[i]);
            // Second-order one-sided differences: a first-order one is off
            // by half the curvature times h, which a tight cubic makes large.
            let v = |t: f32| track.sample(t);
            let ti = times[i];
            let left = (3.0 * v(ti) - 4.0 * v(ti - h) + v(ti - 2.0 * h)) / (2.0 * h);
            let right = (-3.0 * v(ti) + 4.0 * v(ti + h) - v(ti + 2.0 * h)) / (2.0 * h);
            let m = key.tangent.unwrap();
            let tol = 0.05 * (1.0 + m.abs()) + 2e-3 * values[i].abs() / h.max(1e-6);
            prop_assert!((left - m).abs() < tol && (right - m).abs() < tol, "{} {} {}", left, m, right);
        }
    }

    #[test]
    fn cursor_matches_random_access(
        (times, values) in scalar_keys(1, 40),
        uniform in any::<bool>(),
        probes in prop::collection::vec(-0.5..1.5_f32, 1..60),
        sorted in any::<bool>(),
    ) {
        let times: Vec<f32> = if uniform { (0..times.len()).map(|i| i as f32 * 0.1).collect() } else { times };
        let track = Track::catmull_rom(&times, &values).unwrap();
        if uniform && times.len() > 1 {
            prop_assert!(track.is_uniform());
        }
        let span = track.end() - track.start();
        let mut ts: Vec<f32> = probes.iter().map(|p| track.start() + p * span).collect();
        if sorted {
            ts.sort_by(f32::total_cmp);
        }
        let mut cursor = track.cursor();
        for &t in &ts {
            prop_assert_eq!(cursor.sample(t), track.sample(t), "at {}", t);
        }
        for (i, &t) in times.iter().enumerate() {
            prop_assert!((track.sample(t) - values[i]).abs() <= 1e-4 * (1.0 + values[i].abs()));
        }
        prop_assert_eq!(track.sample(f32::NAN), values[0]);
    }

    #[test]
    fn mixed_interpolations_hit_keys((times, values) in scalar_keys(2, 12), pick in prop::collection::vec(0u8..5, 12)) {
        let interps = [
            Interp::Constant,
            Interp::Linear,
            Interp::Hermite,
            Interp::CatmullRom,
            Interp::Ease(Easing::Penner(EaseFamily::Back, EaseMode::InOut)),
        ];
        let keys = times.iter().zip(&values).enumerate()
            .map(|(i, (&t, &v))| Key::new(t, v, interps[pick[i % pick.len()] as usize]))
            .collect();
        let track = Track::new(keys).unwrap();
        for (i, &t) in times.iter().enumerate() {
            prop_assert!((track.sample(t) - values[i]).abs() <= 1e-4 * (1.0 + values[i].abs()));
        }
        // Constant holds until the next key.
        for i in 0..times.len() - 1 {
            if track.keys()[i].interp == Interp::Constant {
                let t = 0.5 * (times[i] + times[i + 1]);
                prop_assert_eq!(track.sample(t), values[i]);
            }
        }
    }

    #[test]
    fn quaternion_tracks_stay_unit(qs in prop::collection::vec(unit_quat(), 2..8), t in 0.0..1.0_f32) {
        let times: Vec<f32> = (0..qs.len()).map(|i| i as f32).collect();
        for interp in [Interp::Linear, Interp::Hermite, Interp::CatmullRom] {
            let track = Track::from_values(&times, &qs, interp).unwrap();
            let q = track.sample(t * (qs.len() - 1) as f32);
            prop_assert!((q.length() - 1.0).abs() < 1e-5);
            for (i, k) in track.keys().iter().enumerate() {
                prop_assert!(k.value.abs_diff_eq(qs[i], 1e-5) || k.value.abs_diff_eq(-qs[i], 1e-5));
            }
        }
    }

    #[test]
    fn planar_angles_become_short_quaternion_steps(
        (times, mut angles) in scalar_keys(2, 10),
    ) {
        unwrap_angles(&mut angles);
        let keys: Vec<(f32, f32)> = times.iter().copied().zip(angles.iter().copied()).collect();
        let q = planar_quat_keys(&keys, MAX_KEY_STEP).unwrap();
        for w in q.windows(2) {
            prop_assert!(w[0].0 < w[1].0);
            prop_assert!(w[0].1.angle_between(w[1].1) <= MAX_KEY_STEP + 1e-3);
            // Consecutive keys in one hemisphere: slerp(shortest) is the intended turn.
            prop_assert!(w[0].1.dot(w[1].1) > 0.49);
        }
        let track = Track::from_values(&times, &angles, Interp::Linear).unwrap();
        let qt = planar_track_to_quat(&track, MAX_KEY_STEP).unwrap();
        for w in qt.keys().windows(2) {
            prop_assert!(w[0].value.angle_between(w[1].value) <= MAX_KEY_STEP + 1e-3);
        }
    }

    #[test]
    fn timing_curves_are_monotone(samples in prop::collection::vec((0.0..10.0_f64, 0.0..100.0_f64), 2..40), smooth in 0usize..4, ts in prop::collection::vec(0.0..1.0_f64, 20)) {
        let Ok(tc) = TimingCurve::from_samples(&samples, smooth) else { return Ok(()); };
        prop_assert_eq!(tc.sample(0.0), 0.0);
        prop_assert!((tc.sample(1.0) - 1.0).abs() < 1e-12);
        let mut ts = ts;
        ts.sort_by(f64::total_cmp);
        for w in ts.windows(2) {
            prop_assert!(tc.sample(w[0]) <= tc.sample(w[1]) + 1e-12);
        }
    }

    #[test]
    fn css_easing_solves_x(x1 in 0.0..1.0_f64, y1 in -1.0..2.0_f64, x2 in 0.0..1.0_f64, y2 in -1.0..2.0_f64, t in 0.0..1.0_f64) {
        let e = CubicBezierEasing::new(x1, y1, x2, y2).unwrap();
        let u = e.param_for(t, 1e-9);
        // x(u) from the Bézier definition directly.
        let x = 3.0 * (1.0 - u) * (1.0 - u) * u * x1 + 3.0 * (1.0 - u) * u * u * x2 + u * u * u;
        prop_assert!((x - t).abs() <= 1e-9, "x({}) = {} for t = {}", u, x, t);
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        // The regression files sit next to this file (tests/ has no lib.rs
        // for proptest's default to find): every recorded case runs first.
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(48)
    })]

    #[test]
    fn arc_length_sampling_is_equally_spaced(p in prop::array::uniform4(dvec2()), accuracy_exp in 4..10i32) {
        let c = CubicBez::new(p[0], p[1], p[2], p[3]);
        let accuracy = 10f64.powi(-accuracy_exp);
        let table = ArcLength::new(&c, accuracy).unwrap();
        let n = 23;
        let mut cursor = table.cursor();
        for k in 0..=n {
            let s = table.length() * k as f64 / n as f64;
            let t = cursor.param_at(s);
            prop_assert_eq!(t, table.param_at(s));
            // Independent reference: adaptive Gauss–Legendre to 1e-12.
            let truth = reference_length(&c, t);
            prop_assert!((truth - s).abs() <= accuracy, "s = {}, reached {} (err {:e}, acc {:e})", s, truth, (truth - s).abs(), accuracy);
        }
    }
}

/// Arc length of `c` over `[0, t]` by 5-point Gauss–Legendre, adaptive on
/// its own error: a piece is split until its halves agree with it to its
/// share of 1e-12 (independent of the table's cuts and of its error
/// estimate). Equal pieces were not enough: near a tight turn the speed
/// `|C'|` has a kink about 1e-4 wide, and 2000 equal pieces misread it by
/// up to 5e-9, more than the 1e-9 this test asks of the table (a fresh
/// seed found one; it is in the regression file).
fn reference_length(c: &CubicBez<DVec2>, t: f64) -> f64 {
    const X: [f64; 3] = [0.0, 0.538_469_310_105_683, 0.906_179_845_938_664];
    const W: [f64; 3] = [
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
    ];
    let f = |x: f64| c.deriv(x).length();
    let gl = |a: f64, b: f64| {
        let (m, r) = (0.5 * (a + b), 0.5 * (b - a));
        (W[0] * f(m)
            + W[1] * (f(m - r * X[1]) + f(m + r * X[1]))
            + W[2] * (f(m - r * X[2]) + f(m + r * X[2])))
            * r
    };
    fn split(
        gl: &dyn Fn(f64, f64) -> f64,
        a: f64,
        b: f64,
        whole: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let m = 0.5 * (a + b);
        let (left, right) = (gl(a, m), gl(m, b));
        if depth >= 40 || (left + right - whole).abs() <= tol {
            left + right
        } else {
            split(gl, a, m, left, 0.5 * tol, depth + 1)
                + split(gl, m, b, right, 0.5 * tol, depth + 1)
        }
    }
    const PIECES: usize = 16;
    let h = t / PIECES as f64;
    (0..PIECES)
        .map(|i| {
            let (a, b) = (i as f64 * h, (i + 1) as f64 * h);
            split(&gl, a, b, gl(a, b), 1e-12 / PIECES as f64, 0)
        })
        .sum()
}

#[test]
fn nurbs_quarter_circle_is_exact() {
    let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    let q64 = Nurbs::new(
        2,
        knots.clone(),
        &[DVec2::X, DVec2::ONE, DVec2::Y],
        &[1.0, FRAC_1_SQRT_2, 1.0],
    )
    .unwrap();
    let q32 = Nurbs::new(
        2,
        knots.iter().map(|&k| k as f32).collect(),
        &[Vec2::X, Vec2::ONE, Vec2::Y],
        &[1.0, FRAC_1_SQRT_2 as f32, 1.0],
    )
    .unwrap();
    let (mut e64, mut e32) = (0.0_f64, 0.0_f32);
    for k in 0..=1000 {
        let u = k as f64 / 1000.0;
        e64 = e64.max((q64.sample(u).length() - 1.0).abs());
        e32 = e32.max((q32.sample(u as f32).length() - 1.0).abs());
    }
    assert!(e64 < 1e-12, "f64 error {e64:e}");
    assert!(e32 < 1e-6, "f32 error {e32:e}");
    println!("quarter circle max radius error: f64 {e64:e}, f32 {e32:e}");
}

#[test]
fn arc_length_accuracy_figures() {
    // The figures quoted in `arclen`'s docs: requested vs reached.
    let c = CubicBez::new(
        DVec2::ZERO,
        DVec2::new(0.0, 80.0),
        DVec2::new(100.0, -40.0),
        DVec2::new(100.0, 40.0),
    );
    for acc in [1e-3, 1e-6, 1e-9] {
        let table = ArcLength::new(&c, acc).unwrap();
        let mut worst = 0.0_f64;
        for k in 0..=500 {
            let s = table.length() * k as f64 / 500.0;
            worst = worst.max((reference_length(&c, table.param_at(s)) - s).abs());
        }
        println!(
            "accuracy {acc:e}: {} intervals, worst error {worst:e}",
            table.intervals()
        );
        assert!(worst <= acc);
    }
}

#[test]
fn easing_families_are_monotone_where_they_should_be() {
    // Every family but back, elastic and bounce never goes backwards.
    for fam in EaseFamily::ALL {
        let monotone = !matches!(
            fam,
            EaseFamily::Back | EaseFamily::Elastic | EaseFamily::Bounce
        );
        for mode in [EaseMode::In, EaseMode::Out, EaseMode::InOut] {
            let e = Easing::Penner(fam, mode);
            let ok = (0..200)
                .all(|k| e.sample(k as f64 / 200.0) <= e.sample((k + 1) as f64 / 200.0) + 1e-12);
            assert!(ok || !monotone, "{e} goes backwards");
        }
    }
}

#[test]
fn a_track_is_a_curve_that_arc_length_and_retiming_take() {
    use motion_doodle::curves::{ParamCurveArclen, Retimed};
    // A straight Vec2 track, 3 px/s for 2 s: length 6 whatever the keys.
    let times = [0.0, 0.5, 1.0, 1.5, 2.0];
    let values: Vec<Vec2> = times.iter().map(|&t| Vec2::new(3.0 * t, 0.0)).collect();
    let track = Track::from_values(&times, &values, Interp::Linear).unwrap();
    assert_eq!(track.deriv(0.7), Vec2::new(3.0, 0.0));
    let len = track.arclen(1e-4).unwrap();
    assert!((len - 6.0).abs() <= 1e-4, "{len}");
    let played = Retimed::new(&track, Easing::Linear, 1e-4).unwrap();
    assert!((played.sample(0.5) - Vec2::new(3.0, 0.0)).length() < 1e-3);
}

proptest! {
    #![proptest_config(ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(64)
    })]

    #[test]
    fn split_turns_leaves_no_step_over_the_maximum(turns in 0.0..40.0_f32, frames in 1..20usize) {
        use motion_doodle::curves::planar::split_turns;
        // An angle turning `turns` radians over `frames` frames.
        let at = |t: f32| t * turns;
        let turn = |a: &f32, b: &f32| (b - a).abs();
        let mut keys = vec![(0.0, 0.0)];
        for k in 1..=frames {
            let t = k as f32 / frames as f32;
            let before = keys[keys.len() - 1];
            split_turns(before, (t, at(t)), MAX_KEY_STEP, &turn, &mut |t| at(t), &mut keys);
        }
        prop_assert!(keys.windows(2).all(|w| (w[1].1 - w[0].1).abs() <= MAX_KEY_STEP + 1e-4));
        prop_assert!(keys.windows(2).all(|w| w[1].0 > w[0].0));
    }
}
