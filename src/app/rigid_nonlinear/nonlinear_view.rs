//! The rigid wheel's nonlinear picture (seed sec. 3.3–3.4, the trolley of Table 3.1 with the
//! inferred k_l = 100 N/m): the (v, l) chart of Fig 3.8 at the b_l of the slider, the bifurcation
//! diagram A_ψ along a line through the operating point, and the (ψ, ψ̇, q) phase space with the
//! orbits there and a live trajectory (Fig 3.7b). Drawing only: the jobs advance in the update step.

use crate::app::export::request::on_export;
use crate::app::export::rigid_csv::{diagram_table, fold_chart_table};
use crate::app::rigid_nonlinear::diagram_job::DiagramJob;
use crate::app::rigid_nonlinear::fold_job::FoldJob;
use crate::app::rigid_nonlinear::phase_job::PhaseJob;
use crate::app::state::nonlinear_state::{DiagramParam, NonlinearSettings};
use crate::app::widgets::plot_key::{Glyph, KeyEntry, Mark, plot_key_ui};
use crate::orbit::branch::BranchEvent;
use crate::orbit::fold_chart::HopfMark;
use crate::render::{OrbitCamera, PhaseCurve, phase_view_ui};
use egui::Color32;
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoints, Points, Polygon, VLine};

const HOPF: Color32 = Color32::from_rgb(150, 20, 30);
const FOLD: Color32 = Color32::from_rgb(20, 130, 60);
/// The bistable region: opaque, so that the convex pieces it is filled with (egui fills convex
/// shapes only; one non-convex polygon came out as stripes) meet without seams.
const BISTABLE_FILL: Color32 = Color32::from_rgb(240, 205, 150);
const BISTABLE_EDGE: Color32 = Color32::from_rgb(200, 120, 0);
const STABLE: Color32 = Color32::from_rgb(20, 90, 200);
const UNSTABLE: Color32 = Color32::from_rgb(200, 40, 40);

/// The mode's own controls in the side panel; true when a setting changed.
pub fn nonlinear_controls_ui(ui: &mut egui::Ui, s: &mut NonlinearSettings) -> bool {
    let before = *s;
    ui.label(egui::RichText::new("Nonlinear picture (trolley, Table 3.1, k_l = 100 N/m)").strong());
    let (v0, v1) = NonlinearSettings::V_RANGE_M_PER_S;
    let (l0, l1) = NonlinearSettings::L_RANGE_M;
    let bl = ui
        .add(
            egui::Slider::new(&mut s.bl_ns_per_m, 0.0..=NonlinearSettings::BL_MAX_NS_PER_M)
                .text("b_l [N s/m]"),
        )
        .on_hover_text("lateral damping of the king pin (Fig 3.8: 0.5; Fig 3.9: 0, 0.269, 0.5)");
    crate::app::widgets::handles::mark_slider(ui, "slider.bl", &bl);
    let v = ui.add(egui::Slider::new(&mut s.v_m_per_s, v0..=v1).text("v [m/s]"));
    crate::app::widgets::handles::mark_slider(ui, "slider.nl_v", &v);
    let l = ui.add(
        egui::Slider::new(&mut s.l_m, l0..=l1)
            .text("l [m]")
            .max_decimals(4),
    );
    crate::app::widgets::handles::mark_slider(ui, "slider.nl_l", &l);
    let m = NonlinearSettings::PSI0_MAX_RAD;
    ui.add(egui::Slider::new(&mut s.psi0_rad, -m..=m).text("ψ0 [rad]"))
        .on_hover_text("initial caster angle of the live trajectory (dψ/dt(0) = q(0) = 0)");
    ui.horizontal(|ui| {
        ui.label("Diagram in");
        for p in DiagramParam::ALL {
            ui.radio_value(&mut s.diagram, p, p.name());
        }
    });
    *s != before
}

