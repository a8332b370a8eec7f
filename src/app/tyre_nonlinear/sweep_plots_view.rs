//! The sweep panel's plots (seed sec. 5.3.5, Fig 5.23): (c) the amplitude A_ψ against the belt
//! speed, both sweep directions, the unstable points and the linearly unstable band; the
//! pure-rolling orbit branches with their stability; (d) the sliding power.

use crate::app::export::request::on_export;
use crate::app::export::sweep_csv::{branches_table, sweep_table};
use crate::app::tyre_nonlinear::sliding_branch_job::SlidingBranchJob;
use crate::app::tyre_nonlinear::sweep_pick::{PickBranch, SweepPick, pick_at};
use crate::app::tyre_nonlinear::tyre_branch_job::TyreBranchJob;
use crate::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use crate::app::widgets::plot_key::{Glyph, KeyEntry, Mark, plot_key_ui};
use crate::orbit::sliding_branch::SlidingBranchResult;
use crate::orbit::tyre::param;
use crate::orbit::{BranchEvent, BranchPoint};
use crate::sim::sweep::{Direction, SweepPoint};
use egui::Color32;
use egui_plot::{Line, LineStyle, MarkerShape, Points, Span};

pub const UP: Color32 = Color32::from_rgb(20, 90, 200);

pub const DOWN: Color32 = Color32::from_rgb(20, 140, 60);

pub const UNSTABLE: Color32 = Color32::from_rgb(200, 40, 40);

pub const LINEAR: Color32 = Color32::from_rgba_premultiplied(120, 30, 30, 40);

/// The linear band's colour as the key shows it (over the panel, not the plot's grid).
const LINEAR_KEY: Color32 = Color32::from_rgb(240, 200, 200);

pub const ORBIT: Color32 = Color32::from_rgb(130, 40, 170);

pub const SLIDING: Color32 = Color32::from_rgb(30, 30, 30);

/// Points of one sweep direction as (v, y).
pub fn series(
    points: &[SweepPoint],
    d: Direction,
    y: impl Fn(&SweepPoint) -> f64,
) -> Vec<[f64; 2]> {
    points
        .iter()
        .filter(|p| p.direction == d && y(p).is_finite())
        .map(|p| [p.v_m_per_s, y(p)])
        .collect()
}

/// The linearly unstable interval(s), shaded across the plot.
pub fn linear_spans(plot: &mut egui_plot::PlotUi<'_>, job: &TyreSweepJob) {
    for &(a, b) in &job.unstable_intervals {
        // named in the plot's key above it, not inside the band (where the label ran over curves)
        plot.span(
            Span::new("", a..=b)
                .fill(LINEAR)
                .border_color(Color32::from_rgb(150, 20, 30))
                .border_style(LineStyle::dashed_loose()),
        );
    }
}

/// The ring around the picked point (out of the legend).
pub fn picked_ring(plot: &mut egui_plot::PlotUi<'_>, p: &SweepPick) {
    plot.points(
        Points::new("", vec![[p.v_m_per_s, p.amplitude_psi_rad]])
            .shape(MarkerShape::Circle)
            .filled(false)
            .radius(8.0)
            .color(Color32::from_rgb(20, 20, 20)),
    );
}

/// The branch's points as runs of equal stability, each run with the next run's first point so
/// that the drawn curve has no gaps.
pub fn stability_runs(points: &[BranchPoint]) -> Vec<(bool, Vec<[f64; 2]>)> {
    runs_of(
        points
            .iter()
            .map(|p| (p.stable, [p.params[param::V], p.amplitude[0]])),
    )
}

