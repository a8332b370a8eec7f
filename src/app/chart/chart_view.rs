//! The stability chart in the (V, L) plane: shaded domains (a texture rebuilt only when a new
//! chart arrives), domain counts, model-specific boundary lines and the draggable operating point.

use crate::app::chart::chart_job::ChartJob;
use crate::app::state::explorer_state::{ChartKey, ChartWindow, ExplorerState, RigChart};
use crate::model::ModelKind;
use crate::model::presets::{PresetKind, Presets, Rig};
use crate::stability::boundary::{Boundaries, BoundaryKind, frequency_ratio};
use crate::stability::chart::{CountRegion, StabilityChart};
use crate::stability::rigid::{self, Rigid};
use egui::{Color32, ColorImage, TextureHandle, TextureOptions};
use egui_plot::{Line, MarkerShape, Plot, PlotImage, PlotPoint, PlotPoints, Points, Text, VLine};

/// Colour of a cell with `n` unstable roots (stable domains shaded as in the seed's charts).
pub fn count_color(n: Option<u16>) -> Color32 {
    match n {
        None => Color32::from_rgb(120, 120, 120),
        Some(0) => Color32::from_rgb(120, 170, 215),
        Some(1) => Color32::from_rgb(250, 226, 190),
        Some(2) => Color32::from_rgb(248, 200, 170),
        Some(3) => Color32::from_rgb(240, 170, 140),
        Some(4) => Color32::from_rgb(232, 140, 120),
        Some(k) => {
            let t = (f32::from(k.min(12)) - 4.0) / 8.0;
            Color32::from_rgb(
                225 - (60.0 * t) as u8,
                115 - (60.0 * t) as u8,
                105 - (50.0 * t) as u8,
            )
        }
    }
}

/// The chart image: row 0 of the chart (smallest L) at the bottom. A dimensional chart has no
/// traced curves, so its boundaries are drawn into the image: a cell whose count differs from its
/// right or upper neighbour's by an even number (a pair crossed: Hopf) is dark red, by an odd one
/// (a real root: saddle-node) green.
pub fn chart_image(chart: &StabilityChart) -> ColorImage {
    let (w, h) = (chart.v_axis.len(), chart.l_axis.len());
    let edges = chart.is_dimensional();
    let cell = |i: usize, j: usize| {
        chart
            .unstable
            .get(i)
            .and_then(|r| r.get(j))
            .copied()
            .flatten()
    };
    let mut pixels = Vec::with_capacity(w * h);
    for i in (0..h).rev() {
        for j in 0..w {
            let n = chart.unstable[i][j];
            let jump = [cell(i, j + 1), cell(i + 1, j)]
                .into_iter()
                .filter_map(|m| Some(i32::from(m?) - i32::from(n?)))
                .find(|d| *d != 0);
            pixels.push(match jump {
                Some(d) if edges && d % 2 == 0 => Color32::from_rgb(150, 20, 20),
                Some(_) if edges => Color32::from_rgb(20, 120, 40),
                _ => count_color(n),
            });
        }
    }
    ColorImage::new([w, h], pixels)
}

/// View-side cache of the chart (texture and labels of the shown generation).
#[derive(Default)]
pub struct ChartView {
    texture: Option<TextureHandle>,
    shown: Option<(ChartKey, u64)>,
    regions: Vec<CountRegion>,
}

