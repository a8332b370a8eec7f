//! The live simulation panel: controls, the deforming tyre (wgpu), ψ(t), the contact line q*(x)
//! with its tails and sliding points, the phase portrait (ψ, ψ̇) and the spectrum of a_t = l_p ψ̈.

use crate::app::sim::sim_job::SimJob;
use crate::app::sim::waterfall_view::WaterfallView;
use crate::app::state::explorer_state::ExplorerState;
use crate::app::widgets::layout::Hero;
use crate::render::{TyreScene, tyre_view_ui};
use crate::sim::Status;
use egui_plot::{Line, Plot, PlotPoint, PlotPoints, Points, Text};

/// Most points drawn per plotted line.
const MAX_DRAWN: usize = 1000;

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

/// The largest |ψ| of the last 10 s of samples (the camera keeps the wheel in view over it).
pub fn recent_psi_span_rad(job: &SimJob) -> f64 {
    let psi = &job.trace.psi_rad;
    let from = psi.len().saturating_sub(2000);
    psi[from..]
        .iter()
        .filter(|p| p.is_finite())
        .fold(0.0f64, |m, p| m.max(p.abs()))
}

/// The tyre seen from above with the current contact line and the track.
pub fn tyre_scene(job: &SimJob, state: &ExplorerState) -> TyreScene {
    let a = state.sim.half_contact_m;
    let mut scene = TyreScene {
        caster_m: state.params.l * a,
        relaxation_m: state.params.effective_sigma() * a,
        exaggeration: state.sim.exaggeration,
        tilt_rad: state.sim.tilt_deg.clamp(0.0, 80.0).to_radians(),
        psi_span_rad: recent_psi_span_rad(job),
        line_scale: if state.projector { 1.6 } else { 1.0 },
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
                Plot::new("psi_t")
                    .width(w)
                    .height(height)
                    .x_axis_label("t [s]")
                    .y_axis_label("ψ [rad]")
                    .show(ui, |p| p.line(Line::new("ψ(t)", psi).width(lw)))
                    .response
                    .rect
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
                Plot::new("phase")
                    .width(w)
                    .height(height)
                    .x_axis_label("ψ [rad]")
                    .y_axis_label("dψ/dt [rad/s]")
                    .show(ui, |p| p.line(Line::new("(ψ, dψ/dt)", phase).width(lw)))
                    .response
                    .rect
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
                    Plot::new("spectrum")
                        .width(w)
                        .height(height)
                        .x_axis_label("f [Hz]")
                        .y_axis_label("|a_t| [m/s²]")
                        .show(ui, |p| p.line(Line::new("spectrum of a_t", pts).width(lw)))
                        .response
                        .rect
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
        .response
        .rect
}

/// The tyre view in `size` with its buttons above it (Enlarge / Full screen, or Back) and the
/// exaggeration factor written over it; returns where the user asked the view to go. Marked as
/// `view.tyre`, `button.hero` (enlarge or back) and `button.fullscreen`.
pub fn tyre_hero_ui(
    ui: &mut egui::Ui,
    job: &SimJob,
    state: &mut ExplorerState,
    gpu: bool,
    hero: Hero,
    size: egui::Vec2,
) -> Option<Hero> {
    let mut asked = None;
    ui.allocate_ui_with_layout(size, egui::Layout::top_down(egui::Align::Min), |ui| {
        ui.set_max_width(size.x);
        ui.horizontal_wrapped(|ui| {
            let (label, to, tip) = match hero {
                Hero::Off => (
                    "Enlarge",
                    Hero::Central,
                    "Show the tyre in the central area",
                ),
                _ => ("Back", Hero::Off, "The tyre back beside the plots"),
            };
            let b = ui.button(label).on_hover_text(tip);
            crate::app::widgets::handles::mark(ui, "button.hero", b.rect);
            if b.clicked() {
                asked = Some(to);
            }
            if hero != Hero::Full {
                let f = ui
                    .button("Full screen")
                    .on_hover_text("The tyre over the whole window (Back or Esc returns)");
                crate::app::widgets::handles::mark(ui, "button.fullscreen", f.rect);
                if f.clicked() {
                    asked = Some(Hero::Full);
                }
            }
            view_controls_ui(ui, &mut state.sim);
        });
        let h = ui.available_height().max(40.0);
        let view_size = egui::vec2(size.x, h);
        if gpu {
            let scene = tyre_scene(job, state);
            let view = tyre_view_ui(ui, &scene, view_size);
            crate::app::widgets::handles::mark_view(ui, "view.tyre", view.rect);
            exaggeration_label_ui(ui, view.rect, &scene, state.projector);
        } else {
            let (rect, _) = ui.allocate_exact_size(view_size, egui::Sense::hover());
            ui.painter()
                .rect_filled(rect, 4.0, egui::Color32::from_rgb(24, 28, 34));
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "The tyre view needs the wgpu renderer.",
                egui::FontId::proportional(13.0),
                egui::Color32::LIGHT_GRAY,
            );
            crate::app::widgets::handles::mark_view(ui, "view.tyre", rect);
        }
    });
    asked
}

