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

use crate::app::state::explorer_state::{ChartKey, ExplorerState};
use crate::orbit::bautin::{BautinPoint, BautinSearch};
use crate::orbit::bistable::Polygon;
use crate::orbit::chart_sense::{
    BranchScan, ChartSenseSpec, SensePoint, bistable_zones, sense_at, sense_marks,
};
use crate::orbit::criticality::Sense;
use crate::orbit::plane_sense::{PlaneSenseSpec, plane_sense_at, plane_sense_marks};
use crate::orbit::sense_error::SenseError;
use web_time::{Duration, Instant};

/// Mesh intervals of the contact line in the page's senses (the CLI's default is 100).
pub const PAGE_MESH: usize = 40;
/// Points along the Hopf boundaries.
pub const PAGE_POINTS: usize = 30;
/// Rows of the rig chart whose crossings give the boundary points.
pub const PAGE_ROWS: usize = 40;

/// What the senses are computed for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SenseTarget {
    /// A dimensionless (V, L) chart with Table 4.1's (or the simulated tyre's) a, k, ω_n.
    Chart(ChartSenseSpec),
    /// The rig's (v, l) chart.
    Plane(PlaneSenseSpec),
}

impl SenseTarget {
    /// The target of the state's chart (a tyre model's), at [`PAGE_MESH`], without folds.
    pub fn of(state: &ExplorerState) -> Option<Self> {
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

    fn marks(&self) -> Result<Vec<SensePoint>, SenseError> {
        match self {
            SenseTarget::Chart(s) => sense_marks(s),
            SenseTarget::Plane(s) => plane_sense_marks(s),
        }
    }

    /// The branch of a computed point, to be stepped.
    fn branch_at(&self, pt: &SensePoint) -> Result<BranchScan, SenseError> {
        match self {
            SenseTarget::Chart(s) => BranchScan::at_chart_point(s, pt),
            SenseTarget::Plane(s) => BranchScan::at_plane_point(s, pt),
        }
    }

    fn sense(&self, pt: &mut SensePoint) -> Result<(), SenseError> {
        match self {
            SenseTarget::Chart(s) => sense_at(s, pt),
            SenseTarget::Plane(s) => plane_sense_at(s, pt),
        }
    }
}

/// Progressive senses of one chart.
#[derive(Default)]
pub struct SenseJob {
    target: Option<SenseTarget>,
    /// The boundary points, those before [`Self::done`] with their sense (or error).
    pub points: Vec<SensePoint>,
    /// Points computed.
    pub done: usize,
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
        let t = SenseTarget::of(state);
        if t != self.target {
            self.restart(t);
        }
        self.zones_wanted = state.zones_on;
    }

    fn restart(&mut self, target: Option<SenseTarget>) {
        self.target = target;
        self.points.clear();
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
                Ok(p) => self.points = p,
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

    /// Computes points while `budget` is not spent (a point, once begun, runs to its end); true
    /// while points are left.
    pub fn advance(&mut self, budget: Duration) -> bool {
        let Some(t) = self.target else {
            return false;
        };
        let start = Instant::now();
        let mut stepped = false;
        while self.pending() && start.elapsed() < budget {
            let s = Instant::now();
            if self.done < self.points.len() {
                let pt = &mut self.points[self.done];
                if let Err(e) = t.sense(pt) {
                    pt.error = Some(e);
                }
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
            } else if !self.bautin_done {
                self.bautin_step(&t);
            } else {
                // one step of the current branch: its start, a continuation point, or its end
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
            self.max_step_s = self.max_step_s.max(s.elapsed().as_secs_f64());
            stepped = true;
        }
        if stepped {
            self.busy_s += start.elapsed().as_secs_f64();
            self.zones = bistable_zones(&self.points[..self.done]);
            if !self.pending() {
                self.finished_after_s = self.started.map(|s| s.elapsed().as_secs_f64());
            }
        }
        self.pending()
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
        let pts = &self.points[..self.done];
        let n = |s: Sense| pts.iter().filter(|p| p.sense == Some(s)).count();
        let (sup, sub) = (n(Sense::Supercritical), n(Sense::Subcritical));
        (sup, sub, pts.len() - sup - sub)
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
