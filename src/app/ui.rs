//! The egui panels around the canvas: the menu bar, the tools on the left,
//! the motions and their editor on the right, the timeline below, and the
//! canvas with its labels in the middle (the dialogs on top of them are in
//! `dialogs.rs`).
//!
//! Each panel borrows what it shows, read-only, and returns the
//! [`Command`]s a person gave in it; the window applies them.

use super::colours::kind_colour;
use super::commands::{self, Command, Menu};
use super::curves::CurveView;
use super::live::Live;
use super::playhead::Playhead;
use super::session::{Mode, Session};
use crate::render::film::Look;
use crate::segment::Motion;
use crate::sketch::{Direction, Edit, Link, MotionKind, Sample};
use egui::{Color32, Pos2, Stroke as Line, Ui, vec2};

/// The left and right panels' widths and the menu bar and timeline
/// heights, in logical px: the canvas (1280 × 720 at 1:1) sits between
/// them in a window sized to fit it.
pub const LEFT: f32 = 190.0;
pub const RIGHT: f32 = 280.0;
pub const TOP: f32 = 26.0;
pub const BOTTOM: f32 = 96.0;

/// What the panels show: read-only views of the window's state.
pub struct Shown<'a> {
    pub session: &'a Session,
    pub playhead: &'a Playhead,
    pub look: &'a Look,
    /// Canvas px per logical px.
    pub zoom: f32,
    pub selected: Option<usize>,
    pub status: &'a str,
    pub title: &'a str,
    pub curve_joint: &'a str,
    pub curves: CurveView,
    /// The canvas picture's egui texture, when egui draws it (rather than
    /// the GPU copying it onto the surface).
    pub texture: Option<egui::TextureId>,
}

/// Where the canvas is on screen (logical px): its whole rectangle and
/// the part its scrolled view shows. Converts between window and canvas
/// coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    pub rect: egui::Rect,
    pub visible: egui::Rect,
    pub zoom: f32,
}

impl Place {
    pub const NOTHING: Place = Place {
        rect: egui::Rect::NOTHING,
        visible: egui::Rect::NOTHING,
        zoom: 1.0,
    };

    /// A window position (logical px) in canvas px.
    pub fn to_canvas(self, p: Pos2) -> (f32, f32) {
        let c = (p - self.rect.min) / self.zoom;
        (c.x, c.y)
    }

    /// A canvas point in window logical px.
    pub fn to_screen(self, x: f32, y: f32) -> Pos2 {
        self.rect.min + vec2(x, y) * self.zoom
    }
}

/// One frame of the panels and the canvas: where the canvas went, and
/// what was asked.
pub fn panels(ui: &mut Ui, shown: &Shown) -> (Place, Vec<Command>) {
    let mut asked = Vec::new();
    egui::Panel::top("menu")
        .exact_size(TOP)
        .show(ui, |ui| asked.extend(menu(ui, shown.title)));
    egui::Panel::left("tools")
        .exact_size(LEFT)
        .resizable(false)
        .show(ui, |ui| asked.extend(tools(ui, shown)));
    egui::Panel::right("motions")
        .exact_size(RIGHT)
        .resizable(false)
        .show(ui, |ui| {
            asked.extend(motions_panel(ui, shown.session, shown.selected));
            ui.separator();
            let (joint, view) = super::curves::panel(
                ui,
                shown.session,
                shown.curve_joint,
                shown.curves,
                shown.playhead.t,
            );
            asked.extend(joint.map(Command::SetCurveJoint));
            asked.extend(view.map(Command::SetCurveView));
        });
    egui::Panel::bottom("timeline")
        .exact_size(BOTTOM)
        .resizable(false)
        .show(ui, |ui| {
            asked.extend(timeline(ui, shown.session, shown.playhead))
        });
    // No fill: the canvas picture is under this panel (copied onto the
    // surface before egui draws), the surface's clear colour around it.
    let mut place = Place::NOTHING;
    egui::CentralPanel::default()
        .frame(egui::Frame::NONE)
        .show(ui, |ui| {
            let (p, a) = canvas(ui, shown);
            place = p;
            asked.extend(a);
        });
    (place, asked)
}

