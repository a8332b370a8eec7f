//! The live simulation panel: controls, the deforming tyre (wgpu), ψ(t), the contact line q*(x)
//! with its tails and sliding points, the phase portrait (ψ, ψ̇) and the spectrum of a_t = l_p ψ̈.

use super::sim_job::SimJob;
use super::state::ExplorerState;
use super::waterfall_view::WaterfallView;
use crate::render::{TyreScene, tyre_view_ui};
use crate::sim::Status;
use crate::sim::spectrum::Spectrum;
use egui_plot::{Line, Plot, PlotPoint, PlotPoints, Points, Text};

/// Most points drawn per plotted line.
const MAX_DRAWN: usize = 1000;

/// What the user did in the controls row.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SimActions {
    /// Reset pressed.
    pub reset: bool,
    /// Settings that restart the run changed.
    pub restart: bool,
    /// Export the samples as CSV.
    pub export_csv: bool,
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
        super::handles::mark(ui, "button.play", play.rect);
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
        egui::ComboBox::from_id_salt("mesh")
            .selected_text(format!("mesh {}", s.mesh))
            .show_ui(ui, |ui| {
                for m in [50usize, 100, 200, 400] {
                    ui.selectable_value(&mut s.mesh, m, format!("{m} intervals"));
                }
            })
            .response
            .on_hover_text("Mesh intervals on the contact patch (the seed: 100)");
        ui.checkbox(&mut s.sliding, "sliding")
            .on_hover_text("Partial sliding with Coulomb friction (4.90)–(4.95)");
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
        ui.label("exaggeration");
        ui.add(egui::Slider::new(&mut s.exaggeration, 1.0..=20.0).logarithmic(true));
        ui.label("3-D tilt");
        ui.add(egui::Slider::new(&mut s.tilt_deg, 0.0..=70.0).suffix("°"))
            .on_hover_text("0°: from above; tilted: the wheel stands up as a disc");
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

/// The tyre seen from above with the current contact line and the track.
pub fn tyre_scene(job: &SimJob, state: &ExplorerState) -> TyreScene {
    let a = state.sim.half_contact_m;
    let mut scene = TyreScene {
        caster_m: state.params.l * a,
        relaxation_m: state.params.effective_sigma() * a,
        exaggeration: state.sim.exaggeration,
        tilt_rad: state.sim.tilt_deg.clamp(0.0, 80.0).to_radians(),
        ..TyreScene::default()
    };
    if let Some(r) = job.rigid() {
        scene.caster_m = state.params.l * r.length_m;
        scene.half_contact_m = 0.002;
        scene.relaxation_m = 0.0;
        scene.wheel_radius_m = 0.04;
        scene.psi_rad = r.psi_rad();
        scene.pin_offset_m = r.q_m();
    }
    if let Some(sim) = job.sim() {
        let line = sim.line();
        scene.psi_rad = sim.psi_rad();
        scene.contact_line_m = line
            .x
            .iter()
            .zip(sim.deformation_m())
            .map(|(x, q)| [*x, *q])
            .collect();
        scene.sliding = (0..line.x.len()).map(|i| sim.sliding(i)).collect();
        scene.track_m = job.track_m(scene.exaggeration);
    }
    scene
}

