//! The live simulation panel: controls, the deforming tyre (wgpu), ψ(t), the contact line q*(x)
//! with its tails and sliding points, the phase portrait (ψ, ψ̇) and the spectrum of a_t = l_p ψ̈.

use crate::app::sim::plots_view::sim_plots_ui;
use crate::app::sim::sim_job::SimJob;
use crate::app::sim::tyre_panel_view::{fixed_rect_ui, tyre_hero_ui};
use crate::app::sim::waterfall_view::WaterfallView;
use crate::app::state::explorer_state::ExplorerState;
use crate::app::widgets::layout::Hero;
use crate::sim::Status;

/// What the user did in the controls row.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SimActions {
    /// Reset pressed.
    pub reset: bool,
    /// Settings that restart the run changed.
    pub restart: bool,
    /// Export the samples as CSV.
    pub export_csv: bool,
    /// Where the tyre view was asked to go.
    pub hero: Option<Hero>,
}

/// Play/pause, step, reset, kick, speed, sliding; returns what needs the app's attention.
pub fn sim_controls_ui(
    ui: &mut egui::Ui,
    job: &mut SimJob,
    state: &mut ExplorerState,
) -> SimActions {
    let mut act = SimActions::default();
    let s = &mut state.sim;
    ui.horizontal_wrapped(|ui| {
        let label = if job.playing { "Pause" } else { "Play" };
        let play = ui
            .button(label)
            .on_hover_text("Run the simulation of (4.20) with the contact line (4.5) (space bar)");
        crate::app::widgets::handles::mark(ui, "button.play", play.rect);
        if play.clicked() {
            job.playing = !job.playing;
        }
        if ui.button("Step").on_hover_text("Advance 10 ms of simulated time").clicked() {
            job.advance(0.01, web_time::Duration::from_millis(50));
        }
        if ui.button("Reset").on_hover_text("q = 0, ψ = 0, dψ/dt = kick (sec. 4.8)").clicked() {
            act.reset = true;
        }
        let diverged = matches!(job.status, crate::sim::Status::Diverged { .. });
        if ui
            .add_enabled(!diverged, egui::Button::new("Kick"))
            .on_hover_text("Add the kick to dψ/dt (an impulse on the caster)")
            .on_disabled_hover_text("The run diverged and stays stopped: Reset first")
            .clicked()
        {
            // refused only for a diverged run (the button is disabled then) or a kick beyond
            // ±100 rad/s (the field allows ±20): the status line shows the run's state
            let _ = job.kick(s.kick_rad_per_s);
        }
        ui.add(
            egui::DragValue::new(&mut s.kick_rad_per_s)
                .range(-20.0..=20.0)
                .speed(0.05)
                .suffix(" rad/s"),
        )
        .on_hover_text("dψ/dt at t = 0 and the kick size (the seed: −2 rad/s in ch. 4, −0.1 in ch. 5)");
        ui.label("speed");
        ui.add(
            egui::Slider::new(&mut s.speed, 0.05..=20.0)
                .logarithmic(true)
                .suffix("×"),
        )
        .on_hover_text("Simulated seconds per wall second");
        let before = s.physics_key();
        ui.checkbox(&mut s.sliding, "sliding")
            .on_hover_text("Partial sliding with Coulomb friction (4.90)–(4.95)");
        let menu = ui.menu_button("Options", |ui| {
        egui::ComboBox::from_id_salt("mesh")
            .selected_text(format!("mesh {}", s.mesh))
            .show_ui(ui, |ui| {
                for m in [50usize, 100, 200, 400] {
                    ui.selectable_value(&mut s.mesh, m, format!("{m} intervals"));
                }
            })
            .response
            .on_hover_text("Mesh intervals on the contact patch (the seed: 100)");
        if s.sliding {
            ui.add(
                egui::DragValue::new(&mut s.normal_load_n)
                    .range(1.0..=10000.0)
                    .prefix("F_z ")
                    .suffix(" N"),
            );
            ui.add(
                egui::DragValue::new(&mut s.mu_static)
                    .range(0.05..=3.0)
                    .speed(0.01)
                    .prefix("µs "),
            );
            ui.add(
                egui::DragValue::new(&mut s.mu_dynamic)
                    .range(0.05..=3.0)
                    .speed(0.01)
                    .prefix("µd "),
            );
            s.mu_dynamic = s.mu_dynamic.min(s.mu_static);
            ui.checkbox(&mut s.coupled, "coupled")
                .on_hover_text("Integrate the sliding zone (4.94) in time instead of the seed's instant relaxation");
        }
        if ui
            .button("Export CSV")
            .on_hover_text("t, ψ, dψ/dt, ψ'', a_t, max |q|, sliding power and share of the samples shown")
            .clicked()
        {
            act.export_csv = true;
        }
        ui.checkbox(&mut s.force_plot, "force p(x)")
            .on_hover_text("Show the lateral force density (4.92) and ±p_cr (4.90) instead of q*(x)");
        ui.checkbox(&mut s.waterfall, "waterfall")
            .on_hover_text("Short-time spectra of a_t in the last plot instead of one spectrum");
        });
        crate::app::widgets::handles::mark(ui, "button.options", menu.response.rect);
        if s.physics_key() != before {
            act.restart = true;
        }
    });
    act
}