/// The menu bar, drawn from [`commands::TABLE`], and the window's title.
fn menu(ui: &mut Ui, title: &str) -> Vec<Command> {
    let mut asked = Vec::new();
    egui::MenuBar::new().ui(ui, |ui| {
        for m in Menu::ALL {
            ui.menu_button(m.title(), |ui| {
                for e in commands::in_menu(m) {
                    if ui.button(e.menu_text()).clicked() {
                        asked.push(e.command.clone());
                    }
                }
            });
        }
        ui.label(title);
    });
    asked
}

/// A button for `command`, labelled and hovered from the table.
fn button(ui: &mut Ui, command: Command, asked: &mut Vec<Command>) {
    if ui
        .button(command.label())
        .on_hover_text(command.keys_text())
        .clicked()
    {
        asked.push(command);
    }
}

/// A check box for a switch in the table, with its key in the label.
fn switch(ui: &mut Ui, command: Command, on: bool, asked: &mut Vec<Command>) {
    let mut value = on;
    let label = format!("{}  ({})", command.label(), command.keys_text());
    if ui.checkbox(&mut value, label).changed() {
        asked.push(command);
    }
}

fn tools(ui: &mut Ui, shown: &Shown) -> Vec<Command> {
    let mut asked = Vec::new();
    let session = shown.session;
    ui.heading("Draw");
    for mode in [Mode::Character, Mode::Motion, Mode::World] {
        let command = Command::SetMode(mode);
        let label = format!("{}  ({})", command.label(), command.keys_text());
        if ui.radio(session.mode == mode, label).clicked() {
            asked.push(command);
        }
    }
    if session.mode == Mode::World {
        ui.small("Draw the ground itself: slopes, steps, platforms. Each stroke is a surface seen from the side, solid from above.");
    }
    if session.mode == Mode::Character {
        match session.character() {
            Ok(c) if c.builtin => {
                ui.small("Built-in character. Draw seven links (head, torso, upper and lower arm, upper and lower leg, foot) to make your own.");
            }
            Ok(_) => {
                ui.small("Click a label to reassign a misread link.");
            }
            Err(e) => {
                ui.colored_label(Color32::from_rgb(200, 60, 40), e.to_string());
            }
        }
    }
    ui.separator();
    ui.heading("Play");
    ui.horizontal(|ui| {
        let label = if shown.playhead.playing {
            "Pause"
        } else {
            "Play"
        };
        if ui
            .button(label)
            .on_hover_text(Command::PlayPause.keys_text())
            .clicked()
        {
            asked.push(Command::PlayPause);
        }
        button(ui, Command::StepBack, &mut asked);
        button(ui, Command::StepOn, &mut asked);
    });
    switch(ui, Command::ToggleLoop, shown.playhead.looping, &mut asked);
    switch(ui, Command::ToggleOnion, shown.look.onion > 0, &mut asked);
    ui.label("Playback speed (view)");
    let mut rate = shown.playhead.rate;
    if ui
        .add(egui::Slider::new(&mut rate, 0.25..=2.0).suffix("×"))
        .changed()
    {
        asked.push(Command::SetRate(rate));
    }
    ui.label("Motion speed (saved)");
    let mut speed = session.sketch().speed;
    if ui
        .add(
            egui::DragValue::new(&mut speed)
                .range(0.1..=10.0)
                .speed(0.01),
        )
        .changed()
    {
        asked.push(Command::SetSpeed(speed));
    }
    ui.separator();
    ui.horizontal(|ui| {
        button(ui, Command::Undo, &mut asked);
        button(ui, Command::Redo, &mut asked);
    });
    button(ui, Command::CutGesture, &mut asked);
    ui.separator();
    ui.label(format!("zoom {:.0}%", shown.zoom * 100.0));
    ui.small(format!("{}: the gestures", Command::CheatSheet.keys_text()));
    if !shown.status.is_empty() {
        ui.separator();
        ui.small(shown.status);
    }
    asked
}

