//! What opens on top of the panels: the in-window file dialog (open, save,
//! export; no native dialog, which needs desktop services CI lacks), the
//! offer to restore a recovery file, the question before quitting with
//! unsaved work, and the gesture cheat sheet. Export from the menu makes
//! the calls `doodle export` and `doodle render` make.

use super::window::{App, LEFT, TOP};
use crate::render::job::{self, RenderJob};
use crate::sketch::Sketch;
use egui::Key;
use std::path::PathBuf;

/// What is open on top of the panels.
#[derive(Default)]
pub struct Dialogs {
    /// The file dialog, and what it is for.
    pub file: Option<FileDialog>,
    /// A recovery file to offer: its path and the sketch it holds.
    pub recovery: Option<(PathBuf, Sketch)>,
    pub confirm_quit: bool,
    pub cheat_sheet: bool,
    /// A screenshot to take with the next frame.
    pub screenshot: Option<PathBuf>,
}

impl Dialogs {
    /// Whether a dialog is open (the canvas takes no strokes then).
    pub fn any_open(&self) -> bool {
        self.file.is_some() || self.recovery.is_some() || self.confirm_quit
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileAction {
    Open,
    Save,
    Export,
}

/// The in-window file dialog (no native one: CI has no desktop services).
pub struct FileDialog {
    pub action: FileAction,
    pub dir: PathBuf,
    pub name: String,
    /// Save, then quit (the quit dialog's Save on an unnamed sketch).
    pub then_quit: bool,
}

impl FileDialog {
    pub(super) fn new(action: FileAction, current: Option<&PathBuf>) -> FileDialog {
        let dir = current
            .and_then(|p| p.parent().map(|d| d.to_owned()))
            .filter(|d| !d.as_os_str().is_empty())
            .or_else(|| std::env::current_dir().ok())
            .unwrap_or_else(|| PathBuf::from("."));
        let name = match action {
            FileAction::Export => current
                .and_then(|p| p.file_stem())
                .map(|s| format!("{}.gif", s.to_string_lossy()))
                .unwrap_or_else(|| "doodle.gif".into()),
            _ => current
                .and_then(|p| p.file_name())
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "doodle.ron".into()),
        };
        FileDialog {
            action,
            dir,
            name,
            then_quit: false,
        }
    }
}

impl App {
    pub(super) fn dialogs(&mut self, ctx: &egui::Context) {
        self.recovery_dialog(ctx);
        self.quit_dialog(ctx);
        self.file_dialog(ctx);
        if self.dialogs.cheat_sheet {
            let mut open = true;
            egui::Window::new("Gestures (F1)")
                .open(&mut open)
                .default_pos(egui::pos2(LEFT + 40.0, TOP + 40.0))
                .show(ctx, super::cheat_sheet::show);
            self.dialogs.cheat_sheet = open;
        }
    }

    fn recovery_dialog(&mut self, ctx: &egui::Context) {
        let Some((path, _)) = &self.dialogs.recovery else {
            return;
        };
        let path = path.clone();
        let mut choice = None;
        egui::Modal::new(egui::Id::unique("restore")).show(ctx, |ui| {
            ui.heading("Restore unsaved work?");
            ui.label(format!(
                "Strokes drawn last time were not saved. They are kept in {}.",
                path.display()
            ));
            ui.horizontal(|ui| {
                if ui.button("Restore  (Enter)").clicked() {
                    choice = Some(true);
                }
                if ui.button("Discard  (Esc)").clicked() {
                    choice = Some(false);
                }
            });
        });
        use egui::Modifiers as M;
        if ctx.input_mut(|i| i.consume_key(M::NONE, Key::Enter)) {
            choice = Some(true);
        } else if ctx.input_mut(|i| i.consume_key(M::NONE, Key::Escape)) {
            choice = Some(false);
        }
        match choice {
            Some(true) => {
                if let Some((_, sketch)) = self.dialogs.recovery.take() {
                    let file = self.session.path().cloned();
                    self.session.replace(sketch, file);
                    self.session.mark_dirty();
                    self.reset_clock();
                    self.hooks.log(format_args!("restored {}", path.display()));
                }
            }
            Some(false) => {
                self.dialogs.recovery = None;
                let _ = super::recovery::discard(self.session.path().map(|p| p.as_path()));
                self.hooks
                    .log(format_args!("recovery discarded {}", path.display()));
            }
            None => {}
        }
    }