/// Runs `add` in a child ui whose whole space is `rect`, clipped to it.
pub fn fixed_rect_ui<R>(
    ui: &mut egui::Ui,
    rect: egui::Rect,
    add: impl FnOnce(&mut egui::Ui) -> R,
) -> R {
    let builder = egui::UiBuilder::new()
        .max_rect(rect)
        .layout(egui::Layout::top_down(egui::Align::Min));
    ui.scope_builder(builder, |ui| {
        ui.set_clip_rect(rect.intersect(ui.clip_rect()));
        add(ui)
    })
    .inner
}

/// The drawing's settings beside the tyre view: the exaggeration of q and the camera's tilt. In a
/// wrapped row each label starts a new row together with its slider when the two do not fit in what
/// is left of the row (a slider does not wrap by itself: it would be cut at the row's end).
pub fn view_controls_ui(ui: &mut egui::Ui, s: &mut crate::app::state::explorer_state::SimSettings) {
    labelled_slider_break(ui);
    ui.label("q x");
    ui.add(
        egui::Slider::new(&mut s.exaggeration, 1.0..=20.0)
            .logarithmic(true)
            .max_decimals(1),
    )
    .on_hover_text("The contact line's deformation is drawn exaggerated by this factor");
    labelled_slider_break(ui);
    ui.label("tilt");
    ui.add(
        egui::Slider::new(&mut s.tilt_deg, 0.0..=70.0)
            .suffix("°")
            .max_decimals(0),
    )
    .on_hover_text("0°: from above; tilted: the wheel stands up as a disc");
}

/// Ends a wrapped row when a short label, a slider and its value box no longer fit in it.
fn labelled_slider_break(ui: &mut egui::Ui) {
    let spacing = ui.spacing();
    // the label (20-30 points), the rail, the value box (at least interact_size.x) and the gaps
    let needed =
        36.0 + spacing.slider_width + spacing.interact_size.x + 3.0 * spacing.item_spacing.x;
    if ui.available_size_before_wrap().x < needed {
        ui.end_row();
    }
}

/// Writes the exaggeration factor and the colours' meaning in the view's top-left corner, one per
/// line (so that the projector's larger text stays inside a narrow view).
fn exaggeration_label_ui(ui: &egui::Ui, rect: egui::Rect, scene: &TyreScene, projector: bool) {
    let size = if projector { 15.0 } else { 12.0 };
    let text = if scene.exaggeration > 1.0 + 1e-6 {
        format!(
            "deformation q x{:.1}\ntails: sigma = {:.0} mm\nred-orange: sliding",
            scene.exaggeration,
            1e3 * scene.relaxation_m
        )
    } else {
        format!(
            "deformation q true size\ntails: sigma = {:.0} mm\nred-orange: sliding",
            1e3 * scene.relaxation_m
        )
    };
    ui.painter().text(
        rect.left_top() + egui::vec2(6.0, 4.0),
        egui::Align2::LEFT_TOP,
        text,
        egui::FontId::proportional(size),
        egui::Color32::from_rgb(230, 232, 236),
    );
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
    let columns = if plots.width() / 4.0 >= 150.0 { 4 } else { 2 };
    let wf = state.sim.waterfall.then_some(waterfall);
    let force = state.sim.force_plot;
    fixed_rect_ui(ui, plots, |ui| {
        sim_plots_ui(ui, job, wf, force, plots.size(), columns);
    });
    ui.allocate_rect(area, egui::Sense::hover());
    act
}
