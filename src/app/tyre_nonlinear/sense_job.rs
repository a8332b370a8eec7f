//! The senses of a tyre chart's Hopf boundaries for the page (issue 10): the points along the
//! linear boundaries ([`sense_marks`] for a (V, L) chart, [`plane_sense_marks`] for the rig's
//! (v, l) chart), then one point per step ([`sense_at`], [`plane_sense_at`]: the meshed contact
//! line's Hopf point next to the linear one and the sense of its first orbit), under the frame
//! budget. The page uses a coarse mesh ([`PAGE_MESH`]) so that one step stays short (0.04 s
//! natively, measured on the string's and the rig's charts); restarted when the chart changes.
//!
//! The bistable zones need each point's branch followed to its folds: 1–18 s per point at mesh 40
//! natively (measured on the string's and the rig's charts), so the page does it only when asked
//! ("bistable zones"), after every sense is known, for every point with a sense (a zone can lie
//! beyond the fold of a supercritical branch too, as at the rig's l = 0.3 m), one continuation
//! point per step ([`BranchScan`]: its start costs about a sense point, each point ≈ 0.1 s natively).

use crate::app::pool::WorkerPool;
use crate::app::state::explorer_state::{ChartKey, ExplorerState};
use crate::job::Report;
pub use crate::job::SenseTarget;
use crate::job::{SenseMark, SensePointTask, Task, TaskOutput};
use crate::orbit::bautin::{BautinPoint, BautinSearch};
use crate::orbit::bistable::Polygon;
use crate::orbit::chart_sense::{BranchScan, ChartSenseSpec, SensePoint, bistable_zones};
use crate::orbit::criticality::Sense;
use crate::orbit::plane_sense::PlaneSenseSpec;
use crate::orbit::sense_error::SenseError;
use web_time::{Duration, Instant};

/// Mesh intervals of the contact line in the page's senses (the CLI's default is 100).
pub const PAGE_MESH: usize = 40;
/// Points along the Hopf boundaries.
pub const PAGE_POINTS: usize = 30;
/// Rows of the rig chart whose crossings give the boundary points.
pub const PAGE_ROWS: usize = 40;

/// The target of the state's chart (a tyre model's), at [`PAGE_MESH`], without folds.
pub fn target_of(state: &ExplorerState) -> Option<SenseTarget> {
    if !state.params.kind.is_tyre() {
        return None;
    }
    Some(match state.chart_key() {
        ChartKey::Rig(r) => SenseTarget::Plane(PlaneSenseSpec {
            rows: PAGE_ROWS,
            mesh: PAGE_MESH,
            folds: false,
            check_orbit: false,
            ..PlaneSenseSpec::new(r.plane(), r.v_m_per_s, r.l_m, PAGE_POINTS)
        }),
        ChartKey::Dimensionless(base, w) => SenseTarget::Chart(ChartSenseSpec {
            mesh: PAGE_MESH,
            folds: false,
            check_orbit: false,
            half_contact_m: state.sim.half_contact_m,
            stiffness_n_per_m2: state.sim.stiffness_n_per_m2,
            omega_n_rad_per_s: state.sim.omega_n_rad_per_s,
            // the boundaries start at V > 0
            ..ChartSenseSpec::new(base, (w.v.0.max(0.01 * w.v.1), w.v.1), w.l, PAGE_POINTS)
        }),
    })
}

