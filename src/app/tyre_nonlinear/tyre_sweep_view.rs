//! The tyre's speed-sweep panel (seed sec. 5.3.5, Fig 5.23): (c) the amplitude A_ψ against the belt
//! speed v — the up sweep's and the down sweep's settled points, the unstable branch from the
//! basin-edge bisection dashed, the linearly unstable interval shaded — and (d) the mean sliding
//! power against v; progress, Cancel and Restart; a click on a point of (c) picks it, and the two
//! start buttons run the live simulation there from just inside or just outside the unstable
//! cycle. Drawing only: the job advances in the update step.

use crate::app::state::tyre_sweep_state::TyreBranchSettings;
use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::app::tasks::PoolJob;
use crate::app::tyre_nonlinear::sliding_branch_job::SlidingBranchJob;
use crate::app::tyre_nonlinear::sweep_pick::SweepPick;
use crate::app::tyre_nonlinear::sweep_plots_view::{
    amplitude_plot_ui, branch_plot_ui, power_plot_ui,
};
use crate::app::tyre_nonlinear::tyre_branch_job::TyreBranchJob;
use crate::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use crate::orbit::BranchEvent;
use egui::Color32;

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
                 (at l = 0.3 m natively on one thread: mesh 20 about 1 s, 40 about 3 s, 100 \
                 about 9 s; a few times that in the browser, in a worker where there is one)",
            );
        crate::app::widgets::handles::mark(ui, "toggle.branches", r.rect);
        for m in TyreBranchSettings::MESHES {
            ui.selectable_value(&mut b.mesh, m, m.to_string());
        }
    });
    (*s, *b) != before
}

/// The least height of one of the sweep's plots with its key and tick numbers [points].
const MIN_PLOT_H: f32 = 170.0;

/// The sweep panel: heading, progress, the two diagrams and the pick; the user's action, if any.
pub fn tyre_sweep_panel_ui(
    ui: &mut egui::Ui,
    job: &TyreSweepJob,
    branches: &TyreBranchJob,
    sliding: &SlidingBranchJob,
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
            job.tasks.busy_s,
            job.tasks
                .finished_after_s
                .map_or(String::new(), |t| format!(", finished after {t:.0} s"))
        ));
    });
    if let Some(e) = &job.tasks.error {
        ui.colored_label(Color32::from_rgb(220, 60, 40), e);
    }
    if branches_status_ui(ui, branches) {
        action = Some(SweepAction::StopBranches);
    }
    sliding_status_ui(ui, sliding);
    let w = ui.available_width();
    // room below the plots for the pick's line and its two start buttons
    let h_all = ui.available_height() - 120.0;
    let range = (s.from_m_per_s, s.to_m_per_s);
    let drawn = branches.mesh().is_some();
    let plots = if drawn { 3.0 } else { 2.0 };
    if s.sliding && h_all < plots * MIN_PLOT_H {
        // too little height for the plots one above the other (each needs room for its key and
        // its tick numbers): one at a time, chosen by tabs
        let id = egui::Id::unique("shimmy_sweep_plot_tab");
        let mut tab: usize = ui.data(|d| d.get_temp(id)).unwrap_or(0);
        let names = ["A_ψ (Fig 5.23c)", "P (Fig 5.23d)", "pure-rolling orbits"];
        ui.horizontal(|ui| {
            for (k, name) in names.iter().enumerate().take(plots as usize) {
                let r = ui.selectable_label(tab == k, *name);
                crate::app::widgets::handles::mark(ui, &format!("sweep.tab{k}"), r.rect);
                if r.clicked() {
                    tab = k;
                }
            }
        });
        tab = tab.min(plots as usize - 1);
        ui.data_mut(|d| d.insert_temp(id, tab));
        let size = egui::vec2(w, (h_all - 28.0).max(MIN_PLOT_H));
        let computed = sliding.active().then_some(sliding);
        let picked = match tab {
            0 => amplitude_plot_ui(ui, job, None, computed, pick, range, size),
            1 => {
                power_plot_ui(ui, job, range, size);
                None
            }
            _ => branch_plot_ui(ui, branches, pick, range, size),
        };
        if let Some(p) = picked {
            action = Some(SweepAction::Picked(p));
        }
    } else if s.sliding {
        // the sliding sweep's cycles are small (≲ 0.02 rad): the pure-rolling orbits (up to
        // ≈ 0.6 rad) get a diagram of their own below the sweep's two
        let h = (h_all * if drawn { 0.36 } else { 0.58 }).max(100.0);
        let hp = (h_all * if drawn { 0.2 } else { 0.42 }).max(70.0);
        let computed = sliding.active().then_some(sliding);
        if let Some(p) = amplitude_plot_ui(ui, job, None, computed, pick, range, egui::vec2(w, h)) {
            action = Some(SweepAction::Picked(p));
        }
        ui.label(egui::RichText::new("Mean sliding power P against v (Fig 5.23d)").small());
        power_plot_ui(ui, job, range, egui::vec2(w, hp));
        if drawn {
            ui.label(egui::RichText::new("Pure-rolling orbits A_ψ against v").small());
            let hb = (h_all - h - hp - 36.0).max(100.0);
            if let Some(p) = branch_plot_ui(ui, branches, pick, range, egui::vec2(w, hb)) {
                action = Some(SweepAction::Picked(p));
            }
        }
    } else {
        // pure rolling: the sweep's settled cycles lie on the stable orbits, drawn together; no
        // sliding power
        let h = h_all.max(160.0);
        if let Some(p) =
            amplitude_plot_ui(ui, job, Some(branches), None, pick, range, egui::vec2(w, h))
        {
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

/// The sliding branch's line: points, folds, ends, the time.
fn sliding_status_ui(ui: &mut egui::Ui, b: &SlidingBranchJob) {
    if !b.active() {
        return;
    }
    if let Some(e) = &b.tasks.error {
        ui.colored_label(Color32::from_rgb(220, 60, 40), e);
        return;
    }
    let r = &b.result;
    let folds: Vec<String> = r
        .folds
        .iter()
        .map(|f| format!("{:.3}", f.v_m_per_s))
        .collect();
    let state = if b.pending() {
        format!("computing, {:.1} s of work", b.tasks.busy_s)
    } else {
        b.tasks.finished_after_s.map_or(String::new(), |t| {
            format!("done in {:.1} s of work ({t:.0} s)", b.tasks.busy_s)
        })
    };
    let l = ui.label(format!(
        "Sliding orbits (shot through the simulation, mesh {}): {} points, fold at v = {} m/s; {state}",
        crate::app::state::tyre_sweep_state::TyreSweepSettings::MESH,
        r.points.len(),
        if folds.is_empty() { "–".to_string() } else { folds.join(", ") },
    ));
    crate::app::widgets::handles::mark(ui, "sliding.status", l.rect);
}

/// The orbit branches' progress line: points, folds, the time, the mesh, and Stop while they
/// run; true when Stop was clicked.
fn branches_status_ui(ui: &mut egui::Ui, b: &TyreBranchJob) -> bool {
    let Some(mesh) = b.mesh() else {
        return false;
    };
    if let Some(e) = &b.tasks.error {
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
        format!("computing, {:.1} s of work", b.tasks.busy_s)
    } else if b.stopped {
        format!("stopped after {:.1} s of work", b.tasks.busy_s)
    } else {
        b.tasks.finished_after_s.map_or(String::new(), |t| {
            format!("done in {:.1} s of work ({t:.0} s)", b.tasks.busy_s)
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
