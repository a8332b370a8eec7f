//! The explorer app shell: the app's parts, the per-frame chart budget, persistence. Its
//! methods are grouped by what they do: [`lessons`] (links and lessons), [`side`] (the side
//! and simulation panels), [`areas`] (the chart area and the layouts of each screen size).

mod areas;
mod lessons;
mod side;

use crate::app::chart::chart_job::ChartJob;
use crate::app::chart::chart_view::{ChartView, frequency_panel_ui};
use crate::app::chart::locus_job::{LocusJob, LocusKey};
use crate::app::chart::locus_view::locus_view_ui;
use crate::app::chart::point_view::{PointAnalysis, root_view_ui};
use crate::app::lessons::course::{Condition, Observation};
use crate::app::lessons::lesson_progress::{LessonKeys, LessonProgress};
use crate::app::lessons::lessons_view::{LessonAction, lessons_bar_ui, lessons_panel_ui};
use crate::app::platform;
use crate::app::rigid_nonlinear::nonlinear_mode::NonlinearMode;
use crate::app::rigid_nonlinear::nonlinear_view::nonlinear_controls_ui;
use crate::app::sim::plots_view::sim_plots_ui;
use crate::app::sim::sim_job::SimJob;
use crate::app::sim::sim_view::{SimActions, sim_controls_ui, sim_status_ui, simulation_panel_ui};
use crate::app::sim::tyre_panel_view::tyre_hero_ui;
use crate::app::state::explorer_state::ExplorerState;
use crate::app::state::url_state::from_fragment;
use crate::app::tasks::PoolJob;
use crate::app::tyre_nonlinear::tyre_nonlinear_mode::TyreNonlinearMode;
use crate::app::tyre_nonlinear::tyre_sweep_view::tyre_sweep_controls_ui;
use crate::app::widgets::layout::{Hero, LayoutKind, Tab, touch_style_ui};
use crate::app::widgets::params_ui::params_ui;
use crate::app::widgets::presets_ui::presets_ui;
use crate::render::{PhaseRenderer, TyreRenderer};
use web_time::Duration;

/// Storage key of the persisted state, as JSON (eframe's `get_value` would need RON, and with it
/// the `ron` crate in the page: 0.26 MB of code; the browser's storage is localStorage).
const STATE_KEY: &str = "shimmy_explorer_state_json";

/// Main-thread time given to chart refinement per frame (at least; see [`chart_budget`]).
pub const CHART_BUDGET: Duration = Duration::from_millis(6);
/// The most a slow frame gives to the linear chart's refinement and the root locus: they answer a
/// slider's drag, and the live simulation shares the frame with them.
pub const CHART_BUDGET_MAX: Duration = Duration::from_millis(30);
/// The most a slow frame gives to the long analyses (the rigid wheel's fold chart, diagram and
/// phase space; the tyre's sweep, senses and orbit branches), which show progress and partial
/// results while they run: with software GL at ≈ 3 frames/s (330 ms a frame) they get 80 ms, not
/// 30, and finish 2.7× sooner while the frame grows by a quarter at most (issue 19; issue 20 moves
/// them to workers).
pub const ANALYSIS_BUDGET_MAX: Duration = Duration::from_millis(80);

/// The chart refinement's share of a frame that took `frame_s` (egui's stable frame time): a
/// quarter of it, between [`CHART_BUDGET`] and [`CHART_BUDGET_MAX`]. At 60 frames/s that is the
/// 6 ms floor; where drawing is slow (software GL, an old laptop) the work gets a fixed share of
/// the time instead of a fixed slice per frame, so a chart does not take 5× longer than drawing
/// it would allow, while the frame grows by at most a quarter.
pub fn chart_budget(frame_s: f64) -> Duration {
    quarter_frame(frame_s).clamp(CHART_BUDGET, CHART_BUDGET_MAX)
}

/// The long analyses' share of a frame: a quarter of it, between [`CHART_BUDGET`] and
/// [`ANALYSIS_BUDGET_MAX`].
pub fn analysis_budget(frame_s: f64) -> Duration {
    quarter_frame(frame_s).clamp(CHART_BUDGET, ANALYSIS_BUDGET_MAX)
}