/// Progressive senses of one chart.
#[derive(Default)]
pub struct SenseJob {
    target: Option<SenseTarget>,
    /// The boundary points, those [`Self::sensed`] with their sense (or error).
    pub points: Vec<SensePoint>,
    /// Which points hold their sense (the pool's come back in any order).
    pub sensed: Vec<bool>,
    /// Points computed.
    pub done: usize,
    /// Points out in the pool: task id and index.
    in_flight: Vec<(u64, usize)>,
    /// Its number in the pool's queue (a new one on every restart).
    job_id: u64,
    /// The sensed points in order along their curves (refreshed when one is added, for the
    /// zones and the view).
    pub sensed_in_order: Vec<SensePoint>,
    /// Whether the bistable zones are wanted (every sensed point's branch followed).
    pub zones_wanted: bool,
    /// The points whose branches are followed (indices into `points`).
    pub zone_queue: Vec<usize>,
    /// Branches followed so far.
    pub zone_done: usize,
    /// The branch being followed, one continuation point per step.
    branch: Option<BranchScan>,
    /// The search for Bautin points (a (V, L) chart's, after every sense is known).
    bautin: Option<BautinSearch>,
    /// Whether the Bautin search has ended (or does not apply).
    bautin_done: bool,
    /// The Bautin points found (l₁ = 0 on a Hopf curve).
    pub bautin_points: Vec<BautinPoint>,
    /// The bistable zones of the points computed, in chart coordinates.
    pub zones: Vec<Polygon>,
    /// Why there are no senses, for a notice.
    pub error: Option<String>,
    /// Bumped on every restart.
    pub restarts: u64,
    /// Time spent in the steps [s].
    pub busy_s: f64,
    /// Longest step (one point) [s].
    pub max_step_s: f64,
    started: Option<Instant>,
    /// Wall time from the restart to the last point [s].
    pub finished_after_s: Option<f64>,
}

impl SenseJob {
    /// Restarts for the state's chart unless it already computes it; takes the state's wish for
    /// the bistable zones.
    pub fn sync(&mut self, state: &ExplorerState) {
        let t = target_of(state);
        if t != self.target {
            self.restart(t);
        }
        self.zones_wanted = state.zones_on;
    }

    fn restart(&mut self, target: Option<SenseTarget>) {
        self.target = target;
        self.job_id = crate::app::tasks::task_queue::new_job_id();
        self.points.clear();
        self.sensed.clear();
        self.sensed_in_order.clear();
        self.in_flight.clear();
        self.zones.clear();
        self.done = 0;
        self.zone_queue.clear();
        self.zone_done = 0;
        self.branch = None;
        self.bautin = None;
        self.bautin_done = false;
        self.bautin_points.clear();
        self.busy_s = 0.0;
        self.max_step_s = 0.0;
        self.started = Some(Instant::now());
        self.finished_after_s = None;
        self.restarts += 1;
        self.error = None;
        if let Some(t) = &self.target {
            match t.marks() {
                Ok(p) => {
                    self.sensed = vec![false; p.len()];
                    self.points = p;
                }
                Err(e) => self.error = Some(format!("Senses: {e}")),
            }
        }
    }

    /// The target computed.
    pub fn target(&self) -> Option<&SenseTarget> {
        self.target.as_ref()
    }

    /// Whether the chart is the rig's (v, l) one.
    pub fn is_plane(&self) -> bool {
        matches!(self.target, Some(SenseTarget::Plane(_)))
    }

    /// Whether points are left (senses, the Bautin search, or branches of wanted zones).
    pub fn pending(&self) -> bool {
        self.target.is_some()
            && (self.done < self.points.len()
                || !self.bautin_done
                || (self.zones_wanted && self.zone_done < self.zone_queue.len()))
    }

    /// (branches followed, branches in all) of the bistable zones; `None` before every sense is
    /// known or when the zones are not wanted.
    pub fn zone_progress(&self) -> Option<(usize, usize)> {
        (self.zones_wanted && self.done == self.points.len() && self.target.is_some())
            .then_some((self.zone_done, self.zone_queue.len()))
    }

    /// The points that hold their sense (or its error).
    pub fn sensed_points(&self) -> impl Iterator<Item = &SensePoint> {
        self.points
            .iter()
            .zip(&self.sensed)
            .filter_map(|(p, &s)| s.then_some(p))
    }