    fn quit_dialog(&mut self, ctx: &egui::Context) {
        if !self.dialogs.confirm_quit {
            return;
        }
        egui::Modal::new(egui::Id::unique("quit")).show(ctx, |ui| {
            ui.heading("Quit with unsaved work?");
            ui.label("The strokes since the last save are kept in the recovery file either way.");
            ui.horizontal(|ui| {
                if ui.button("Save").clicked() {
                    self.dialogs.confirm_quit = false;
                    self.save_or_ask(true);
                }
                if ui.button("Quit without saving").clicked() {
                    self.quit = true;
                }
                if ui.button("Cancel").clicked() {
                    self.dialogs.confirm_quit = false;
                }
            });
        });
    }

    fn file_dialog(&mut self, ctx: &egui::Context) {
        let Some(dialog) = self.dialogs.file.as_mut() else {
            return;
        };
        let title = match dialog.action {
            FileAction::Open => "Open a sketch",
            FileAction::Save => "Save the sketch",
            FileAction::Export => "Export",
        };
        let mut done: Option<Option<PathBuf>> = None;
        egui::Modal::new(egui::Id::unique("file")).show(ctx, |ui| {
            ui.heading(title);
            ui.label(dialog.dir.display().to_string());
            egui::ScrollArea::vertical()
                .max_height(240.0)
                .show(ui, |ui| {
                    if ui.button("..").clicked()
                        && let Some(up) = dialog.dir.parent()
                    {
                        dialog.dir = up.to_owned();
                    }
                    let mut entries: Vec<(bool, String)> = std::fs::read_dir(&dialog.dir)
                        .into_iter()
                        .flatten()
                        .flatten()
                        .map(|e| {
                            (
                                e.path().is_dir(),
                                e.file_name().to_string_lossy().into_owned(),
                            )
                        })
                        .filter(|(_, n)| !n.starts_with('.'))
                        .collect();
                    entries.sort();
                    entries.sort_by_key(|e| !e.0);
                    for (is_dir, name) in entries {
                        let label = if is_dir { format!("{name}/") } else { name.clone() };
                        if ui.selectable_label(dialog.name == name, label).clicked() {
                            if is_dir {
                                dialog.dir = dialog.dir.join(&name);
                            } else {
                                dialog.name = name;
                            }
                        }
                    }
                });
            ui.horizontal(|ui| {
                ui.label("Name");
                ui.text_edit_singleline(&mut dialog.name);
            });
            if dialog.action == FileAction::Export {
                ui.small("Keyframes: .clip.ron .clip.json .csv .glb .gltf .bvh   Pictures: .png .gif .mp4, or a folder/");
            }
            ui.horizontal(|ui| {
                let verb = match dialog.action {
                    FileAction::Open => "Open",
                    FileAction::Save => "Save",
                    FileAction::Export => "Export",
                };
                let enter = ui.input(|i| i.key_pressed(Key::Enter));
                if (ui.button(verb).clicked() || enter) && !dialog.name.is_empty() {
                    let mut path = dialog.dir.join(&dialog.name);
                    if dialog.name.ends_with('/') {
                        path.push("");
                    }
                    done = Some(Some(path));
                }
                if ui.button("Cancel").clicked() {
                    done = Some(None);
                }
            });
        });
        let Some(choice) = done else {
            return;
        };
        let dialog = self.dialogs.file.take().expect("open");
        let Some(path) = choice else {
            return;
        };
        match dialog.action {
            FileAction::Open => self.open(&path),
            FileAction::Save => {
                self.save(&path);
                if dialog.then_quit && !self.session.is_dirty() {
                    self.quit = true;
                }
            }
            FileAction::Export => self.export(&path),
        }
    }

    /// Export from the menu: the same calls as `doodle export` and `doodle
    /// render`, on the sketch as it is now.
    fn export(&mut self, path: &std::path::Path) {
        let sketch = self.session.sketch().clone();
        let anim = match crate::synth::animate(&sketch) {
            Ok(a) => a,
            Err(e) => {
                self.status = format!("the character cannot be read: {e}");
                return;
            }
        };
        let result = if crate::export::Format::of(path).is_some() {
            let options = crate::export::ExportOptions {
                fps: 30.0,
                cubic: false,
            };
            crate::export::write_file(path, &anim, &options).map_err(|e| e.to_string())
        } else {
            job::render_file(path, &sketch, &anim, &RenderJob::default(), &mut |_, _| {})
                .map_err(|e| e.to_string())
        };
        self.status = match result {
            Ok(written) => format!("exported {written}"),
            Err(e) => e,
        };
        let status = self.status.clone();
        self.hooks.log(format_args!("{status}"));
    }
}
