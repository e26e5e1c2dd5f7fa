//! The synthesizer's iteration probe (issue 14): `doodle check` on every
//! file in `sketches/` (the library call the command makes), and the
//! key-to-key spikes of the synthesizer bar's corpus (`tests/synth_bar.rs`'s
//! rule: a key step over 30° and 2.5× both neighbours) broken down by
//! motion kind, track and where in the motion. Builds without the renderer:
//! `cargo run -p doodle-testkit --example motion_probe --profile test`.
//! Arguments: `check`, `spikes` (default both), `list` to print each spike,
//! `bar` for `doodle check`'s figures over the corpus, `dump FILE|SEED T0 T1`
//! for the leg tracks' keys of one sketch.

use doodle_character::{Character, Joint};
use doodle_curves::AnyTrack;
use doodle_segment::read_sketch;
use doodle_sketch::Sketch;
use doodle_synth::{Settings, synthesize};
use doodle_testkit::{doodle, samples};
use std::collections::BTreeMap;
use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let all = args.is_empty() || args.iter().all(|a| a == "list");
    if all || args.iter().any(|a| a == "check") {
        check();
    }
    if args.first().is_some_and(|a| a == "dump") {
        dump(&args[1], args[2].parse().unwrap(), args[3].parse().unwrap());
        return;
    }
    if args.iter().any(|a| a == "bar") {
        bar();
    }
    if all || args.iter().any(|a| a == "spikes" || a == "held") {
        spikes(args.iter().any(|a| a == "list"));
    }
}

fn check() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sketches");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    names.sort();
    let mut pass = 0;
    for p in &names {
        let sketch = Sketch::load(p).unwrap();
        let anim = doodle_synth::animate(&sketch).unwrap();
        let report = doodle_synth::check::check(&anim, doodle_synth::limits::Limits::builtin());
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        if report.ok {
            pass += 1;
        } else {
            print!("{}", report.text(&name));
        }
    }
    println!("doodle check: {pass} of {} pass", names.len());
}

fn corpus() -> Vec<(String, Sketch)> {
    let samples = samples::doodle_samples()
        .into_iter()
        .map(|s| (s.name.to_string(), s.sketch));
    samples.chain(samples::tuning_corpus()).collect()
}

/// `doodle check`'s figures over the bar's corpus: frames outside the
/// joint limits, and each figure's worst (the key step aside).
fn bar() {
    let mut outside = 0;
    let mut frames = 0;
    let mut worst: BTreeMap<&'static str, (f32, String)> = BTreeMap::new();
    for (name, sketch) in corpus() {
        let anim = doodle_synth::animate(&sketch).unwrap();
        let r = doodle_synth::check::check(&anim, doodle_synth::limits::Limits::builtin());
        outside += r.outside;
        frames += r.frames;
        if r.outside > 0 {
            println!("{name}: {} outside, worst {:?}", r.outside, r.worst);
        }
        let out: Vec<_> = r
            .figures
            .iter()
            .filter(|f| !f.ok)
            .map(|f| format!("{} {:.3} at {}", f.name, f.value, f.at))
            .collect();
        if !out.is_empty() {
            println!("{name}: OUT {out:?}");
        }
        for f in &r.figures {
            let w = worst.entry(f.name).or_insert((0.0, String::new()));
            if f.value > w.0 {
                *w = (f.value, format!("{name} {}", f.at));
            }
        }
    }
    println!("outside: {outside} of {frames} frames");
    for (k, (v, at)) in &worst {
        println!("  worst {k}: {v:.3} ({at})");
    }
}