    /// Computes while `budget` is not spent: with workers ready in `pool` the senses go to them,
    /// one point per task, all at once (the Bautin search and the zones' branches, which follow
    /// from every sense, run here); without, one point per step here (a point, once begun, runs
    /// to its end). True while work is left.
    pub fn advance(&mut self, budget: Duration, pool: &mut WorkerPool) -> bool {
        let Some(t) = self.target else {
            return false;
        };
        if pool.ready() > 0 {
            self.dispatch(&t, pool);
        }
        let start = Instant::now();
        let mut stepped = false;
        while self.pending() && start.elapsed() < budget {
            let s = Instant::now();
            if self.done < self.points.len() {
                if pool.ready() > 0 || !self.sense_one_here(&t) {
                    // the pool's points come back through `receive`
                    break;
                }
            } else if !self.bautin_done {
                self.bautin_step(&t);
            } else {
                self.zone_step(&t);
            }
            self.max_step_s = self.max_step_s.max(s.elapsed().as_secs_f64());
            stepped = true;
        }
        if stepped {
            self.busy_s += start.elapsed().as_secs_f64();
            self.after_progress();
        }
        // the points out in the pool come back through `receive`, their reports waking the frame
        let waiting_on_pool = pool.ready() > 0 && self.done < self.points.len();
        self.pending() && !waiting_on_pool
    }

    /// Hands every point not yet sensed nor out to the pool.
    fn dispatch(&mut self, t: &SenseTarget, pool: &mut WorkerPool) {
        for i in 0..self.points.len() {
            if self.sensed[i] || self.in_flight.iter().any(|(_, k)| *k == i) {
                continue;
            }
            let task = Task::Sense(SensePointTask {
                target: *t,
                mark: SenseMark::of(&self.points[i]),
            });
            let id = pool.submit(task, self.job_id);
            self.in_flight.push((id, i));
        }
    }

    /// Takes this job's points among the pool's finished tasks; a lost one is computed again.
    pub fn receive(&mut self, reports: &[Report]) {
        let mut got = false;
        for Report { id, result, .. } in reports.iter().filter(|r| r.last) {
            let Some(k) = self.in_flight.iter().position(|(i, _)| i == id) else {
                continue;
            };
            let (_, i) = self.in_flight.swap_remove(k);
            if let Ok(TaskOutput::Sense(r)) = result
                && let Some(pt) = self.points.get_mut(i)
                && !self.sensed[i]
            {
                r.clone().apply(pt);
                self.mark_sensed(i);
                got = true;
            }
        }
        if got {
            self.after_progress();
        }
    }

    /// Whether the pool's task `id` is one of this job's.
    pub fn owns(&self, id: u64) -> bool {
        self.in_flight.iter().any(|(i, _)| *i == id)
    }

    /// Senses the first point neither sensed nor out, here; false if there is none.
    fn sense_one_here(&mut self, t: &SenseTarget) -> bool {
        let out = |i: usize| self.in_flight.iter().any(|(_, k)| *k == i);
        let Some(i) = (0..self.points.len()).find(|&i| !self.sensed[i] && !out(i)) else {
            return false;
        };
        let pt = &mut self.points[i];
        if let Err(e) = t.sense(pt) {
            pt.error = Some(e);
        }
        self.mark_sensed(i);
        true
    }

    /// Counts point `i` as sensed; once all are, queues the zones' branches.
    fn mark_sensed(&mut self, i: usize) {
        self.sensed[i] = true;
        self.done += 1;
        if self.done == self.points.len() {
            // the subcritical points first (their zones lie next to the boundary)
            let pts = &self.points;
            let of = |want: Sense| -> Vec<usize> {
                (0..pts.len())
                    .filter(|&i| pts[i].sense == Some(want))
                    .collect()
            };
            let mut q = of(Sense::Subcritical);
            q.extend(of(Sense::Supercritical));
            q.extend(of(Sense::Undecided));
            self.zone_queue = q;
        }
    }

    /// One step of the current zone branch: its start, a continuation point, or its end.
    fn zone_step(&mut self, t: &SenseTarget) {
        let i = self.zone_queue[self.zone_done];
        match self.branch.as_mut() {
            None => match t.branch_at(&self.points[i]) {
                Ok(b) => self.branch = Some(b),
                Err(e) => {
                    self.points[i].error = Some(SenseError::Branch(Box::new(e)));
                    self.zone_done += 1;
                }
            },
            Some(b) => {
                if !b.step()
                    && let Some(b) = self.branch.take()
                {
                    self.points[i].branch = Some(b.finish());
                    self.zone_done += 1;
                }
            }
        }
    }

