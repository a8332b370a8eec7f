//! The lessons' widgets: the bar's "Lessons" button and the panel (the lesson list, the open
//! step's explanation, its task and whether it is done, Back / Next / Show me / Close). They only
//! draw and report what was clicked; the app applies it (`explorer/`). Marked for the tests as
//! `lessons.open`, `lessons.close`, `lessons.back`, `lessons.next`, `lessons.example`,
//! `lessons.lesson<N>` (1-based), `lessons.done`.

use crate::app::lessons::lesson_progress::LessonProgress;
use crate::app::widgets::handles::mark;

/// What the learner asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LessonAction {
    /// Show or hide the panel.
    TogglePanel,
    /// Open this lesson's step (0-based).
    Open(usize, usize),
    /// End the lesson and hide the panel.
    Close,
    /// Do the open step's task ("Show me").
    Example,
}

const DONE_GREEN: egui::Color32 = egui::Color32::from_rgb(30, 150, 60);

/// A filled green badge with a white tick and `text` (drawn: egui's fonts have no tick glyph),
/// so that "done" reads at a glance, also on a projector; a grey outlined box while not done.
pub fn done_badge_ui(ui: &mut egui::Ui, done: bool, text: &str) -> egui::Response {
    let font = egui::TextStyle::Button.resolve(ui.style());
    let colour = if done {
        egui::Color32::WHITE
    } else {
        ui.visuals().text_color()
    };
    let galley = ui
        .painter()
        .layout_no_wrap(text.to_string(), font.clone(), colour);
    let h = (font.size * 1.6).max(ui.spacing().interact_size.y);
    let size = egui::vec2(h + galley.size().x + 10.0, h);
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
    let p = ui.painter();
    let tick_box = egui::Rect::from_min_size(rect.min, egui::vec2(h, h)).shrink(3.0);
    if done {
        p.rect_filled(rect, 5.0, DONE_GREEN);
        let (a, b, c) = (
            tick_box.lerp_inside(egui::vec2(0.18, 0.52)),
            tick_box.lerp_inside(egui::vec2(0.42, 0.78)),
            tick_box.lerp_inside(egui::vec2(0.84, 0.22)),
        );
        let stroke = egui::Stroke::new((h * 0.14).max(2.5), egui::Color32::WHITE);
        p.line_segment([a, b], stroke);
        p.line_segment([b, c], stroke);
    } else {
        p.rect_stroke(
            tick_box,
            3.0,
            egui::Stroke::new(2.0, egui::Color32::GRAY),
            egui::StrokeKind::Inside,
        );
    }
    let text_pos = egui::pos2(
        rect.min.x + h + 2.0,
        rect.center().y - 0.5 * galley.size().y,
    );
    p.galley(text_pos, galley, colour);
    response
}

/// The bar above the chart: the Lessons button and, while a lesson is open, where the learner is.
pub fn lessons_bar_ui(ui: &mut egui::Ui, p: &LessonProgress) -> Option<LessonAction> {
    let mut action = None;
    ui.horizontal(|ui| {
        let b = ui.selectable_label(p.panel_open, "Lessons").on_hover_text(
            "Guided lessons through the seed: rigid wheel, tyre, damper, nonlinear, experiment",
        );
        mark(ui, "lessons.open", b.rect);
        if b.clicked() {
            action = Some(LessonAction::TogglePanel);
        }
        if let (Some((lesson, step)), Some((l, s))) = (p.current(), p.at) {
            ui.label(format!(
                "Lesson {}: {} (step {} of {}: {})",
                l + 1,
                lesson.title,
                s + 1,
                lesson.steps.len(),
                step.title
            ));
            if p.done {
                done_badge_ui(ui, true, "Done");
            }
        }
    });
    action
}

/// The panel's content.
pub fn lessons_panel_ui(ui: &mut egui::Ui, p: &LessonProgress) -> Option<LessonAction> {
    let mut action = None;
    ui.horizontal(|ui| {
        ui.heading("Lessons");
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            let close = ui
                .button("Close")
                .on_hover_text("End the lesson, hide this panel");
            mark(ui, "lessons.close", close.rect);
            if close.clicked() {
                action = Some(LessonAction::Close);
            }
        });
    });
    if let Some(e) = &p.load_error {
        ui.colored_label(egui::Color32::from_rgb(220, 60, 40), e);
    }
    egui::ScrollArea::vertical().show(ui, |ui| {
        for (i, lesson) in p.lessons.iter().enumerate() {
            let open = p.at.is_some_and(|(l, _)| l == i);
            let r = ui
                .selectable_label(open, format!("{}. {}", i + 1, lesson.title))
                .on_hover_text(&lesson.covers);
            mark(ui, &format!("lessons.lesson{}", i + 1), r.rect);
            if r.clicked() {
                action = Some(LessonAction::Open(i, 0));
            }
        }
        ui.separator();
        match (p.current(), p.at) {
            (Some((lesson, step)), Some((l, s))) => {
                ui.label(
                    egui::RichText::new(format!(
                        "Step {} of {}: {}",
                        s + 1,
                        lesson.steps.len(),
                        step.title
                    ))
                    .strong(),
                );
                ui.label(&step.text);
                ui.add_space(4.0);
                ui.label(egui::RichText::new("Your turn").strong());
                ui.label(&step.task);
                let done = ui
                    .horizontal_wrapped(|ui| {
                        if p.done {
                            done_badge_ui(ui, true, "Done. Next when you are ready.");
                        } else {
                            done_badge_ui(ui, false, "");
                            ui.label(format!("Waiting for: {}", step.done.describe()));
                        }
                    })
                    .response;
                mark(ui, "lessons.done", done.rect);
                ui.horizontal(|ui| {
                    let back = ui.add_enabled(p.back().is_some(), egui::Button::new("Back"));
                    mark(ui, "lessons.back", back.rect);
                    if back.clicked()
                        && let Some((l, s)) = p.back()
                    {
                        action = Some(LessonAction::Open(l, s));
                    }
                    let next_text = egui::RichText::new("Next");
                    let next_text = if p.done {
                        next_text.strong().color(DONE_GREEN)
                    } else {
                        next_text
                    };
                    let next = ui.add_enabled(p.next().is_some(), egui::Button::new(next_text));
                    mark(ui, "lessons.next", next.rect);
                    if next.clicked()
                        && let Some((l, s)) = p.next()
                    {
                        action = Some(LessonAction::Open(l, s));
                    }
                    let example = ui
                        .add_enabled(!p.done, egui::Button::new("Show me"))
                        .on_hover_text("Do this step's task for me");
                    mark(ui, "lessons.example", example.rect);
                    if example.clicked() {
                        action = Some(LessonAction::Example);
                    }
                    let again = ui
                        .button("Again")
                        .on_hover_text("Set this step's state again");
                    mark(ui, "lessons.again", again.rect);
                    if again.clicked() {
                        action = Some(LessonAction::Open(l, s));
                    }
                });
                ui.label(
                    egui::RichText::new(format!(
                        "Link to this step: #lesson={}&step={}",
                        l + 1,
                        s + 1
                    ))
                    .small(),
                );
            }
            _ => {
                ui.label("Choose a lesson above. Each step sets the explorer up, explains what it shows and asks you to do something; a tick appears when you have.");
            }
        }
    });
    action
}
