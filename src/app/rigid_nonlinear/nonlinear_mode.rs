//! The rigid wheel's nonlinear mode: its three jobs (fold chart, bifurcation diagram, phase space),
//! kept in step with the settings and advanced under one shared per-frame budget, and its panel.

use crate::app::pool::WorkerPool;
use crate::app::rigid_nonlinear::diagram_job::DiagramJob;
use crate::app::rigid_nonlinear::fold_job::FoldJob;
use crate::app::rigid_nonlinear::nonlinear_view::{diagram_ui, fold_chart_ui, phase_ui};
use crate::app::rigid_nonlinear::phase_job::PhaseJob;
use crate::app::state::nonlinear_state::NonlinearSettings;
use crate::app::tasks::PoolJob;
use crate::job::Report;
use crate::render::OrbitCamera;
use web_time::{Duration, Instant};

/// The jobs and view state of the mode.
pub struct NonlinearMode {
    /// The (v, l) chart of Fig 3.8.
    pub fold: FoldJob,
    /// The bifurcation diagram through the operating point.
    pub diagram: DiagramJob,
    /// Orbits and live trajectory at the operating point.
    pub phase: PhaseJob,
    camera: OrbitCamera,
    frames: u64,
    /// Longest time one frame spent in the jobs [s] (for the page's tests).
    pub max_frame_s: f64,
    /// Time the last frame spent in the jobs [s].
    pub last_frame_s: f64,
}

impl NonlinearMode {
    /// Starts the jobs for `s`.
    pub fn new(s: &NonlinearSettings) -> Self {
        let mut m = NonlinearMode {
            fold: FoldJob::new(s.bl_ns_per_m),
            diagram: DiagramJob::default(),
            phase: PhaseJob::default(),
            camera: OrbitCamera::default(),
            frames: 0,
            max_frame_s: 0.0,
            last_frame_s: 0.0,
        };
        m.sync(s);
        m
    }

    /// Restarts what depends on a changed setting (b_l: the chart; the point, b_l or the diagram's
    /// parameter: the diagram; anything: the trajectory).
    pub fn sync(&mut self, s: &NonlinearSettings) {
        if s.check().is_ok() {
            self.fold.sync(s.bl_ns_per_m);
        }
        self.diagram.sync(s);
        self.phase.sync(s);
    }

    /// One frame of work: the chart and the diagram share `budget` (taking turns to go first),
    /// then the trajectory advances by the frame's wall time under `sim_budget`. True while
    /// anything is left to do (the caller asks for a repaint then).
    pub fn frame(
        &mut self,
        s: &NonlinearSettings,
        budget: Duration,
        wall_dt_s: f64,
        sim_budget: Duration,
        pool: &mut WorkerPool,
    ) -> bool {
        let start = Instant::now();
        self.frames += 1;
        let left = |start: Instant| budget.saturating_sub(start.elapsed());
        // in the pool, the chart of Fig 3.8 first (first come, first served); here, by turns
        let (fold, diagram) = if pool.usable() || self.frames.is_multiple_of(2) {
            let f = self.fold.advance(left(start), pool);
            (f, self.diagram.advance(left(start), pool))
        } else {
            let d = self.diagram.advance(left(start), pool);
            (self.fold.advance(left(start), pool), d)
        };
        if self.diagram.cycles_ready {
            self.phase
                .set_orbits(s, &self.diagram.cycles, self.diagram.cycles_generation);
        }
        self.last_frame_s = start.elapsed().as_secs_f64();
        self.max_frame_s = self.max_frame_s.max(self.last_frame_s);
        let running = self.phase.frame(wall_dt_s, sim_budget);
        fold || diagram || running
    }

    /// Takes the jobs' reports among the pool's.
    pub fn receive(&mut self, reports: &[Report], pool: &mut WorkerPool) {
        self.fold.receive(reports, pool);
        self.diagram.receive(reports, pool);
    }

    /// Whether the pool's task `id` is one of the jobs'.
    pub fn owns(&self, id: u64) -> bool {
        self.fold.owns(id) || self.diagram.owns(id)
    }

    /// Every error of the jobs, for notices.
    pub fn notices(&self) -> Vec<String> {
        let mut out: Vec<String> = [&self.fold.tasks.error, &self.diagram.tasks.error]
            .into_iter()
            .flatten()
            .cloned()
            .collect();
        for b in self.diagram.branches() {
            if let Some(crate::orbit::branch::BranchEnd::Failed(e)) = &b.end {
                out.push(format!("A branch stopped: continuation failed: {e}"));
            }
        }
        out.extend(self.diagram.notes().iter().map(|n| format!("Diagram: {n}")));
        out.extend(
            self.fold
                .chart
                .notes
                .iter()
                .map(|n| format!("Fold chart: {n}")),
        );
        out
    }

    /// The central panel: the chart and the diagram side by side, the phase space below. True
    /// when a click moved the operating point.
    pub fn panel_ui(&mut self, ui: &mut egui::Ui, s: &mut NonlinearSettings, gpu: bool) -> bool {
        ui.horizontal(|ui| {
            ui.heading(format!(
                "Nonlinear picture — the trolley (Table 3.1, k_l = 100 N/m), b_l = {:.3} N s/m",
                self.fold.bl_ns_per_m()
            ));
        });
        ui.horizontal(|ui| {
            progress_ui(ui, "fold chart", self.fold.progress());
            progress_ui(ui, "diagram", self.diagram.progress());
            ui.label(format!(
                "jobs {:.1} ms this frame (max {:.1})",
                1e3 * self.last_frame_s,
                1e3 * self.max_frame_s
            ));
        });
        let w = ui.available_width();
        let h = (ui.available_height() * 0.55).max(200.0);
        let mut moved = false;
        ui.horizontal(|ui| {
            let half = egui::vec2((w * 0.5 - 8.0).max(100.0), h);
            moved = fold_chart_ui(ui, &self.fold, s, half);
            diagram_ui(ui, &self.diagram, s, half);
        });
        let hp = (ui.available_height() - 40.0).max(120.0);
        phase_ui(ui, &self.phase, &self.diagram, &mut self.camera, gpu, hp);
        moved
    }
}

fn progress_ui(ui: &mut egui::Ui, name: &str, p: Option<(usize, usize)>) {
    match p {
        Some((done, left)) => {
            let f = done as f32 / (done + left).max(1) as f32;
            ui.add(
                egui::ProgressBar::new(f)
                    .desired_width(140.0)
                    .text(format!("{name}: {done}/{}", done + left)),
            );
        }
        None => {
            ui.label(format!("{name}: done"));
        }
    }
}
