//! Everything a person can ask of the window, as data: the panels return
//! [`Command`]s and the window applies them (`App::apply` in the window),
//! so a menu entry, its key and its button are one command, not three
//! copies of the same code.
//!
//! [`TABLE`] gives each command a person names (menu entry, shortcut or
//! button) its label, its keys and its menu. The menu bar, the shortcuts
//! and the buttons' labels and hover texts are all drawn from it.

use super::curves::CurveView;
use super::session::Mode;
use crate::sketch::{Edit, Link};
use egui::{Key, Modifiers};

/// One thing to do to the window's state.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// A new sketch (asks first when there is unsaved work).
    New,
    /// The file dialog, to open a sketch (asks first when there is
    /// unsaved work).
    Open,
    Save,
    SaveAs,
    Export,
    /// Quits (asks first when there is unsaved work), as closing the
    /// window does.
    Quit,
    Undo,
    Redo,
    /// Cuts the doodle back to its last touch-down.
    CutGesture,
    ZoomReset,
    ZoomIn,
    ZoomOut,
    CheatSheet,
    Screenshot,
    PlayPause,
    StepBack,
    StepOn,
    ToggleLoop,
    ToggleOnion,
    SetMode(Mode),
    /// The playback speed (a view setting).
    SetRate(f32),
    /// The file's motion speed (saved).
    SetSpeed(f64),
    /// Pauses and moves the playhead to this clip time.
    Seek(f32),
    /// Selects the n-th motion in the panel.
    Select(usize),
    /// A correction of one motion (saved as the file's `edits`).
    SetEdit(Edit),
    /// Reads a drawn stroke as this link (saved as the file's `links`).
    AssignLink(usize, Link),
    /// The curve panel's joint.
    SetCurveJoint(String),
    /// The curve panel's switches.
    SetCurveView(CurveView),
    /// What a person chose in a dialog.
    Answer(Answer),
}

/// A dialog's answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Answer {
    /// Save first, then do the command that asked.
    SaveThen(Box<Command>),
    /// Do the command that asked, dropping the unsaved work.
    Discard(Box<Command>),
    /// Neither: the question closes.
    Cancel,
    /// The recovery file offered at the start: take it, or throw it away.
    Restore,
    DiscardRecovery,
    /// The open dialog's sketch.
    OpenPath(std::path::PathBuf),
    /// The file dialog's path to save to, then what to do after.
    SaveTo(std::path::PathBuf, Option<Box<Command>>),
    ExportTo(std::path::PathBuf),
}

impl Command {
    /// Whether it throws away the work since the last save, and so asks
    /// first when there is any.
    pub fn discards_work(&self) -> bool {
        matches!(self, Command::New | Command::Open | Command::Quit)
    }

    /// This command's row of [`TABLE`], if a person can name it.
    pub fn entry(&self) -> Option<&'static Entry> {
        TABLE.iter().find(|e| &e.command == self)
    }

    /// The label for a button that gives this command.
    pub fn label(&self) -> &'static str {
        self.entry().map_or("", |e| e.label)
    }

    /// The hover text for a button: its keys.
    pub fn keys_text(&self) -> &'static str {
        self.entry().map_or("", |e| e.keys_text)
    }
}

/// The menus of the menu bar, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Menu {
    File,
    Edit,
    View,
}

impl Menu {
    pub const ALL: [Menu; 3] = [Menu::File, Menu::Edit, Menu::View];

    pub fn title(self) -> &'static str {
        match self {
            Menu::File => "File",
            Menu::Edit => "Edit",
            Menu::View => "View",
        }
    }
}

/// A command a person can name: its label, its keys and its menu.
pub struct Entry {
    pub command: Command,
    pub label: &'static str,
    /// Each key with the modifiers it is pressed with; any of them gives
    /// the command.
    pub keys: &'static [(Modifiers, Key)],
    /// The keys as the menu and hover texts show them.
    pub keys_text: &'static str,
    pub menu: Option<Menu>,
}

impl Entry {
    /// The menu entry: the label and its keys.
    pub fn menu_text(&self) -> String {
        if self.keys_text.is_empty() {
            self.label.to_string()
        } else {
            format!("{}  {}", self.label, self.keys_text)
        }
    }
}

const NONE: Modifiers = Modifiers::NONE;
const COMMAND: Modifiers = Modifiers::COMMAND;
const COMMAND_SHIFT: Modifiers = Modifiers {
    shift: true,
    ..Modifiers::COMMAND
};

