//! The tyre's speed-sweep panel (seed sec. 5.3.5, Fig 5.23): (c) the amplitude A_ψ against the belt
//! speed v — the up sweep's and the down sweep's settled points, the unstable branch from the
//! basin-edge bisection dashed, the linearly unstable interval shaded — and (d) the mean sliding
//! power against v; progress, Cancel and Restart; a click on a point of (c) picks it, and the two
//! start buttons run the live simulation there from just inside or just outside the unstable
//! cycle. Drawing only: the job advances in the update step.

use crate::app::state::tyre_sweep_state::TyreBranchSettings;
use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::app::tyre_nonlinear::sweep_pick::{PickBranch, SweepPick, pick_at};
use crate::app::tyre_nonlinear::tyre_branch_job::TyreBranchJob;
use crate::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use crate::orbit::tyre::param;
use crate::orbit::{BranchEvent, BranchPoint};
use crate::sim::sweep::{Direction, SweepPoint};
use egui::Color32;
use egui_plot::{Legend, Line, LineStyle, MarkerShape, Points, Span};

const UP: Color32 = Color32::from_rgb(20, 90, 200);
const DOWN: Color32 = Color32::from_rgb(20, 140, 60);
const UNSTABLE: Color32 = Color32::from_rgb(200, 40, 40);
const LINEAR: Color32 = Color32::from_rgba_premultiplied(120, 30, 30, 40);
const ORBIT: Color32 = Color32::from_rgb(130, 40, 170);

/// What the user asked of the panel.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepAction {
    /// Stop the sweep where it is.
    Cancel,
    /// Start the sweep again.
    Restart,
    /// A point of the diagram was clicked.
    Picked(SweepPick),
    /// Run the live simulation from the picked point's start 0 (inside) or 1 (outside).
    Start(usize),
    /// Stop the orbit branches where they are.
    StopBranches,
}

/// The sweep's settings in the side panel, and the orbit branches'; true when one changed.
pub fn tyre_sweep_controls_ui(
    ui: &mut egui::Ui,
    s: &mut TyreSweepSettings,
    b: &mut TyreBranchSettings,
) -> bool {
    let before = (*s, *b);
    ui.label(egui::RichText::new("Speed sweep (Fig 5.23, the rig of Table 5.4)").strong());
    let (l0, l1) = TyreSweepSettings::L_RANGE_M;
    let l = ui.add(
        egui::Slider::new(&mut s.caster_m, l0..=l1)
            .text("l [m]")
            .max_decimals(3),
    );
    crate::app::widgets::handles::mark_slider(ui, "slider.sweep_l", &l);
    ui.add(
        egui::Slider::new(
            &mut s.extra_inertia_kgm2,
            0.0..=crate::app::state::explorer_state::RigChart::MAX_EXTRA_INERTIA_KGM2,
        )
        .text("J_A+ [kg m²]"),
    )
    .on_hover_text("the rig's added yaw inertia of (5.1) (Fig 5.23: 3.17 kg m²)");
    let (v0, v1) = TyreSweepSettings::V_RANGE_M_PER_S;
    ui.horizontal(|ui| {
        ui.label("v from");
        ui.add(
            egui::DragValue::new(&mut s.from_m_per_s)
                .range(v0..=v1)
                .speed(0.01)
                .suffix(" m/s"),
        );
        ui.label("to");
        ui.add(
            egui::DragValue::new(&mut s.to_m_per_s)
                .range(v0..=v1)
                .speed(0.01)
                .suffix(" m/s"),
        );
    });
    ui.add(egui::Slider::new(&mut s.speeds, 2..=TyreSweepSettings::MAX_SPEEDS).text("speeds n"));
    ui.checkbox(&mut s.sliding, "sliding (F_z = 180 N, µs = 1.5, µd = 1.0)")
        .on_hover_text("partial sliding with the rig's friction (sec. 5.3.2), split integration");
    ui.checkbox(&mut s.unstable_branch, "unstable branch (bisection)")
        .on_hover_text(
            "at each linearly stable speed, bisect the kick between a start that decays and one \
             that reaches the stable cycle: the edge of straight rolling's basin",
        );
    ui.horizontal_wrapped(|ui| {
        let r = ui
            .checkbox(&mut b.on, "orbit branches (pure rolling), mesh")
            .on_hover_text(
                "the periodic orbits of the rig's contact line without sliding, continued in v \
                 from each Hopf point: solid where stable, dashed where unstable, folds marked \
                 (at l = 0.3 m: mesh 20 about 7 s, mesh 40 about 30 s natively, several times \
                 that in the browser)",
            );
        crate::app::widgets::handles::mark(ui, "toggle.branches", r.rect);
        for m in TyreBranchSettings::MESHES {
            ui.selectable_value(&mut b.mesh, m, m.to_string());
        }
    });
    (*s, *b) != before
}