fn motions_panel(ui: &mut Ui, session: &Session, selected: Option<usize>) -> Vec<Command> {
    let mut asked = Vec::new();
    ui.heading("Motions");
    let read = session.read_motions();
    let motions = session.motions();
    egui::ScrollArea::vertical()
        .max_height(260.0)
        .show(ui, |ui| {
            for (i, m) in motions.iter().enumerate() {
                let text = egui::RichText::new(format!(
                    "{}  {} {}{}  {:.2} s",
                    i + 1,
                    m.kind,
                    m.direction.as_str(),
                    if m.edited { " (edited)" } else { "" },
                    m.duration()
                ))
                .color(kind_colour(m.kind));
                if ui.selectable_label(selected == Some(i), text).clicked() {
                    asked.push(Command::Select(i));
                }
            }
            if let Some(t) = session.tentative() {
                ui.label(
                    egui::RichText::new(format!("…  {}?", t.kind))
                        .italics()
                        .color(Color32::GRAY),
                );
            }
        });
    ui.separator();
    let Some(i) = selected.filter(|&i| i < motions.len() && i < read.len()) else {
        ui.small("Select a motion to correct it.");
        return asked;
    };
    let edit = session.edit_at(read[i].t0).copied();
    asked.extend(motion_editor(ui, &read[i], &motions[i], edit).map(Command::SetEdit));
    asked
}

/// The selected motion's kind, direction, height, distance and
/// duration; a change is the edit to save (and re-synthesize at once).
fn motion_editor(ui: &mut Ui, read: &Motion, shown: &Motion, edit: Option<Edit>) -> Option<Edit> {
    let mut edit = edit.unwrap_or(Edit {
        at: read.t0,
        ..Default::default()
    });
    let before = edit;
    let mut kind = shown.kind;
    egui::ComboBox::from_label("kind")
        .selected_text(kind.as_str())
        .show_ui(ui, |ui| {
            for k in MotionKind::ALL {
                ui.selectable_value(&mut kind, k, k.as_str());
            }
        });
    if kind != shown.kind {
        edit.kind = Some(kind);
        if !kind.allows(shown.direction) {
            edit.direction = [Direction::Forward, Direction::InPlace]
                .into_iter()
                .find(|&d| kind.allows(d));
        }
    }
    let mut direction = shown.direction;
    egui::ComboBox::from_label("direction")
        .selected_text(direction.as_str())
        .show_ui(ui, |ui| {
            for d in [Direction::Forward, Direction::Backward, Direction::InPlace] {
                if kind.allows(d) {
                    ui.selectable_value(&mut direction, d, d.as_str());
                }
            }
        });
    if direction != shown.direction {
        edit.direction = Some(direction);
    }
    let mut height = shown.height;
    if ui
        .add(
            egui::DragValue::new(&mut height)
                .range(0.0..=2000.0)
                .suffix(" px height"),
        )
        .changed()
    {
        edit.height = Some(height);
    }
    let mut distance = shown.distance;
    if ui
        .add(
            egui::DragValue::new(&mut distance)
                .range(0.0..=5000.0)
                .suffix(" px distance"),
        )
        .changed()
    {
        edit.distance = Some(distance);
    }
    let mut duration = shown.duration();
    if ui
        .add(
            egui::DragValue::new(&mut duration)
                .range(0.05..=30.0)
                .speed(0.01)
                .suffix(" s duration"),
        )
        .changed()
    {
        edit.duration = Some(duration);
    }
    if ui.button("Back to as drawn").clicked() {
        edit = Edit {
            at: read.t0,
            ..Default::default()
        };
    }
    (edit != before).then_some(edit)
}

