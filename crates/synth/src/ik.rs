//! Two-link inverse kinematics in the plane: where the knee goes so that
//! the ankle reaches its target.
//!
//! With the hip at H, the target at A at distance d, and link lengths l₁
//! (thigh) and l₂ (shin), the law of cosines gives the angle at the hip
//! between HA and the thigh, α = acos((l₁² + d² − l₂²) / 2 l₁ d). The knee
//! sits on one of the two sides of HA; a leg bends its knee forward, the way
//! the character faces. A target out of reach is approached along HA with
//! the leg straight.

use glam::Vec2;

/// The solved leg: knee and ankle positions, and whether the ankle reached
/// its target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    pub knee: Vec2,
    pub ankle: Vec2,
    pub reached: bool,
}

/// Solves for the knee; `forward` is the unit x direction the knee should
/// point (the facing).
pub fn solve(hip: Vec2, target: Vec2, l1: f32, l2: f32, forward: f32) -> Leg {
    let to = target - hip;
    let d_raw = to.length();
    let dir = if d_raw > 1e-6 { to / d_raw } else { Vec2::Y };
    let (lo, hi) = ((l1 - l2).abs() + 1e-4, l1 + l2 - 1e-4);
    let d = d_raw.clamp(lo, hi.max(lo));
    let cos = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
    let alpha = cos.acos();
    let ankle = hip + dir * d;
    // The knee stays on one side of the line from hip to ankle, whatever
    // that line's direction: turned from it by −α for a character facing
    // +x (y down, so −α turns toward +x when the leg hangs down). Choosing
    // "the candidate further forward" instead flips the knee through the
    // line as a swinging leg passes horizontal: a broken-knee snap between
    // two keys.
    let side = if forward >= 0.0 { -1.0 } else { 1.0 };
    let knee = hip + l1 * Vec2::from_angle(side * alpha).rotate(dir);
    Leg {
        knee,
        ankle,
        reached: (d - d_raw).abs() < 1e-3,
    }
}

/// Like [`solve`], with a soft reach (after Nicholas, "Soft IK", 2011): a
/// target within `soft` × (l₁ + l₂) of full reach is approached along an
/// exponential, so the knee unfolds smoothly instead of snapping straight
/// (near full extension the knee angle moves infinitely fast with the
/// target: α = acos(d / 2l) for equal links). The ankle falls short of the
/// target by at most soft · e⁻¹ of the leg; for feet in the air only.
pub fn solve_soft(hip: Vec2, target: Vec2, l1: f32, l2: f32, forward: f32, soft: f32) -> Leg {
    let full = l1 + l2;
    let ds = (soft * full).max(1e-4);
    let start = full - ds;
    let to = target - hip;
    let d = to.length();
    if d <= start {
        return solve(hip, target, l1, l2, forward);
    }
    let eased = start + ds * (1.0 - (-(d - start) / ds).exp());
    let leg = solve(hip, hip + to * (eased / d), l1, l2, forward);
    Leg {
        reached: false,
        ..leg
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reaches_and_keeps_lengths_and_bends_forward() {
        let hip = Vec2::new(0.0, 0.0);
        let target = Vec2::new(10.0, 60.0);
        let leg = solve(hip, target, 40.0, 38.0, 1.0);
        assert!(leg.reached);
        assert!(leg.ankle.distance(target) < 1e-3);
        assert!((leg.knee.distance(hip) - 40.0).abs() < 1e-3);
        assert!((leg.knee.distance(leg.ankle) - 38.0).abs() < 1e-3);
        // The knee is ahead of the line from hip to ankle.
        let mid = (hip + target) / 2.0;
        assert!(leg.knee.x > mid.x);
        let back = solve(hip, target, 40.0, 38.0, -1.0);
        assert!(back.knee.x < mid.x);
    }

    #[test]
    fn the_knee_never_crosses_the_leg_line_as_the_leg_swings_round() {
        // The ankle swept from behind, under, to in front of and above the
        // hip: the knee stays on the same side of hip→ankle all the way.
        let hip = Vec2::ZERO;
        for facing in [1.0f32, -1.0] {
            let mut last: Option<f32> = None;
            for k in 0..=180 {
                let a = (k as f32).to_radians() * 1.5 - 0.3;
                let target = 60.0 * Vec2::new(-a.cos(), a.sin());
                let leg = solve(hip, target, 40.0, 38.0, facing);
                let side = (target - hip).perp_dot(leg.knee - hip).signum() * facing;
                assert!(last.is_none_or(|s| s == side), "the knee flipped at {k}");
                last = Some(side);
            }
        }
    }

    #[test]
    fn a_soft_leg_unfolds_smoothly_through_full_reach() {
        // The target pulled away from the hip 0.1 px at a time, through
        // full reach: the hard knee snaps straight (its angle's rate blows
        // up at full extension), the soft one never turns more than 1° a
        // step, stops short of the target by at most soft · e⁻¹ of the leg,
        // and matches the hard solution well inside its reach.
        let (l1, l2, soft) = (40.0, 38.0, 0.08);
        let knee = |leg: Leg| (leg.knee - Vec2::ZERO).angle_to(leg.ankle - leg.knee).abs();
        let mut last: Option<(f32, f32)> = None;
        let mut hard_worst = 0.0f32;
        let mut soft_worst = 0.0f32;
        for k in 0..400 {
            let target = Vec2::new(0.0, 60.0 + 0.1 * k as f32);
            let hard = knee(solve(Vec2::ZERO, target, l1, l2, 1.0));
            let leg = solve_soft(Vec2::ZERO, target, l1, l2, 1.0, soft);
            let s = knee(leg);
            if let Some((h0, s0)) = last {
                hard_worst = hard_worst.max((hard - h0).abs().to_degrees());
                soft_worst = soft_worst.max((s - s0).abs().to_degrees());
            }
            last = Some((hard, s));
            let short = target.length().min(l1 + l2) - leg.ankle.length();
            assert!(short <= soft * (l1 + l2) * (-1f32).exp() + 1e-3, "{short}");
            if target.length() < (1.0 - soft) * (l1 + l2) {
                assert!((s - hard).abs() < 1e-4);
            }
        }
        assert!(soft_worst < 1.0, "soft: {soft_worst}° in one step");
        assert!(
            hard_worst > 3.0 * soft_worst,
            "hard {hard_worst}° vs soft {soft_worst}°"
        );
    }

    #[test]
    fn out_of_reach_goes_straight_toward_the_target() {
        let leg = solve(Vec2::ZERO, Vec2::new(0.0, 500.0), 40.0, 38.0, 1.0);
        assert!(!leg.reached);
        assert!((leg.ankle.y - 78.0).abs() < 0.01);
    }
}
