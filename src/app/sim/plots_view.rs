//! The four plots beside the tyre view: ψ(t), the contact line q*(x) with its tails and sliding
//! points (or the tyre force), the phase portrait (ψ, ψ̇) and the spectrum of a_t = l_p ψ̈.

use crate::app::sim::sim_job::SimJob;
use crate::app::sim::waterfall_view::WaterfallView;
use egui_plot::{Line, Plot, PlotPoints, Points};

/// Most points drawn per plotted line.
const MAX_DRAWN: usize = 1000;

/// The four plots beside the tyre view, in `columns` columns (4: one row; 2: two rows; 1: one
/// above the other) filling `size`. Each is marked as a view (`plot.psi`, `plot.contact`,
/// `plot.phase`, `plot.spectrum`) for the tests that check nothing is cut off.
pub fn sim_plots_ui(
    ui: &mut egui::Ui,
    job: &SimJob,
    waterfall: Option<&mut WaterfallView>,
    force: bool,
    size: egui::Vec2,
    columns: usize,
) {
    let columns = columns.clamp(1, 4);
    let rows = 4usize.div_ceil(columns);
    let gap = ui.spacing().item_spacing;
    let w = ((size.x - gap.x * (columns as f32 - 1.0)) / columns as f32 - 1.0).max(60.0);
    let height = ((size.y - gap.y * (rows as f32 - 1.0)) / rows as f32).max(50.0);
    let lw = crate::app::widgets::layout::plot_line_width(ui);
    let tr = &job.trace;
    // at most MAX_DRAWN points per line: the samples are 200 Hz, a line needs far fewer
    let k = tr.len().div_ceil(MAX_DRAWN).max(1);
    let mut waterfall = waterfall;
    let mut one = |ui: &mut egui::Ui, i: usize| {
        let r = match i {
            0 => {
                let psi: PlotPoints = tr
                    .t_s
                    .iter()
                    .zip(&tr.psi_rad)
                    .step_by(k)
                    .map(|(t, p)| [*t, *p])
                    .collect();
                crate::app::widgets::ticks::nice_ticks(Plot::new("psi_t"))
                    .width(w)
                    .height(height)
                    .x_axis_label("t [s]")
                    .y_axis_label("ψ [rad]")
                    .show(ui, |p| p.line(Line::new("ψ(t)", psi).width(lw)))
                    .marked_rect(ui, "sim.psi")
            }
            1 => contact_plot_ui(ui, job, force, w, height),
            2 => {
                let phase: PlotPoints = tr
                    .psi_rad
                    .iter()
                    .zip(&tr.psi_dot_rad_per_s)
                    .step_by(k)
                    .map(|(a, b)| [*a, *b])
                    .collect();
                crate::app::widgets::ticks::nice_ticks(Plot::new("phase"))
                    .width(w)
                    .height(height)
                    .x_axis_label("ψ [rad]")
                    .y_axis_label("dψ/dt [rad/s]")
                    .show(ui, |p| p.line(Line::new("(ψ, dψ/dt)", phase).width(lw)))
                    .marked_rect(ui, "sim.phase")
            }
            _ => {
                if let Some(w_view) = waterfall.as_deref_mut() {
                    let before = ui.cursor().min;
                    w_view.ui(ui, job, w, height);
                    egui::Rect::from_min_size(before, egui::vec2(w, height))
                } else {
                    let spec = job.spectrum();
                    let pts: PlotPoints = spec
                        .freq_hz
                        .iter()
                        .zip(&spec.amplitude)
                        .take_while(|(f, _)| **f <= 20.0)
                        .map(|(f, a)| [*f, *a])
                        .collect();
                    crate::app::widgets::ticks::nice_ticks(Plot::new("spectrum"))
                        .width(w)
                        .height(height)
                        .x_axis_label("f [Hz]")
                        .y_axis_label("|a_t| [m/s²]")
                        .show(ui, |p| p.line(Line::new("spectrum of a_t", pts).width(lw)))
                        .marked_rect(ui, "sim.spectrum")
                }
            }
        };
        let name = ["plot.psi", "plot.contact", "plot.phase", "plot.spectrum"][i.min(3)];
        crate::app::widgets::handles::mark_view(ui, name, r);
    };
    ui.vertical(|ui| {
        for row in 0..rows {
            ui.horizontal_top(|ui| {
                for c in 0..columns {
                    let i = row * columns + c;
                    if i < 4 {
                        one(ui, i);
                    }
                }
            });
        }
    });
}

