//! The character stage: seven drawn links become a skeleton.
//!
//! Following Thorne, Burke and van de Panne (*Motion Doodles*, SIGGRAPH
//! 2004), a character is drawn as seven links, one stroke each, in any
//! order: head, torso, upper arm, lower arm, upper leg, lower leg, foot.
//! [`Character::infer`] reads which stroke is which from each stroke's
//! principal axes and oriented box ([`obb`]), places the joints where the
//! links meet, weighs each link by its box's area, and binds every further
//! stroke (hair, a hand, a hat, a nose) to the link nearest to it. The far
//! arm and leg are copies of the drawn ones. The result stands on a
//! [`Skeleton`] named as in `docs/skeleton.md`, with planar forward kinematics.
//!
//! The built-in character is a sketch file in the repository, read through
//! the same inference ([`Character::builtin`]).
//!
//! Coordinates are canvas pixels, y down; angles are counter-clockwise as
//! seen on screen (see [`skeleton`]).

mod bind;
mod builtin;
mod error;
mod identify;
mod joints;
mod names;
pub mod obb;
mod part;
pub mod skeleton;
mod summary;
mod terms;

pub use bind::{Binding, Detail};
pub use builtin::{BUILTIN_FILE, BUILTIN_SKETCH, builtin_sketch};
pub use error::{CharacterError, Doubt};
pub use names::{Bone, Joint, Side};
pub use skeleton::{BoneFrame, BoneRest, Pose, Posed, Skeleton, screen_angle, turn};
pub use summary::{JointMap, Summary};

pub use doodle_sketch::Facing;
use doodle_sketch::{Canvas, Link, Links, Sketch, Stroke};
use part::Scene;

/// A character read from its strokes: the skeleton, which stroke is which
/// link, the details, every stroke bound to its bone, its height and the way
/// it faces.
#[derive(Clone, Debug, PartialEq)]
pub struct Character {
    pub skeleton: Skeleton,
    /// The stroke of each link, inferred or as the person set them.
    pub links: Links,
    /// Every stroke that is not a link, with the link it is bound to.
    pub details: Vec<Detail>,
    /// Every stroke's binding to its bone (limbs twice: near and far).
    pub bindings: Vec<Binding>,
    /// H: the vertical extent of the seven link strokes as drawn, details
    /// excluded (`docs/skeleton.md`, Height H).
    pub height: f32,
    /// The way the foot points: from the ankle to the toe.
    pub facing: Facing,
    /// Whether this is the built-in character.
    pub builtin: bool,
}

impl Character {
    /// Reads a character from its strokes, in any drawing order. `links`,
    /// when given (the file's override), replaces the inference: the
    /// strokes are then taken as the person said, with no doubt raised.
    pub fn infer(strokes: &[Stroke], links: Option<Links>) -> Result<Character, CharacterError> {
        let scene = Scene::new(strokes);
        let links = match links {
            Some(links) => checked(&scene, links)?,
            None => identify::identify(&scene)?,
        };
        let frame = terms::frame(&scene, links);
        let placed = joints::place(&scene, &frame);
        let skeleton = Skeleton::new(placed.joints, placed.masses, placed.sole);
        let details = bind::details(&scene, links);
        let bindings = bind::bindings(&scene, &skeleton, links, &details);
        let (lo, hi) = Link::ALL
            .iter()
            .map(|&l| &scene.parts[links.get(l)])
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.min_y), hi.max(p.max_y))
            });
        let ankle = skeleton.rest_joint(Joint::NearAnkle);
        let toe = skeleton.rest_joint(Joint::NearToe);
        Ok(Character {
            skeleton,
            links,
            details,
            bindings,
            height: (hi - lo).max(0.0),
            facing: if toe.x >= ankle.x {
                Facing::Right
            } else {
                Facing::Left
            },
            builtin: false,
        })
    }

    /// The sketch's character: drawn (with the file's `links` override) or,
    /// when the sketch has no character strokes, the built-in one.
    pub fn from_sketch(sketch: &Sketch) -> Result<Character, CharacterError> {
        if sketch.uses_builtin_character() {
            Ok(Character::builtin())
        } else {
            Character::infer(&sketch.character, sketch.links)
        }
    }

    /// The rest pose placed at clip time 0: both ankles at `x`, the sole on
    /// the ground line ([`Skeleton::placement`]).
    pub fn placement(&self, ground_y: f32, x: f32) -> Pose {
        self.skeleton.placement(ground_y, x)
    }

    /// Where the window stands the character before any doodle: at 15% of
    /// the canvas width, 85% if it faces left (`docs/skeleton.md`, Placement).
    pub fn standing(&self, canvas: Canvas, ground_y: f32) -> Pose {
        let at = match self.facing {
            Facing::Right => 0.15,
            Facing::Left => 0.85,
        };
        self.placement(ground_y, at * canvas.width)
    }
}

/// Checks a `links` override against the strokes.
fn checked(scene: &Scene, links: Links) -> Result<Links, CharacterError> {
    let count = scene.parts.len();
    for (k, &link) in Link::ALL.iter().enumerate() {
        let stroke = links.get(link);
        if stroke >= count {
            return Err(CharacterError::LinkOutOfRange {
                link,
                stroke,
                count,
            });
        }
        if let Some(&first) = Link::ALL[..k].iter().find(|&&o| links.get(o) == stroke) {
            return Err(CharacterError::LinkRepeated {
                stroke,
                first,
                second: link,
            });
        }
        if scene.parts[stroke].pts.is_empty() {
            return Err(CharacterError::LinkEmpty { link, stroke });
        }
    }
    Ok(links)
}