/// The sweep panel: heading, progress, the two diagrams and the pick; the user's action, if any.
pub fn tyre_sweep_panel_ui(
    ui: &mut egui::Ui,
    job: &TyreSweepJob,
    branches: &TyreBranchJob,
    pick: Option<&SweepPick>,
) -> Option<SweepAction> {
    let mut action = None;
    let s = job.settings().copied().unwrap_or_default();
    ui.heading(format!(
        "Speed sweep — l = {:.3} m, J_A+ = {:.2} kg m², {}",
        s.caster_m,
        s.extra_inertia_kgm2,
        if s.sliding { "sliding" } else { "pure rolling" }
    ));
    ui.horizontal_wrapped(|ui| {
        let (done, all) = job.progress();
        let f = done as f32 / all.max(1) as f32;
        let text = if job.cancelled {
            format!("cancelled at {done}/{all}")
        } else if job.pending() {
            format!("sweep {done}/{all}")
        } else {
            format!("done {done}/{all}")
        };
        let bar = ui.add(egui::ProgressBar::new(f).desired_width(160.0).text(text));
        crate::app::widgets::handles::mark(ui, "sweep.progress", bar.rect);
        if job.pending() {
            let b = ui
                .button("Cancel")
                .on_hover_text("stop the sweep; what it found stays");
            crate::app::widgets::handles::mark(ui, "sweep.cancel", b.rect);
            if b.clicked() {
                action = Some(SweepAction::Cancel);
            }
        } else {
            let b = ui.button("Restart").on_hover_text("run the sweep again");
            crate::app::widgets::handles::mark(ui, "sweep.restart", b.rect);
            if b.clicked() {
                action = Some(SweepAction::Restart);
            }
        }
        ui.label(format!(
            "{:.1} s of work{}",
            job.busy_s,
            job.finished_after_s
                .map_or(String::new(), |t| format!(", finished after {t:.0} s"))
        ));
    });
    if let Some(e) = &job.error {
        ui.colored_label(Color32::from_rgb(220, 60, 40), e);
    }
    if branches_status_ui(ui, branches) {
        action = Some(SweepAction::StopBranches);
    }
    let w = ui.available_width();
    // room below the plots for the pick's line and its two start buttons
    let h_all = ui.available_height() - 120.0;
    let range = (s.from_m_per_s, s.to_m_per_s);
    let drawn = branches.mesh().is_some();
    if s.sliding {
        // the sliding sweep's cycles are small (≲ 0.02 rad): the pure-rolling orbits (up to
        // ≈ 0.6 rad) get a diagram of their own below the sweep's two
        let h = (h_all * if drawn { 0.36 } else { 0.58 }).max(100.0);
        let hp = (h_all * if drawn { 0.2 } else { 0.42 }).max(70.0);
        if let Some(p) = amplitude_plot_ui(ui, job, None, pick, range, egui::vec2(w, h)) {
            action = Some(SweepAction::Picked(p));
        }
        ui.label(egui::RichText::new("Mean sliding power P against v (Fig 5.23d)").small());
        power_plot_ui(ui, job, range, egui::vec2(w, hp));
        if drawn {
            ui.label(
                egui::RichText::new(
                    "Pure-rolling orbits (purple): solid stable, dashed unstable, diamonds at the folds",
                )
                .small(),
            );
            let hb = (h_all - h - hp - 36.0).max(100.0);
            if let Some(p) = branch_plot_ui(ui, branches, pick, range, egui::vec2(w, hb)) {
                action = Some(SweepAction::Picked(p));
            }
        }
    } else {
        // pure rolling: the sweep's settled cycles lie on the stable orbits, drawn together; no
        // sliding power
        let h = h_all.max(160.0);
        if let Some(p) = amplitude_plot_ui(ui, job, Some(branches), pick, range, egui::vec2(w, h)) {
            action = Some(SweepAction::Picked(p));
        }
    }
    match pick {
        Some(p) => {
            ui.label(format!(
                "Picked: v = {:.3} m/s, A_ψ = {:.4} rad ({}{}). Run the simulation from",
                p.v_m_per_s,
                p.amplitude_psi_rad,
                p.branch.label(),
                match &p.starts[0].1 {
                    crate::app::tyre_nonlinear::sweep_pick::SimStart::Orbit { mesh, .. } => {
                        format!(", its whole state, pure rolling, mesh {mesh}")
                    }
                    crate::app::tyre_nonlinear::sweep_pick::SimStart::Kick(_) => String::new(),
                }
            ));
            ui.horizontal_wrapped(|ui| {
                for (k, (label, _)) in p.starts.iter().enumerate() {
                    let b = ui.button(label);
                    crate::app::widgets::handles::mark(ui, &format!("sweep.start{k}"), b.rect);
                    if b.clicked() {
                        action = Some(SweepAction::Start(k));
                    }
                }
            });
        }
        None => {
            ui.label(
                "Click a point of the diagram to run the simulation there, from just inside or \
                 just outside the unstable cycle.",
            );
        }
    }
    action
}

/// Points of one sweep direction as (v, y).
fn series(points: &[SweepPoint], d: Direction, y: impl Fn(&SweepPoint) -> f64) -> Vec<[f64; 2]> {
    points
        .iter()
        .filter(|p| p.direction == d && y(p).is_finite())
        .map(|p| [p.v_m_per_s, y(p)])
        .collect()
}