/// The contact line q*(x) with its tails and sliding points, or (`force`) the lateral force density
/// p(x) = k(q − σ²q″) + b dq/dt of (4.92) on the patch with the static limit ±p_cr(x) of (4.90).
fn contact_plot_ui(
    ui: &mut egui::Ui,
    job: &SimJob,
    force: bool,
    w: f32,
    height: f32,
) -> egui::Rect {
    let lw = crate::app::widgets::layout::plot_line_width(ui);
    if job.rigid().is_some() {
        // the rigid wheel: its contact point's track behind the king pin, not a contact line
        let track: PlotPoints = job
            .rigid_track_m()
            .iter()
            .map(|q| [q[0], 1e3 * q[1]])
            .collect();
        return crate::app::widgets::ticks::nice_ticks(Plot::new("contact_line"))
            .width(w)
            .height(height)
            .x_axis_label("x behind the king pin [m]")
            .y_axis_label("y_C [mm]")
            .show(ui, |p| {
                p.line(Line::new("contact point's track", track).width(lw));
            })
            .marked_rect(ui, "sim.contact");
    }
    crate::app::widgets::ticks::nice_ticks(Plot::new("contact_line"))
        .width(w)
        .height(height)
        .x_axis_label("x [mm]")
        .y_axis_label(if force { "p [N/m]" } else { "q* [mm]" })
        // at rest the line is flat: a ±1 mm (±1 N/m) window keeps numbers on the axis
        .include_y(-1.0)
        .include_y(1.0)
        .show(ui, |p| {
            let Some(sim) = job.sim() else {
                return;
            };
            let line = sim.line();
            let orange = egui::Color32::from_rgb(255, 90, 30);
            if force {
                // the edge nodes carry a kink's concentrated force: left out of the curve
                let f = sim.force_density_n_per_m();
                let inner = 1..line.n;
                let pts: PlotPoints = inner.clone().map(|i| [line.x[i] * 1e3, f[i]]).collect();
                p.line(Line::new("p(x) (4.92)", pts).width(lw));
                if sim.static_limit_n_per_m(0).is_some() {
                    for sign in [1.0, -1.0] {
                        let env: PlotPoints = (0..=line.n)
                            .map(|i| {
                                let lim = sim.static_limit_n_per_m(i).unwrap_or(0.0);
                                [line.x[i] * 1e3, sign * lim]
                            })
                            .collect();
                        p.line(
                            Line::new("±p_cr(x) (4.90)", env)
                                .style(egui_plot::LineStyle::dashed_dense())
                                .color(orange),
                        );
                    }
                }
                return;
            }
            let span = 3.0 * line.sigma.max(line.a);
            let n = 160;
            let pts: PlotPoints = (0..=n)
                .map(|j| {
                    let x = -line.a - span + (2.0 * (line.a + span)) * j as f64 / n as f64;
                    [x * 1e3, sim.deformation_at_m(x) * 1e3]
                })
                .collect();
            p.line(Line::new("q*(x)", pts).width(lw));
            let sliding: Vec<[f64; 2]> = line
                .x
                .iter()
                .enumerate()
                .filter(|(i, _)| sim.sliding(*i))
                .map(|(i, x)| [x * 1e3, sim.deformation_m()[i] * 1e3])
                .collect();
            if !sliding.is_empty() {
                p.points(Points::new("sliding", sliding).radius(2.5).color(orange));
            }
        })
        .marked_rect(ui, "sim.contact")
}

/// A drawn plot's rect, its frame, data window and tick numbers marked as `name` (the e2e
/// readability check).
trait MarkedPlot {
    fn marked_rect(self, ui: &egui::Ui, name: &str) -> egui::Rect;
}

impl<R> MarkedPlot for egui_plot::PlotResponse<R> {
    fn marked_rect(self, ui: &egui::Ui, name: &str) -> egui::Rect {
        crate::app::widgets::handles::mark_plot(ui, name, &self.transform);
        self.response.rect
    }
}