/// Every command a person names. Shortcuts are read in this order, so a
/// key with more modifiers comes before the same key with fewer
/// (`Ctrl+Shift+Z` before `Ctrl+Z`: egui matches a press with Shift held
/// to a shortcut without it).
pub const TABLE: &[Entry] = &[
    entry(
        Command::New,
        "New",
        &[(COMMAND, Key::N)],
        "Ctrl+N",
        Some(Menu::File),
    ),
    entry(
        Command::Open,
        "Open…",
        &[(COMMAND, Key::O)],
        "Ctrl+O",
        Some(Menu::File),
    ),
    entry(
        Command::Save,
        "Save",
        &[(COMMAND, Key::S)],
        "Ctrl+S",
        Some(Menu::File),
    ),
    entry(Command::SaveAs, "Save as…", &[], "", Some(Menu::File)),
    entry(
        Command::Export,
        "Export…",
        &[(COMMAND, Key::E)],
        "Ctrl+E",
        Some(Menu::File),
    ),
    entry(
        Command::Quit,
        "Quit",
        &[(COMMAND, Key::Q)],
        "Ctrl+Q",
        Some(Menu::File),
    ),
    entry(
        Command::Redo,
        "Redo",
        &[(COMMAND_SHIFT, Key::Z), (COMMAND, Key::Y)],
        "Ctrl+Shift+Z",
        Some(Menu::Edit),
    ),
    entry(
        Command::Undo,
        "Undo",
        &[(COMMAND, Key::Z)],
        "Ctrl+Z",
        Some(Menu::Edit),
    ),
    entry(
        Command::CutGesture,
        "Undo gesture",
        &[(NONE, Key::Backspace)],
        "Backspace",
        Some(Menu::Edit),
    ),
    entry(
        Command::ZoomReset,
        "Zoom 1:1",
        &[(NONE, Key::Num0)],
        "0",
        Some(Menu::View),
    ),
    entry(
        Command::ZoomIn,
        "Zoom in",
        &[(NONE, Key::Plus), (NONE, Key::Equals)],
        "+",
        Some(Menu::View),
    ),
    entry(
        Command::ZoomOut,
        "Zoom out",
        &[(NONE, Key::Minus)],
        "−",
        Some(Menu::View),
    ),
    entry(
        Command::CheatSheet,
        "Gesture cheat sheet",
        &[(NONE, Key::F1), (NONE, Key::H)],
        "F1",
        Some(Menu::View),
    ),
    entry(
        Command::Screenshot,
        "Screenshot",
        &[(NONE, Key::F12)],
        "F12",
        Some(Menu::View),
    ),
    entry(
        Command::PlayPause,
        "Play / pause",
        &[(NONE, Key::Space)],
        "Space",
        None,
    ),
    entry(
        Command::StepBack,
        "< frame",
        &[(NONE, Key::ArrowLeft)],
        "←: a frame back",
        None,
    ),
    entry(
        Command::StepOn,
        "frame >",
        &[(NONE, Key::ArrowRight)],
        "→: a frame on",
        None,
    ),
    entry(Command::ToggleLoop, "Loop", &[(NONE, Key::L)], "L", None),
    entry(
        Command::ToggleOnion,
        "Onion skin",
        &[(NONE, Key::O)],
        "O",
        None,
    ),
    entry(
        Command::SetMode(Mode::Character),
        "Character",
        &[(NONE, Key::C)],
        "C",
        None,
    ),
    entry(
        Command::SetMode(Mode::Motion),
        "Motion",
        &[(NONE, Key::M)],
        "M",
        None,
    ),
    entry(
        Command::SetMode(Mode::World),
        "World",
        &[(NONE, Key::W)],
        "W",
        None,
    ),
];

const fn entry(
    command: Command,
    label: &'static str,
    keys: &'static [(Modifiers, Key)],
    keys_text: &'static str,
    menu: Option<Menu>,
) -> Entry {
    Entry {
        command,
        label,
        keys,
        keys_text,
        menu,
    }
}

/// The table's entries in `menu`, in order.
pub fn in_menu(menu: Menu) -> impl Iterator<Item = &'static Entry> {
    TABLE.iter().filter(move |e| e.menu == Some(menu))
}

/// The commands whose keys were pressed since the last frame, each press
/// consumed (a press and its release may come within one frame).
pub fn pressed(ctx: &egui::Context) -> Vec<Command> {
    let mut out = Vec::new();
    for e in TABLE {
        let hit = e
            .keys
            .iter()
            .any(|&(m, k)| ctx.input_mut(|i| i.consume_key(m, k)));
        if hit {
            out.push(e.command.clone());
        }
    }
    out
}

/// The zoom, canvas px per logical px: each step multiplies or divides by
/// [`ZOOM_STEP`] (five steps from 1:1 to 3:1 would be too many; 1.25 is a
/// step the eye sees), between [`ZOOM_MIN`] and [`ZOOM_MAX`].
pub const ZOOM_STEP: f32 = 1.25;
/// A quarter size: a 1280 px canvas in a 320 px wide view, the smallest
/// at which the character (160 px tall) can still be read.
pub const ZOOM_MIN: f32 = 0.25;
/// Twice the size: more shows nothing new at the pen's resolution.
pub const ZOOM_MAX: f32 = 2.0;

/// The zoom after a step in (`+1`) or out (`-1`).
pub fn zoom_step(zoom: f32, steps: i32) -> f32 {
    (zoom * ZOOM_STEP.powi(steps)).clamp(ZOOM_MIN, ZOOM_MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_key_gives_one_command() {
        let mut seen = std::collections::HashSet::new();
        for e in TABLE {
            for k in e.keys {
                assert!(seen.insert(format!("{k:?}")), "{k:?} is bound twice");
            }
        }
    }

    #[test]
    fn the_commands_that_discard_work_are_new_open_and_quit() {
        let discarding: Vec<&Command> = TABLE
            .iter()
            .map(|e| &e.command)
            .filter(|c| c.discards_work())
            .collect();
        assert_eq!(discarding, [&Command::New, &Command::Open, &Command::Quit]);
    }

    #[test]
    fn zoom_steps_stay_in_range_and_come_back() {
        assert_eq!(zoom_step(1.0, 1), 1.25);
        assert_eq!(zoom_step(zoom_step(1.0, 1), -1), 1.0);
        assert_eq!(zoom_step(ZOOM_MAX, 1), ZOOM_MAX);
        assert_eq!(zoom_step(ZOOM_MIN, -1), ZOOM_MIN);
    }
}