    /// The zones of the points so far, and the finish time once nothing is left.
    fn after_progress(&mut self) {
        self.sensed_in_order = self.sensed_points().cloned().collect();
        self.zones = bistable_zones(&self.sensed_in_order);
        if !self.pending() && self.finished_after_s.is_none() {
            self.finished_after_s = self.started.map(|s| s.elapsed().as_secs_f64());
        }
    }

    /// One step of the Bautin search: its start (the brackets of opposite senses), or one l₁ of
    /// a bisection.
    fn bautin_step(&mut self, t: &SenseTarget) {
        match self.bautin.as_mut() {
            None => {
                let search = match t {
                    SenseTarget::Chart(spec) => BautinSearch::new(spec, &self.points),
                    SenseTarget::Plane(spec) => Ok(BautinSearch::for_plane(spec, &self.points)),
                };
                match search {
                    Ok(b) => {
                        self.bautin_done = b.remaining() == 0;
                        self.bautin = Some(b);
                    }
                    Err(_) => self.bautin_done = true,
                }
            }
            Some(b) => {
                if !b.step() {
                    self.bautin_done = true;
                }
                self.bautin_points = b.found.clone();
            }
        }
    }

    /// (supercritical, subcritical, without a sense) among the points computed.
    pub fn counts(&self) -> (usize, usize, usize) {
        let n = |s: Sense| self.sensed_points().filter(|p| p.sense == Some(s)).count();
        let (sup, sub) = (n(Sense::Supercritical), n(Sense::Subcritical));
        (sup, sub, self.done - sup - sub)
    }
}

/// Neighbours farther apart than this many times the median spacing of neighbours (in the
/// window's scale) are not joined: on the rig's chart "curve k" is the k-th crossing of each
/// row, which jumps between boundaries where a row's number of crossings changes.
const JUMP: f64 = 3.0;

/// Runs of one sense along each curve: (sense, points), neighbouring runs sharing the midpoint
/// of the stretch where the sense changes. Points without a sense, a change of curve and a jump
/// (see [`JUMP`]) end a run.
pub fn sense_runs(points: &[SensePoint]) -> Vec<(Sense, Vec<[f64; 2]>)> {
    let span = |f: fn(&SensePoint) -> f64| {
        let (lo, hi) = points
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        (hi - lo).max(1e-12)
    };
    let (sv, sl) = (span(|p| p.v), span(|p| p.l));
    let gap = |a: &SensePoint, b: &SensePoint| {
        (((a.v - b.v) / sv).powi(2) + ((a.l - b.l) / sl).powi(2)).sqrt()
    };
    let mut gaps: Vec<f64> = points
        .windows(2)
        .filter(|w| w[0].curve == w[1].curve)
        .map(|w| gap(&w[0], &w[1]))
        .collect();
    gaps.sort_by(f64::total_cmp);
    let limit = JUMP * gaps.get(gaps.len() / 2).copied().unwrap_or(f64::INFINITY);
    let mut out: Vec<(Sense, Vec<[f64; 2]>)> = Vec::new();
    let mut prev: Option<&SensePoint> = None;
    for p in points {
        let same_curve = prev.is_some_and(|q| q.curve == p.curve && gap(q, p) <= limit);
        match (p.sense, prev.and_then(|q| q.sense).filter(|_| same_curve)) {
            (Some(s), Some(t)) if s == t => {
                if let Some(run) = out.last_mut() {
                    run.1.push([p.v, p.l]);
                }
            }
            (Some(s), Some(_)) => {
                let q = prev.map_or([p.v, p.l], |q| [q.v, q.l]);
                let mid = [0.5 * (q[0] + p.v), 0.5 * (q[1] + p.l)];
                if let Some(run) = out.last_mut() {
                    run.1.push(mid);
                }
                out.push((s, vec![mid, [p.v, p.l]]));
            }
            (Some(s), None) => out.push((s, vec![[p.v, p.l]])),
            (None, _) => {}
        }
        prev = Some(p);
    }
    out
}
