//! What opens on top of the panels: the in-window file dialog (open, save,
//! export; no native dialog, which needs desktop services CI lacks), the
//! offer to restore a recovery file, the question before quitting with
//! unsaved work, and the gesture cheat sheet. Export from the menu makes
//! the calls `doodle export` and `doodle render` make.

use super::commands::{Answer, Command};
use super::ui::{LEFT, TOP};
use crate::render::job::{self, RenderJob};
use crate::sketch::Sketch;
use crate::sketch::written::Written;
use egui::Key;
use std::path::PathBuf;

/// What is open on top of the panels.
#[derive(Default)]
pub struct Dialogs {
    /// The file dialog, and what it is for.
    pub file: Option<FileDialog>,
    /// A recovery file to offer: its path and the sketch it holds.
    pub recovery: Option<(PathBuf, Sketch)>,
    /// A command that would discard unsaved work, asking first.
    pub confirm: Option<Command>,
    pub cheat_sheet: bool,
    /// A screenshot to take with the next frame.
    pub screenshot: Option<PathBuf>,
}

impl Dialogs {
    /// Whether a dialog is open (the canvas takes no strokes then).
    pub fn any_open(&self) -> bool {
        self.file.is_some() || self.recovery.is_some() || self.confirm.is_some()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileAction {
    Open,
    Save,
    Export,
}

impl FileAction {
    /// As the log names it.
    pub fn name(self) -> &'static str {
        match self {
            FileAction::Open => "open",
            FileAction::Save => "save",
            FileAction::Export => "export",
        }
    }
}

/// The in-window file dialog (no native one: CI has no desktop services).
pub struct FileDialog {
    pub action: FileAction,
    pub dir: PathBuf,
    pub name: String,
    /// What to do once saved (a Save in the question before discarding
    /// work, on an unnamed sketch).
    pub then: Option<Box<Command>>,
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
            then: None,
        }
    }
}

/// Whatever is open on top of the panels, this frame; what the person
/// chose in it.
pub fn show(ctx: &egui::Context, dialogs: &mut Dialogs) -> Vec<Command> {
    let mut asked = Vec::new();
    asked.extend(recovery_dialog(
        ctx,
        dialogs.recovery.as_ref().map(|r| &r.0),
    ));
    asked.extend(confirm_dialog(ctx, dialogs.confirm.as_ref()));
    asked.extend(file_dialog(ctx, &mut dialogs.file));
    if dialogs.cheat_sheet {
        let mut open = true;
        egui::Window::new("Gestures (F1)")
            .open(&mut open)
            .default_pos(egui::pos2(LEFT + 40.0, TOP + 40.0))
            .show(ctx, super::cheat_sheet::show);
        dialogs.cheat_sheet = open;
    }
    asked.into_iter().map(Command::Answer).collect()
}

fn recovery_dialog(ctx: &egui::Context, path: Option<&PathBuf>) -> Option<Answer> {
    let path = path?;
    let mut choice = None;
    egui::Modal::new(egui::Id::unique("restore")).show(ctx, |ui| {
        ui.heading("Restore unsaved work?");
        ui.label(format!(
            "Strokes drawn last time were not saved. They are kept in {}.",
            path.display()
        ));
        ui.horizontal(|ui| {
            if ui.button("Restore  (Enter)").clicked() {
                choice = Some(Answer::Restore);
            }
            if ui.button("Discard  (Esc)").clicked() {
                choice = Some(Answer::DiscardRecovery);
            }
        });
    });
    use egui::Modifiers as M;
    if ctx.input_mut(|i| i.consume_key(M::NONE, Key::Enter)) {
        choice = Some(Answer::Restore);
    } else if ctx.input_mut(|i| i.consume_key(M::NONE, Key::Escape)) {
        choice = Some(Answer::DiscardRecovery);
    }
    choice
}

/// The question before a command that would discard unsaved work: save
/// first, discard, or cancel.
fn confirm_dialog(ctx: &egui::Context, command: Option<&Command>) -> Option<Answer> {
    let command = command?;
    let (heading, discard) = match command {
        Command::New => (
            "Start a new sketch with unsaved work?",
            "Discard and start anew",
        ),
        Command::Open => (
            "Open another sketch with unsaved work?",
            "Discard and open…",
        ),
        _ => ("Quit with unsaved work?", "Quit without saving"),
    };
    let mut choice = None;
    egui::Modal::new(egui::Id::unique("confirm")).show(ctx, |ui| {
        ui.heading(heading);
        ui.label("The strokes since the last save are kept in the recovery file either way.");
        ui.horizontal(|ui| {
            if ui.button("Save").clicked() {
                choice = Some(Answer::SaveThen(Box::new(command.clone())));
            }
            if ui.button(discard).clicked() {
                choice = Some(Answer::Discard(Box::new(command.clone())));
            }
            if ui.button("Cancel  (Esc)").clicked() {
                choice = Some(Answer::Cancel);
            }
        });
    });
    if ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, Key::Escape)) {
        choice = Some(Answer::Cancel);
    }
    choice
}

fn file_dialog(ctx: &egui::Context, open: &mut Option<FileDialog>) -> Option<Answer> {
    let dialog = open.as_mut()?;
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
    if ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, Key::Escape)) {
        done = Some(None);
    }
    let choice = done?;
    let dialog = open.take()?;
    let Some(path) = choice else {
        return Some(Answer::Cancel);
    };
    Some(match dialog.action {
        FileAction::Open => Answer::OpenPath(path),
        FileAction::Save => Answer::SaveTo(path, dialog.then),
        FileAction::Export => Answer::ExportTo(path),
    })
}

/// Export from the menu: the same calls as `doodle export` and `doodle
/// render`, on the sketch as it is now: what was written, or why not, in
/// words.
pub fn export(sketch: &Sketch, path: &std::path::Path) -> Result<Written, String> {
    let anim =
        crate::synth::animate(sketch).map_err(|e| format!("the character cannot be read: {e}"))?;
    if crate::export::Format::of(path).is_some() {
        let options = crate::export::ExportOptions {
            fps: 30.0,
            cubic: false,
        };
        crate::export::write_file_with_terrain(path, &anim, &sketch.terrain, &options)
            .map_err(|e| e.to_string())
    } else {
        job::render_file(path, sketch, &anim, &RenderJob::default(), &mut |_, _| {})
            .map_err(|e| e.to_string())
    }
}
