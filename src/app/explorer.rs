//! The explorer app shell: panels, the per-frame chart budget, persistence.

use super::chart_job::ChartJob;
use super::chart_view::{ChartView, frequency_panel_ui};
use super::layout::{Hero, LayoutKind, Tab, touch_style_ui};
use super::lesson_progress::{LessonKeys, LessonProgress};
use super::lessons::{Condition, Observation};
use super::lessons_view::{LessonAction, lessons_bar_ui, lessons_panel_ui};
use super::locus_job::{LocusJob, LocusKey};
use super::locus_view::locus_view_ui;
use super::nonlinear_mode::NonlinearMode;
use super::nonlinear_view::nonlinear_controls_ui;
use super::params_ui::params_ui;
use super::platform;
use super::point_view::{PointAnalysis, root_view_ui};
use super::presets_ui::presets_ui;
use super::sim_job::SimJob;
use super::sim_view::{
    SimActions, sim_controls_ui, sim_plots_ui, sim_status_ui, simulation_panel_ui, tyre_hero_ui,
};
use super::state::ExplorerState;
use super::tyre_nonlinear_mode::TyreNonlinearMode;
use super::tyre_sweep_view::tyre_sweep_controls_ui;
use super::url_state::from_fragment;
use crate::render::{PhaseRenderer, TyreRenderer};
use web_time::Duration;

/// Storage key of the persisted state, as JSON (eframe's `get_value` would need RON, and with it
/// the `ron` crate in the page: 0.26 MB of code; the browser's storage is localStorage).
const STATE_KEY: &str = "shimmy_explorer_state_json";

/// Main-thread time given to chart refinement per frame (at least; see [`chart_budget`]).
pub const CHART_BUDGET: Duration = Duration::from_millis(6);
/// The most a slow frame gives to chart refinement.
pub const CHART_BUDGET_MAX: Duration = Duration::from_millis(30);

/// The chart refinement's share of a frame that took `frame_s` (egui's stable frame time): a
/// quarter of it, between [`CHART_BUDGET`] and [`CHART_BUDGET_MAX`]. At 60 frames/s that is the
/// 6 ms floor; where drawing is slow (software GL, an old laptop) the work gets a fixed share of
/// the time instead of a fixed slice per frame, so a chart does not take 5× longer than drawing
/// it would allow, while the frame grows by at most a quarter.
pub fn chart_budget(frame_s: f64) -> Duration {
    let quarter = if frame_s.is_finite() && frame_s > 0.0 {
        Duration::from_secs_f64((0.25 * frame_s).min(1.0))
    } else {
        CHART_BUDGET
    };
    quarter.clamp(CHART_BUDGET, CHART_BUDGET_MAX)
}
/// Shortest time between two root computations of a moving operating point.
pub const POINT_INTERVAL: Duration = Duration::from_millis(150);
/// Main-thread time given to the live simulation per frame.
pub const SIM_BUDGET: Duration = Duration::from_millis(4);

/// The app.
pub struct ExplorerApp {
    /// What the user set (persisted).
    pub state: ExplorerState,
    /// Chart work for the current state.
    pub chart: ChartJob,
    chart_view: ChartView,
    /// Message for parameters that the model rejects.
    pub notice: Option<String>,
    /// What was wrong with the link the page was opened with.
    pub link_notice: Option<String>,
    /// Links applied while running (a fragment edited in the address bar; published for tests).
    pub links_applied: u64,
    /// Result of the last export.
    export_notice: Option<String>,
    /// Unstable roots at the operating point (recomputed only when it changes).
    point: PointAnalysis,
    /// The operating point changed and its roots are not recomputed yet; when they were last.
    point_stale: bool,
    point_at: Option<web_time::Instant>,
    /// The live simulation at the operating point.
    pub sim: SimJob,
    /// CPU time of the last frame, as eframe measures it [s].
    pub frame_cpu_s: f32,
    /// A PNG export waiting for its screenshot.
    shot: super::png_export::PendingShot,
    waterfall: super::waterfall_view::WaterfallView,
    gpu: bool,
    /// The rigid wheel's nonlinear mode's jobs, while it is on.
    pub nonlinear: Option<NonlinearMode>,
    /// The guided lessons and the learner's place in them.
    pub lessons: LessonProgress,
    /// The root locus at the operating point's caster length (Figs 5.15–5.17).
    pub locus: LocusJob,
    /// The arrangement of the last frame (chosen by the window's size).
    pub layout: LayoutKind,
    /// The tab shown in the tab layout.
    pub tab: Tab,
    /// Where the tyre view is.
    pub hero: Hero,
    /// The tyre's nonlinear picture (speed sweep, senses), while it is on.
    pub tyre_nl: Option<TyreNonlinearMode>,
    /// The simulation panel's height as a share of the window, once the user has dragged its
    /// top edge.
    pub sim_panel_frac: Option<f32>,
}

