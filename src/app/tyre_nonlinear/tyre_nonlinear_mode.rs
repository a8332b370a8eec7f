//! The elastic tyre's nonlinear picture (issue 10): the speed sweep of Fig 5.23c–d beside the
//! stability chart, with the live simulation below it, and the picked point of the diagram. Its
//! jobs are kept in step with the settings and advanced under the frame budget the chart leaves.

use crate::app::pool::WorkerPool;
use crate::app::state::explorer_state::ExplorerState;
use crate::app::tasks::PoolJob;
use crate::app::tyre_nonlinear::sense_job::SenseJob;
use crate::app::tyre_nonlinear::sliding_branch_job::SlidingBranchJob;
use crate::app::tyre_nonlinear::sweep_pick::{Played, SweepPick, apply_pick};
use crate::app::tyre_nonlinear::tyre_branch_job::TyreBranchJob;
use crate::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use crate::app::tyre_nonlinear::tyre_sweep_view::{SweepAction, tyre_sweep_panel_ui};
use crate::job::Report;
use web_time::{Duration, Instant};

/// The jobs and view state of the tyre's nonlinear picture.
#[derive(Default)]
pub struct TyreNonlinearMode {
    /// The speed sweep (Fig 5.23c–d).
    pub sweep: TyreSweepJob,
    /// The senses of the chart's Hopf boundaries and its bistable zones.
    pub senses: SenseJob,
    /// The pure-rolling orbit branches of the sweep's row.
    pub branches: TyreBranchJob,
    /// The sliding orbit branch of the sweep's row (with a sliding sweep).
    pub sliding: SlidingBranchJob,
    /// The point picked on the diagram.
    pub pick: Option<SweepPick>,
    frames: u64,
    /// Time the last frame spent in the jobs [s].
    pub last_frame_s: f64,
    /// Longest time one frame spent in the jobs [s].
    pub max_frame_s: f64,
}

impl TyreNonlinearMode {
    /// Starts what `state` asks for.
    pub fn new(state: &ExplorerState) -> Self {
        let mut m = TyreNonlinearMode::default();
        m.sync(state);
        m
    }

    /// Restarts what depends on a changed setting (a sweep setting: the sweep, and a pick of an
    /// old sweep is dropped; the chart: the senses).
    pub fn sync(&mut self, state: &ExplorerState) {
        if state.senses_on {
            self.senses.sync(state);
        } else if self.senses.target().is_some() {
            self.senses = SenseJob::default();
        }
        if state.tyre_sweep_on {
            let before = self.sweep.restarts;
            self.sweep.sync(&state.tyre_sweep);
            let before_branches = self.branches.restarts;
            self.branches.sync(&state.tyre_sweep, &state.tyre_branches);
            self.sliding.sync(&state.tyre_sweep, &state.tyre_branches);
            if self.sweep.restarts != before || self.branches.restarts != before_branches {
                self.pick = None;
            }
        }
    }

    /// One frame of work: the sweep, the orbit branches, the sliding branch and the senses share
    /// `budget`, taking turns to go first where they run here. Where the pool has workers they
    /// only start here; the pool's queue then gives a free worker to the job that has had the
    /// least time ([`crate::app::tasks::task_queue::TaskQueue`]: the sweep's chunks, the senses
    /// and the branches take turns, the sliding branch waits as a background job), and the order
    /// here only breaks its ties: with one worker the sweep (Fig 5.23c's main curve) first, then
    /// the chart's senses, then the branches, then the sliding branch; with more, the two branches
    /// first (long tasks: the longest first keeps the last one short), then the sweep's parts and
    /// the senses. True while it needs frames here.
    pub fn frame(
        &mut self,
        state: &ExplorerState,
        budget: Duration,
        pool: &mut WorkerPool,
    ) -> bool {
        let start = Instant::now();
        self.frames += 1;
        let sweep_on = state.tyre_sweep_on;
        let mut going = false;
        let order = match (pool.usable(), pool.workers()) {
            (false, _) => [0, 1, 2, 3].map(|k| (self.frames as usize + k) % 4),
            (true, 0 | 1) => [0, 1, 2, 3],
            (true, _) => [2, 3, 0, 1],
        };
        for job in order {
            let left = budget.saturating_sub(start.elapsed());
            going |= match job {
                0 => sweep_on && self.sweep.advance(left, pool),
                1 => self.senses.advance(left, pool),
                2 => sweep_on && self.branches.advance(left, pool),
                _ => sweep_on && self.sliding.advance(left, pool),
            };
        }
        self.last_frame_s = start.elapsed().as_secs_f64();
        self.max_frame_s = self.max_frame_s.max(self.last_frame_s);
        going
    }

    /// Takes the jobs' reports among the pool's.
    pub fn receive(&mut self, reports: &[Report], pool: &mut WorkerPool) {
        self.senses.receive(reports, pool);
        self.sweep.receive(reports, pool);
        self.branches.receive(reports, pool);
        self.sliding.receive(reports, pool);
    }

    /// Whether the pool's task `id` is one of the jobs'.
    pub fn owns(&self, id: u64) -> bool {
        self.senses.owns(id)
            || self.sweep.owns(id)
            || self.branches.owns(id)
            || self.sliding.owns(id)
    }

    /// Every error of the jobs, for notices.
    pub fn notices(&self) -> Vec<String> {
        let mut out: Vec<String> = [
            &self.sweep.tasks.error,
            &self.senses.tasks.error,
            &self.branches.tasks.error,
            &self.sliding.tasks.error,
        ]
        .into_iter()
        .flatten()
        .cloned()
        .collect();
        out.extend(
            self.sweep
                .result
                .notes
                .iter()
                .take(4)
                .map(|n| format!("Sweep: {n}")),
        );
        out.extend(
            self.branches
                .notes()
                .iter()
                .take(2)
                .map(|n| format!("Orbit branches: {n}")),
        );
        out.extend(
            self.sliding
                .failures()
                .into_iter()
                .take(2)
                .map(|n| format!("Sliding orbits: {n}")),
        );
        out
    }

    /// Does what the panel asked; what to restart and play the simulation from when the
    /// operating point and the simulation's start were set.
    pub fn act(&mut self, state: &mut ExplorerState, action: SweepAction) -> Option<Played> {
        match action {
            SweepAction::Cancel => {
                self.sweep.cancel();
                None
            }
            SweepAction::StopBranches => {
                self.branches.stop();
                None
            }
            SweepAction::Restart => {
                self.sweep.restart(&state.tyre_sweep);
                self.pick = None;
                None
            }
            SweepAction::Picked(p) => {
                let s = self.sweep.settings().copied().unwrap_or(state.tyre_sweep);
                let played = apply_pick(state, &s, &p, 0);
                self.pick = Some(p);
                played
            }
            SweepAction::Start(k) => {
                let s = self.sweep.settings().copied().unwrap_or(state.tyre_sweep);
                self.pick.as_ref().and_then(|p| apply_pick(state, &s, p, k))
            }
        }
    }

    /// The sweep panel (right of the chart); what the user asked of it.
    pub fn panel_ui(&self, ui: &mut egui::Ui) -> Option<SweepAction> {
        crate::app::widgets::handles::mark(ui, "panel.sweep", ui.max_rect());
        tyre_sweep_panel_ui(
            ui,
            &self.sweep,
            &self.branches,
            &self.sliding,
            self.pick.as_ref(),
        )
    }
}
