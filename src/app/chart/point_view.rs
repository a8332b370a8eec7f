//! The operating point: its characteristic roots (computed once per change, never per frame) and
//! the root view, the rightmost roots in the complex plane.

use crate::model::ModelParams;
use crate::stability::{Region, Root, spectrum};
use egui::Color32;
use egui_plot::{MarkerShape, Plot, Points, VLine};

/// Roots of the current point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointAnalysis {
    /// Rightmost roots (Im ≥ 0).
    pub roots: Vec<Root>,
    /// Exact unstable count.
    pub unstable: Option<usize>,
    /// Why there is no analysis (bad parameters, a root on the axis).
    pub error: Option<String>,
}

impl PointAnalysis {
    /// Analyses a point (about 10 ms in the browser).
    pub fn of(p: &ModelParams) -> Self {
        match spectrum(
            p,
            Region {
                re_min: -1.5,
                im_max: 40.0,
            },
        ) {
            Ok(s) => PointAnalysis {
                roots: s.roots,
                unstable: Some(s.unstable),
                error: None,
            },
            Err(e) => PointAnalysis {
                error: Some(e.to_string()),
                ..Default::default()
            },
        }
    }

    /// One line for the side panel.
    pub fn summary(&self) -> String {
        match (&self.error, self.unstable) {
            (Some(e), _) => e.clone(),
            (None, Some(n)) => {
                let top: Vec<String> = self
                    .roots
                    .iter()
                    .take(2)
                    .map(|r| format!("{:.4} ± {:.4}i", r.re, r.im))
                    .collect();
                format!("{n} unstable root(s); rightmost {}", top.join(", "))
            }
            _ => String::new(),
        }
    }
}

/// The rightmost roots (and conjugates) in the complex plane; unstable ones red.
pub fn root_view_ui(ui: &mut egui::Ui, a: &PointAnalysis, height: f32) {
    let mut stable = Vec::new();
    let mut unstable = Vec::new();
    for r in &a.roots {
        let dst = if r.re > 0.0 {
            &mut unstable
        } else {
            &mut stable
        };
        dst.push([r.re, r.im]);
        if r.im > 0.0 {
            dst.push([r.re, -r.im]);
        }
    }
    let response = crate::app::widgets::ticks::nice_ticks(Plot::new("root_view"))
        .height(height)
        .x_axis_label("Re λ")
        .y_axis_label("Im λ")
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .include_x(-1.5)
        .include_x(0.5)
        .show(ui, |plot| {
            plot.vline(VLine::new("Re λ = 0", 0.0).color(Color32::GRAY));
            plot.points(
                Points::new("stable roots", stable)
                    .shape(MarkerShape::Cross)
                    .radius(5.0)
                    .color(Color32::from_rgb(40, 90, 180)),
            );
            plot.points(
                Points::new("unstable roots", unstable)
                    .shape(MarkerShape::Cross)
                    .radius(6.0)
                    .color(Color32::from_rgb(210, 40, 30)),
            );
        });
    crate::app::widgets::handles::mark_plot(ui, "roots", &response.transform);
}
