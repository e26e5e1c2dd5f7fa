//! The files of one crate and which use which, read from their paths.
//!
//! File F uses file G when F's code (comments and its `#[cfg(test)]` tail
//! left out) names a path into G's module: `crate::a::b::…`,
//! `super::…`, or a child module by name. A path resolves to the deepest
//! module it names that has a file; a path to an item of the crate root
//! that the root re-exports (`pub use a::Item`) resolves to `a`. A parent's
//! `mod a;` and `pub use a::…` declare and re-export and are not uses.
//!
//! A parent module's file (a crate's `lib.rs`, a `mod.rs`) holds the
//! vocabulary its children share, so a child naming its parents is no
//! edge; every other pair of files that reach each other, siblings above
//! all, is a cycle.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub struct FileGraph {
    /// Module path (`["app", "ui"]`) → file, for every file of the crate.
    modules: BTreeMap<Vec<String>, PathBuf>,
    /// Module → the modules it uses.
    uses: BTreeMap<Vec<String>, Vec<Vec<String>>>,
}

impl FileGraph {
    /// The graph of the crate whose sources are in `src`.
    pub fn read(src: &Path) -> FileGraph {
        let mut modules = BTreeMap::new();
        collect(src, src, &mut modules);
        let root_exports = modules
            .get(&Vec::new())
            .map(|f| re_exports(&code_of(f)))
            .unwrap_or_default();
        let mut uses = BTreeMap::new();
        for (module, file) in &modules {
            let code = code_of(file);
            let mut used: Vec<Vec<String>> = paths(&code, module, &modules)
                .into_iter()
                .map(|path| resolve(&path, &modules, &root_exports))
                // A module's own file, and its parents' (their shared
                // vocabulary, which every child may use), are no edge.
                .filter(|m| !module.starts_with(m))
                .collect();
            used.sort();
            used.dedup();
            uses.insert(module.clone(), used);
        }
        FileGraph { modules, uses }
    }

    pub fn len(&self) -> usize {
        self.modules.len()
    }

    /// Each group of files that reach each other (Tarjan's strongly
    /// connected components with more than one file), by file name.
    pub fn cycles(&self) -> Vec<Vec<String>> {
        let index: BTreeMap<&Vec<String>, usize> = self
            .modules
            .keys()
            .enumerate()
            .map(|(i, m)| (m, i))
            .collect();
        let edges: Vec<Vec<usize>> = self
            .modules
            .keys()
            .map(|m| {
                self.uses[m]
                    .iter()
                    .filter_map(|u| index.get(u).copied())
                    .collect()
            })
            .collect();
        let names: Vec<String> = self
            .modules
            .values()
            .map(|f| f.display().to_string())
            .collect();
        strongly_connected(&edges)
            .into_iter()
            .filter(|c| c.len() > 1)
            .map(|c| c.into_iter().map(|i| names[i].clone()).collect())
            .collect()
    }
}

fn collect(src: &Path, dir: &Path, out: &mut BTreeMap<Vec<String>, PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            collect(src, &path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            // The binary's root beside a library's is another crate, whose
            // paths into the library are `motion_doodle::…`.
            if path.file_name().is_some_and(|n| n == "main.rs") && dir.join("lib.rs").exists() {
                continue;
            }
            let rel = path.strip_prefix(src).unwrap().with_extension("");
            let mut module: Vec<String> = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            if matches!(
                module.last().map(String::as_str),
                Some("mod" | "lib" | "main")
            ) {
                module.pop();
            }
            out.insert(module, path);
        }
    }
}

