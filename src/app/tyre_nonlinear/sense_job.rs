//! The senses of a tyre chart's Hopf boundaries for the page (issue 10), all of it tasks of the
//! worker pool (issue 20; stepped here under the frame budget where the page has no workers): the
//! points along the linear boundaries ([`Task::SenseMarks`]: [`sense_marks`] for a (V, L) chart,
//! [`plane_sense_marks`] for the rig's (v, l) chart), then one task per point ([`Task::Sense`]:
//! the meshed contact line's Hopf point next to the linear one and the sense of its first orbit),
//! then, once every sense is known, the Bautin search ([`Task::Bautin`]). The page uses a coarse
//! mesh ([`PAGE_MESH`]) so that one point stays short (0.04 s natively, measured on the string's
//! and the rig's charts); restarted when the chart changes.
//!
//! The bistable zones need each point's branch followed to its folds: 1–18 s per point at mesh 40
//! natively (measured on the string's and the rig's charts), so the page does it only when asked
//! ("bistable zones"), after every sense is known, for every point with a sense (a zone can lie
//! beyond the fold of a supercritical branch too, as at the rig's l = 0.3 m), one task per point
//! ([`Task::ZoneBranch`]: its start costs about a sense point, each continuation point ≈ 0.1 s
//! natively), the workers taking one each.
//!
//! [`sense_marks`]: crate::orbit::chart_sense::sense_marks
//! [`plane_sense_marks`]: crate::orbit::plane_sense::plane_sense_marks

use crate::app::state::explorer_state::{ChartKey, ExplorerState};
use crate::app::tasks::{JobTasks, PoolJob};
pub use crate::job::SenseTarget;
use crate::job::{
    BautinTask, SenseMark, SensePointTask, SenseResult, SensedMark, Task, TaskOutput,
    ZoneBranchTask,
};
use crate::orbit::bautin::BautinPoint;
use crate::orbit::bistable::Polygon;
use crate::orbit::chart_sense::{ChartSenseSpec, SensePoint, bistable_zones};
use crate::orbit::criticality::Sense;
use crate::orbit::plane_sense::PlaneSenseSpec;
use crate::orbit::sense_error::SenseError;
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
    /// Its tasks, their figures (busy time, longest step, wall time) and its error.
    pub tasks: JobTasks,
    /// What each task (by index) is.
    task_of: Vec<SenseTask>,
    /// The boundary points, those [`Self::sensed`] with their sense (or error).
    pub points: Vec<SensePoint>,
    /// Each point's sense once known (the pool's come back in any order).
    results: Vec<Option<SenseResult>>,
    /// Points computed.
    pub done: usize,
    /// The sensed points in order along their curves (refreshed when one is added, for the
    /// zones and the view).
    pub sensed_in_order: Vec<SensePoint>,
    /// Whether the bistable zones are wanted (every sensed point's branch followed).
    pub zones_wanted: bool,
    /// The points whose branches are followed (indices into `points`), once every sense is known.
    pub zone_queue: Vec<usize>,
    /// Whether their tasks have been started.
    zones_started: bool,
    /// Branches followed so far.
    pub zone_done: usize,
    /// The Bautin points found (l₁ = 0 on a Hopf curve).
    pub bautin_points: Vec<BautinPoint>,
    /// The bistable zones of the points computed, in chart coordinates.
    pub zones: Vec<Polygon>,
    /// Bumped on every restart.
    pub restarts: u64,
}

/// What one of the job's tasks is.
#[derive(Clone, Copy)]
enum SenseTask {
    /// The points along the boundaries.
    Marks,
    /// Point `i`'s sense.
    Point(usize),
    /// The Bautin search.
    Bautin,
    /// Point `i`'s zone branch.
    Zone(usize),
}

impl SenseJob {
    /// Restarts for the state's chart unless it already computes it; takes the state's wish for
    /// the bistable zones (their branches start once every sense is known).
    pub fn sync(&mut self, state: &ExplorerState) {
        let t = target_of(state);
        if t != self.target {
            self.restart(t);
        }
        self.zones_wanted = state.zones_on;
        self.start_zones();
    }

