//! The layout's promises, enforced (docs/architecture.md): the crate graph
//! runs forward through the pipeline's stages, the GPU and window crates
//! stay where they belong, the test kit never ships, and no two files of a
//! crate use each other.
//!
//! The crate graph is read from `cargo metadata`'s source, the manifests;
//! the file graph from each file's paths (`crate::…`, `super::…` and child
//! modules), the way a reviewer reads the imports.

mod files;
mod manifest;

use files::FileGraph;
use manifest::Manifest;
use std::path::Path;

/// The stages in pipeline order: a crate may depend only on crates of a
/// lower order. Render and export share an order, so neither may use the
/// other. The test kit draws sketches and characters for the tests and
/// runs whole cases through the pipeline (the fuzz target's); it comes
/// after every stage, and no crate may depend on it except as a
/// dev-dependency.
const STAGES: [(&str, u32); 10] = [
    ("doodle-curves", 0),
    ("doodle-sketch", 1),
    ("doodle-character", 2),
    ("doodle-segment", 3),
    ("doodle-synth", 4),
    ("doodle-figure", 5),
    ("doodle-render", 6),
    ("doodle-export", 6),
    ("doodle-testkit", 7),
    ("motion-doodle", 8),
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn manifests() -> Vec<Manifest> {
    let mut all = vec![Manifest::read(&root().join("Cargo.toml"))];
    let mut dirs: Vec<_> = std::fs::read_dir(root().join("crates"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    dirs.sort();
    all.extend(dirs.iter().map(|d| Manifest::read(&d.join("Cargo.toml"))));
    all
}

fn order(name: &str) -> Option<u32> {
    STAGES.iter().find(|(n, _)| *n == name).map(|&(_, o)| o)
}

#[test]
fn every_crate_depends_only_on_earlier_stages() {
    let manifests = manifests();
    assert!(manifests.len() >= 10, "{} manifests", manifests.len());
    for m in &manifests {
        for dep in m.dependencies.iter().filter(|d| d.starts_with("doodle-")) {
            assert_ne!(
                dep, "doodle-testkit",
                "{}: the test kit is a dev-dependency only",
                m.name
            );
            let (Some(from), Some(to)) = (order(&m.name), order(dep)) else {
                panic!("{} → {dep}: a crate missing from STAGES", m.name);
            };
            assert!(to < from, "{} → {dep}: an arrow back", m.name);
        }
    }
    let curves = manifests
        .iter()
        .find(|m| m.name == "doodle-curves")
        .unwrap();
    assert!(
        curves
            .dependencies
            .iter()
            .all(|d| !d.starts_with("doodle-")),
        "curves depends on {:?}",
        curves.dependencies
    );
}

#[test]
fn gpu_and_window_crates_stay_in_render_and_the_app() {
    for m in manifests() {
        let has = |dep: &str| m.dependencies.iter().any(|d| d == dep);
        let app = m.name == "motion-doodle";
        for window in ["winit", "egui", "egui-winit", "egui-wgpu"] {
            assert!(app || !has(window), "{} depends on {window}", m.name);
        }
        assert!(
            app || m.name == "doodle-render" || !has("wgpu"),
            "{} depends on wgpu",
            m.name
        );
    }
}

#[test]
fn no_two_files_of_a_crate_use_each_other() {
    let mut dirs = vec![root().join("src")];
    let mut crates: Vec<_> = std::fs::read_dir(root().join("crates"))
        .unwrap()
        .map(|e| e.unwrap().path().join("src"))
        .collect();
    crates.sort();
    dirs.extend(crates);
    let mut files = 0;
    let mut cycles = Vec::new();
    for dir in &dirs {
        let graph = FileGraph::read(dir);
        files += graph.len();
        cycles.extend(graph.cycles());
    }
    assert!(files > 80, "read only {files} files");
    assert!(
        cycles.is_empty(),
        "files that use each other:\n{}",
        cycles
            .iter()
            .map(|c| format!("  {}", c.join(" ↔ ")))
            .collect::<Vec<_>>()
            .join("\n")
    );
}