/// The clip's motions as labelled spans, the playhead, and scrubbing.
fn timeline(ui: &mut Ui, session: &Session, playhead: &Playhead) -> Option<Command> {
    let duration = session.clip().duration;
    // The time changes every playing frame: painted live (`live.rs`), in
    // a row kept for it.
    let font = egui::TextStyle::Body.resolve(ui.style());
    let (row, _) = ui.allocate_exact_size(
        vec2(
            ui.available_width(),
            ui.text_style_height(&egui::TextStyle::Body),
        ),
        egui::Sense::hover(),
    );
    Live::new(ui.ctx(), row).text(
        row.left_center(),
        egui::Align2::LEFT_CENTER,
        format!(
            "{:.2} s of {:.2} s{}",
            playhead.t,
            duration,
            if playhead.playing { "" } else { "  (paused)" }
        ),
        font,
        ui.visuals().text_color(),
    );
    let (rect, response) = ui.allocate_exact_size(
        vec2(ui.available_width(), 44.0),
        egui::Sense::click_and_drag(),
    );
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 3.0, Color32::from_gray(40));
    let scale = rect.width() / duration.max(1.0);
    let x_of = |t: f32| rect.left() + t * scale;
    for span in session.spans() {
        let r = egui::Rect::from_x_y_ranges(
            x_of(span.start)..=x_of(span.end).max(x_of(span.start) + 2.0),
            rect.top() + 4.0..=rect.bottom() - 4.0,
        );
        painter.rect_filled(r, 2.0, kind_colour(span.kind));
        if r.width() > 24.0 {
            painter.text(
                r.center(),
                egui::Align2::CENTER_CENTER,
                span.kind.as_str(),
                egui::FontId::proportional(11.0),
                Color32::WHITE,
            );
        }
    }
    let x = x_of(playhead.t);
    Live::new(ui.ctx(), painter.clip_rect()).line(
        egui::pos2(x, rect.top()),
        egui::pos2(x, rect.bottom()),
        Line::new(2.0, Color32::WHITE),
    );
    if response.dragged() || response.clicked() {
        let p = response.interact_pointer_pos()?;
        return Some(Command::Seek((p.x - rect.left()) / scale));
    }
    None
}

/// The canvas picture, zoomed and scrolled, with the doodle's labels
/// on top.
fn canvas(ui: &mut Ui, shown: &Shown) -> (Place, Vec<Command>) {
    let session = shown.session;
    let canvas = session.sketch().canvas;
    let size = vec2(canvas.width, canvas.height) * shown.zoom;
    let pen = session
        .pen_stroke()
        .and_then(|(_, s)| s.points.last().copied());
    let mut out = (Place::NOTHING, Vec::new());
    egui::ScrollArea::both()
        .scroll_source(egui::containers::scroll_area::ScrollSource {
            drag: egui::containers::scroll_area::DragScroll::Never,
            ..Default::default()
        })
        .auto_shrink([false, false])
        .show(ui, |ui| {
            let (rect, _) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
            if let Some(id) = shown.texture {
                ui.painter().image(
                    id,
                    rect,
                    egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                    Color32::WHITE,
                );
            }
            let place = Place {
                rect,
                visible: ui.clip_rect(),
                zoom: shown.zoom,
            };
            labels(ui, session, &place);
            if session.mode == Mode::Character {
                out.1.extend(link_labels(ui, session, &place));
            }
            // The view follows a pen that runs past the edge.
            if let Some(p) = pen {
                let at = place.to_screen(p.x, p.y);
                ui.scroll_to_rect(egui::Rect::from_center_size(at, vec2(80.0, 80.0)), None);
            }
            out.0 = place;
        });
    out
}

