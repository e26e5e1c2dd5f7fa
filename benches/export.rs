//! Exporting a 60-second doodle's animation: glTF binary (baked LINEAR and
//! --cubic), BVH and CSV, each to bytes in memory (the atomic write is the
//! file system's time, not ours).

use criterion::{Criterion, criterion_group, criterion_main};
use doodle_testkit::doodle;
use motion_doodle::export::{ExportOptions, bake, gltf, write_bvh, write_csv};
use motion_doodle::sketch::Sketch;
use motion_doodle::synth::animate;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut sketch = Sketch::default();
    sketch.motion.push(doodle::minute_doodle());
    let anim = animate(&sketch).expect("the built-in character reads");
    eprintln!(
        "60 s doodle: {} motions, clip {:.1} s",
        anim.reading.motions.len(),
        anim.clip.duration
    );
    let baked = ExportOptions::default();
    let cubic = ExportOptions {
        cubic: true,
        ..baked
    };
    eprintln!(
        "glb: {} bytes baked, {} bytes cubic",
        gltf::document(&anim, &baked).unwrap().to_glb().len(),
        gltf::document(&anim, &cubic).unwrap().to_glb().len()
    );
    c.bench_function("export/60 s doodle to .glb (baked 30 fps)", |b| {
        b.iter(|| gltf::document(black_box(&anim), &baked).unwrap().to_glb())
    });
    c.bench_function("export/60 s doodle to .glb (--cubic)", |b| {
        b.iter(|| gltf::document(black_box(&anim), &cubic).unwrap().to_glb())
    });
    c.bench_function("export/60 s doodle to .bvh", |b| {
        b.iter(|| write_bvh(black_box(&anim), &baked))
    });
    c.bench_function("export/60 s doodle to .csv", |b| {
        b.iter(|| write_csv(&bake(&anim.clip, &anim.character.skeleton, 30.0)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