/// Points (stable, (x, y)) in order as runs of equal stability, each run with the next run's
/// first point; non-finite points left out.
pub fn runs_of(points: impl IntoIterator<Item = (bool, [f64; 2])>) -> Vec<(bool, Vec<[f64; 2]>)> {
    let mut runs: Vec<(bool, Vec<[f64; 2]>)> = Vec::new();
    for (stable, xy) in points {
        if !(xy[0].is_finite() && xy[1].is_finite()) {
            continue;
        }
        match runs.last_mut() {
            Some((st, pts)) if *st == stable => pts.push(xy),
            Some((_, pts)) => {
                pts.push(xy);
                runs.push((stable, vec![xy]));
            }
            None => runs.push((stable, vec![xy])),
        }
    }
    runs
}

/// The pure-rolling orbit branches: solid stable, dashed unstable, folds as diamonds; the mesh
/// they were computed at in their legend entries.
pub fn orbit_branches(plot: &mut egui_plot::PlotUi<'_>, b: &TyreBranchJob) {
    let mut folds = Vec::new();
    let mesh = b.mesh().unwrap_or(0);
    let stable_name = format!("stable orbits (pure rolling, mesh {mesh})");
    let unstable_name = format!("unstable orbits (pure rolling, mesh {mesh})");
    for br in b.branches() {
        for (stable, pts) in stability_runs(&br.points) {
            let (name, style) = if stable {
                (stable_name.as_str(), LineStyle::Solid)
            } else {
                (unstable_name.as_str(), LineStyle::dashed_dense())
            };
            plot.line(Line::new(name, pts).color(ORBIT).width(2.0).style(style));
        }
        for e in &br.events {
            if let BranchEvent::Fold { after, .. } = e
                && let Some(p) = br.points.get(*after)
            {
                folds.push([p.params[param::V], p.amplitude[0]]);
            }
        }
    }
    if !folds.is_empty() {
        plot.points(
            Points::new("fold", folds)
                .shape(MarkerShape::Diamond)
                .filled(true)
                .radius(5.0)
                .color(ORBIT),
        );
    }
}

/// The sliding orbits' branch (computed by shooting): solid stable, dashed unstable, the fold a
/// diamond.
pub fn sliding_branch(plot: &mut egui_plot::PlotUi<'_>, r: &SlidingBranchResult) {
    let runs = runs_of(
        r.points
            .iter()
            .map(|p| (p.stable, [p.v_m_per_s, p.amplitude_psi_rad])),
    );
    for (stable, pts) in runs {
        let (name, style) = if stable {
            ("stable orbits (sliding, computed)", LineStyle::Solid)
        } else {
            (
                "unstable orbits (sliding, computed)",
                LineStyle::dashed_dense(),
            )
        };
        plot.line(Line::new(name, pts).color(SLIDING).width(2.0).style(style));
    }
    let folds: Vec<[f64; 2]> = r
        .folds
        .iter()
        .map(|f| [f.v_m_per_s, f.amplitude_psi_rad])
        .collect();
    if !folds.is_empty() {
        plot.points(
            Points::new("fold (sliding)", folds)
                .shape(MarkerShape::Diamond)
                .filled(true)
                .radius(5.0)
                .color(SLIDING),
        );
    }
}

/// The amplitude diagram's key: what it draws.
fn amplitude_key(job: &TyreSweepJob, branches: bool, sliding: bool) -> Vec<KeyEntry> {
    let mut k = Vec::new();
    if !job.unstable_intervals.is_empty() {
        k.push(KeyEntry::new(
            "linearly unstable",
            LINEAR_KEY,
            Glyph::Region,
        ));
    }
    k.push(KeyEntry::new("up sweep", UP, Glyph::Marker(Mark::Up)));
    k.push(KeyEntry::new("down sweep", DOWN, Glyph::Marker(Mark::Down)));
    k.push(KeyEntry::new("basin edge", UNSTABLE, Glyph::Dashed));
    if sliding {
        k.push(KeyEntry::new(
            "stable (sliding, shot)",
            SLIDING,
            Glyph::Line,
        ));
        k.push(KeyEntry::new(
            "unstable (sliding, shot)",
            SLIDING,
            Glyph::Dashed,
        ));
        k.push(KeyEntry::new("fold", SLIDING, Glyph::Marker(Mark::Diamond)));
    }
    if branches {
        k.extend(orbit_key());
    }
    k
}