/// Splits the Hopf marks into curves: the k-th mark (by l) of neighbouring columns are joined.
fn hopf_segments(marks: &[HopfMark], l_span_m: f64) -> Vec<([f64; 2], [f64; 2], bool)> {
    let mut cols: Vec<(f64, Vec<&HopfMark>)> = Vec::new();
    for m in marks {
        match cols.iter_mut().find(|(v, _)| *v == m.v_m_per_s) {
            Some((_, c)) => c.push(m),
            None => cols.push((m.v_m_per_s, vec![m])),
        }
    }
    cols.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (_, c) in &mut cols {
        c.sort_by(|a, b| a.l_m.total_cmp(&b.l_m));
    }
    let mut out = Vec::new();
    for w in cols.windows(2) {
        for (a, b) in w[0].1.iter().zip(&w[1].1) {
            if (a.l_m - b.l_m).abs() < 0.3 * l_span_m {
                let sub = a.subcritical == Some(true) && b.subcritical == Some(true);
                out.push(([a.v_m_per_s, a.l_m], [b.v_m_per_s, b.l_m], sub));
            }
        }
    }
    out
}

/// A region stacked from columns ([`crate::orbit::bistable::stack_columns`]: its lower edge, then
/// its upper edge reversed) as a filled region with a clean outline: each pair of neighbouring
/// columns a convex quadrilateral filled (and stroked in its own colour, closing the seams), the
/// outline drawn once.
fn region(plot: &mut egui_plot::PlotUi<'_>, pts: &[[f64; 2]]) {
    let n = pts.len();
    if n < 3 {
        return;
    }
    let m = n / 2;
    if n.is_multiple_of(2) && m >= 2 {
        for k in 0..m - 1 {
            let quad = vec![pts[k], pts[k + 1], pts[n - 2 - k], pts[n - 1 - k]];
            plot.polygon(
                Polygon::new("", PlotPoints::from(quad))
                    .fill_color(BISTABLE_FILL)
                    .stroke(egui::Stroke::new(1.0, BISTABLE_FILL)),
            );
        }
    } else {
        plot.polygon(
            Polygon::new("", PlotPoints::from(pts.to_vec()))
                .fill_color(BISTABLE_FILL)
                .stroke(egui::Stroke::new(1.0, BISTABLE_FILL)),
        );
    }
    // the outline: the lower and the upper edge (the closing sides are where a column's chain
    // starts or ends, or where pieces meet at a fork: inside the region, left undrawn)
    if n.is_multiple_of(2) && m >= 2 {
        for edge in [pts[..m].to_vec(), pts[m..].to_vec()] {
            plot.line(Line::new("", edge).color(BISTABLE_EDGE).width(1.5));
        }
    }
}

/// The (v, l) chart of Fig 3.8; a click or drag moves the operating point (true then).
pub fn fold_chart_ui(
    ui: &mut egui::Ui,
    job: &FoldJob,
    s: &mut NonlinearSettings,
    size: egui::Vec2,
) -> bool {
    let key = [
        KeyEntry::new("bistable", BISTABLE_FILL, Glyph::Region),
        KeyEntry::new("Hopf, supercritical", HOPF, Glyph::Line),
        KeyEntry::new("subcritical", HOPF, Glyph::Dashed),
        KeyEntry::new("fold of cycles", FOLD, Glyph::Line),
        KeyEntry::new("Bautin point", Color32::BLACK, Glyph::Marker(Mark::Diamond)),
        KeyEntry::new(
            "operating point",
            Color32::from_rgb(20, 20, 20),
            Glyph::Marker(Mark::Circle),
        ),
    ];
    let mut moved_out = false;
    ui.allocate_ui_with_layout(size, egui::Layout::top_down(egui::Align::Min), |ui| {
        moved_out = fold_chart_plot_ui(ui, job, s, size, &key);
    });
    moved_out
}

