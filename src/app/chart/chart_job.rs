//! A stability chart refined over several frames: a coarse grid at once, then finer ones, each
//! advanced under a per-frame time budget, restarted when a parameter changes.

use crate::app::state::explorer_state::ChartKey;
use crate::model::ParamError;
use crate::stability::boundary::{Boundaries, BoundarySpec, boundaries};
use crate::stability::chart::{ChartSpec, StabilityChart};
use crate::stability::plane::PlaneCrossing;
use web_time::{Duration, Instant};

/// Grid sides of the successive refinements.
pub const LEVELS: [usize; 3] = [40, 120, 300];

/// Rows of the rig chart scanned for boundary crossings (l resolution 2 mm in the 0.3 m window).
pub const CROSSING_ROWS: usize = 150;

/// Progressive computation of the chart for one key.
pub struct ChartJob {
    key: ChartKey,
    level: usize,
    /// Newest complete chart (shown), if any.
    pub shown: Option<StabilityChart>,
    working: Option<StabilityChart>,
    /// Bumped whenever `shown` changes (the view re-uploads its texture then, not every frame).
    pub generation: u64,
    /// Why the chart cannot be computed (bad parameters), for the UI to show.
    pub error: Option<String>,
    /// Hopf and saddle-node curves of a (V, L) window (traced once per key, after the coarse chart).
    pub boundaries: Option<Boundaries>,
    /// Boundary crossings of the rig chart's rows, filled row by row after the coarse chart.
    pub crossings: Vec<PlaneCrossing>,
    crossing_rows_done: usize,
}

impl ChartJob {
    /// Starts a job for the chart key.
    pub fn new(key: ChartKey) -> Self {
        let mut job = ChartJob {
            key,
            level: 0,
            shown: None,
            working: None,
            generation: 0,
            error: None,
            boundaries: None,
            crossings: Vec::new(),
            crossing_rows_done: 0,
        };
        job.start_level();
        job
    }

    fn chart(&self, n: usize) -> Result<StabilityChart, ParamError> {
        match self.key {
            ChartKey::Dimensionless(base, w) => StabilityChart::new(&ChartSpec {
                base,
                v_range: w.v,
                l_range: w.l,
                n_v: n,
                n_l: n,
            }),
            ChartKey::Rig(r) => {
                StabilityChart::new_dimensional(r.plane(), r.v_m_per_s, r.l_m, n, n)
            }
        }
    }

    fn start_level(&mut self) {
        match self.chart(LEVELS[self.level]) {
            Ok(c) => self.working = Some(c),
            Err(e) => {
                self.error = Some(e.to_string());
                self.working = None;
            }
        }
    }

    /// The key this job computes.
    pub fn key(&self) -> &ChartKey {
        &self.key
    }

    /// Scans one more row of the rig chart for crossings; false when there is nothing left.
    fn scan_crossing_row(&mut self) -> bool {
        let ChartKey::Rig(r) = self.key else {
            return false;
        };
        if self.shown.is_none() || self.crossing_rows_done >= CROSSING_ROWS {
            return false;
        }
        let h = (r.l_m.1 - r.l_m.0) / CROSSING_ROWS as f64;
        let l = r.l_m.0 + (self.crossing_rows_done as f64 + 0.5) * h;
        if let Ok(xs) = r.plane().row_crossings(l, r.v_m_per_s) {
            self.crossings.extend(xs);
        }
        self.crossing_rows_done += 1;
        true
    }

    /// Advances the work for at most `budget`; returns true while work remains.
    pub fn advance(&mut self, budget: Duration) -> bool {
        let start = Instant::now();
        loop {
            // the rig's boundary rows first (cheap, and the view needs them), then the finer grid
            let scanned = self.scan_crossing_row();
            if !scanned {
                let Some(chart) = self.working.as_mut() else {
                    break;
                };
                chart.compute_rows(2);
                if chart.is_complete() {
                    self.shown = self.working.take();
                    self.generation += 1;
                    if let (None, ChartKey::Dimensionless(base, w)) = (&self.boundaries, self.key) {
                        self.boundaries = boundaries(&BoundarySpec::new(base, w.v, w.l)).ok();
                    }
                    if self.level + 1 < LEVELS.len() {
                        self.level += 1;
                        self.start_level();
                    }
                }
            }
            if start.elapsed() >= budget {
                break;
            }
        }
        self.working.is_some() || self.crossings_pending()
    }

    /// True while rows of the rig chart remain to be scanned for crossings.
    pub fn crossings_pending(&self) -> bool {
        matches!(self.key, ChartKey::Rig(_))
            && self.error.is_none()
            && self.crossing_rows_done < CROSSING_ROWS
    }

    /// Progress of the refinement in progress (0..1), `None` when done.
    pub fn progress(&self) -> Option<(usize, f32)> {
        self.working
            .as_ref()
            .map(|c| (LEVELS[self.level], c.progress()))
    }
}