fn quarter_frame(frame_s: f64) -> Duration {
    if frame_s.is_finite() && frame_s > 0.0 {
        Duration::from_secs_f64((0.25 * frame_s).min(1.0))
    } else {
        CHART_BUDGET
    }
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
    /// The chart's key, its grid and the parameters the chart and the point's summary were last
    /// brought in step with, as text (so that a NaN compares equal to itself and does not
    /// restart the chart every frame).
    synced: Option<String>,
    point_at: Option<web_time::Instant>,
    /// The live simulation at the operating point.
    pub sim: SimJob,
    /// CPU time of the last frame, as eframe measures it [s].
    pub frame_cpu_s: f32,
    /// A PNG export waiting for its screenshot.
    shot: crate::app::widgets::png_export::PendingShot,
    /// A plot's PNG export waiting for that screenshot: its file name and rect [points].
    shot_region: Option<(String, egui::Rect)>,
    waterfall: crate::app::sim::waterfall_view::WaterfallView,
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
    /// Where the heavy jobs run off the UI thread (Web Workers, threads; issue 20).
    pub pool: crate::app::pool::WorkerPool,
    /// The simulation panel's height as a share of the window, once the user has dragged its
    /// top edge.
    pub sim_panel_frac: Option<f32>,
    /// The boundary surfaces over (V, L, p), while their view is on (issue 22).
    pub surface: crate::app::surface::surface_job::SurfaceJob,
    /// Their 3-D view's camera and built scene.
    pub surface_view: crate::app::surface::surface_view::SurfaceView,
}