/// The linearly unstable interval(s), shaded across the plot.
fn linear_spans(plot: &mut egui_plot::PlotUi<'_>, job: &TyreSweepJob) {
    for (k, &(a, b)) in job.unstable_intervals.iter().enumerate() {
        // one legend entry for all of them (a span's name is its legend entry)
        let name = if k == 0 { "linearly unstable" } else { "" };
        plot.span(
            Span::new(name, a..=b)
                .fill(LINEAR)
                .border_color(Color32::from_rgb(150, 20, 30))
                .border_style(LineStyle::dashed_loose()),
        );
    }
}

/// The orbit branches' progress line: points, folds, the time, the mesh, and Stop while they
/// run; true when Stop was clicked.
fn branches_status_ui(ui: &mut egui::Ui, b: &TyreBranchJob) -> bool {
    let Some(mesh) = b.mesh() else {
        return false;
    };
    if let Some(e) = &b.error {
        ui.colored_label(Color32::from_rgb(220, 60, 40), e);
        return false;
    }
    let folds = b
        .branches()
        .iter()
        .flat_map(|br| &br.events)
        .filter(|e| matches!(e, BranchEvent::Fold { .. }))
        .count();
    let hopf: Vec<String> = b.hopf_speeds().iter().map(|v| format!("{v:.4}")).collect();
    let state = if b.pending() {
        format!("computing, {:.1} s of work", b.busy_s)
    } else if b.stopped {
        format!("stopped after {:.1} s of work", b.busy_s)
    } else {
        b.finished_after_s.map_or(String::new(), |t| {
            format!("done in {:.1} s of work ({t:.0} s)", b.busy_s)
        })
    };
    let mut stop = false;
    ui.horizontal_wrapped(|ui| {
        let r = ui.label(format!(
            "Orbit branches (pure rolling, mesh {mesh}): {} points, {folds} folds, Hopf at v = {} m/s; {state}",
            b.points(),
            if hopf.is_empty() { "–".to_string() } else { hopf.join(", ") },
        ));
        crate::app::widgets::handles::mark(ui, "branches.status", r.rect);
        if b.pending() {
            let s = ui
                .small_button("Stop")
                .on_hover_text("stop following the branches; what they found stays");
            crate::app::widgets::handles::mark(ui, "branches.stop", s.rect);
            stop = s.clicked();
        }
    });
    stop
}

/// The ring around the picked point (out of the legend).
fn picked_ring(plot: &mut egui_plot::PlotUi<'_>, p: &SweepPick) {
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
fn stability_runs(points: &[BranchPoint]) -> Vec<(bool, Vec<[f64; 2]>)> {
    let mut runs: Vec<(bool, Vec<[f64; 2]>)> = Vec::new();
    for p in points {
        let xy = [p.params[param::V], p.amplitude[0]];
        if !(xy[0].is_finite() && xy[1].is_finite()) {
            continue;
        }
        match runs.last_mut() {
            Some((st, pts)) if *st == p.stable => pts.push(xy),
            Some((_, pts)) => {
                pts.push(xy);
                runs.push((p.stable, vec![xy]));
            }
            None => runs.push((p.stable, vec![xy])),
        }
    }
    runs
}

/// The pure-rolling orbit branches: solid stable, dashed unstable, folds as diamonds.
fn orbit_branches(plot: &mut egui_plot::PlotUi<'_>, b: &TyreBranchJob) {
    let mut folds = Vec::new();
    for br in b.branches() {
        for (stable, pts) in stability_runs(&br.points) {
            let (name, style) = if stable {
                ("stable orbits (pure rolling)", LineStyle::Solid)
            } else {
                ("unstable orbits (pure rolling)", LineStyle::dashed_dense())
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

/// Fig 5.23c: A_ψ against v (with the orbit branches where they are the same model: pure
/// rolling); a click picks the nearest point.
fn amplitude_plot_ui(
    ui: &mut egui::Ui,
    job: &TyreSweepJob,
    branches: Option<&TyreBranchJob>,
    pick: Option<&SweepPick>,
    range: (f64, f64),
    size: egui::Vec2,
) -> Option<SweepPick> {
    let r = &job.result;
    let mut clicked = None;
    let mut span = (range.1 - range.0, 0.02);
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
    .legend(Legend::default().position(egui_plot::Corner::LeftTop))
    .show(ui, |plot| {
        linear_spans(plot, job);
        if let Some(b) = branches {
            orbit_branches(plot, b);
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
    let c = clicked?;
    let (bs, mesh) = branches.map_or((&[][..], 0), |b| (b.branches(), b.mesh().unwrap_or(0)));
    pick_at(r, bs, mesh, c.x, c.y, span)
}

/// The pure-rolling orbit branches alone (beside a sliding sweep), over the linearly unstable
/// interval; a click picks the nearest orbit.
fn branch_plot_ui(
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
fn power_plot_ui(ui: &mut egui::Ui, job: &TyreSweepJob, range: (f64, f64), size: egui::Vec2) {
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