/// The four plots beside the tyre view.
pub fn sim_plots_ui(
    ui: &mut egui::Ui,
    job: &SimJob,
    waterfall: Option<&mut WaterfallView>,
    force: bool,
    height: f32,
) {
    let tr = &job.trace;
    let w = ((ui.available_width() - 24.0) / 4.0).max(120.0);
    ui.horizontal_top(|ui| {
        // at most MAX_DRAWN points per line: the samples are 200 Hz, a line needs far fewer
        let k = tr.len().div_ceil(MAX_DRAWN).max(1);
        let psi: PlotPoints = tr
            .t_s
            .iter()
            .zip(&tr.psi_rad)
            .step_by(k)
            .map(|(t, p)| [*t, *p])
            .collect();
        Plot::new("psi_t")
            .width(w)
            .height(height)
            .x_axis_label("t [s]")
            .y_axis_label("ψ [rad]")
            .show(ui, |p| p.line(Line::new("ψ(t)", psi)));
        contact_plot_ui(ui, job, force, w, height);
        let phase: PlotPoints = tr
            .psi_rad
            .iter()
            .zip(&tr.psi_dot_rad_per_s)
            .step_by(k)
            .map(|(a, b)| [*a, *b])
            .collect();
        Plot::new("phase")
            .width(w)
            .height(height)
            .x_axis_label("ψ [rad]")
            .y_axis_label("dψ/dt [rad/s]")
            .show(ui, |p| p.line(Line::new("(ψ, dψ/dt)", phase)));
        if let Some(w_view) = waterfall {
            w_view.ui(ui, job, w, height);
            return;
        }
        let spec = job.spectrum();
        let pts: PlotPoints = spec
            .freq_hz
            .iter()
            .zip(&spec.amplitude)
            .take_while(|(f, _)| **f <= 20.0)
            .map(|(f, a)| [*f, *a])
            .collect();
        Plot::new("spectrum")
            .width(w)
            .height(height)
            .x_axis_label("f [Hz]")
            .y_axis_label("|a_t| [m/s²]")
            .show(ui, |p| p.line(Line::new("spectrum of a_t", pts)));
    });
}

/// The contact line q*(x) with its tails and sliding points, or (`force`) the lateral force density
/// p(x) = k(q − σ²q″) + b dq/dt of (4.92) on the patch with the static limit ±p_cr(x) of (4.90).
fn contact_plot_ui(ui: &mut egui::Ui, job: &SimJob, force: bool, w: f32, height: f32) {
    Plot::new("contact_line")
        .width(w)
        .height(height)
        .x_axis_label("x [mm]")
        .y_axis_label(if force { "p [N/m]" } else { "q* [mm]" })
        .show(ui, |p| {
            let Some(sim) = job.sim() else {
                if job.rigid().is_some() {
                    p.text(Text::new(
                        "note",
                        PlotPoint::new(0.0, 0.0),
                        "rigid wheel: a single contact point",
                    ));
                }
                return;
            };
            let line = sim.line();
            let orange = egui::Color32::from_rgb(255, 90, 30);
            if force {
                // the edge nodes carry a kink's concentrated force: left out of the curve
                let f = sim.force_density_n_per_m();
                let inner = 1..line.n;
                let pts: PlotPoints = inner.clone().map(|i| [line.x[i] * 1e3, f[i]]).collect();
                p.line(Line::new("p(x) (4.92)", pts));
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
            p.line(Line::new("q*(x)", pts));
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
        });
}

/// The spectrum shown: a_t over the last 10 s of samples.
pub fn spectrum_of(job: &SimJob) -> Spectrum {
    let tr = &job.trace;
    if tr.len() < 16 {
        return Spectrum::default();
    }
    let from = tr.len().saturating_sub(2000);
    let at: Vec<f64> = tr.tangential_acceleration_m_per_s2()[from..].to_vec();
    Spectrum::of(&at, tr.t_s[1] - tr.t_s[0])
}

/// The whole panel: controls, status, then the tyre view and the plots in what height is left.
pub fn simulation_panel_ui(
    ui: &mut egui::Ui,
    job: &mut SimJob,
    state: &mut ExplorerState,
    waterfall: &mut WaterfallView,
    gpu: bool,
) -> SimActions {
    let act = sim_controls_ui(ui, job, state);
    sim_status_ui(ui, job);
    let h = (ui.available_height() - 6.0).max(60.0);
    ui.horizontal_top(|ui| {
        let view_w = (ui.available_width() * 0.28).max(160.0);
        ui.allocate_ui(egui::vec2(view_w, h), |ui| {
            if gpu {
                let view = tyre_view_ui(ui, &tyre_scene(job, state), h);
                super::handles::mark(ui, "view.tyre", view.rect);
            } else {
                ui.label("The tyre view needs the wgpu renderer.");
            }
        });
        let wf = state.sim.waterfall.then_some(waterfall);
        sim_plots_ui(ui, job, wf, state.sim.force_plot, h);
    });
    act
}
