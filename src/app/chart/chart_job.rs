//! A stability chart refined over several frames: a coarse grid at once, then finer ones,
//! restarted when a parameter changes. Its rows go to the worker pool in bands (issue 20: the
//! page's Web Workers, the window's threads) where it has workers ready, else they are counted
//! here under a per-frame time budget; either way each row is counted by the same code, so the
//! chart is the same bit for bit. Its boundary lines are tasks too, once the coarse chart is
//! shown: the (V, L) window's curves, or the rig chart's crossing rows in bands.

use crate::app::pool::WorkerPool;
use crate::app::state::explorer_state::ChartKey;
use crate::app::tasks::JobTasks;
use crate::app::tasks::task_queue::new_job_id;
use crate::job::Report;
use crate::job::{CrossingRowsTask, Task, TaskOutput};
use crate::model::ParamError;
use crate::stability::boundary::{Boundaries, BoundarySpec};
use crate::stability::chart::{ChartSpec, StabilityChart};
use crate::stability::crossing_lines::{CrossingLine, RowGrid, crossing_lines};
use crate::stability::plane::PlaneCrossing;
use web_time::{Duration, Instant};

/// Hands every band of `chart` not yet out to the pool.
fn hand_out(
    chart: &mut StabilityChart,
    ahead: bool,
    pool: &mut WorkerPool,
    job: u64,
    in_flight: &mut Vec<(u64, usize, bool)>,
) {
    let rows = chart.l_axis.len().div_ceil(BANDS_PER_LEVEL).max(1);
    while let Some(band) = chart.next_band(rows) {
        let first = band.first_row;
        let id = pool.submit(Task::ChartBand(band), job);
        in_flight.push((id, first, ahead));
    }
}

/// Grid sides of the successive refinements before the finest (the state's `chart_cells`).
pub const COARSE_LEVELS: [usize; 2] = [40, 120];

/// Bands a refinement is split into for the pool (each a task of a few milliseconds).
const BANDS_PER_LEVEL: usize = 16;

/// Rows of the rig chart scanned for boundary crossings (l resolution 2 mm in the 0.3 m window).
pub const CROSSING_ROWS: usize = 150;

/// Bands of the rig chart's crossing rows (tasks of the pool, a few rows each).
const CROSSING_BANDS: usize = 10;

/// Progressive computation of the chart for one key.
pub struct ChartJob {
    key: ChartKey,
    /// Grid sides of its refinements, coarse to finest.
    levels: [usize; 3],
    level: usize,
    /// Newest complete chart (shown), if any.
    pub shown: Option<StabilityChart>,
    working: Option<StabilityChart>,
    /// The next refinement, handed to the pool as soon as the current one is all out (so that
    /// the workers do not wait for the frame that shows the current one).
    ahead: Option<StabilityChart>,
    /// Bumped whenever `shown` changes (the view re-uploads its texture then, not every frame).
    pub generation: u64,
    /// Why the chart cannot be computed (bad parameters), for the UI to show.
    pub error: Option<String>,
    /// Hopf and saddle-node curves of a (V, L) window (traced once per key, after the coarse chart).
    pub boundaries: Option<Boundaries>,
    /// Boundary crossings of the rig chart's rows, filled band by band (pool tasks) after the coarse chart.
    pub crossings: Vec<PlaneCrossing>,
    /// The crossings joined row to row into the boundaries' lines (rebuilt as rows arrive).
    pub crossing_lines: Vec<CrossingLine>,
    /// The boundaries' tasks (started after the coarse chart): the (V, L) window's curves, or
    /// the rig chart's crossing rows in bands.
    lines: JobTasks,
    lines_started: bool,
    /// Each band's crossings so far (joined in row order into `crossings`).
    crossing_bands: Vec<Vec<PlaneCrossing>>,
    /// Bands out in the pool: task id, first row, and whether of the refinement ahead.
    in_flight: Vec<(u64, usize, bool)>,
    /// Its number in the pool's queue.
    job_id: u64,
    started: Instant,
    /// Wall time from the (re)start to the finest refinement complete [s] (the job's own: the
    /// frame that shows it not included).
    pub finished_after_s: Option<f64>,
    /// Time the pool's workers spent on its bands [s] (the rows counted here not included).
    pub pool_busy_s: f64,
}