impl ExplorerApp {
    /// Restores the state from storage (or defaults) and installs the GPU resources.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        cc.egui_ctx
            .set_fonts(crate::app::widgets::fonts::definitions());
        let stored: ExplorerState = cc
            .storage
            .and_then(|s| s.get_string(STATE_KEY))
            .and_then(|json| serde_json::from_str(&json).ok())
            .unwrap_or_default();
        let gpu = if let Some(rs) = cc.wgpu_render_state.as_ref() {
            platform::publish_gpu_backend(&format!("{:?}", rs.adapter.get_info().backend));
            TyreRenderer::install(rs);
            PhaseRenderer::install(rs);
            crate::render::surface_view::SurfaceRenderer::install(rs);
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
        let chart = ChartJob::new(state.chart_key(), state.chart_cells);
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
            synced: None,
            point_at: None,
            sim: SimJob::default(),
            frame_cpu_s: 0.0,
            shot: Default::default(),
            shot_region: None,
            waterfall: Default::default(),
            gpu,
            nonlinear: None,
            tyre_nl: None,
            pool: crate::app::pool::WorkerPool::start(),
            sim_panel_frac: None,
            lessons: LessonProgress::builtin(),
            locus: LocusJob::new(LocusKey::of(&state_for_locus)),
            layout: LayoutKind::Wide,
            tab: Tab::default(),
            hero: Hero::Off,
            surface: Default::default(),
            surface_view: Default::default(),
        };
        app.sync_jobs();
        app
    }

    /// The one scheduler (issue 20): once per frame, before the jobs advance (and at once after
    /// an edit that calls an `on_*_changed`), every job is brought in step with the state. Each
    /// compares what it depends on and restarts only when that changed, its stale pool tasks
    /// then cancelled by the frame. A view that edits the state needs no call of its own.
    pub fn sync_jobs(&mut self) {
        let key = format!(
            "{:?}",
            (
                self.state.chart_key(),
                self.state.chart_cells,
                self.state.params
            )
        );
        if self.synced.as_deref() != Some(key.as_str()) {
            self.synced = Some(key);
            if *self.chart.key() != self.state.chart_key() {
                self.chart = ChartJob::new(self.state.chart_key(), self.state.chart_cells);
            } else if self.chart.finest() != self.state.chart_cells {
                self.chart.refine_to(self.state.chart_cells);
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
        }
        self.sim.sync(&self.state);
        self.sync_tyre_nonlinear();
        self.locus.sync(&self.state);
        self.sync_nonlinear();
        self.surface.sync(&self.state);
    }

    /// Starts, restarts or cancels the nonlinear mode's jobs after its settings changed.
    pub fn on_nonlinear_changed(&mut self) {
        self.sync_jobs();
    }

    fn sync_nonlinear(&mut self) {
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
        self.sync_jobs();
    }

    fn sync_tyre_nonlinear(&mut self) {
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
    pub fn sweep_action(
        &mut self,
        action: crate::app::tyre_nonlinear::tyre_sweep_view::SweepAction,
    ) {
        let Some(m) = self.tyre_nl.as_mut() else {
            return;
        };
        let Some(played) = m.act(&mut self.state, action) else {
            return;
        };
        self.on_params_changed();
        match played {
            crate::app::tyre_nonlinear::sweep_pick::Played::Kick => self.sim.reset(&self.state),
            crate::app::tyre_nonlinear::sweep_pick::Played::FromState(x) => {
                self.sim.reset_from_state(&self.state, &x)
            }
        }
        self.sim.playing = true;
    }

    /// Restarts the chart if its key changed and refreshes the operating-point summary (its
    /// notice too, even for the same parameters).
    pub fn on_params_changed(&mut self) {
        self.synced = None;
        self.sync_jobs();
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
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.frame_cpu_s = frame.info().cpu_usage.unwrap_or(0.0);
        if let Some(f) = platform::edited_fragment() {
            self.apply_link(&f);
        }
        if let Some(k) = platform::kill_worker_request() {
            self.pool.kill_worker(k);
        }
        // the state as the last frame's views and inputs left it: every job in step with it
        self.sync_jobs();
        let ctx = ui.ctx().clone();
        let want = if self.state.dark {
            egui::Theme::Dark
        } else {
            egui::Theme::Light
        };
        if ctx.theme() != want {
            ctx.set_theme(want);
        }
        let zoom = crate::app::widgets::layout::zoom_for(self.state.projector);
        if (ctx.zoom_factor() - zoom).abs() > 1e-3 {
            ctx.set_zoom_factor(zoom);
        }
        self.pool.set_waker(&ctx);
        let wall_dt = f64::from(ctx.input(|i| i.stable_dt));
        let budget = chart_budget(wall_dt);
        // the pool's reports go to their jobs; a stale job's tasks are dropped or cancelled
        let reports = self.pool.poll();
        self.chart.receive(&reports, &mut self.pool);
        if let Some(m) = self.tyre_nl.as_mut() {
            m.receive(&reports, &mut self.pool);
        }
        if let Some(m) = self.nonlinear.as_mut() {
            m.receive(&reports, &mut self.pool);
        }
        self.surface.receive(&reports, &mut self.pool);
        self.locus.receive(&reports, &mut self.pool);
        let (chart, tyre, rigid, surface, locus) = (
            &self.chart,
            &self.tyre_nl,
            &self.nonlinear,
            &self.surface,
            &self.locus,
        );
        self.pool.retain(|id| {
            chart.owns(id)
                || tyre.as_ref().is_some_and(|m| m.owns(id))
                || rigid.as_ref().is_some_and(|m| m.owns(id))
                || surface.owns(id)
                || locus.owns(id)
        });
        let analysis = analysis_budget(wall_dt);
        if let Some(m) = self.nonlinear.as_mut() {
            // the nonlinear mode takes the analyses' budget; the linear chart and simulation wait
            if m.frame(
                &self.state.nonlinear,
                analysis,
                wall_dt,
                SIM_BUDGET,
                &mut self.pool,
            ) {
                ui.ctx().request_repaint();
            }
        } else {
            // the chart first; the root locus in the frames the chart leaves free
            let start = web_time::Instant::now();
            let chart_busy = self.chart.advance(budget, &mut self.pool);
            if chart_busy || self.locus.advance(budget, &mut self.pool) {
                ui.ctx().request_repaint();
            }
            // the tyre's sweep, senses and branches take what the chart left of the analyses' budget
            if let Some(m) = self.tyre_nl.as_mut()
                && m.frame(
                    &self.state,
                    analysis.saturating_sub(start.elapsed()),
                    &mut self.pool,
                )
            {
                ui.ctx().request_repaint();
            }
            // the boundary surfaces: in the pool, or here with what is left of the budget
            if self
                .surface
                .advance(analysis.saturating_sub(start.elapsed()), &mut self.pool)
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
            use crate::app::widgets::png_export::{crop, encode_png};
            let (name, image) = match self.shot_region.take() {
                Some((name, rect)) => (name, crop(&image, rect, ctx.pixels_per_point())),
                None => (
                    format!("shimmy-{}.png", self.state.params.kind.name()),
                    Ok((*image).clone()),
                ),
            };
            self.export_notice = Some(
                image
                    .and_then(|i| encode_png(&i))
                    .and_then(|bytes| platform::save_bytes(&name, "image/png", &bytes))
                    .unwrap_or_else(|e| e),
            );
        }
        self.panels_ui(ui);
        self.plot_exports(&ctx);
        let handles = crate::app::widgets::handles::take(&ctx);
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
    crate::app::widgets::handles::mark(ui, "sim.resize", rect);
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
