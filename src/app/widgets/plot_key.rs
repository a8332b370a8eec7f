//! A plot's key on a line of its own above the plot (issue 23): egui_plot's legend is drawn inside
//! the plot and covers its data on the small panels (the sweep diagram's six entries covered half
//! of it), so the plots with several series draw this instead.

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
    /// A marker: ▲ ▼ ● ◆ ■.
    Marker(char),
    /// A shaded region.
    Region,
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

/// The key: the entries side by side, wrapped, in small text; its height.
pub fn plot_key_ui(ui: &mut egui::Ui, id: &str, entries: &[KeyEntry]) -> f32 {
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
                Glyph::Marker(c) => {
                    p.text(
                        rect.center(),
                        egui::Align2::CENTER_CENTER,
                        c,
                        egui::FontId::proportional(11.0),
                        e.color,
                    );
                }
                Glyph::Region => {
                    p.rect_filled(rect.shrink(1.0), 1.0, e.color);
                }
            }
            ui.label(egui::RichText::new(&e.label).small());
            ui.add_space(6.0);
        }
    });
    crate::app::widgets::handles::mark(ui, &format!("{id}.key"), r.response.rect);
    ui.cursor().top() - top
}
