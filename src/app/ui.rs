//! The egui panels around the canvas: the menu bar, the tools on the left,
//! the motions and their editor on the right, the timeline below, and the
//! canvas with its labels in the middle (the dialogs on top of them are in
//! [`super::dialogs`]). Keyboard shortcuts are read here too, from egui's
//! input.

use super::dialogs::{FileAction, FileDialog};
use super::session::Mode;
use super::window::{App, BOTTOM, LEFT, RIGHT, TOP};
use crate::segment::Motion;
use crate::sketch::{Direction, Edit, Link, MotionKind, Sample, Sketch};
use egui::{Color32, Key, Pos2, Stroke as Line, Ui, vec2};

/// A colour for each motion kind (by its place in [`MotionKind::ALL`]).
pub fn kind_colour(kind: MotionKind) -> Color32 {
    const COLOURS: [Color32; 12] = [
        Color32::from_rgb(31, 119, 180),
        Color32::from_rgb(23, 190, 207),
        Color32::from_rgb(140, 86, 75),
        Color32::from_rgb(127, 127, 127),
        Color32::from_rgb(44, 160, 44),
        Color32::from_rgb(214, 39, 40),
        Color32::from_rgb(255, 127, 14),
        Color32::from_rgb(148, 103, 189),
        Color32::from_rgb(227, 119, 194),
        Color32::from_rgb(188, 189, 34),
        Color32::from_rgb(100, 60, 40),
        Color32::from_rgb(80, 80, 80),
    ];
    let i = MotionKind::ALL.iter().position(|&k| k == kind).unwrap_or(0);
    COLOURS[i]
}

impl App {
    /// One frame of the panels.
    pub(super) fn ui(&mut self, ui: &mut Ui) {
        let mode = self.session.mode;
        self.shortcuts(ui.ctx());
        egui::Panel::top("menu")
            .exact_size(TOP)
            .show(ui, |ui| self.menu(ui));
        egui::Panel::left("tools")
            .exact_size(LEFT)
            .resizable(false)
            .show(ui, |ui| self.tools(ui));
        egui::Panel::right("motions")
            .exact_size(RIGHT)
            .resizable(false)
            .show(ui, |ui| {
                self.motions_panel(ui);
                ui.separator();
                self.curve_panel(ui);
            });
        egui::Panel::bottom("timeline")
            .exact_size(BOTTOM)
            .resizable(false)
            .show(ui, |ui| self.timeline(ui));
        // No fill: the canvas picture is under this panel (copied onto the
        // surface before egui draws), the surface's clear colour around it.
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| self.canvas(ui));
        self.dialogs(ui.ctx());
        if self.session.mode != mode {
            let name = match self.session.mode {
                Mode::Character => "character",
                Mode::Motion => "motion",
            };
            self.hooks.log(format_args!("mode {name}"));
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        // A dialog takes the keys (Ctrl+S under the restore prompt would
        // save over the work it offers to restore).
        if ctx.egui_wants_keyboard_input() || self.dialogs.any_open() {
            return;
        }
        let duration = self.session.clip().duration;
        // Each key press with the modifiers it was pressed with (a press
        // and its release may come within one frame).
        let pressed = |modifiers, key| ctx.input_mut(|i| i.consume_key(modifiers, key));
        use egui::Modifiers as M;
        if pressed(M::COMMAND | M::SHIFT, Key::Z) || pressed(M::COMMAND, Key::Y) {
            self.redo();
        }
        if pressed(M::COMMAND, Key::Z) {
            self.undo();
        }
        if pressed(M::COMMAND, Key::S) {
            self.save_or_ask(false);
        }
        if pressed(M::COMMAND, Key::O) {
            self.dialogs.file = Some(FileDialog::new(FileAction::Open, self.session.path()));
        }
        if pressed(M::COMMAND, Key::E) {
            self.dialogs.file = Some(FileDialog::new(FileAction::Export, self.session.path()));
        }
        if pressed(M::COMMAND, Key::Q) {
            self.request_quit();
        }
        if pressed(M::NONE, Key::Space) {
            self.playhead.toggle();
        }
        if pressed(M::NONE, Key::ArrowRight) {
            self.playhead.step(1, duration);
        }
        if pressed(M::NONE, Key::ArrowLeft) {
            self.playhead.step(-1, duration);
        }
        if pressed(M::NONE, Key::L) {
            self.playhead.looping = !self.playhead.looping;
        }
        if pressed(M::NONE, Key::O) {
            self.toggle_onion();
        }
        if pressed(M::NONE, Key::C) {
            self.session.mode = Mode::Character;
        }
        if pressed(M::NONE, Key::M) {
            self.session.mode = Mode::Motion;
        }
        if pressed(M::NONE, Key::Backspace) {
            self.cut_gesture();
        }
        if pressed(M::NONE, Key::F1) || pressed(M::NONE, Key::H) {
            self.dialogs.cheat_sheet = !self.dialogs.cheat_sheet;
        }
        if pressed(M::NONE, Key::F12) {
            self.dialogs.screenshot = Some(self.hooks.next_screenshot());
        }
        if pressed(M::NONE, Key::Plus) || pressed(M::NONE, Key::Equals) {
            self.zoom = (self.zoom * 1.25).min(2.0);
        }
        if pressed(M::NONE, Key::Minus) {
            self.zoom = (self.zoom / 1.25).max(0.25);
        }
        if pressed(M::NONE, Key::Num0) {
            self.zoom = 1.0;
        }
    }

