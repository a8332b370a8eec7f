//! A stability chart refined over several frames: a coarse grid at once, then finer ones, each
//! advanced under a per-frame time budget, restarted when a parameter changes.

use super::state::ChartWindow;
use crate::model::ModelParams;
use crate::stability::boundary::{Boundaries, BoundarySpec, boundaries};
use crate::stability::chart::{ChartSpec, StabilityChart};
use web_time::{Duration, Instant};

/// Grid sides of the successive refinements.
pub const LEVELS: [usize; 3] = [40, 120, 300];

/// Progressive computation of the chart for one key.
pub struct ChartJob {
    key: (ModelParams, ChartWindow),
    level: usize,
    /// Newest complete chart (shown), if any.
    pub shown: Option<StabilityChart>,
    working: Option<StabilityChart>,
    /// Bumped whenever `shown` changes (the view re-uploads its texture then, not every frame).
    pub generation: u64,
    /// Why the chart cannot be computed (bad parameters), for the UI to show.
    pub error: Option<String>,
    /// Hopf and saddle-node curves of the window (traced once per key, after the coarse chart).
    pub boundaries: Option<Boundaries>,
}

impl ChartJob {
    /// Starts a job for the chart key.
    pub fn new(key: (ModelParams, ChartWindow)) -> Self {
        let mut job = ChartJob {
            key,
            level: 0,
            shown: None,
            working: None,
            generation: 0,
            error: None,
            boundaries: None,
        };
        job.start_level();
        job
    }

    fn spec(&self, n: usize) -> ChartSpec {
        let (base, w) = self.key;
        ChartSpec {
            base,
            v_range: w.v,
            l_range: w.l,
            n_v: n,
            n_l: n,
        }
    }

    fn start_level(&mut self) {
        match StabilityChart::new(&self.spec(LEVELS[self.level])) {
            Ok(c) => self.working = Some(c),
            Err(e) => {
                self.error = Some(e.to_string());
                self.working = None;
            }
        }
    }

    /// The key this job computes.
    pub fn key(&self) -> &(ModelParams, ChartWindow) {
        &self.key
    }

    /// Advances the work for at most `budget`; returns true while work remains.
    pub fn advance(&mut self, budget: Duration) -> bool {
        let start = Instant::now();
        while let Some(chart) = self.working.as_mut() {
            chart.compute_rows(2);
            if chart.is_complete() {
                self.shown = self.working.take();
                self.generation += 1;
                if self.boundaries.is_none() {
                    let (base, w) = self.key;
                    self.boundaries = boundaries(&BoundarySpec::new(base, w.v, w.l)).ok();
                }
                if self.level + 1 < LEVELS.len() {
                    self.level += 1;
                    self.start_level();
                }
            }
            if start.elapsed() >= budget {
                break;
            }
        }
        self.working.is_some()
    }

    /// Progress of the refinement in progress (0..1), `None` when done.
    pub fn progress(&self) -> Option<(usize, f32)> {
        self.working
            .as_ref()
            .map(|c| (LEVELS[self.level], c.progress()))
    }
}