/// The pure-rolling branches' key entries.
fn orbit_key() -> Vec<KeyEntry> {
    vec![
        KeyEntry::new("stable orbits (pure rolling)", ORBIT, Glyph::Line),
        KeyEntry::new("unstable", ORBIT, Glyph::Dashed),
        KeyEntry::new("fold", ORBIT, Glyph::Marker(Mark::Diamond)),
    ]
}

/// Fig 5.23c: A_ψ against v (with the orbit branches where they are the same model: pure
/// rolling); a click picks the nearest point.
#[allow(clippy::too_many_arguments)]
pub fn amplitude_plot_ui(
    ui: &mut egui::Ui,
    job: &TyreSweepJob,
    branches: Option<&TyreBranchJob>,
    sliding: Option<&SlidingBranchJob>,
    pick: Option<&SweepPick>,
    range: (f64, f64),
    size: egui::Vec2,
) -> Option<SweepPick> {
    let r = &job.result;
    let mut clicked = None;
    let mut span = (range.1 - range.0, 0.02);
    let key = amplitude_key(job, branches.is_some(), sliding.is_some());
    let corner = ui.cursor().min;
    let key = plot_key_ui(ui, "sweep.diagram", &key);
    let size = egui::vec2(size.x, (size.y - key.height).max(60.0));
    let response = crate::app::widgets::fixed_plot::fixed_plot(
        "sweep_amplitude",
        size,
        "v [m/s]",
        "A_ψ [rad]",
    )
    .include_x(range.0)
    .include_x(range.1)
    .include_y(0.0)
    .include_y(0.005)
    .include_y(if sliding.is_some() { 0.022 } else { 0.0 })
    .show(ui, |plot| {
        linear_spans(plot, job);
        if let Some(b) = branches {
            orbit_branches(plot, b);
        }
        if let Some(b) = sliding {
            sliding_branch(plot, &b.result);
        }
        let amp = |p: &SweepPoint| p.amplitude_psi_rad;
        for (d, name, colour, shape) in [
            (Direction::Up, "up sweep", UP, MarkerShape::Up),
            (Direction::Down, "down sweep", DOWN, MarkerShape::Down),
        ] {
            plot.points(
                Points::new(name, series(&r.points, d, amp))
                    .shape(shape)
                    .filled(true)
                    .radius(4.5)
                    .color(colour),
            );
        }
        let unstable: Vec<[f64; 2]> = r
            .unstable
            .iter()
            .filter(|e| e.amplitude_psi_rad.is_finite())
            .map(|e| [e.v_m_per_s, e.amplitude_psi_rad])
            .collect();
        plot.line(
            Line::new("unstable branch (basin edge)", unstable.clone())
                .color(UNSTABLE)
                .width(2.0)
                .style(LineStyle::dashed_dense()),
        );
        plot.points(
            Points::new("unstable branch (basin edge)", unstable)
                .shape(MarkerShape::Circle)
                .radius(3.0)
                .color(UNSTABLE),
        );
        // an orbit's pick only where the orbits are drawn (it would stretch a sliding sweep's axis)
        let shown = pick.filter(|p| {
            branches.is_some()
                || !matches!(
                    p.branch,
                    crate::app::tyre_nonlinear::sweep_pick::PickBranch::Orbit { .. }
                )
        });
        if let Some(p) = shown {
            picked_ring(plot, p);
        }
        let b = plot.plot_bounds();
        span = (b.width(), b.height());
        let resp = plot.response();
        if resp.clicked() {
            clicked = plot.pointer_coordinate();
        }
    });
    crate::app::widgets::handles::mark_plot(ui, "sweep.diagram", &response.transform);
    let whole = egui::Rect::from_min_size(corner, egui::vec2(size.x, key.height + size.y));
    on_export(ui, key.export, "sweep", whole, || {
        sweep_table(
            r,
            branches.map(|b| (b.branches(), b.mesh().unwrap_or(0))),
            sliding.map(|s| &s.result),
        )
    });
    let c = clicked?;
    let (bs, mesh) = branches.map_or((&[][..], 0), |b| (b.branches(), b.mesh().unwrap_or(0)));
    pick_at(r, bs, mesh, c.x, c.y, span)
}

