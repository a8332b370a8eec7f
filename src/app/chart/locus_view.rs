//! The root locus view (Figs 5.15–5.17, panel (b)): f/f_n (above) and Re λ (below) of the
//! rightmost roots against the speed at the operating point's caster length, a marker at the
//! operating point's speed; a click on either plot sets the speed there. It only draws what the
//! [`LocusJob`] has computed.

use crate::app::chart::locus_job::LocusJob;
use crate::app::state::explorer_state::{ChartKey, ExplorerState};
use crate::app::widgets::handles::{mark_plot, mark_view};
use egui::Color32;
use egui_plot::{HLine, MarkerShape, Points, VLine};

/// Colours of the roots by rank at each speed (rightmost first), as the seed's blue, green, red.
const RANKS: [Color32; 4] = [
    Color32::from_rgb(30, 80, 200),
    Color32::from_rgb(20, 150, 60),
    Color32::from_rgb(210, 40, 30),
    Color32::from_rgb(130, 130, 130),
];

/// Draws the two plots into `size`; returns the speed clicked (m/s on the rig chart, V otherwise).
pub fn locus_view_ui(
    ui: &mut egui::Ui,
    job: &LocusJob,
    state: &ExplorerState,
    size: egui::Vec2,
) -> Option<f64> {
    let rig = matches!(state.chart_key(), ChartKey::Rig(_));
    let here = if rig {
        state.point_m().0
    } else {
        state.params.v
    };
    let (x_label, title) = if rig {
        (
            "v [m/s]",
            format!(
                "Root locus at l = {:.3} m (Figs 5.15-5.17)",
                state.point_m().1
            ),
        )
    } else {
        ("V", format!("Root locus at L = {:.3}", state.params.l))
    };
    let locus = &job.locus;
    let range = (locus.from, locus.to);
    let mut clicked = None;
    let radius = if state.projector { 3.2 } else { 2.2 };
    let width = crate::app::widgets::layout::plot_line_width(ui);
    let outer = ui
        .allocate_ui_with_layout(size, egui::Layout::top_down(egui::Align::Min), |ui| {
            ui.set_max_width(size.x);
            let mut export = None;
            ui.horizontal_wrapped(|ui| {
                ui.label(egui::RichText::new(title).strong());
                export = crate::app::export::request::export_buttons_ui(ui, "locus");
                if !job.is_complete() {
                    ui.add(
                        egui::ProgressBar::new(job.progress())
                            .desired_width(90.0)
                            .text("roots"),
                    );
                }
            });
            let h = ((ui.available_height() - ui.spacing().item_spacing.y) / 2.0).max(40.0);
            for (name, y_label, value) in [
                ("locus.freq", "f/f_n", 0usize),
                ("locus.re", "Re λ", 1usize),
            ] {
                let resp = crate::app::widgets::fixed_plot::fixed_plot(
                    name,
                    egui::vec2(size.x, h),
                    x_label,
                    y_label,
                )
                .include_x(range.0)
                .include_x(range.1)
                .include_y(0.0)
                .show(ui, |plot| {
                    for (rank, colour) in RANKS.iter().enumerate() {
                        let pts: Vec<[f64; 2]> = locus
                            .points
                            .iter()
                            .filter_map(|p| p.roots.get(rank).map(|r| (p.x, r)))
                            .filter(|(_, r)| value == 0 || r.re > -3.0)
                            .map(|(x, r)| [x, if value == 0 { r.f_over_fn } else { r.re }])
                            .collect();
                        plot.points(
                            Points::new(format!("root {}", rank + 1), pts)
                                .shape(MarkerShape::Circle)
                                .filled(true)
                                .radius(radius)
                                .color(*colour),
                        );
                    }
                    if value == 1 {
                        plot.hline(
                            HLine::new("Re λ = 0", 0.0)
                                .color(Color32::GRAY)
                                .width(width),
                        );
                    }
                    plot.vline(
                        VLine::new("operating point", here)
                            .color(Color32::from_rgb(20, 20, 20))
                            .width(width),
                    );
                    let r = plot.response();
                    if r.clicked() {
                        clicked = plot.pointer_coordinate().map(|p| p.x);
                    }
                });
                mark_plot(ui, name, &resp.transform);
            }
            crate::app::export::request::on_export(ui, export, "locus", ui.min_rect(), || {
                crate::app::export::linear_csv::locus_table(locus)
            });
        })
        .response;
    mark_view(ui, "view.locus", outer.rect);
    clicked.map(|x| x.clamp(range.0, range.1))
}
