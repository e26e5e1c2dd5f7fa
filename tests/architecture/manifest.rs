//! A package's name and its normal dependencies, read from its
//! `Cargo.toml`. Only the two tables the rules need are read:
//! `[package]`'s `name` and the keys of `[dependencies]` (dev-dependencies
//! may use anything, the test kit included).

use std::path::Path;

pub struct Manifest {
    pub name: String,
    /// Package names under `[dependencies]`.
    pub dependencies: Vec<String>,
}

impl Manifest {
    pub fn read(path: &Path) -> Manifest {
        let text =
            std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut name = None;
        let mut dependencies = Vec::new();
        let mut table = String::new();
        for line in text.lines().map(str::trim) {
            if line.starts_with('[') {
                table = line.trim_matches(['[', ']']).to_string();
                continue;
            }
            let Some((key, value)) = line.split_once('=') else {
                continue;
            };
            let key = key.trim().trim_end_matches(".workspace").to_string();
            match table.as_str() {
                "package" if key == "name" => {
                    name = Some(value.trim().trim_matches('"').to_string());
                }
                // `x = { package = "y", … }` renames: the package is y.
                "dependencies" if !key.starts_with('#') => {
                    let renamed = value
                        .split_once("package = \"")
                        .and_then(|(_, rest)| rest.split_once('"'))
                        .map(|(package, _)| package.to_string());
                    dependencies.push(renamed.unwrap_or(key));
                }
                _ => {}
            }
        }
        Manifest {
            name: name.unwrap_or_else(|| panic!("{}: no package name", path.display())),
            dependencies,
        }
    }
}
