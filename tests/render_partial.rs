//! The window's canvas draws again only where the character moved
//! (`Offscreen::submit_changed`): every frame of a played clip must be,
//! pixel for pixel, what a whole draw makes (`doodle render`'s), or the
//! window would show what no file says.

use motion_doodle::render::film::{Film, Look};
use motion_doodle::render::headless::Offscreen;
use motion_doodle::sketch::Sketch;

mod common;
use common::sample;

fn stage(sketch: &Sketch) -> Option<(Offscreen, Film)> {
    let anim = motion_doodle::synth::read(sketch).unwrap().synthesize();
    let mut screen = Offscreen::new(640, 360).ok()?;
    let film = Film::new(
        screen.renderer(),
        sketch,
        &anim.character,
        anim.clip.clone(),
    )
    .unwrap();
    Some((screen, film))
}

/// The partly drawn picture `a` is the whole draw `b`, pixel for pixel.
fn assert_same(a: &image::RgbaImage, b: &image::RgbaImage, at: &str) {
    let differ = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
    assert_eq!(differ, 0, "{at}: {differ} pixels differ");
}

/// The frame at `t` of `film` drawn on `screen` as it changed, against
/// the frame at `t` of `full` drawn whole on `whole`: the same pixels
/// (`what` names the case in the message).
fn assert_drawn_alike(
    (film, screen): (&Film, &mut Offscreen),
    (full, whole): (&Film, &mut Offscreen),
    look: &Look,
    t: f32,
    what: &str,
) {
    let a = film
        .frame(t, f32::INFINITY, look, |f| screen.render_changed(f))
        .unwrap();
    let b = full
        .frame(t, f32::INFINITY, look, |f| whole.render(f))
        .unwrap();
    assert_same(&a, &b, &format!("{what} at t = {t}"));
}

#[test]
fn a_partly_drawn_frame_is_the_whole_draw() {
    if common::gpu_skipped("a_partly_drawn_frame_is_the_whole_draw") {
        return;
    }
    // A walk, a flip (turning through every angle) over level ground, and a
    // fall over terrain, with and without ghosts.
    for (name, onion) in [("walk", 0), ("front-flip", 2), ("fall", 0)] {
        let sketch = Sketch::load(sample(name)).unwrap();
        let (Some((mut partly, film_a)), Some((mut whole, film_b))) =
            (stage(&sketch), stage(&sketch))
        else {
            eprintln!("no GPU adapter: skipped");
            return;
        };
        let look = Look {
            onion,
            ..Look::default()
        };
        let end = film_a.clip().duration;
        let frames = (end * 30.0).ceil() as usize;
        // Twice over the last frame too: a frame with nothing changed.
        for k in (0..=frames).chain([frames]) {
            let t = (k as f32 / 30.0).min(end);
            assert_drawn_alike(
                (&film_a, &mut partly),
                (&film_b, &mut whole),
                &look,
                t,
                name,
            );
        }
        assert!(
            partly.partial_draws() as usize >= frames / 2,
            "{name}: only {} of {frames} frames were drawn in part",
            partly.partial_draws()
        );
    }
}

/// While the pen moves, each gesture that turns final gives the window a
/// new clip and nothing else: its film keeps its meshes (`Film::remake`),
/// so the canvas is drawn again only where the character moves, not whole.
/// A finished stroke makes the trail anew, and the picture is still the
/// whole draw's.
#[test]
fn a_remade_film_keeps_what_did_not_change() {
    if common::gpu_skipped("a_remade_film_keeps_what_did_not_change") {
        return;
    }
    let sketch = Sketch::load(sample("walk")).unwrap();
    let anim = motion_doodle::synth::read(&sketch).unwrap().synthesize();
    // The same doodle, half drawn: what the window had a moment before.
    let mut half = sketch.clone();
    let n = half.motion[0].points.len();
    half.motion[0].points.truncate(n / 2);
    let (Some((mut screen, film)), Some((mut whole, full_film))) = (stage(&half), stage(&sketch))
    else {
        eprintln!("no GPU adapter: skipped");
        return;
    };
    let look = Look::default();
    let t = 0.25;
    film.frame(t, f32::INFINITY, &look, |f| screen.render_changed(f))
        .unwrap();

    // A new clip only: no mesh is uploaded, the frame is not drawn whole.
    let generation = screen.renderer().generation();
    let mut clip = film.clip().clone();
    clip.duration += 0.5;
    let film = film
        .remake(screen.renderer(), &half, &anim.character, clip)
        .unwrap();
    assert_eq!(screen.renderer().generation(), generation, "meshes kept");
    let parts = screen.partial_draws();
    film.frame(t, f32::INFINITY, &look, |f| screen.render_changed(f))
        .unwrap();
    assert_eq!(
        screen.partial_draws(),
        parts + 1,
        "drawn in part or not at all"
    );

    // The stroke finished: the trail anew, the picture the whole draw's.
    let film = film
        .remake(
            screen.renderer(),
            &sketch,
            &anim.character,
            anim.clip.clone(),
        )
        .unwrap();
    let end = film.clip().duration;
    for t in [0.0, 0.5 * end, end] {
        assert_drawn_alike(
            (&film, &mut screen),
            (&full_film, &mut whole),
            &look,
            t,
            "remade",
        );
    }
}

/// The pen lifts: the finished stroke adds its own trail mesh, the strokes
/// before keep theirs, and the canvas is drawn again only where the new
/// stroke lies and the character moves, the picture still the whole
/// draw's. (The window's pen-up frame: a whole redraw of the canvas was
/// most of it on a software rasterizer.)
#[test]
fn a_finished_stroke_is_drawn_where_it_lies() {
    if common::gpu_skipped("a_finished_stroke_is_drawn_where_it_lies") {
        return;
    }
    let sketch = Sketch::load(sample("two-strokes")).unwrap();
    assert!(
        sketch.motion.len() >= 2,
        "the sample has two doodle strokes"
    );
    let anim = motion_doodle::synth::read(&sketch).unwrap().synthesize();
    // What the window had before the last lift: the strokes before it.
    let mut before = sketch.clone();
    before.motion.pop();
    let (Some((mut screen, film)), Some((mut whole, full_film))) = (stage(&before), stage(&sketch))
    else {
        eprintln!("no GPU adapter: skipped");
        return;
    };
    let look = Look::default();
    let end = full_film.clip().duration;
    film.frame(0.5 * end, f32::INFINITY, &look, |f| {
        screen.render_changed(f)
    })
    .unwrap();
    let film = film
        .remake(
            screen.renderer(),
            &sketch,
            &anim.character,
            anim.clip.clone(),
        )
        .unwrap();
    let parts = screen.partial_draws();
    for (k, t) in [0.5 * end, 0.0, end].into_iter().enumerate() {
        assert_drawn_alike(
            (&film, &mut screen),
            (&full_film, &mut whole),
            &look,
            t,
            "after the lift",
        );
        assert_eq!(
            screen.partial_draws(),
            parts + k as u64 + 1,
            "the frame at t = {t} after the lift is drawn in part"
        );
    }
}
