//! The trolley's (v, l) chart of Fig 3.8 (Hopf boundary with its sense, fold curves of cycles,
//! bistable region) at one b_l: the core's [`FoldChartPlan`], each stage's parts tasks of the
//! worker pool side by side (issue 20), stepped here under the frame budget where the page has no
//! workers; the chart so far streams in; restarted when b_l changes. The stages are joined as
//! [`crate::orbit::fold_chart::FoldChartJob`] joins them on one thread: the same chart.

use crate::app::pool::WorkerPool;
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{Task, TaskOutput};
use crate::orbit::fold_chart::{
    FoldChart, FoldChartPlan, FoldChartSpec, FoldPartOutput, FoldPartTask, FoldStage,
};
use crate::orbit::rigid::param;
use web_time::{Duration, Instant};

/// The job's name in its errors.
const NAME: &str = "Fold chart";

/// Progressive computation of the fold chart for one b_l.
pub struct FoldJob {
    bl_ns_per_m: f64,
    plan: Option<FoldChartPlan>,
    /// The current stage's tasks, and the job's error.
    pub tasks: JobTasks,
    /// Their latest outputs, by task.
    latest: Vec<Option<FoldPartOutput>>,
    /// Busy time of the finished stages [s].
    busy_before_s: f64,
    started: Instant,
    /// The chart so far, fold curves being traced included.
    pub chart: FoldChart,
    /// Bumped on every restart (the page's tests watch it).
    pub restarts: u64,
    /// Time spent in this job's steps so far, all stages, by the workers or here [s].
    pub busy_s: f64,
    /// Wall time from the (re)start to the finished chart [s].
    pub finished_after_s: Option<f64>,
    /// (units done, units left) at the last report.
    progress: (usize, usize),
}

impl FoldJob {
    /// Starts the chart of Fig 3.8's window at `bl_ns_per_m`.
    pub fn new(bl_ns_per_m: f64) -> Self {
        let mut j = FoldJob {
            bl_ns_per_m: f64::NAN,
            plan: None,
            tasks: JobTasks::default(),
            latest: Vec::new(),
            busy_before_s: 0.0,
            started: Instant::now(),
            chart: FoldChart::default(),
            restarts: 0,
            busy_s: 0.0,
            finished_after_s: None,
            progress: (0, 1),
        };
        j.restart(bl_ns_per_m);
        j
    }

    /// The b_l computed [N s/m].
    pub fn bl_ns_per_m(&self) -> f64 {
        self.bl_ns_per_m
    }

    /// Restarts the job for `bl_ns_per_m` unless it already computes it.
    pub fn sync(&mut self, bl_ns_per_m: f64) {
        if bl_ns_per_m.to_bits() != self.bl_ns_per_m.to_bits() {
            self.restart(bl_ns_per_m);
        }
    }

    fn restart(&mut self, bl_ns_per_m: f64) {
        self.bl_ns_per_m = bl_ns_per_m;
        self.chart = FoldChart::default();
        self.busy_s = 0.0;
        self.finished_after_s = None;
        self.progress = (0, 1);
        self.restarts += 1;
        self.busy_before_s = 0.0;
        self.started = Instant::now();
        let spec = FoldChartSpec::fig_3_8(bl_ns_per_m);
        match spec.validate() {
            Ok(_) => {
                self.plan = Some(FoldChartPlan::new(spec, (param::V, param::L)));
                self.start_stage();
            }
            Err(e) => {
                self.plan = None;
                self.tasks = JobTasks::failed(NAME, e);
            }
        }
    }

    /// The plan's current stage's parts as the group's tasks (none once done).
    fn start_stage(&mut self) {
        let Some(plan) = self.plan.as_ref() else {
            return;
        };
        let spec = *plan.spec();
        let tasks: Vec<Task> = plan
            .parts()
            .into_iter()
            .map(|part| Task::FoldPart(FoldPartTask { spec, part }))
            .collect();
        self.latest = vec![None; tasks.len()];
        if tasks.is_empty() {
            self.tasks.stop();
            self.finished_after_s = Some(self.started.elapsed().as_secs_f64());
        } else {
            self.tasks = JobTasks::start(NAME, tasks);
        }
    }

    /// (done units, units left) for a progress bar; `None` when finished or failed.
    pub fn progress(&self) -> Option<(usize, usize)> {
        self.pending().then_some(self.progress)
    }
}

impl PoolJob for FoldJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    /// Applies the stage's outputs; once all are in, joins them and starts the next stage.
    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        if self.tasks.group().is_none() || self.tasks.error.is_some() {
            return;
        }
        self.busy_s = self.busy_before_s + self.tasks.busy_s;
        let (done, total) = self.tasks.progress;
        let after = self.plan.as_ref().map_or(0, FoldChartPlan::steps_after);
        self.progress = (done, total.saturating_sub(done) + after);
        for (k, o) in out {
            if let (TaskOutput::FoldPart(p), Some(slot)) = (o, self.latest.get_mut(k)) {
                *slot = Some(p);
            }
        }
        let over = !self.tasks.pending();
        let Some(plan) = self.plan.as_mut() else {
            return;
        };
        if over {
            // the stage is in: joined in the parts' order, then the next stage's parts go out
            self.busy_before_s = self.busy_s;
            let outputs = self
                .latest
                .drain(..)
                .map(Option::unwrap_or_default)
                .collect();
            plan.finish_stage(outputs);
            self.chart = plan.chart().clone();
            self.start_stage();
        } else {
            self.chart = plan.chart_with(self.latest.iter().flatten());
        }
    }

    /// Whether work remains.
    fn pending(&self) -> bool {
        self.tasks.pending()
            || (self.tasks.error.is_none()
                && self
                    .plan
                    .as_ref()
                    .is_some_and(|p| p.stage() != FoldStage::Done))
    }

    /// Hands the task to the pool where it has workers, else steps it here while `budget` is not
    /// spent (a step once begun runs to its end); true while it needs frames here
    /// (its pooled tasks' reports wake the frame; [`Self::pending`] says whether work remains).
    fn advance(&mut self, budget: Duration, pool: &mut WorkerPool) -> bool {
        let (going, out) = self.tasks.advance(budget, pool);
        self.apply(out);
        // a stage that ended here hands out the next one's parts in the next frame
        going || self.tasks.waiting()
    }
}