/// The pure-rolling orbit branches alone (beside a sliding sweep), over the linearly unstable
/// interval; a click picks the nearest orbit.
pub fn branch_plot_ui(
    ui: &mut egui::Ui,
    branches: &TyreBranchJob,
    pick: Option<&SweepPick>,
    range: (f64, f64),
    size: egui::Vec2,
) -> Option<SweepPick> {
    let mut clicked = None;
    let mut span = (range.1 - range.0, 0.5);
    let top = branches
        .branches()
        .iter()
        .flat_map(|b| &b.points)
        .map(|p| p.amplitude[0])
        .filter(|a| a.is_finite())
        .fold(0.05, f64::max);
    let corner = ui.cursor().min;
    let key = plot_key_ui(ui, "sweep.branches", &orbit_key());
    let size = egui::vec2(size.x, (size.y - key.height).max(60.0));
    let response =
        crate::app::widgets::fixed_plot::fixed_plot("sweep_branches", size, "v [m/s]", "A_ψ [rad]")
            .include_x(range.0)
            .include_x(range.1)
            .include_y(0.0)
            .include_y(1.1 * top)
            .show(ui, |plot| {
                orbit_branches(plot, branches);
                if let Some(p) = pick.filter(|p| matches!(p.branch, PickBranch::Orbit { .. })) {
                    picked_ring(plot, p);
                }
                let b = plot.plot_bounds();
                span = (b.width(), b.height());
                if plot.response().clicked() {
                    clicked = plot.pointer_coordinate();
                }
            });
    crate::app::widgets::handles::mark_plot(ui, "sweep.branches", &response.transform);
    let whole = egui::Rect::from_min_size(corner, egui::vec2(size.x, key.height + size.y));
    on_export(ui, key.export, "branches", whole, || {
        branches_table(branches.branches(), branches.mesh().unwrap_or(0))
    });
    let c = clicked?;
    pick_at(
        &crate::sim::sweep::SweepResult::default(),
        branches.branches(),
        branches.mesh().unwrap_or(0),
        c.x,
        c.y,
        span,
    )
}

/// Fig 5.23d: the mean sliding power against v.
pub fn power_plot_ui(ui: &mut egui::Ui, job: &TyreSweepJob, range: (f64, f64), size: egui::Vec2) {
    let r = &job.result;
    let response =
        crate::app::widgets::fixed_plot::fixed_plot("sweep_power", size, "v [m/s]", "P [W]")
            .include_x(range.0)
            .include_x(range.1)
            .include_y(0.0)
            .show(ui, |plot| {
                linear_spans(plot, job);
                let power = |p: &SweepPoint| p.mean_sliding_power_w;
                for (d, name, colour, shape) in [
                    (Direction::Up, "up sweep", UP, MarkerShape::Up),
                    (Direction::Down, "down sweep", DOWN, MarkerShape::Down),
                ] {
                    let mut pts = series(&r.points, d, power);
                    pts.sort_by(|a, b| a[0].total_cmp(&b[0]));
                    plot.line(Line::new(name, pts.clone()).color(colour).width(1.0));
                    plot.points(
                        Points::new(name, pts)
                            .shape(shape)
                            .filled(true)
                            .radius(4.0)
                            .color(colour),
                    );
                }
            });
    crate::app::widgets::handles::mark_plot(ui, "sweep.power", &response.transform);
}