    fn restart(&mut self, target: Option<SenseTarget>) {
        *self = SenseJob {
            target,
            restarts: self.restarts + 1,
            zones_wanted: self.zones_wanted,
            ..SenseJob::default()
        };
        if let Some(t) = target {
            self.tasks = JobTasks::start("Senses", vec![Task::SenseMarks(t)]);
            self.task_of.push(SenseTask::Marks);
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

    /// (branches followed, branches in all) of the bistable zones; `None` before every sense is
    /// known or when the zones are not wanted.
    pub fn zone_progress(&self) -> Option<(usize, usize)> {
        (self.zones_wanted && self.zones_started).then_some((self.zone_done, self.zone_queue.len()))
    }

    /// The points that hold their sense (or its error).
    pub fn sensed_points(&self) -> impl Iterator<Item = &SensePoint> {
        self.points
            .iter()
            .zip(&self.results)
            .filter_map(|(p, r)| r.is_some().then_some(p))
    }

    /// The sensed points as the Bautin and zone tasks carry them.
    fn sensed_mark(&self, i: usize) -> Option<SensedMark> {
        Some(SensedMark {
            mark: SenseMark::of(self.points.get(i)?),
            result: self.results.get(i)?.clone()?,
        })
    }

    /// Adds a task of kind `what`.
    fn push(&mut self, task: Task, what: SenseTask) {
        if self.tasks.push(task).is_some() {
            self.task_of.push(what);
        }
    }

    /// The points along the boundaries are known: one task per point.
    fn marks_found(&mut self, t: SenseTarget, marks: Vec<SenseMark>) {
        if !self.points.is_empty() {
            return;
        }
        self.points = marks.iter().map(SenseMark::point).collect();
        self.results = vec![None; marks.len()];
        for (i, mark) in marks.into_iter().enumerate() {
            let task = Task::Sense(SensePointTask { target: t, mark });
            self.push(task, SenseTask::Point(i));
        }
    }

    /// Point `i`'s sense is known; once every one is, the Bautin search and the zones' queue.
    fn sensed(&mut self, t: SenseTarget, i: usize, r: SenseResult) {
        let Some(pt) = self.points.get_mut(i) else {
            return;
        };
        if self.results[i].is_some() {
            return;
        }
        r.clone().apply(pt);
        self.results[i] = Some(r);
        self.done += 1;
        if self.done < self.points.len() {
            return;
        }
        let points = (0..self.points.len())
            .filter_map(|i| self.sensed_mark(i))
            .collect();
        self.push(
            Task::Bautin(BautinTask { target: t, points }),
            SenseTask::Bautin,
        );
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
        self.start_zones();
    }

    /// Starts the zones' branches once they are wanted and every sense is known (once).
    fn start_zones(&mut self) {
        let Some(t) = self.target else {
            return;
        };
        if !self.zones_wanted || self.zones_started || self.done < self.points.len() {
            return;
        }
        if self.points.is_empty() {
            return;
        }
        self.zones_started = true;
        for k in 0..self.zone_queue.len() {
            let i = self.zone_queue[k];
            if let Some(point) = self.sensed_mark(i) {
                let task = Task::ZoneBranch(ZoneBranchTask { target: t, point });
                self.push(task, SenseTask::Zone(i));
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

impl PoolJob for SenseJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        let Some(t) = self.target else {
            return;
        };
        if out.is_empty() {
            return;
        }
        for (k, o) in out {
            match (o, self.task_of.get(k).copied()) {
                (TaskOutput::SenseMarks(m), Some(SenseTask::Marks)) => self.marks_found(t, m),
                (TaskOutput::Sense(r), Some(SenseTask::Point(i))) => self.sensed(t, i, r),
                (TaskOutput::Bautin(found), Some(SenseTask::Bautin)) => self.bautin_points = found,
                (TaskOutput::ZoneBranch(Some(z)), Some(SenseTask::Zone(i))) => {
                    if let Some(pt) = self.points.get_mut(i) {
                        pt.branch = z.branch;
                        if let Some(e) = z.error {
                            pt.error = Some(SenseError::Elsewhere(e));
                        }
                        self.zone_done += 1;
                    }
                }
                _ => {}
            }
        }
        self.sensed_in_order = self.sensed_points().cloned().collect();
        self.zones = bistable_zones(&self.sensed_in_order);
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