impl ExplorerApp {
    /// Restores the state from storage (or defaults) and installs the GPU resources.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx.set_fonts(super::fonts::definitions());
        let stored: ExplorerState = cc
            .storage
            .and_then(|s| s.get_string(STATE_KEY))
            .and_then(|json| serde_json::from_str(&json).ok())
            .unwrap_or_default();
        let gpu = if let Some(rs) = cc.wgpu_render_state.as_ref() {
            platform::publish_gpu_backend(&format!("{:?}", rs.adapter.get_info().backend));
            TyreRenderer::install(rs);
            PhaseRenderer::install(rs);
            true
        } else {
            false
        };
        let mut app = Self::with_state(stored, gpu);
        platform::watch_fragment(&cc.egui_ctx);
        // a link's fragment wins over the stored state; what it gets wrong is shown, not applied
        if let Some(f) = platform::initial_fragment() {
            let notices = app.take_link(&f);
            app.set_link_notice(&notices);
        }
        app
    }

    /// An app over a given state (also used by tests without a window).
    pub fn with_state(state: ExplorerState, gpu: bool) -> Self {
        let chart = ChartJob::new(state.chart_key());
        let state_for_locus = state.clone();
        let mut app = ExplorerApp {
            state,
            chart,
            chart_view: ChartView::default(),
            notice: None,
            link_notice: None,
            links_applied: 0,
            export_notice: None,
            point: PointAnalysis::default(),
            point_stale: false,
            point_at: None,
            sim: SimJob::default(),
            frame_cpu_s: 0.0,
            shot: Default::default(),
            waterfall: Default::default(),
            gpu,
            nonlinear: None,
            tyre_nl: None,
            sim_panel_frac: None,
            lessons: LessonProgress::builtin(),
            locus: LocusJob::new(LocusKey::of(&state_for_locus)),
            layout: LayoutKind::Wide,
            tab: Tab::default(),
            hero: Hero::Off,
        };
        app.on_params_changed();
        app.on_nonlinear_changed();
        app
    }

    /// Starts, restarts or cancels the nonlinear mode's jobs after its settings changed.
    pub fn on_nonlinear_changed(&mut self) {
        if !self.state.nonlinear_mode {
            self.nonlinear = None;
            return;
        }
        let s = self.state.nonlinear;
        match self.nonlinear.as_mut() {
            Some(m) => m.sync(&s),
            None => self.nonlinear = Some(NonlinearMode::new(&s)),
        }
    }

    /// Starts, restarts or ends the tyre's nonlinear picture after its settings or the model
    /// changed.
    pub fn on_tyre_nonlinear_changed(&mut self) {
        if !self.state.tyre_nonlinear() {
            self.tyre_nl = None;
            return;
        }
        match self.tyre_nl.as_mut() {
            Some(m) => m.sync(&self.state),
            None => self.tyre_nl = Some(TyreNonlinearMode::new(&self.state)),
        }
    }

    /// Does what the sweep panel asked; a pick puts the operating point there and plays the
    /// simulation from the chosen start.
    pub fn sweep_action(&mut self, action: super::tyre_sweep_view::SweepAction) {
        let Some(m) = self.tyre_nl.as_mut() else {
            return;
        };
        let Some(played) = m.act(&mut self.state, action) else {
            return;
        };
        self.on_params_changed();
        match played {
            super::sweep_pick::Played::Kick => self.sim.reset(&self.state),
            super::sweep_pick::Played::FromState(x) => self.sim.reset_from_state(&self.state, &x),
        }
        self.sim.playing = true;
    }

    /// The tyre's nonlinear switches and the sweep's settings (tyre models, linear explorer).
    fn tyre_nonlinear_side_ui(&mut self, ui: &mut egui::Ui) {
        if !self.state.params.kind.is_tyre() {
            return;
        }
        let mut changed = false;
        let sweep = ui
            .checkbox(
                &mut self.state.tyre_sweep_on,
                "Speed sweep with sliding (Fig 5.23c-d)",
            )
            .on_hover_text(
                "brute-force sweeps up and down in v on the rig, and the unstable branch by \
                 bisection: A_ψ and the mean sliding power against v",
            );
        super::handles::mark(ui, "toggle.sweep", sweep.rect);
        changed |= sweep.changed();
        if self.state.tyre_sweep_on {
            changed |= tyre_sweep_controls_ui(
                ui,
                &mut self.state.tyre_sweep,
                &mut self.state.tyre_branches,
            );
            if let Err(e) = self.state.tyre_sweep.check() {
                ui.colored_label(
                    egui::Color32::from_rgb(220, 60, 40),
                    format!("Sweep settings rejected: {e}"),
                );
            }
        }
        let senses = ui
            .checkbox(&mut self.state.senses_on, "Senses of the Hopf boundaries")
            .on_hover_text(
                "solid where supercritical, dashed where subcritical (from the first orbit of the \
                 contact line's branch at each point), bistable zones shaded",
            );
        super::handles::mark(ui, "toggle.senses", senses.rect);
        changed |= senses.changed();
        if self.state.senses_on {
            changed |= ui
                .checkbox(&mut self.state.zones_on, "and bistable zones (takes a while)")
                .on_hover_text(
                    "after the senses, each point's branch is followed (the subcritical ones first), \
                     one orbit per frame (1-18 s per branch natively at mesh 40, several times that \
                     in the browser); the zones where straight rolling is stable and a stable cycle \
                     exists are shaded",
                )
                .changed();
        }
        if changed {
            self.on_tyre_nonlinear_changed();
        }
        if let Some(m) = &self.tyre_nl {
            for n in m.notices().iter().take(6) {
                ui.colored_label(egui::Color32::from_rgb(220, 60, 40), n);
            }
        }
    }

    fn nonlinear_side_ui(&mut self, ui: &mut egui::Ui) {
        if nonlinear_controls_ui(ui, &mut self.state.nonlinear) {
            self.on_nonlinear_changed();
        }
        if let Err(e) = self.state.nonlinear.check() {
            ui.colored_label(
                egui::Color32::from_rgb(220, 60, 40),
                format!("Settings rejected: {e}"),
            );
        }
        if let Some(m) = &self.nonlinear {
            for n in m.notices().iter().take(6) {
                ui.colored_label(egui::Color32::from_rgb(220, 60, 40), n);
            }
        }
        ui.label(
            "Chart: Hopf boundary solid where supercritical, dashed where subcritical; green: folds \
             of cycles; orange: bistable (stable rolling and a stable cycle). Click to move the point.",
        );
    }

    /// Applies a link edited while the page runs, as at start-up: what it gets wrong is listed in
    /// the notice and not applied.
    pub fn apply_link(&mut self, fragment: &str) {
        let notices = self.take_link(fragment);
        self.set_link_notice(&notices);
        self.links_applied += 1;
    }

    fn set_link_notice(&mut self, notices: &[String]) {
        self.link_notice = (!notices.is_empty()).then(|| format!("Link: {}", notices.join("; ")));
    }

    /// Applies a link: its lesson keys open that lesson's step (its state), then the rest of the
    /// link's keys are applied on top (so a link the page wrote during a lesson reproduces both).
    /// Returns what was wrong with it.
    fn take_link(&mut self, fragment: &str) -> Vec<String> {
        let (keys, rest) = LessonKeys::split(fragment);
        let mut notices = Vec::new();
        if keys.any() {
            let (at, n) = self.lessons.resolve(&keys);
            notices.extend(n);
            if let Some((l, s)) = at {
                notices.extend(self.open_lesson_step(l, s));
            }
        }
        if !keys.any() || !rest.is_empty() {
            let (state, n) = from_fragment(&rest, &self.state);
            notices.extend(n);
            self.state = state;
            self.on_params_changed();
            self.on_nonlinear_changed();
        }
        notices
    }

    /// Opens a lesson's step (0-based): the state of its link (keeping the theme, projector mode
    /// and count labels), the simulation restarted and playing or paused as the step says. Returns
    /// what the step's link got wrong (the lessons' test asks for nothing).
    pub fn open_lesson_step(&mut self, lesson: usize, step: usize) -> Vec<String> {
        let Some(s) = self.lessons.step(lesson, step).cloned() else {
            return vec![format!(
                "there is no step {} of lesson {}",
                step + 1,
                lesson + 1
            )];
        };
        let (dark, projector, counts) = (
            self.state.dark,
            self.state.projector,
            self.state.show_counts,
        );
        let (state, notices) = from_fragment(&s.link, &self.state);
        self.state = ExplorerState {
            dark,
            projector,
            show_counts: counts,
            ..state
        };
        self.lessons.set(lesson, step);
        self.on_params_changed();
        self.on_nonlinear_changed();
        self.sim.reset(&self.state);
        self.sim.playing = s.play;
        notices
    }

    /// Does the open step's task for the learner ("Show me"): its `example` fragment, or the
    /// condition's own change (a parameter just past its threshold, the mode, model, sliding, play).
    pub fn show_lesson_example(&mut self) -> Vec<String> {
        let Some((_, step)) = self.lessons.current() else {
            return Vec::new();
        };
        let (example, done) = (step.example.clone(), step.done);
        let fragment = match (example, done) {
            (Some(e), _) => e,
            (None, Condition::Above(p, x)) => {
                format!("{}={}", p.name(), x + 0.02 * x.abs().max(0.5))
            }
            (None, Condition::Below(p, x)) => {
                format!("{}={}", p.name(), x - 0.02 * x.abs().max(0.5))
            }
            (None, Condition::Nonlinear(b)) => {
                format!("mode={}", if b { "nonlinear" } else { "linear" })
            }
            (None, Condition::Model(k)) => format!("model={}", k.name()),
            (None, Condition::Sliding(b)) => format!("sliding={}", u8::from(b)),
            (None, Condition::Playing(b)) => {
                self.sim.playing = b;
                return Vec::new();
            }
            (None, Condition::CountAtPoint(_)) => return Vec::new(),
        };
        let (state, notices) = from_fragment(&fragment, &self.state);
        self.state = state;
        self.on_params_changed();
        self.on_nonlinear_changed();
        notices
    }

    /// The unstable-root count at the operating point, when it is known for the current state.
    pub fn unstable_at_point(&self) -> Option<usize> {
        if self.point_stale {
            None
        } else {
            self.point.unstable
        }
    }

    /// Computes the operating point's roots now (the app does it at most every
    /// [`POINT_INTERVAL`]; tests without a window call this).
    pub fn analyse_point_now(&mut self) {
        self.point = PointAnalysis::of(&self.state.params);
        self.point_stale = false;
        self.point_at = Some(web_time::Instant::now());
    }

    /// What the lessons' conditions are judged on.
    pub fn lesson_observation(&self) -> Observation<'_> {
        Observation {
            state: &self.state,
            unstable: self.unstable_at_point(),
            playing: self.sim.playing,
        }
    }

    /// Judges the open step's task against the app as it is now.
    pub fn observe_lesson(&mut self) {
        let o = Observation {
            state: &self.state,
            unstable: self.unstable_at_point(),
            playing: self.sim.playing,
        };
        self.lessons.observe(&o);
    }

    fn lesson_action(&mut self, action: LessonAction) {
        let notices = match action {
            LessonAction::TogglePanel => {
                self.lessons.panel_open = !self.lessons.panel_open;
                Vec::new()
            }
            LessonAction::Open(l, s) => self.open_lesson_step(l, s),
            LessonAction::Close => {
                self.lessons.close();
                Vec::new()
            }
            LessonAction::Example => self.show_lesson_example(),
        };
        if !notices.is_empty() {
            self.set_link_notice(&notices);
        }
    }

    fn lessons_bar_ui(&mut self, ui: &mut egui::Ui) {
        let mut action = None;
        egui::Panel::top("lessons_bar").show(ui, |ui| {
            action = lessons_bar_ui(ui, &self.lessons);
        });
        if let Some(a) = action {
            self.lesson_action(a);
        }
    }

    fn lessons_panel_ui(&mut self, ui: &mut egui::Ui) {
        if !self.lessons.panel_open {
            return;
        }
        let mut action = None;
        egui::Panel::right("lessons")
            .resizable(true)
            .default_size(310.0)
            .min_size(220.0)
            .show(ui, |ui| {
                action = lessons_panel_ui(ui, &self.lessons);
            });
        if let Some(a) = action {
            self.lesson_action(a);
        }
    }

    /// Restarts the chart if its key changed and refreshes the operating-point summary.
    pub fn on_params_changed(&mut self) {
        if *self.chart.key() != self.state.chart_key() {
            self.chart = ChartJob::new(self.state.chart_key());
        }
        match self.state.params.check_ranges() {
            Err(e) => {
                self.notice = Some(format!("Parameters rejected: {e}"));
                self.point = PointAnalysis::default();
            }
            Ok(()) => {
                self.notice = None;
                self.point_stale = true;
            }
        }
        self.sim.sync(&self.state);
        self.on_tyre_nonlinear_changed();
        self.locus.sync(&self.state);
    }

    /// Moves the tyre view (the hero buttons): the browser's full screen follows [`Hero::Full`].
    pub fn set_hero(&mut self, ctx: &egui::Context, hero: Hero) {
        if (hero == Hero::Full) != (self.hero == Hero::Full) {
            platform::set_fullscreen(ctx, hero == Hero::Full);
        }
        self.hero = hero;
    }

    /// Recomputes the operating point's roots if it changed, at most every [`POINT_INTERVAL`] while
    /// it keeps moving (a drag would otherwise spend ≈ 10 ms of every frame on them).
    fn refresh_point(&mut self, ctx: &egui::Context) {
        if !self.point_stale {
            return;
        }
        let due = self.point_at.is_none_or(|t| t.elapsed() >= POINT_INTERVAL);
        if due {
            self.point = PointAnalysis::of(&self.state.params);
            self.point_stale = false;
            self.point_at = Some(web_time::Instant::now());
        } else {
            ctx.request_repaint_after(POINT_INTERVAL);
        }
    }

    /// The parameters, the operating point, presets and notices (the left panel, or a tab).
    fn parameters_ui(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            if self.state.nonlinear_mode {
                self.nonlinear_toggle_ui(ui);
                self.nonlinear_side_ui(ui);
                if let Some(n) = &self.link_notice {
                    ui.colored_label(egui::Color32::from_rgb(200, 120, 20), n);
                }
                return;
            }
            if params_ui(ui, &mut self.state) {
                self.on_params_changed();
            }
            ui.separator();
            ui.label(egui::RichText::new("Operating point").strong());
            ui.label(self.point.summary());
            root_view_ui(ui, &self.point, 170.0);
            ui.separator();
            if presets_ui(ui, &mut self.state) {
                self.on_params_changed();
            }
            if let Some(n) = &self.link_notice {
                ui.colored_label(egui::Color32::from_rgb(200, 120, 20), n);
            }
            if let Some(n) = &self.notice {
                ui.colored_label(egui::Color32::from_rgb(220, 60, 40), n);
            }
            // below the linear controls, so their places on screen stay where they were
            ui.separator();
            self.nonlinear_toggle_ui(ui);
            self.tyre_nonlinear_side_ui(ui);
        });
    }

    fn side_panel_ui(&mut self, ui: &mut egui::Ui, width: f32) {
        egui::Panel::left("parameters")
            .resizable(true)
            .default_size(width)
            .show(ui, |ui| self.parameters_ui(ui));
    }

    /// The switch between the linear explorer and the nonlinear picture.
    fn nonlinear_toggle_ui(&mut self, ui: &mut egui::Ui) {
        if ui
            .checkbox(
                &mut self.state.nonlinear_mode,
                "Nonlinear picture (rigid wheel, ch. 3)",
            )
            .on_hover_text(
                "the trolley's (v, l) chart with folds and the bistable region (Fig 3.8), \
                 bifurcation diagram, phase space",
            )
            .changed()
        {
            self.on_nonlinear_changed();
            self.on_tyre_nonlinear_changed();
        }
    }

    fn simulation_panel_ui(&mut self, ui: &mut egui::Ui, height: f32, window_h: f32) {
        let mut act = SimActions::default();
        // sized from the window every frame (egui's remembered size would keep the first frame's,
        // taken while the page's canvas was still its default 300 x 150); the strip along its top
        // edge resizes it, kept as a share of the window's height
        let mut dragged = 0.0;
        egui::Panel::bottom("simulation")
            .resizable(false)
            .exact_size(height)
            .show(ui, |ui| {
                dragged = resize_strip_ui(ui);
                act = simulation_panel_ui(
                    ui,
                    &mut self.sim,
                    &mut self.state,
                    &mut self.waterfall,
                    self.gpu,
                    self.hero,
                );
            });
        if dragged != 0.0 && window_h > 0.0 {
            self.sim_panel_frac = Some(((height - dragged) / window_h).clamp(0.15, 0.75));
        }
        self.sim_actions(ui.ctx(), act);
    }

    /// Applies what the simulation's controls asked for.
    fn sim_actions(&mut self, ctx: &egui::Context, act: SimActions) {
        if act.reset {
            self.sim.reset(&self.state);
        } else if act.restart {
            self.sim.sync(&self.state);
        }
        if act.export_csv {
            let name = format!("shimmy-simulation-{}.csv", self.state.params.kind.name());
            self.export_notice =
                Some(platform::save_text(&name, &self.sim.trace.to_csv()).unwrap_or_else(|e| e));
        }
        if let Some(h) = act.hero {
            self.set_hero(ctx, h);
        }
    }

    /// The tyre view filling `ui` (the central area, the whole window or the Tyre tab), with the
    /// simulation's controls above it when `controls`.
    fn tyre_area_ui(&mut self, ui: &mut egui::Ui, controls: bool) {
        let mut act = SimActions::default();
        let full_w = ui.available_width();
        if controls {
            act = sim_controls_ui(ui, &mut self.sim, &mut self.state);
            sim_status_ui(ui, &self.sim);
        }
        // the panel's own width: a wide control row must not widen the view beyond the window
        let size = egui::vec2(full_w, ui.available_height());
        act.hero =
            tyre_hero_ui(ui, &self.sim, &mut self.state, self.gpu, self.hero, size).or(act.hero);
        self.sim_actions(ui.ctx(), act);
    }

    fn nonlinear_panel_ui(&mut self, ui: &mut egui::Ui) {
        let gpu = self.gpu;
        let mut moved = false;
        if let Some(m) = self.nonlinear.as_mut() {
            let s = &mut self.state.nonlinear;
            egui::CentralPanel::default().show(ui, |ui| {
                super::handles::mark(ui, "panel.central", ui.max_rect());
                moved = m.panel_ui(ui, s, gpu);
            });
        }
        if moved {
            self.on_nonlinear_changed();
        }
    }

    /// The chart's heading row: title, exports, the refinement's progress.
    fn chart_header_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.heading(match self.state.rig_chart() {
                Some(r) => format!(
                    "Stability chart — the rig of Table 5.4 in (v, l), J_A+ = {:.2} kg m²",
                    r.extra_inertia_kgm2
                ),
                None => format!("Stability chart — {}", self.state.params.kind.label()),
            });
            let csv = self.chart.shown.as_ref().map(|_| {
                ui.button("Export chart CSV")
                    .on_hover_text("V, L (or v, l) and the unstable-root count of every cell")
            });
            if let Some(b) = &csv {
                super::handles::mark(ui, "button.csv", b.rect);
            }
            if let Some(chart) = &self.chart.shown
                && csv.is_some_and(|b| b.clicked())
            {
                let name = if chart.is_dimensional() {
                    "shimmy-chart-rig.csv".to_string()
                } else {
                    format!("shimmy-chart-{}.csv", self.state.params.kind.name())
                };
                self.export_notice =
                    Some(platform::save_text(&name, &chart.to_csv()).unwrap_or_else(|e| e));
            }
            let png = ui
                .button("Export PNG")
                .on_hover_text("The whole view as an image");
            super::handles::mark(ui, "button.png", png.rect);
            if png.clicked() {
                self.shot.request(ui.ctx());
            }
            if let Some(n) = &self.export_notice {
                ui.label(n);
            }
            if let Some((n, f)) = self.chart.progress() {
                ui.add(
                    egui::ProgressBar::new(f)
                        .desired_width(120.0)
                        .text(format!("{n}×{n}")),
                );
            }
        });
        if let Some(e) = &self.chart.error {
            ui.colored_label(egui::Color32::from_rgb(220, 60, 40), e);
        }
    }

    /// The chart with its frequency panel above, and the root locus beside it (a wide area) or
    /// below it (a tall one).
    fn chart_area_ui(&mut self, ui: &mut egui::Ui) {
        self.chart_header_ui(ui);
        let avail = ui.available_size();
        let beside = avail.x >= 1.25 * avail.y && avail.x >= 640.0;
        // below the chart only where the chart keeps most of a tall area (the sweep panel or a
        // short window would leave the chart a strip: then the locus waits for more room)
        let below = !beside && avail.y >= 560.0;
        let gap = ui.spacing().item_spacing;
        let (chart_size, locus_size) = if !beside && !below {
            (avail, egui::Vec2::ZERO)
        } else if beside {
            let lw = (avail.x * 0.36).clamp(240.0, 520.0);
            (
                egui::vec2(avail.x - lw - gap.x, avail.y),
                egui::vec2(lw, avail.y),
            )
        } else {
            let lh = (avail.y * 0.34).clamp(150.0, 420.0);
            (
                egui::vec2(avail.x, avail.y - lh - gap.y),
                egui::vec2(avail.x, lh),
            )
        };
        let mut moved = false;
        let mut locus_v = None;
        let layout = if beside {
            egui::Layout::left_to_right(egui::Align::Min)
        } else {
            egui::Layout::top_down(egui::Align::Min)
        };
        ui.with_layout(layout, |ui| {
            ui.allocate_ui_with_layout(
                chart_size,
                egui::Layout::top_down(egui::Align::Min),
                |ui| {
                    ui.set_min_size(chart_size);
                    let h = (chart_size.y * 0.2).clamp(60.0, 160.0);
                    frequency_panel_ui(ui, &self.chart, &self.state, h);
                    let senses = self
                        .tyre_nl
                        .as_ref()
                        .map(|m| &m.senses)
                        .filter(|s| s.target().is_some());
                    if let Some(s) = senses {
                        super::sense_view::senses_status_ui(ui, s);
                    }
                    moved = self
                        .chart_view
                        .chart_ui(ui, &self.chart, &mut self.state, senses);
                },
            );
            if !self.state.nonlinear_mode && (beside || below) {
                locus_v = locus_view_ui(ui, &self.locus, &self.state, locus_size);
            }
        });
        if let Some(v) = locus_v {
            moved |= match self.state.rig_chart() {
                Some(r) => {
                    let l = self.state.point_m().1;
                    self.state.set_rig_point(&r, v.max(1e-6), l)
                }
                None => {
                    self.state.params.v = v.max(1e-6);
                    true
                }
            };
        }
        if moved {
            self.on_params_changed();
        }
    }

    /// The sweep panel right of the chart, while the sweep is on.
    fn tyre_sweep_panel_ui(&mut self, ui: &mut egui::Ui) {
        let Some(m) = self.tyre_nl.as_ref().filter(|_| self.state.tyre_sweep_on) else {
            return;
        };
        let mut action = None;
        let w = ui.available_width();
        egui::Panel::right("tyre_sweep")
            .resizable(true)
            .default_size((0.45 * w).max(300.0))
            .min_size(260.0)
            .show(ui, |ui| {
                action = m.panel_ui(ui);
            });
        if let Some(a) = action {
            self.sweep_action(a);
        }
    }

    fn chart_panel_ui(&mut self, ui: &mut egui::Ui) {
        egui::CentralPanel::default().show(ui, |ui| {
            super::handles::mark(ui, "panel.central", ui.max_rect());
            self.chart_area_ui(ui);
        });
    }

    /// The tyre in the central area (the hero), the chart's place.
    fn tyre_central_ui(&mut self, ui: &mut egui::Ui) {
        egui::CentralPanel::default().show(ui, |ui| {
            super::handles::mark(ui, "panel.central", ui.max_rect());
            self.tyre_area_ui(ui, false);
        });
    }

    /// Every panel of a frame, in the layout the window's size calls for ([`LayoutKind`]), then
    /// the lesson's judgement of the state (the app's frame without its jobs; tests call it on a
    /// headless context).
    pub fn panels_ui(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        super::layout::set_projector(&ctx, self.state.projector);
        if self.hero != Hero::Off && ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
            self.set_hero(&ctx, Hero::Off);
        }
        let screen = ui.max_rect();
        self.layout = LayoutKind::for_screen(screen.width(), screen.height());
        match self.layout {
            LayoutKind::Wide => self.wide_ui(ui, screen),
            LayoutKind::Tabs => self.tabs_ui(ui),
        }
        self.observe_lesson();
    }

    /// The side-panel layout (laptop, projector, landscape tablet).
    fn wide_ui(&mut self, ui: &mut egui::Ui, screen: egui::Rect) {
        if self.hero == Hero::Full && self.nonlinear.is_none() {
            egui::CentralPanel::default().show(ui, |ui| self.tyre_area_ui(ui, false));
            return;
        }
        let side = (screen.width() * 0.22).clamp(240.0, 320.0);
        self.side_panel_ui(ui, side);
        self.lessons_bar_ui(ui);
        if self.nonlinear.is_some() {
            self.lessons_panel_ui(ui);
            self.nonlinear_panel_ui(ui);
            return;
        }
        let sim_h = match self.sim_panel_frac {
            // the user's drag, as a share of the window (it follows the window's size)
            Some(f) => (screen.height() * f).clamp(160.0, screen.height() * 0.75),
            None => (screen.height() * 0.4).clamp(240.0, 480.0),
        };
        self.simulation_panel_ui(ui, sim_h, screen.height());
        self.lessons_panel_ui(ui);
        self.tyre_sweep_panel_ui(ui);
        if self.hero == Hero::Central {
            self.tyre_central_ui(ui);
        } else {
            self.chart_panel_ui(ui);
        }
    }

    /// The tab layout (phone, portrait tablet): a bar of tabs, one view under it.
    fn tabs_ui(&mut self, ui: &mut egui::Ui) {
        touch_style_ui(ui);
        if self.hero == Hero::Full && self.nonlinear.is_none() {
            egui::CentralPanel::default().show(ui, |ui| self.tyre_area_ui(ui, false));
            return;
        }
        let mut action = None;
        egui::Panel::top("tabs").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                for t in Tab::ALL {
                    let r =
                        ui.selectable_label(self.tab == t, egui::RichText::new(t.label()).strong());
                    super::handles::mark(ui, t.handle(), r.rect);
                    if r.clicked() {
                        self.tab = t;
                    }
                }
            });
            if self.lessons.at.is_some() && self.tab != Tab::Lessons {
                action = lessons_bar_ui(ui, &self.lessons);
            }
        });
        if let Some(a) = action {
            self.lesson_action(a);
        }
        egui::CentralPanel::default().show(ui, |ui| {
            super::handles::mark(ui, "panel.central", ui.max_rect());
            match self.tab {
                Tab::Chart => match self.nonlinear.as_mut() {
                    Some(m) => {
                        if m.panel_ui(ui, &mut self.state.nonlinear, self.gpu) {
                            self.on_nonlinear_changed();
                        }
                    }
                    None => self.chart_area_ui(ui),
                },
                Tab::Tyre => self.tyre_area_ui(ui, true),
                Tab::Simulation => {
                    let act = sim_controls_ui(ui, &mut self.sim, &mut self.state);
                    sim_status_ui(ui, &self.sim);
                    self.sim_actions(ui.ctx(), act);
                    let size = ui.available_size();
                    let columns = if size.x >= 1.2 * size.y { 4 } else { 2 };
                    let size = if columns == 2 && size.x < 500.0 {
                        // one column of four on a phone held upright
                        egui::vec2(size.x, size.y.max(4.0 * 180.0))
                    } else {
                        size
                    };
                    let columns = if size.x < 500.0 { 1 } else { columns };
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        let wf = self.state.sim.waterfall.then_some(&mut self.waterfall);
                        sim_plots_ui(ui, &self.sim, wf, self.state.sim.force_plot, size, columns);
                    });
                }
                Tab::Parameters => self.parameters_ui(ui),
                Tab::Lessons => {
                    let mut action = lessons_bar_ui(ui, &self.lessons);
                    self.lessons.panel_open = true;
                    action = lessons_panel_ui(ui, &self.lessons).or(action);
                    if let Some(a) = action {
                        self.lesson_action(a);
                    }
                }
            }
        });
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.frame_cpu_s = frame.info().cpu_usage.unwrap_or(0.0);
        if let Some(f) = platform::edited_fragment() {
            self.apply_link(&f);
        }
        let ctx = ui.ctx().clone();
        let want = if self.state.dark {
            egui::Theme::Dark
        } else {
            egui::Theme::Light
        };
        if ctx.theme() != want {
            ctx.set_theme(want);
        }
        let zoom = super::layout::zoom_for(self.state.projector);
        if (ctx.zoom_factor() - zoom).abs() > 1e-3 {
            ctx.set_zoom_factor(zoom);
        }
        let wall_dt = f64::from(ctx.input(|i| i.stable_dt));
        let budget = chart_budget(wall_dt);
        if let Some(m) = self.nonlinear.as_mut() {
            // the nonlinear mode takes the chart's budget; the linear chart and simulation wait
            if m.frame(&self.state.nonlinear, budget, wall_dt, SIM_BUDGET) {
                ui.ctx().request_repaint();
            }
        } else {
            // the chart first; the root locus in the frames the chart leaves free
            let start = web_time::Instant::now();
            let chart_busy = self.chart.advance(budget);
            if chart_busy || self.locus.advance(budget) {
                ui.ctx().request_repaint();
            }
            // the tyre's sweep and senses take what the chart left of the budget
            if let Some(m) = self.tyre_nl.as_mut()
                && m.frame(&self.state, budget.saturating_sub(start.elapsed()))
            {
                ui.ctx().request_repaint();
            }
            if ctx.input(|i| i.key_pressed(egui::Key::Space))
                && ctx.memory(|m| m.focused().is_none())
            {
                self.sim.playing = !self.sim.playing;
            }
            self.sim.frame(&self.state.sim, wall_dt, SIM_BUDGET);
            if self.sim.playing {
                ui.ctx().request_repaint();
            }
            self.refresh_point(&ctx);
        }
        if let Some(image) = self.shot.take() {
            let name = format!("shimmy-{}.png", self.state.params.kind.name());
            self.export_notice = Some(
                super::png_export::encode_png(&image)
                    .and_then(|bytes| platform::save_bytes(&name, "image/png", &bytes))
                    .unwrap_or_else(|e| e),
            );
        }
        self.panels_ui(ui);
        let handles = super::handles::take(&ctx);
        platform::publish(self, &ctx, &handles);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if let Ok(json) = serde_json::to_string(&self.state) {
            storage.set_string(STATE_KEY, json);
        }
    }
}

/// A thin strip across the top of a bottom panel that resizes it: the vertical drag this frame
/// [points] (down is positive).
fn resize_strip_ui(ui: &mut egui::Ui) -> f32 {
    let (rect, r) =
        ui.allocate_exact_size(egui::vec2(ui.available_width(), 6.0), egui::Sense::drag());
    super::handles::mark(ui, "sim.resize", rect);
    let r = r.on_hover_cursor(egui::CursorIcon::ResizeVertical);
    let c = if r.hovered() || r.dragged() {
        ui.visuals().widgets.hovered.bg_stroke.color
    } else {
        ui.visuals().widgets.noninteractive.bg_stroke.color
    };
    ui.painter().hline(
        rect.x_range().shrink(0.4 * rect.width()),
        rect.center().y,
        egui::Stroke::new(2.0, c),
    );
    if r.dragged() { r.drag_delta().y } else { 0.0 }
}