/// The file's code: comments removed, and everything from its first
/// `#[cfg(test)]` on (the unit tests sit at the end of a file and may use
/// anything).
fn code_of(file: &Path) -> String {
    let text = std::fs::read_to_string(file).unwrap();
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    text.lines()
        .map(|line| match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// `pub use a::{B, C};` in the crate root: B → a, C → a.
fn re_exports(code: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for statement in code.split(';') {
        let s = statement.trim();
        let Some(rest) = s.strip_prefix("pub use ") else {
            continue;
        };
        let Some((module, items)) = rest.split_once("::") else {
            continue;
        };
        for item in items
            .split([',', '{', '}', ' ', '\n'])
            .filter(|i| !i.is_empty())
        {
            out.insert(item.to_string(), module.trim().to_string());
        }
    }
    out
}

/// Every path the code names into the crate, as module-path segments from
/// the crate root (the last segment may be an item).
fn paths(
    code: &str,
    module: &[String],
    modules: &BTreeMap<Vec<String>, PathBuf>,
) -> Vec<Vec<String>> {
    // A parent's `mod a;` and `pub use a::…;` are declarations, not uses.
    let code: String = code
        .split(';')
        .filter(|s| {
            let s = s.trim_start();
            !(s.starts_with("mod ") || s.starts_with("pub mod ") || s.starts_with("pub use "))
        })
        .collect::<Vec<_>>()
        .join(";");
    let children: Vec<&String> = modules
        .keys()
        .filter(|m| m.len() == module.len() + 1 && m.starts_with(module))
        .map(|m| m.last().unwrap())
        .collect();
    let words = segments(&code);
    let mut out = Vec::new();
    for path in words {
        let mut base: Vec<String> = match path.first().map(String::as_str) {
            Some("crate") => Vec::new(),
            Some("super") => {
                let mut m = module.to_vec();
                let mut p = &path[..];
                while p.first().is_some_and(|s| s == "super") {
                    m.pop();
                    p = &p[1..];
                }
                out.push([m, p.to_vec()].concat());
                continue;
            }
            Some("self") => module.to_vec(),
            Some(first) if children.iter().any(|c| *c == first) => {
                out.push([module.to_vec(), path.clone()].concat());
                continue;
            }
            _ => continue,
        };
        base.extend(path[1..].iter().cloned());
        out.push(base);
    }
    out
}

/// Paths `a::b::c` in the code, including each branch of a `use a::{b, c::d}`
/// group.
fn segments(code: &str) -> Vec<Vec<String>> {
    let chars: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts_word = (chars[i].is_alphabetic() || chars[i] == '_')
            && (i == 0
                || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_' || chars[i - 1] == ':'));
        if !starts_word {
            i += 1;
            continue;
        }
        let (path, end) = path_at(&chars, i, Vec::new(), &mut out);
        if path.len() > 1 {
            out.push(path);
        }
        i = end.max(i + 1);
    }
    out
}

/// Reads `a::b::…` from `start`, appending each finished branch of a brace
/// group to `out`; returns the path read and the index after it.
fn path_at(
    chars: &[char],
    start: usize,
    prefix: Vec<String>,
    out: &mut Vec<Vec<String>>,
) -> (Vec<String>, usize) {
    let mut path = prefix;
    let mut i = start;
    loop {
        let s = i;
        while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
            i += 1;
        }
        if i == s {
            return (path, i);
        }
        path.push(chars[s..i].iter().collect());
        if chars.get(i) == Some(&':') && chars.get(i + 1) == Some(&':') {
            i += 2;
            if chars.get(i) == Some(&'{') {
                i += 1;
                loop {
                    while i < chars.len() && (chars[i].is_whitespace() || chars[i] == ',') {
                        i += 1;
                    }
                    if i >= chars.len() || chars[i] == '}' {
                        return (Vec::new(), i + 1);
                    }
                    let (branch, end) = path_at(chars, i, path.clone(), out);
                    if branch.len() > 1 {
                        out.push(branch);
                    }
                    i = end.max(i + 1);
                    // Skip an `as name`.
                    while i < chars.len() && !matches!(chars[i], ',' | '}') {
                        i += 1;
                    }
                }
            }
        } else {
            return (path, i);
        }
    }
}

/// The file a path lands in: the deepest module it names that has a file,
/// or, for an item the root re-exports, the module it comes from.
fn resolve(
    path: &[String],
    modules: &BTreeMap<Vec<String>, PathBuf>,
    root_exports: &BTreeMap<String, String>,
) -> Vec<String> {
    if path.len() == 1
        && let Some(from) = root_exports.get(&path[0])
    {
        return vec![from.clone()];
    }
    (0..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|m| modules.contains_key(m))
        .unwrap_or_default()
}

/// Tarjan's algorithm: the strongly connected components of a graph given
/// as adjacency lists.
fn strongly_connected(edges: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct State<'a> {
        edges: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    fn visit(s: &mut State, v: usize) {
        s.index[v] = Some(s.next);
        s.low[v] = s.next;
        s.next += 1;
        s.stack.push(v);
        s.on_stack[v] = true;
        for &w in &s.edges[v] {
            match s.index[w] {
                None => {
                    visit(s, w);
                    s.low[v] = s.low[v].min(s.low[w]);
                }
                Some(iw) if s.on_stack[w] => s.low[v] = s.low[v].min(iw),
                _ => {}
            }
        }
        if Some(s.low[v]) == s.index[v] {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack[w] = false;
                component.push(w);
                if w == v {
                    break;
                }
            }
            s.out.push(component);
        }
    }
    let n = edges.len();
    let mut s = State {
        edges,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in 0..n {
        if s.index[v].is_none() {
            visit(&mut s, v);
        }
    }
    s.out
}