/// [`fold_chart_ui`]'s key and plot, stacked.
fn fold_chart_plot_ui(
    ui: &mut egui::Ui,
    job: &FoldJob,
    s: &mut NonlinearSettings,
    size: egui::Vec2,
    key: &[KeyEntry],
) -> bool {
    let (v0, v1) = NonlinearSettings::V_RANGE_M_PER_S;
    let (l0, l1) = NonlinearSettings::L_RANGE_M;
    let chart = &job.chart;
    let mut moved = None;
    let point = [s.v_m_per_s, s.l_m];
    let diagram = s.diagram;
    let corner = ui.cursor().min;
    let key = plot_key_ui(ui, "chart.fold", key);
    let size = egui::vec2(size.x, (size.y - key.height).max(80.0));
    let response =
        crate::app::widgets::fixed_plot::fixed_plot("fold_chart", size, "v [m/s]", "l [m]")
            .include_x(0.0)
            .include_x(v1)
            .include_y(0.0)
            .include_y(l1)
            .show(ui, |plot| {
                for p in &chart.bistable {
                    region(plot, &p.0);
                }
                for (a, b, sub) in hopf_segments(&chart.hopf, l1 - l0) {
                    let (name, style) = if sub {
                        ("Hopf, subcritical", LineStyle::dashed_dense())
                    } else {
                        ("Hopf, supercritical", LineStyle::Solid)
                    };
                    plot.line(
                        Line::new(name, vec![a, b])
                            .color(HOPF)
                            .width(2.0)
                            .style(style),
                    );
                }
                for c in &chart.folds {
                    let pts: Vec<[f64; 2]> = c
                        .points
                        .iter()
                        .filter(|p| p.params.len() >= 2)
                        .map(|p| [p.params[0], p.params[1]])
                        .collect();
                    plot.line(Line::new("fold of cycles", pts).color(FOLD).width(2.0));
                    let bautin: Vec<[f64; 2]> = c
                        .bautin
                        .iter()
                        .filter(|p| p.params.len() >= 2)
                        .map(|p| [p.params[0], p.params[1]])
                        .collect();
                    if !bautin.is_empty() {
                        plot.points(
                            Points::new("Bautin point", bautin)
                                .shape(MarkerShape::Diamond)
                                .radius(5.0)
                                .color(Color32::BLACK),
                        );
                    }
                }
                // the diagram's line through the operating point
                let line = match diagram {
                    DiagramParam::Speed => Some(vec![[v0, point[1]], [v1, point[1]]]),
                    DiagramParam::Caster => Some(vec![[point[0], l0], [point[0], l1]]),
                    DiagramParam::Damping => None,
                };
                if let Some(l) = line {
                    plot.line(
                        Line::new("diagram line", l)
                            .color(Color32::GRAY)
                            .style(LineStyle::dotted_dense()),
                    );
                }
                plot.points(
                    Points::new("operating point", vec![point])
                        .shape(MarkerShape::Circle)
                        .radius(6.0)
                        .color(Color32::from_rgb(20, 20, 20)),
                );
                let r = plot.response();
                if r.clicked() || r.dragged() {
                    moved = plot.pointer_coordinate();
                }
            });
    crate::app::widgets::handles::mark_plot(ui, "chart.fold", &response.transform);
    let whole = egui::Rect::from_min_size(corner, egui::vec2(size.x, key.height + size.y));
    on_export(ui, key.export, "fold-chart", whole, || {
        fold_chart_table(chart)
    });
    if let Some(p) = moved {
        s.v_m_per_s = p.x.clamp(v0, v1);
        s.l_m = p.y.clamp(l0, l1);
        return true;
    }
    false
}

/// The bifurcation diagram A_ψ = max |ψ| against the chosen parameter: stable orbits solid,
/// unstable dashed, folds marked, the operating point's value as a vertical line.
pub fn diagram_ui(ui: &mut egui::Ui, job: &DiagramJob, s: &NonlinearSettings, size: egui::Vec2) {
    let key = [
        KeyEntry::new("stable orbits", STABLE, Glyph::Line),
        KeyEntry::new("unstable orbits", UNSTABLE, Glyph::Dashed),
        KeyEntry::new("fold", FOLD, Glyph::Marker(Mark::Square)),
        KeyEntry::new("operating point", Color32::GRAY, Glyph::Dotted),
    ];
    ui.allocate_ui_with_layout(size, egui::Layout::top_down(egui::Align::Min), |ui| {
        diagram_plot_ui(ui, job, s, size, &key);
    });
}