impl ChartJob {
    /// Starts a job for the chart key, refined up to `finest` cells a side.
    pub fn new(key: ChartKey, finest: usize) -> Self {
        let mut job = ChartJob {
            key,
            levels: [COARSE_LEVELS[0], COARSE_LEVELS[1], finest],
            level: 0,
            shown: None,
            working: None,
            ahead: None,
            generation: 0,
            error: None,
            boundaries: None,
            crossings: Vec::new(),
            crossing_lines: Vec::new(),
            lines: JobTasks::default(),
            lines_started: false,
            crossing_bands: Vec::new(),
            in_flight: Vec::new(),
            job_id: new_job_id(),
            started: Instant::now(),
            finished_after_s: None,
            pool_busy_s: 0.0,
        };
        job.start_level();
        job
    }

    /// Refines the same chart to `finest` cells a side: the chart shown, its boundaries and the
    /// rig's crossings are kept (a new resolution does not start again from the coarse grids);
    /// the bands out in the pool are no longer its own (the frame cancels them).
    pub fn refine_to(&mut self, finest: usize) {
        self.levels[2] = finest;
        self.level = 2;
        self.ahead = None;
        self.in_flight.clear();
        self.started = Instant::now();
        self.finished_after_s = None;
        self.pool_busy_s = 0.0;
        self.start_level();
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
        match self.chart(self.levels[self.level]) {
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

    /// Cells a side of its finest refinement.
    pub fn finest(&self) -> usize {
        self.levels[2]
    }

    /// Starts the boundaries' tasks once the coarse chart is shown (once per key): the (V, L)
    /// window's curves as one task, the rig chart's [`CROSSING_ROWS`] rows in
    /// [`CROSSING_BANDS`] bands.
    fn start_lines(&mut self) {
        if self.lines_started || self.shown.is_none() {
            return;
        }
        self.lines_started = true;
        match self.key {
            ChartKey::Dimensionless(base, w) => {
                if self.boundaries.is_none() {
                    let spec = BoundarySpec::new(base, w.v, w.l);
                    self.lines = JobTasks::start("Boundaries", vec![Task::Boundaries(spec)]);
                }
            }
            ChartKey::Rig(r) => {
                let per = CROSSING_ROWS.div_ceil(CROSSING_BANDS);
                let tasks: Vec<Task> = (0..CROSSING_ROWS)
                    .step_by(per)
                    .map(|from| {
                        Task::CrossingRows(CrossingRowsTask {
                            plane: r.plane(),
                            v_range_m_per_s: r.v_m_per_s,
                            l_range_m: r.l_m,
                            rows: CROSSING_ROWS,
                            from,
                            to: (from + per).min(CROSSING_ROWS),
                        })
                    })
                    .collect();
                self.crossing_bands = vec![Vec::new(); tasks.len()];
                self.lines = JobTasks::start("Boundaries", tasks);
            }
        }
    }

    /// Takes the boundaries' tasks' outputs: the curves, or a band's crossings (the lines
    /// rebuilt from every band's, in row order).
    fn apply_lines(&mut self, out: Vec<(usize, TaskOutput)>) {
        let mut bands_changed = false;
        for (k, o) in out {
            match o {
                TaskOutput::Boundaries(b) => self.boundaries = b,
                TaskOutput::CrossingRows(xs) => {
                    if let Some(band) = self.crossing_bands.get_mut(k) {
                        *band = xs;
                        bands_changed = true;
                    }
                }
                _ => {}
            }
        }
        if let (true, ChartKey::Rig(r)) = (bands_changed, self.key) {
            self.crossings = self.crossing_bands.concat();
            self.crossing_lines = crossing_lines(
                &self.crossings,
                r.v_m_per_s.1 - r.v_m_per_s.0,
                RowGrid::centred(r.l_m, CROSSING_ROWS),
            );
        }
    }

    /// Advances the work: with workers ready in `pool`, hands the refinement's rows to them in
    /// bands (and does only the rig's crossing rows here); else counts rows here for at most
    /// `budget`. True while it needs frames here (work to do on this thread, or a refinement
    /// not yet handed out); bands out in the pool come back through [`Self::receive`], their
    /// reports waking the frame ([`WorkerPool::set_waker`]). [`Self::pending`] says whether
    /// any work remains.
    pub fn advance(&mut self, budget: Duration, pool: &mut WorkerPool) -> bool {
        let start = Instant::now();
        if pool.ready() > 0 {
            self.dispatch(pool);
        }
        // the boundaries first (the view needs them; in the pool, or here), then the finer grid
        self.start_lines();
        let (lines_here, out) = self.lines.advance(budget, pool);
        self.apply_lines(out);
        loop {
            if start.elapsed() >= budget {
                break;
            }
            if pool.ready() > 0 || !self.in_flight.is_empty() {
                // the pool's bands come back through `receive`; rows it has not taken yet
                // are not counted here as well
                if pool.ready() > 0 || !self.count_here(2) {
                    break;
                }
            } else if !self.count_here(2) {
                break;
            }
            if start.elapsed() >= budget {
                break;
            }
        }
        let all_out =
            |c: &Option<StabilityChart>| c.as_ref().is_none_or(StabilityChart::all_handed_out);
        let waiting_on_pool = pool.ready() > 0
            && !self.in_flight.is_empty()
            && all_out(&self.working)
            && (self.level + 1 >= self.levels.len()
                || (self.ahead.is_some() && all_out(&self.ahead)));
        (self.working.is_some() && !waiting_on_pool) || lines_here || self.lines.waiting()
    }

    /// Whether any work remains (here or in the pool).
    pub fn pending(&self) -> bool {
        self.working.is_some() || self.lines_pending()
    }

    /// Whether the boundaries' curves or the rig chart's crossings are still to come.
    pub fn lines_pending(&self) -> bool {
        self.error.is_none() && (!self.lines_started || self.lines.pending())
    }

    /// Counts up to `rows` rows here; false when there was none to count (no refinement in
    /// progress, or every row of it handed out).
    fn count_here(&mut self, rows: usize) -> bool {
        let Some(chart) = self.working.as_mut() else {
            return false;
        };
        let counted = chart.compute_rows(rows);
        self.promote_if_complete();
        counted > 0
    }

    /// Hands the refinement's rows to the pool, all of them at once in [`BANDS_PER_LEVEL`]
    /// bands (the pool feeds its workers from its queue as they finish, between frames too; a
    /// restarted chart's waiting bands are dropped from the queue).
    fn dispatch(&mut self, pool: &mut WorkerPool) {
        let Some(chart) = self.working.as_mut() else {
            return;
        };
        hand_out(chart, false, pool, self.job_id, &mut self.in_flight);
        if !chart.all_handed_out() || self.level + 1 >= self.levels.len() {
            return;
        }
        if self.ahead.is_none() {
            self.ahead = self.chart(self.levels[self.level + 1]).ok();
        }
        if let Some(next) = self.ahead.as_mut() {
            hand_out(next, true, pool, self.job_id, &mut self.in_flight);
        }
    }

    /// Takes this job's bands among the pool's finished tasks (the others' are not its own); a
    /// lost band is handed out again; and its boundaries' tasks' reports.
    pub fn receive(&mut self, reports: &[Report], pool: &mut WorkerPool) {
        let out = self.lines.receive(reports, pool);
        self.apply_lines(out);
        for Report {
            id, result, busy_s, ..
        } in reports.iter().filter(|r| r.last)
        {
            let Some(k) = self.in_flight.iter().position(|(i, _, _)| i == id) else {
                continue;
            };
            self.pool_busy_s += busy_s;
            let (_, first, ahead) = self.in_flight.swap_remove(k);
            let chart = if ahead {
                self.ahead.as_mut()
            } else {
                self.working.as_mut()
            };
            let Some(chart) = chart else {
                continue;
            };
            match result {
                Ok(TaskOutput::ChartBand(out)) => chart.put_band(out.clone()),
                // a lost band (or an answer that is not a band) is handed out again
                Ok(_) | Err(_) => chart.release_band(first),
            }
        }
        self.promote_if_complete();
    }

    /// Whether the pool's task `id` is one of this job's.
    pub fn owns(&self, id: u64) -> bool {
        self.in_flight.iter().any(|(i, _, _)| *i == id) || self.lines.owns(id)
    }

    /// Shows the refinement once complete and starts the next (the one ahead, if the pool has
    /// it already).
    fn promote_if_complete(&mut self) {
        while self.working.as_ref().is_some_and(|c| c.is_complete()) {
            self.shown = self.working.take();
            // the bands ahead are now the current refinement's
            self.in_flight.retain(|(_, _, ahead)| *ahead);
            for b in &mut self.in_flight {
                b.2 = false;
            }
            self.generation += 1;
            if self.level + 1 < self.levels.len() {
                self.level += 1;
                match self.ahead.take() {
                    Some(next) => self.working = Some(next),
                    None => self.start_level(),
                }
            } else {
                self.finished_after_s = Some(self.started.elapsed().as_secs_f64());
            }
        }
    }

    /// Progress of the refinement in progress (0..1), `None` when done.
    pub fn progress(&self) -> Option<(usize, f32)> {
        self.working
            .as_ref()
            .map(|c| (self.levels[self.level], c.progress()))
    }
}