/// One line of status: time, ψ, the achieved speed, the sliding share, or why it stopped.
pub fn sim_status_ui(ui: &mut egui::Ui, job: &SimJob) {
    if let Some(e) = &job.error {
        ui.label(e);
        return;
    }
    if let Some(r) = job.rigid() {
        ui.label(format!(
            "Rigid wheel, cubic form (3.23) at this chart's V, L, ζ, κ, χ; seconds and metres of the \
             Table 3.1 trolley (ω_n = {:.1} rad/s, l_c = {} mm).   t = {:.2} s   ψ = {:+.4} rad   \
             dψ/dt = {:+.3} rad/s   q = {:+.2} mm",
            r.omega_n_rad_per_s,
            1e3 * r.length_m,
            r.t_s(),
            r.psi_rad(),
            r.psi_dot_rad_per_s(),
            1e3 * r.q_m()
        ));
        status_line_ui(ui, &job.status);
        return;
    }
    let Some(sim) = job.sim() else { return };
    let mut text = format!(
        "t = {:.2} s   ψ = {:+.4} rad   dψ/dt = {:+.3} rad/s   a_t = {:+.2} m/s²",
        sim.t(),
        sim.psi_rad(),
        sim.psi_dot_rad_per_s(),
        crate::sim::trace::ARM_LP_M * sim.psi_ddot_rad_per_s2()
    );
    if job.playing {
        text.push_str(&format!("   {:.1}× real time", job.achieved_speed));
    }
    if sim.config().friction.is_some() {
        text.push_str(&format!(
            "   sliding {:.0} %, {:.2} W",
            100.0 * sim.sliding_fraction(),
            sim.sliding_power_w()
        ));
    }
    ui.label(text);
    status_line_ui(ui, &job.status);
}

/// Why a run stopped, or that it came to rest.
fn status_line_ui(ui: &mut egui::Ui, status: &Status) {
    match status {
        Status::Diverged { reason, t } => {
            ui.colored_label(
                egui::Color32::from_rgb(220, 60, 40),
                format!("Stopped at t = {t:.3} s: {reason}"),
            );
        }
        Status::Settled { t } => {
            ui.label(format!("At rest since t = {t:.2} s (a stationary state)"));
        }
        Status::Running => {}
    }
}

/// The whole panel: controls, status, then (unless the tyre is shown elsewhere) the tyre view,
/// and the plots in what height is left: one row of four where each gets ≥ 170 points, else two
/// rows of two.
pub fn simulation_panel_ui(
    ui: &mut egui::Ui,
    job: &mut SimJob,
    state: &mut ExplorerState,
    waterfall: &mut WaterfallView,
    gpu: bool,
    hero: Hero,
) -> SimActions {
    let full_w = ui.available_width();
    let mut act = sim_controls_ui(ui, job, state);
    sim_status_ui(ui, job);
    let h = (ui.available_height() - 6.0).max(60.0);
    // fixed rects side by side, each clipped to itself: a wide row of controls in one cannot push
    // the other past the window's edge
    let area = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(full_w, h));
    let gap = ui.spacing().item_spacing.x;
    let view_w = if hero == Hero::Off {
        (full_w * 0.34).max(160.0)
    } else {
        0.0
    };
    let plots = egui::Rect::from_min_max(
        egui::pos2(
            area.min.x + view_w + if view_w > 0.0 { gap } else { 0.0 },
            area.min.y,
        ),
        area.max,
    );
    if hero == Hero::Off {
        let r = egui::Rect::from_min_size(area.min, egui::vec2(view_w, h));
        act.hero = fixed_rect_ui(ui, r, |ui| {
            tyre_hero_ui(ui, job, state, gpu, hero, r.size())
        });
    }
    // four in a row only where each keeps room for two numbers on its time axis (≥ 80 points
    // apart, issue 23): on a laptop two rows of two
    let columns = if plots.width() / 4.0 >= 220.0 { 4 } else { 2 };
    let wf = state.sim.waterfall.then_some(waterfall);
    let force = state.sim.force_plot;
    fixed_rect_ui(ui, plots, |ui| {
        sim_plots_ui(ui, job, wf, force, plots.size(), columns);
    });
    ui.allocate_rect(area, egui::Sense::hover());
    act
}
