//! The trolley's (v, l) chart of Fig 3.8 (Hopf boundary with its sense, fold curves of cycles,
//! bistable region) at one b_l, advanced a slice at a time under the frame budget and restarted
//! when b_l changes.

use crate::orbit::fold_chart::{FoldChart, FoldChartJob, FoldChartSpec};
use web_time::{Duration, Instant};

/// Progressive computation of the fold chart for one b_l.
pub struct FoldJob {
    bl_ns_per_m: f64,
    job: Option<FoldChartJob>,
    /// The chart so far, fold curves being traced included (refreshed after each advance).
    pub chart: FoldChart,
    /// Why the chart cannot be computed, for a notice.
    pub error: Option<String>,
    /// Bumped on every restart (the page's tests watch it).
    pub restarts: u64,
    /// Time spent in this job's steps so far [s].
    pub busy_s: f64,
    started: Instant,
    /// Wall time from the (re)start to the finished chart [s].
    pub finished_after_s: Option<f64>,
}

impl FoldJob {
    /// Starts the chart of Fig 3.8's window at `bl_ns_per_m`.
    pub fn new(bl_ns_per_m: f64) -> Self {
        let mut j = FoldJob {
            bl_ns_per_m: f64::NAN,
            job: None,
            chart: FoldChart::default(),
            error: None,
            restarts: 0,
            busy_s: 0.0,
            started: Instant::now(),
            finished_after_s: None,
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
        self.started = Instant::now();
        self.finished_after_s = None;
        self.restarts += 1;
        match FoldChartJob::new(FoldChartSpec::fig_3_8(bl_ns_per_m)) {
            Ok(j) => {
                self.job = Some(j);
                self.error = None;
            }
            Err(e) => {
                self.job = None;
                self.error = Some(format!("Fold chart: {e}"));
            }
        }
    }

    /// Whether work remains.
    pub fn pending(&self) -> bool {
        self.job.as_ref().is_some_and(|j| !j.done())
    }

    /// Steps the job while `budget` is not spent (a step once begun runs to its end); true while
    /// work remains.
    pub fn advance(&mut self, budget: Duration) -> bool {
        let Some(job) = self.job.as_mut() else {
            return false;
        };
        if job.done() {
            return false;
        }
        let start = Instant::now();
        let mut stepped = false;
        while start.elapsed() < budget && job.step() {
            stepped = true;
        }
        if !stepped {
            return !job.done();
        }
        self.busy_s += start.elapsed().as_secs_f64();
        self.chart = job.chart_with_running();
        if job.done() {
            self.finished_after_s = Some(self.started.elapsed().as_secs_f64());
        }
        !job.done()
    }

    /// (done units, units left) for a progress bar; `None` when finished or failed.
    pub fn progress(&self) -> Option<(usize, usize)> {
        self.job
            .as_ref()
            .filter(|j| !j.done())
            .map(FoldChartJob::progress)
    }
}