impl ChartView {
    /// Draws the chart (with the Hopf boundaries' senses and the bistable zones of `senses`, if
    /// given); a click or drag on it moves the operating point ((V, L), or (v, l) on the rig
    /// chart). Returns true then.
    pub fn chart_ui(
        &mut self,
        ui: &mut egui::Ui,
        job: &ChartJob,
        state: &mut ExplorerState,
        senses: Option<&crate::app::tyre_nonlinear::sense_job::SenseJob>,
    ) -> bool {
        let stamp = (*job.key(), job.generation);
        if let Some(chart) = &job.shown
            && (self.texture.is_none() || self.shown != Some(stamp))
        {
            self.texture = Some(ui.ctx().load_texture(
                "stability_chart",
                chart_image(chart),
                TextureOptions::NEAREST,
            ));
            self.shown = Some(stamp);
            let min_cells = (chart.v_axis.len() * chart.l_axis.len() / 400).max(2);
            self.regions = chart.regions(min_cells);
        }
        let rig = match job.key() {
            ChartKey::Rig(r) => Some(*r),
            ChartKey::Dimensionless(..) => None,
        };
        let w = match rig {
            Some(r) => ChartWindow {
                v: r.v_m_per_s,
                l: r.l_m,
            },
            None => state.window,
        };
        let p = state.params;
        let point = if rig.is_some() {
            state.point_m()
        } else {
            (p.v, p.l)
        };
        let mut moved_to = None;
        let (v_per_v, l_per_l) = state.dimensional_scale();
        let dim = state.dimensional_axes && rig.is_none();
        let (x_label, y_label) = match (rig, dim) {
            (Some(_), _) => ("v [m/s] (belt speed)", "l [m] (caster length)"),
            (None, true) => ("v [m/s] (towing speed)", "l [mm] (caster length)"),
            (None, false) => (
                "V (dimensionless towing speed)",
                "L (dimensionless caster length)",
            ),
        };
        let response = crate::app::widgets::ticks::nice_ticks(Plot::new("stability_chart"))
            .x_axis_label(x_label)
            .y_axis_label(y_label)
            .x_axis_formatter(move |m, _| {
                let f = if dim { v_per_v } else { 1.0 };
                tick_label(m.value * f, m.step_size * f)
            })
            .y_axis_formatter(move |m, _| {
                let f = if dim { l_per_l * 1e3 } else { 1.0 };
                tick_label(m.value * f, m.step_size * f)
            })
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .show_grid(false)
            .include_x(w.v.0)
            .include_x(w.v.1)
            .include_y(w.l.0)
            .include_y(w.l.1)
            .show(ui, |plot| {
                if let Some(tex) = &self.texture {
                    let centre = PlotPoint::new(0.5 * (w.v.0 + w.v.1), 0.5 * (w.l.0 + w.l.1));
                    let size = egui::vec2((w.v.1 - w.v.0) as f32, (w.l.1 - w.l.0) as f32);
                    plot.image(PlotImage::new("unstable roots", tex.id(), centre, size));
                }
                if p.kind == ModelKind::Rigid {
                    rigid_overlay(plot, &state.params, w.v);
                }
                if let Some(b) = &job.boundaries {
                    boundary_overlay(plot, b);
                }
                if let Some(r) = rig {
                    rig_overlay(plot, job, &r);
                }
                if let Some(s) = senses {
                    crate::app::tyre_nonlinear::sense_view::senses_overlay(plot, s);
                }
                if state.show_counts {
                    for r in &self.regions {
                        plot.text(Text::new(
                            "count",
                            PlotPoint::new(r.label_at.0, r.label_at.1),
                            egui::RichText::new(format!(" {} ", r.unstable))
                                .size(15.0)
                                .strong()
                                .color(Color32::BLACK)
                                .background_color(Color32::from_rgba_unmultiplied(
                                    255, 255, 255, 190,
                                )),
                        ));
                    }
                }
                plot.points(
                    Points::new("operating point", vec![[point.0, point.1]])
                        .shape(MarkerShape::Circle)
                        .radius(6.0)
                        .color(Color32::from_rgb(20, 20, 20)),
                );
                let r = plot.response();
                if r.clicked() || r.dragged() {
                    moved_to = plot.pointer_coordinate();
                }
            });
        crate::app::widgets::handles::mark_plot(ui, "chart", &response.transform);
        crate::app::widgets::handles::mark_view(ui, "view.chart", response.response.rect);
        if let Some(pt) = moved_to {
            let v = pt.x.clamp(w.v.0.max(1e-6), w.v.1);
            let l = pt.y.clamp(w.l.0, w.l.1);
            return match rig {
                Some(r) => state.set_rig_point(&r, v, l),
                None => {
                    state.params.v = v;
                    state.params.l = l;
                    true
                }
            };
        }
        false
    }
}