fn spikes(list: bool) {
    // `held`: the motion bar's held-out doodles, which nothing was tuned on.
    let cases = if std::env::args().any(|a| a == "held") {
        samples::held_out_corpus()
    } else {
        corpus()
    };
    let mut by_kind: BTreeMap<String, usize> = BTreeMap::new();
    let mut by_track: BTreeMap<String, usize> = BTreeMap::new();
    let mut by_kind_track_u: BTreeMap<String, usize> = BTreeMap::new();
    let mut total = 0;
    let mut lines = Vec::new();
    for (name, sketch) in &cases {
        let character = Character::from_sketch(sketch).unwrap();
        let mut motions = read_sketch(sketch, character.height, character.facing).motions;
        doodle_segment::apply_edits(&mut motions, &sketch.edits);
        let settings = Settings::for_sketch(sketch, &character);
        let synth = synthesize(&character, settings, &motions);
        let spans = synth.spans().to_vec();
        let clip = synth.clip();
        for spike in doodle_testkit::spikes::spikes(&clip, &spans) {
            let (t, [before, step, after]) = (spike.time, spike.steps);
            let (kind, u, prev, next) = match spike.span {
                Some(i) => {
                    let s = &spans[i];
                    (
                        format!("{:?}", s.kind),
                        (t - s.start) / (s.end - s.start),
                        i.checked_sub(1)
                            .map_or("-".to_string(), |j| format!("{:?}", spans[j].kind)),
                        spans
                            .get(i + 1)
                            .map_or("-".to_string(), |n| format!("{:?}", n.kind)),
                    )
                }
                None => ("gap".into(), 0.0, "-".into(), "-".into()),
            };
            total += 1;
            *by_kind.entry(kind.clone()).or_default() += 1;
            let tr = &spike.track;
            let joint = tr.trim_start_matches("near_").trim_start_matches("far_");
            *by_track.entry(joint.to_string()).or_default() += 1;
            let bucket = (u * 10.0).floor().min(9.0) as i32;
            *by_kind_track_u
                .entry(format!("{kind:>10} {joint:<14} u{bucket}"))
                .or_default() += 1;
            lines.push(format!(
                "{step:.0}° {name}: {tr} at t = {t:.3} ({prev} > {kind} u={u:.2} > {next}) steps {before:.0} [{step:.0}] {after:.0}"
            ));
        }
    }
    if list {
        for l in &lines {
            println!("{l}");
        }
    }
    println!("by kind: {by_kind:?}");
    println!("by track: {by_track:?}");
    let mut v: Vec<_> = by_kind_track_u.into_iter().collect();
    v.sort_by_key(|e| std::cmp::Reverse(e.1));
    for (k, n) in v.iter().take(30) {
        println!("  {n:4} {k}");
    }
    println!("spikes: {total} over {} cases", cases.len());
}

/// `dump FILE T0 T1`: the spans and every leg track's keys between T0 and T1
/// (degrees), as the pipeline animates FILE.
fn dump(file: &str, t0: f32, t1: f32) {
    // A number: a generated doodle of the bar's corpus, by its seed.
    let sketch = match file.parse::<u64>() {
        Ok(seed) => {
            let vocab = doodle::vocabulary();
            let single = (1000..1000 + 10 * vocab.len() as u64)
                .contains(&seed)
                .then(|| vocab[((seed - 1000) / 10) as usize]);
            samples::generated(seed, single)
        }
        Err(_) => Sketch::load(Path::new(file)).unwrap(),
    };
    let anim = doodle_synth::animate(&sketch).unwrap();
    for m in &anim.reading.motions {
        println!(
            "{:?} {:.3}..{:.3} x1 {:.1} h {:.1}",
            m.kind,
            anim.settings.clip_time(m.t0),
            anim.settings.clip_time(m.t1),
            m.x1,
            m.height
        );
    }
    let names: Vec<_> = anim
        .clip
        .tracks
        .keys()
        .filter(|n| {
            ["hip", "knee", "ankle", "torso", "root_angle"]
                .iter()
                .any(|j| n.contains(j))
        })
        .cloned()
        .collect();
    let mut header = format!("{:>7}", "t");
    for n in &names {
        header += &format!(" {:>9}", n.replace("near_", "n").replace("far_", "f"));
    }
    println!("{header}");
    let first = &anim.clip.tracks[&names[0]];
    let AnyTrack::Scalar(first) = first else {
        return;
    };
    for (k, key) in first.keys().iter().enumerate() {
        if key.time < t0 || key.time > t1 {
            continue;
        }
        let mut line = format!("{:7.3}", key.time);
        for n in &names {
            if let AnyTrack::Scalar(tr) = &anim.clip.tracks[n] {
                line += &format!(" {:9.1}", tr.keys()[k].value.to_degrees());
            }
        }
        if let Some(AnyTrack::Vec2(tr)) = anim.clip.tracks.get("root.position") {
            let p = tr.keys()[k].value;
            line += &format!("  root {:.1},{:.1}", p.x, p.y);
        }
        // The feet over the ground (y up): ankle and toe of each side.
        let posed = anim
            .character
            .skeleton
            .forward(&doodle_synth::Sampler::new(&anim.clip).pose(key.time));
        let ground = anim.settings.ground;
        for (a, t) in [
            (Joint::FarAnkle, Joint::FarToe),
            (Joint::NearAnkle, Joint::NearToe),
        ] {
            let (a, t) = (posed.joint(a), posed.joint(t));
            line += &format!(
                " | {:.0},{:.1} {:.0},{:.1}",
                a.x,
                ground - a.y,
                t.x,
                ground - t.y
            );
        }
        println!("{line}");
    }
}