/// [`diagram_ui`]'s key and plot, stacked.
fn diagram_plot_ui(
    ui: &mut egui::Ui,
    job: &DiagramJob,
    s: &NonlinearSettings,
    size: egui::Vec2,
    key: &[KeyEntry],
) {
    let corner = ui.cursor().min;
    let key = plot_key_ui(ui, "diagram", key);
    let size = egui::vec2(size.x, (size.y - key.height).max(80.0));
    let i = s.diagram.index();
    let (lo, hi) = s.diagram.range();
    let response = crate::app::widgets::ticks::nice_ticks(Plot::new("bifurcation_diagram"))
        .width(size.x)
        .height(size.y)
        .x_axis_label(s.diagram.label())
        .y_axis_label("A_ψ [rad]")
        .include_x(lo)
        .include_x(hi)
        .include_y(0.0)
        .show(ui, |plot| {
            let mut folds = Vec::new();
            for b in job.branches() {
                let xy = |k: usize| {
                    let p = &b.points[k];
                    [
                        p.params.get(i).copied().unwrap_or(f64::NAN),
                        p.amplitude.first().copied().unwrap_or(f64::NAN),
                    ]
                };
                // runs of equal stability, sharing their end points
                let mut start = 0;
                for k in 1..=b.points.len() {
                    let end = k == b.points.len() || b.points[k].stable != b.points[start].stable;
                    if end {
                        let stop = k.min(b.points.len() - 1);
                        let pts: Vec<[f64; 2]> = (start..=stop).map(xy).collect();
                        let line = if b.points[start].stable {
                            Line::new("stable orbits", pts).color(STABLE).width(2.0)
                        } else {
                            Line::new("unstable orbits", pts)
                                .color(UNSTABLE)
                                .width(2.0)
                                .style(LineStyle::dashed_dense())
                        };
                        plot.line(line);
                        start = k;
                    }
                }
                for e in &b.events {
                    if let BranchEvent::Fold { after, value } = *e
                        && after < b.points.len()
                    {
                        folds.push([value, xy(after)[1]]);
                    }
                }
            }
            if !folds.is_empty() {
                plot.points(
                    Points::new("fold", folds)
                        .shape(MarkerShape::Square)
                        .radius(5.0)
                        .color(FOLD),
                );
            }
            plot.vline(
                VLine::new("operating point", s.diagram_value())
                    .color(Color32::GRAY)
                    .style(LineStyle::dotted_dense()),
            );
        });
    crate::app::widgets::handles::mark_plot(ui, "diagram", &response.transform);
    let whole = egui::Rect::from_min_size(corner, egui::vec2(size.x, key.height + size.y));
    on_export(ui, key.export, "diagram", whole, || {
        diagram_table(job.branches(), i)
    });
}

/// The phase-space view with the orbit list and the trajectory's state below it.
pub fn phase_ui(
    ui: &mut egui::Ui,
    job: &PhaseJob,
    diagram: &DiagramJob,
    cam: &mut OrbitCamera,
    gpu: bool,
    height: f32,
) {
    let mut curves: Vec<PhaseCurve> = job
        .orbits
        .iter()
        .map(|o| PhaseCurve {
            points: o.points.clone(),
            color: if o.stable {
                [0.25, 0.6, 1.0, 1.0]
            } else {
                [1.0, 0.3, 0.3, 1.0]
            },
            dashed: !o.stable,
        })
        .collect();
    curves.push(PhaseCurve {
        points: job.trail.clone(),
        color: [1.0, 0.85, 0.2, 0.9],
        dashed: false,
    });
    phase_view_ui(ui, &curves, cam, gpu, height)
        .on_hover_text("(ψ, dψ/dt, q) at the operating point: drag to turn");
    let orbits = if diagram.cycles_ready {
        if job.orbits.is_empty() {
            "no periodic orbit here".to_string()
        } else {
            job.orbits
                .iter()
                .map(|o| {
                    format!(
                        "{} {:.3} Hz, A_ψ {:.3} rad",
                        if o.stable { "stable" } else { "unstable" },
                        o.frequency_hz,
                        o.amplitude_psi_rad
                    )
                })
                .collect::<Vec<_>>()
                .join("; ")
        }
    } else {
        "orbits: computing…".to_string()
    };
    ui.label(format!(
        "{orbits}. Trajectory (yellow) t = {:.1} s, recent max |ψ| = {:.3} rad",
        job.t_s(),
        job.recent_amplitude_rad
    ));
    if let Some(st) = &job.status {
        ui.colored_label(Color32::from_rgb(220, 60, 40), st);
    }
}