    fn toggle_onion(&mut self) {
        self.look.onion = if self.look.onion == 0 { 3 } else { 0 };
    }

    fn undo(&mut self) {
        if self.session.undo() {
            self.autosave();
        }
    }

    fn redo(&mut self) {
        if self.session.redo() {
            self.autosave();
        }
    }

    fn cut_gesture(&mut self) {
        if self.session.cut_last_gesture() {
            self.autosave();
        }
    }

    /// Ctrl+S: saves to the file's name, or asks for one.
    pub(super) fn save_or_ask(&mut self, then_quit: bool) {
        match self.session.path().cloned() {
            Some(path) => {
                self.save(&path);
                if then_quit && !self.session.is_dirty() {
                    self.quit = true;
                }
            }
            None => {
                let mut dialog = FileDialog::new(FileAction::Save, None);
                dialog.then_quit = then_quit;
                self.dialogs.file = Some(dialog);
            }
        }
    }

    fn menu(&mut self, ui: &mut Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("New").clicked() {
                    self.session.replace(Sketch::default(), None);
                    self.reset_clock();
                }
                if ui.button("Open…  Ctrl+O").clicked() {
                    self.dialogs.file =
                        Some(FileDialog::new(FileAction::Open, self.session.path()));
                }
                if ui.button("Save  Ctrl+S").clicked() {
                    self.save_or_ask(false);
                }
                if ui.button("Save as…").clicked() {
                    self.dialogs.file =
                        Some(FileDialog::new(FileAction::Save, self.session.path()));
                }
                if ui.button("Export…  Ctrl+E").clicked() {
                    self.dialogs.file =
                        Some(FileDialog::new(FileAction::Export, self.session.path()));
                }
                if ui.button("Quit  Ctrl+Q").clicked() {
                    self.request_quit();
                }
            });
            ui.menu_button("Edit", |ui| {
                if ui.button("Undo  Ctrl+Z").clicked() {
                    self.undo();
                }
                if ui.button("Redo  Ctrl+Shift+Z").clicked() {
                    self.redo();
                }
                if ui.button("Undo last gesture  Backspace").clicked() {
                    self.cut_gesture();
                }
            });
            ui.menu_button("View", |ui| {
                if ui.button("Zoom 1:1  0").clicked() {
                    self.zoom = 1.0;
                }
                if ui.button("Zoom in  +").clicked() {
                    self.zoom = (self.zoom * 1.25).min(2.0);
                }
                if ui.button("Zoom out  −").clicked() {
                    self.zoom = (self.zoom / 1.25).max(0.25);
                }
                if ui.button("Gesture cheat sheet  F1").clicked() {
                    self.dialogs.cheat_sheet = true;
                }
                if ui.button("Screenshot  F12").clicked() {
                    self.dialogs.screenshot = Some(self.hooks.next_screenshot());
                }
            });
            ui.label(super::title(&self.session));
        });
    }

    fn tools(&mut self, ui: &mut Ui) {
        ui.heading("Draw");
        ui.radio_value(&mut self.session.mode, Mode::Character, "Character  (C)");
        ui.radio_value(&mut self.session.mode, Mode::Motion, "Motion  (M)");
        if self.session.mode == Mode::Character {
            match self.session.character() {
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
            let label = if self.playhead.playing {
                "Pause"
            } else {
                "Play"
            };
            if ui.button(label).on_hover_text("Space").clicked() {
                self.playhead.toggle();
            }
            let duration = self.session.clip().duration;
            if ui
                .button("< frame")
                .on_hover_text("←: a frame back")
                .clicked()
            {
                self.playhead.step(-1, duration);
            }
            if ui
                .button("frame >")
                .on_hover_text("→: a frame on")
                .clicked()
            {
                self.playhead.step(1, duration);
            }
        });
        ui.checkbox(&mut self.playhead.looping, "Loop  (L)");
        let mut onion = self.look.onion > 0;
        if ui.checkbox(&mut onion, "Onion skin  (O)").changed() {
            self.toggle_onion();
        }
        ui.label("Playback speed (view)");
        let mut rate = self.playhead.rate;
        if ui
            .add(egui::Slider::new(&mut rate, 0.25..=2.0).suffix("×"))
            .changed()
        {
            self.playhead.set_rate(rate);
        }
        ui.label("Motion speed (saved)");
        let mut speed = self.session.sketch().speed;
        if ui
            .add(
                egui::DragValue::new(&mut speed)
                    .range(0.1..=10.0)
                    .speed(0.01),
            )
            .changed()
        {
            self.session.set_speed(speed);
            self.autosave();
        }
        ui.separator();
        ui.horizontal(|ui| {
            if ui.button("Undo").on_hover_text("Ctrl+Z").clicked() {
                self.undo();
            }
            if ui.button("Redo").on_hover_text("Ctrl+Shift+Z").clicked() {
                self.redo();
            }
        });
        if ui
            .button("Undo gesture")
            .on_hover_text("Backspace: cut the doodle back to the last touch-down")
            .clicked()
        {
            self.cut_gesture();
        }
        ui.separator();
        ui.label(format!("zoom {:.0}%", self.zoom * 100.0));
        ui.small("F1: the gestures");
        if !self.status.is_empty() {
            ui.separator();
            ui.small(self.status.clone());
        }
    }

    fn motions_panel(&mut self, ui: &mut Ui) {
        ui.heading("Motions");
        let read: Vec<Motion> = self.session.read_motions().to_vec();
        let motions: Vec<Motion> = self.session.motions().to_vec();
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
                    if ui
                        .selectable_label(self.selected == Some(i), text)
                        .clicked()
                    {
                        self.selected = Some(i);
                    }
                }
                if let Some(t) = self.session.tentative() {
                    ui.label(
                        egui::RichText::new(format!("…  {}?", t.kind))
                            .italics()
                            .color(Color32::GRAY),
                    );
                }
            });
        ui.separator();
        let Some(i) = self
            .selected
            .filter(|&i| i < motions.len() && i < read.len())
        else {
            ui.small("Select a motion to correct it.");
            return;
        };
        self.motion_editor(ui, &read[i], &motions[i]);
    }

    /// The selected motion's kind, direction, height, distance and
    /// duration; a change is saved as the file's `edits` and
    /// re-synthesized at once.
    fn motion_editor(&mut self, ui: &mut Ui, read: &Motion, shown: &Motion) {
        let mut edit = self.session.edit_at(read.t0).copied().unwrap_or(Edit {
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
        if edit != before {
            self.session.set_edit(edit);
            self.autosave();
        }
    }

    /// The clip's motions as labelled spans, the playhead, and scrubbing.
    fn timeline(&mut self, ui: &mut Ui) {
        let duration = self.session.clip().duration;
        ui.label(format!(
            "{:.2} s of {:.2} s{}",
            self.playhead.t,
            duration,
            if self.playhead.playing {
                ""
            } else {
                "  (paused)"
            }
        ));
        let (rect, response) = ui.allocate_exact_size(
            vec2(ui.available_width(), 44.0),
            egui::Sense::click_and_drag(),
        );
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 3.0, Color32::from_gray(40));
        let scale = rect.width() / duration.max(1.0);
        let x_of = |t: f32| rect.left() + t * scale;
        for span in self.session.spans() {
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
        let x = x_of(self.playhead.t);
        painter.line_segment(
            [egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())],
            Line::new(2.0, Color32::WHITE),
        );
        if (response.dragged() || response.clicked())
            && let Some(p) = response.interact_pointer_pos()
        {
            self.playhead.playing = false;
            self.playhead.seek((p.x - rect.left()) / scale, duration);
        }
    }

    /// The canvas picture, zoomed and scrolled, with the doodle's labels
    /// on top.
    fn canvas(&mut self, ui: &mut Ui) {
        let canvas = self.session.sketch().canvas;
        let size = vec2(canvas.width, canvas.height) * self.zoom;
        let texture = self.canvas_texture();
        let pen = self
            .session
            .pen_stroke()
            .and_then(|(_, s)| s.points.last().copied());
        egui::ScrollArea::both()
            .scroll_source(egui::containers::scroll_area::ScrollSource {
                drag: egui::containers::scroll_area::DragScroll::Never,
                ..Default::default()
            })
            .auto_shrink([false, false])
            .show(ui, |ui| {
                let (rect, _) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
                if let Some(id) = texture {
                    ui.painter().image(
                        id,
                        rect,
                        egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                        Color32::WHITE,
                    );
                }
                self.canvas_rect = rect;
                self.canvas_clip = ui.clip_rect();
                self.labels(ui);
                // The view follows a pen that runs past the edge.
                if let Some(p) = pen {
                    let at = self.to_screen(p.x, p.y);
                    ui.scroll_to_rect(egui::Rect::from_center_size(at, vec2(80.0, 80.0)), None);
                }
            });
    }

    fn canvas_texture(&self) -> Option<egui::TextureId> {
        self.gpu_texture()
    }

    /// Each gesture in its kind's colour with its label, the tentative one
    /// grey with a question mark; in Character mode the character's strokes
    /// labelled with their links.
    fn labels(&mut self, ui: &mut Ui) {
        let painter = ui.painter_at(self.canvas_rect);
        let samples: Vec<Sample> = self
            .session
            .sketch()
            .motion
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .chain(
                self.session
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
                .map(|s| self.to_screen(s.x, s.y))
                .collect()
        };
        let font = egui::FontId::proportional(14.0);
        for m in self
            .session
            .read_motions()
            .iter()
            .zip(self.session.motions())
        {
            let (read, shown) = m;
            let colour = kind_colour(shown.kind);
            let points = path(read.t0, read.t1);
            if points.len() > 1 {
                painter.add(egui::Shape::line(points.clone(), Line::new(3.0, colour)));
            }
            let top = points
                .iter()
                .map(|p| p.y)
                .fold(f32::INFINITY, f32::min)
                .min(self.to_screen(0.0, self.session.sketch().ground).y);
            let x = self.to_screen(read.apex.1, 0.0).x;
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
        // The pen's own stroke, and the gesture under it.
        if let Some((mode, stroke)) = self.session.pen_stroke() {
            let points: Vec<Pos2> = stroke
                .points
                .iter()
                .map(|s| self.to_screen(s.x, s.y))
                .collect();
            if points.len() > 1 {
                let ink = if mode == Mode::Character {
                    Color32::from_rgb(38, 38, 46)
                } else {
                    Color32::from_rgb(120, 150, 200)
                };
                painter.add(egui::Shape::line(points, Line::new(2.0, ink)));
            }
        }
        if let Some(t) = self.session.tentative() {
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
                    egui::FontId::proportional(14.0),
                    Color32::GRAY,
                );
            }
        }
        if self.session.mode == Mode::Character {
            self.link_labels(ui);
        }
    }

    /// The drawn character's strokes as drawn, each with the link it was
    /// read as; clicking a label reassigns it (saved as `links`).
    fn link_labels(&mut self, ui: &mut Ui) {
        let strokes = self.session.sketch().character.clone();
        let painter = ui.painter_at(self.canvas_rect);
        for s in &strokes {
            let points: Vec<Pos2> = s.points.iter().map(|p| self.to_screen(p.x, p.y)).collect();
            if points.len() > 1 {
                painter.add(egui::Shape::line(
                    points,
                    Line::new(2.0, Color32::from_rgb(38, 38, 46)),
                ));
            }
        }
        let Ok(character) = self.session.character() else {
            return;
        };
        if character.builtin {
            return;
        }
        let links = character.links;
        let details: Vec<(usize, Link)> = character
            .details
            .iter()
            .map(|d| (d.stroke, d.link))
            .collect();
        let mut assign = None;
        for (i, s) in strokes.iter().enumerate() {
            let Some((lo, hi)) = s.bounds() else {
                continue;
            };
            // Beside the stroke, not over it.
            let centre = (lo + hi) * 0.5;
            let at = self.to_screen(hi.x, centre.y) + vec2(50.0, 0.0);
            let link = Link::ALL.into_iter().find(|&l| links.get(l) == i);
            let text = match (link, details.iter().find(|d| d.0 == i)) {
                (Some(l), _) => l.as_str().to_string(),
                (None, Some((_, l))) => format!("detail ({})", l.as_str()),
                (None, None) => "detail".to_string(),
            };
            let rect = egui::Rect::from_center_size(at, vec2(92.0, 16.0));
            ui.put(rect, |ui: &mut Ui| {
                ui.menu_button(egui::RichText::new(text).small(), |ui| {
                    for l in Link::ALL {
                        if ui.button(l.as_str()).clicked() {
                            assign = Some((i, l));
                        }
                    }
                })
                .response
            });
        }
        if let Some((stroke, link)) = assign
            && self.session.assign_link(stroke, link)
        {
            self.autosave();
        }
    }
}