/// The rig chart's boundary crossings (Hopf dark red, saddle-node green), the belt's slowest speed
/// (dashed, as in Fig 5.9) and the seed's points of Fig 5.10 at this J_A+ (M measured, S simulated,
/// Q quasi-periodic).
fn rig_overlay(plot: &mut egui_plot::PlotUi<'_>, job: &ChartJob, r: &RigChart) {
    // the row crossings joined into lines: a thin tongue shows as its two edges, not a band of dots
    for c in &job.crossing_lines {
        let pts: PlotPoints = c.points.iter().map(|p| [p[0], p[1]]).collect();
        plot.line(match c.kind {
            BoundaryKind::Hopf => Line::new("Hopf boundary", pts)
                .color(Color32::from_rgb(150, 20, 20))
                .width(1.5),
            BoundaryKind::SaddleNode => Line::new("saddle-node boundary", pts)
                .color(Color32::from_rgb(20, 120, 40))
                .width(2.0)
                .style(egui_plot::LineStyle::dashed_dense()),
        });
    }
    if Rig::BELT_MIN_M_PER_S > r.v_m_per_s.0 {
        plot.vline(
            VLine::new("belt minimum 0.5 km/h", Rig::BELT_MIN_M_PER_S)
                .color(Color32::from_rgb(200, 40, 40))
                .style(egui_plot::LineStyle::dashed_loose()),
        );
    }
    for (name, v, l, extra, measured) in rig_points() {
        if (extra - r.extra_inertia_kgm2).abs() > 1e-9 {
            continue;
        }
        let colour = if measured {
            Color32::from_rgb(200, 20, 20)
        } else {
            Color32::from_rgb(20, 20, 160)
        };
        plot.points(
            Points::new(name.clone(), vec![[v, l]])
                .shape(MarkerShape::Cross)
                .radius(5.0)
                .color(colour),
        );
        // measured points labelled on the left, simulated ones on the right (M4, S4 nearly coincide)
        let (text, anchor) = if measured {
            (format!("{name}  "), egui::Align2::RIGHT_BOTTOM)
        } else {
            (format!("  {name}"), egui::Align2::LEFT_BOTTOM)
        };
        plot.text(
            Text::new(
                name.clone(),
                PlotPoint::new(v, l),
                egui::RichText::new(text)
                    .size(13.0)
                    .strong()
                    .color(colour)
                    .background_color(Color32::from_rgba_unmultiplied(255, 255, 255, 170)),
            )
            .anchor(anchor),
        );
    }
}

/// (name, v [m/s], l [m], J_A+ [kg m²]) of Table 5.5's points and of Q (sec. 5.3.4, Fig 5.18).
/// The rig's preset points: name, v [m/s], l [m], J_A+ [kg m²], and whether it was measured.
pub fn rig_points() -> Vec<(String, f64, f64, f64, bool)> {
    let ps = Presets::get();
    ps.rig_points
        .iter()
        .map(|t| {
            (
                t.name.clone(),
                t.tyre.speed_m_per_s,
                t.tyre.caster_m,
                ps.rig.extra_inertia_kgm2(&t.tyre),
                t.kind == PresetKind::Measured,
            )
        })
        .collect()
}

/// Hopf curves (dark red), saddle-node lines (green, dashed), double-Hopf points (black diamonds).
fn boundary_overlay(plot: &mut egui_plot::PlotUi<'_>, b: &Boundaries) {
    for c in &b.curves {
        let pts: PlotPoints = c.points.iter().map(|q| [q.v, q.l]).collect();
        let line = match c.kind {
            BoundaryKind::Hopf => Line::new("Hopf boundary", pts)
                .color(Color32::from_rgb(150, 20, 20))
                .width(1.5),
            BoundaryKind::SaddleNode => Line::new("saddle-node boundary", pts)
                .color(Color32::from_rgb(20, 120, 40))
                .width(2.0)
                .style(egui_plot::LineStyle::dashed_dense()),
        };
        plot.line(line);
    }
    if !b.double_hopf.is_empty() {
        let pts: Vec<[f64; 2]> = b.double_hopf.iter().map(|d| [d.v, d.l]).collect();
        plot.points(
            Points::new("double Hopf", pts)
                .shape(MarkerShape::Diamond)
                .radius(5.0)
                .color(Color32::BLACK),
        );
    }
}

