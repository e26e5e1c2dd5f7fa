//! Tokens: the pieces of a gesture between its corners and touch-downs,
//! each named by its shape (`doodle parse --json`, `tokens`).

use super::Params;
use super::corners::Ipan;
use super::features;
use super::grammar::Gesture;
use super::prep::Point;
use doodle_sketch::MotionKind;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TokenKind {
    LineGround,
    LineUp,
    LineDown,
    LineOblique,
    ArcUp,
    ArcDown,
    LoopCw,
    LoopCcw,
    Hold,
}

/// One piece of the doodle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Token {
    pub kind: TokenKind,
    pub t0: f64,
    pub t1: f64,
    pub x0: f32,
    pub x1: f32,
    /// Highest point above the piece's chord (an arc's bulge; 0 for lines).
    pub height: f32,
}

/// The tokens of a final gesture: split at the IPAN99 corners and around a
/// flip's loop, each piece a line, an arc or the loop.
pub(crate) fn of(pts: &[Point], g: &Gesture, h: f32, p: &Params) -> Vec<Token> {
    let token = |kind, a: usize, b: usize, height| Token {
        kind,
        t0: pts[a].t,
        t1: pts[b].t,
        x0: pts[a].pos.x,
        x1: pts[b].pos.x,
        height,
    };
    match g.kind {
        MotionKind::Pause => {
            return vec![Token {
                kind: TokenKind::Hold,
                t0: g.t0,
                t1: g.t1,
                x0: g.x0,
                x1: g.x1,
                height: 0.0,
            }];
        }
        MotionKind::Shuffle => return vec![token(TokenKind::LineGround, g.a, g.b, 0.0)],
        _ => {}
    }
    if g.b <= g.a {
        return Vec::new();
    }
    let ipan = Ipan {
        d_min: p.corner_min * h,
        d_max: p.corner_max * h,
        alpha_max: p.corner_angle,
    };
    let positions: Vec<_> = pts[g.a..=g.b].iter().map(|q| q.pos).collect();
    let mut cuts: Vec<usize> = vec![g.a, g.b];
    cuts.extend(ipan.corners(&positions).iter().map(|c| g.a + c.index));
    if let Some((i, j)) = g.loop_window {
        cuts.retain(|&c| c <= i || c >= j);
        cuts.extend([i, j]);
    }
    cuts.sort_unstable();
    cuts.dedup();
    cuts.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            if g.loop_window == Some((a, b)) {
                let turn = features::turning(pts, a, b, p.turn_scale * h);
                let cw = turn.last().copied().unwrap_or(0.0) > 0.0;
                let kind = if cw {
                    TokenKind::LoopCw
                } else {
                    TokenKind::LoopCcw
                };
                return token(kind, a, b, 0.0);
            }
            piece(pts, a, b, h, &token)
        })
        .collect()
}

/// A line or an arc, by how far the piece bows from its chord.
fn piece(
    pts: &[Point],
    a: usize,
    b: usize,
    h: f32,
    token: &dyn Fn(TokenKind, usize, usize, f32) -> Token,
) -> Token {
    let (pa, pb) = (pts[a].pos, pts[b].pos);
    let chord = pa.distance(pb).max(1e-3);
    let (up, _) = features::apex(pts, a, b);
    let (down, _) = features::deepest(pts, a, b);
    let bow = up.max(down);
    if bow / chord < 0.06 {
        let d = pb - pa;
        let steep = d.y.abs() > 1.7 * d.x.abs();
        let kind = if steep {
            if d.y < 0.0 {
                TokenKind::LineUp
            } else {
                TokenKind::LineDown
            }
        } else if d.y.abs() < 0.25 * d.x.abs() && d.y.abs() < 0.1 * h {
            TokenKind::LineGround
        } else {
            TokenKind::LineOblique
        };
        return token(kind, a, b, 0.0);
    }
    if up >= down {
        token(TokenKind::ArcUp, a, b, up)
    } else {
        token(TokenKind::ArcDown, a, b, down)
    }
}
