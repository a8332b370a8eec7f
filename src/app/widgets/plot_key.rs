//! A plot's key on a line of its own above the plot (issue 23): egui_plot's legend is drawn inside
//! the plot and covers its data on the small panels (the sweep diagram's six entries covered half
//! of it), so the plots with several series draw this instead.

use crate::app::export::request::{ExportFormat, export_buttons_ui};
use egui::{Color32, Stroke};

/// How an entry's sample is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Glyph {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// A dotted line.
    Dotted,
    /// A marker (painted as a shape: the page's fonts are subsets, and a glyph they lack is
    /// drawn by the browser's canvas, which warns in the console).
    Marker(Mark),
    /// A shaded region.
    Region,
}

/// A marker's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    /// A triangle pointing up.
    Up,
    /// A triangle pointing down.
    Down,
    /// A diamond.
    Diamond,
    /// A disc.
    Circle,
    /// A square.
    Square,
}

/// One entry of a key.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyEntry {
    /// What it stands for.
    pub label: String,
    /// Its colour.
    pub color: Color32,
    /// Its sample.
    pub glyph: Glyph,
}

impl KeyEntry {
    /// An entry.
    pub fn new(label: impl Into<String>, color: Color32, glyph: Glyph) -> Self {
        KeyEntry {
            label: label.into(),
            color,
            glyph,
        }
    }
}

/// What the key line gives back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeyLine {
    /// Its height [points].
    pub height: f32,
    /// The export button clicked at its end, if any.
    pub export: Option<ExportFormat>,
}

/// The key: the entries side by side, wrapped, in small text, then the plot's export buttons.
pub fn plot_key_ui(ui: &mut egui::Ui, id: &str, entries: &[KeyEntry]) -> KeyLine {
    let mut export = None;
    let top = ui.cursor().top();
    let r = ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        for e in entries {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(18.0, 10.0), egui::Sense::hover());
            let p = ui.painter();
            let (a, b) = (rect.left_center(), rect.right_center());
            match e.glyph {
                Glyph::Line => {
                    p.line_segment([a, b], Stroke::new(2.0, e.color));
                }
                Glyph::Dashed | Glyph::Dotted => {
                    let (n, dash) = if e.glyph == Glyph::Dashed {
                        (3, 4.0)
                    } else {
                        (5, 1.5)
                    };
                    let gap = (rect.width() - n as f32 * dash) / (n as f32 - 1.0);
                    for k in 0..n {
                        let x = rect.left() + k as f32 * (dash + gap);
                        p.line_segment(
                            [egui::pos2(x, a.y), egui::pos2(x + dash, a.y)],
                            Stroke::new(2.0, e.color),
                        );
                    }
                }
                Glyph::Marker(m) => {
                    let c = rect.center();
                    let r = 4.5;
                    let pts = |v: &[(f32, f32)]| -> Vec<egui::Pos2> {
                        v.iter().map(|(x, y)| c + egui::vec2(*x, *y)).collect()
                    };
                    let shape = match m {
                        Mark::Up => Some(pts(&[(0.0, -r), (r, r), (-r, r)])),
                        Mark::Down => Some(pts(&[(-r, -r), (r, -r), (0.0, r)])),
                        Mark::Diamond => Some(pts(&[(0.0, -r), (r, 0.0), (0.0, r), (-r, 0.0)])),
                        Mark::Square => Some(pts(&[(-r, -r), (r, -r), (r, r), (-r, r)])),
                        Mark::Circle => None,
                    };
                    match shape {
                        Some(v) => {
                            p.add(egui::Shape::convex_polygon(v, e.color, Stroke::NONE));
                        }
                        None => {
                            p.circle_filled(c, r, e.color);
                        }
                    }
                }
                Glyph::Region => {
                    p.rect_filled(rect.shrink(1.0), 1.0, e.color);
                }
            }
            ui.label(egui::RichText::new(&e.label).small());
            ui.add_space(6.0);
        }
        export = export_buttons_ui(ui, id);
    });
    crate::app::widgets::handles::mark(ui, &format!("{id}.key"), r.response.rect);
    KeyLine {
        height: ui.cursor().top() - top,
        export,
    }
}