/// A tick label with as many decimals as the tick spacing needs.
fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() {
        (-step.log10().floor()).clamp(0.0, 8.0) as usize
    } else {
        2
    };
    format!("{value:.decimals$}")
}

/// The frequency panel (upper panels of Fig 4.4): ω/ω_n of the Hopf boundaries against V; for the
/// rig chart f/f_n of its Hopf crossings against v (upper panels of Fig 5.10).
pub fn frequency_panel_ui(ui: &mut egui::Ui, job: &ChartJob, state: &ExplorerState, height: f32) {
    let (rig, base) = match job.key() {
        ChartKey::Rig(r) => (Some(*r), None),
        ChartKey::Dimensionless(base, _) => (None, Some(*base)),
    };
    let x_range = rig.map_or(state.window.v, |r| r.v_m_per_s);
    let response = crate::app::widgets::ticks::nice_ticks(Plot::new("frequency_panel"))
        .height(height)
        .x_axis_label(if rig.is_some() { "v [m/s]" } else { "V" })
        .y_axis_label(if rig.is_some() { "f/f_n" } else { "ω/ω_n" })
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .include_x(x_range.0)
        .include_x(x_range.1)
        .include_y(0.0)
        .show(ui, |plot| {
            if let (Some(b), Some(base)) = (&job.boundaries, base) {
                for c in b.curves.iter().filter(|c| c.kind == BoundaryKind::Hopf) {
                    let pts: PlotPoints = c
                        .points
                        .iter()
                        .map(|q| [q.v, frequency_ratio(&base, q)])
                        .collect();
                    plot.line(
                        Line::new("ω/ω_n", pts)
                            .color(Color32::from_rgb(150, 20, 20))
                            .width(1.2),
                    );
                }
            }
            if rig.is_some() {
                for c in job
                    .crossing_lines
                    .iter()
                    .filter(|c| c.kind == BoundaryKind::Hopf)
                {
                    let pts: PlotPoints = c.points.iter().map(|p| [p[0], p[2]]).collect();
                    plot.line(
                        Line::new("f/f_n", pts)
                            .color(Color32::from_rgb(150, 20, 20))
                            .width(1.2),
                    );
                }
            }
        });
    crate::app::widgets::handles::mark_plot(ui, "chart.freq", &response.transform);
}

/// L_cr(V) of (3.25) with V_ext and V_max of (3.27).
fn rigid_overlay(
    plot: &mut egui_plot::PlotUi<'_>,
    p: &crate::model::ModelParams,
    v_range: (f64, f64),
) {
    let n = 300;
    let pts: PlotPoints = (0..=n)
        .map(|k| {
            let v = v_range.0 + (v_range.1 - v_range.0) * k as f64 / n as f64;
            [
                v,
                Rigid {
                    v,
                    zeta: p.zeta,
                    kappa: p.kappa,
                    chi: p.chi,
                }
                .l_cr(),
            ]
        })
        .collect();
    plot.line(
        Line::new("L_cr(V) (3.25)", pts)
            .color(Color32::from_rgb(200, 30, 30))
            .width(2.0),
    );
    // only inside the window: a line outside would stretch the plot's bounds
    let inside = |v: f64| v.is_finite() && v > v_range.0 && v < v_range.1;
    if p.kappa > 0.0 {
        let ve = rigid::v_ext(p.zeta, p.kappa);
        if inside(ve) {
            plot.vline(
                VLine::new("V_ext (3.27)", ve)
                    .color(Color32::from_rgb(90, 90, 90))
                    .style(egui_plot::LineStyle::dashed_loose()),
            );
        }
        let vm = rigid::v_max(p.zeta, p.kappa);
        if p.zeta > 0.0 && inside(vm) {
            plot.vline(
                VLine::new("V_max (3.27)", vm)
                    .color(Color32::from_rgb(40, 40, 40))
                    .style(egui_plot::LineStyle::dotted_dense()),
            );
        }
    }
}