/// Each gesture in its kind's colour with its label, the tentative one
/// grey with a question mark.
fn labels(ui: &mut Ui, session: &Session, place: &Place) {
    let painter = ui.painter_at(place.rect);
    let samples: Vec<Sample> = session
        .sketch()
        .motion
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(
            session
                .pen_stroke()
                .filter(|(m, _)| *m == Mode::Motion)
                .into_iter()
                .flat_map(|(_, s)| s.points.iter().copied()),
        )
        .collect();
    let path = |t0: f64, t1: f64| -> Vec<Pos2> {
        samples
            .iter()
            .filter(|s| s.t >= t0 - 1e-9 && s.t <= t1 + 1e-9)
            .map(|s| place.to_screen(s.x, s.y))
            .collect()
    };
    let font = egui::FontId::proportional(14.0);
    for (read, shown) in session.read_motions().iter().zip(session.motions()) {
        let colour = kind_colour(shown.kind);
        let points = path(read.t0, read.t1);
        let top = points
            .iter()
            .map(|p| p.y)
            .fold(f32::INFINITY, f32::min)
            .min(place.to_screen(0.0, session.sketch().ground).y);
        if points.len() > 1 {
            painter.add(egui::Shape::line(points, Line::new(3.0, colour)));
        }
        let x = place.to_screen(read.apex.1, 0.0).x;
        painter.text(
            egui::pos2(x, top - 6.0),
            egui::Align2::CENTER_BOTTOM,
            if shown.edited {
                format!("{}*", shown.kind)
            } else {
                shown.kind.to_string()
            },
            font.clone(),
            colour,
        );
    }
    // The pen's own stroke, and the gesture under it. In Motion mode only
    // the part past the last final motion: the motions' own lines cover the
    // rest (drawing it twice doubles the overlay's cost).
    if let Some((mode, stroke)) = session.pen_stroke() {
        let covered = match mode {
            Mode::Motion => session
                .read_motions()
                .last()
                .map_or(f64::NEG_INFINITY, |m| m.t1),
            Mode::Character | Mode::World => f64::NEG_INFINITY,
        };
        let points: Vec<Pos2> = stroke
            .points
            .iter()
            .filter(|s| s.t >= covered - 1e-9)
            .map(|s| place.to_screen(s.x, s.y))
            .collect();
        if points.len() > 1 {
            let ink = if mode != Mode::Motion {
                INK
            } else {
                Color32::from_rgb(120, 150, 200)
            };
            painter.add(egui::Shape::line(points, Line::new(2.0, ink)));
        }
    }
    if let Some(t) = session.tentative() {
        let end = samples.last().map_or(t.t1, |s| s.t);
        let points = path(t.t0, end);
        for pair in points.windows(2).step_by(2) {
            painter.line_segment([pair[0], pair[1]], Line::new(3.0, Color32::GRAY));
        }
        if let Some(top) = points.iter().map(|p| p.y).reduce(f32::min) {
            let x = points.iter().map(|p| p.x).sum::<f32>() / points.len() as f32;
            painter.text(
                egui::pos2(x, top - 6.0),
                egui::Align2::CENTER_BOTTOM,
                format!("{}?", t.kind),
                font,
                Color32::GRAY,
            );
        }
    }
}

/// The character's ink, as the renderer draws it.
const INK: Color32 = Color32::from_rgb(38, 38, 46);

/// The drawn character's strokes as drawn, each with the link it was
/// read as; clicking a label reassigns it (saved as `links`).
fn link_labels(ui: &mut Ui, session: &Session, place: &Place) -> Option<Command> {
    let strokes = &session.sketch().character;
    let painter = ui.painter_at(place.rect);
    for s in strokes {
        let points: Vec<Pos2> = s.points.iter().map(|p| place.to_screen(p.x, p.y)).collect();
        if points.len() > 1 {
            painter.add(egui::Shape::line(points, Line::new(2.0, INK)));
        }
    }
    let character = session.character().ok()?;
    if character.builtin {
        return None;
    }
    let links = character.links;
    let mut assign = None;
    for (i, s) in strokes.iter().enumerate() {
        let Some((lo, hi)) = s.bounds() else {
            continue;
        };
        // Beside the stroke, not over it.
        let centre = (lo + hi) * 0.5;
        let at = place.to_screen(hi.x, centre.y) + vec2(50.0, 0.0);
        let link = Link::ALL.into_iter().find(|&l| links.get(l) == i);
        let text = match (link, character.details.iter().find(|d| d.stroke == i)) {
            (Some(l), _) => l.as_str().to_string(),
            (None, Some(d)) => format!("detail ({})", d.link.as_str()),
            (None, None) => "detail".to_string(),
        };
        let rect = egui::Rect::from_center_size(at, vec2(92.0, 16.0));
        ui.put(rect, |ui: &mut Ui| {
            ui.menu_button(egui::RichText::new(text).small(), |ui| {
                for l in Link::ALL {
                    if ui.button(l.as_str()).clicked() {
                        assign = Some(Command::AssignLink(i, l));
                    }
                }
            })
            .response
        });
    }
    assign
}
