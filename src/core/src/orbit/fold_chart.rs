//! The (v, l) chart of Fig 3.8 at one b_l: the Hopf boundary with its sense, the fold curves of
//! cycles and the bistable region, computed a slice at a time. The job is generic over the model
//! family ([`StudyFamily`]) and its two chart parameters; [`FoldChartJob::new`] runs it on the
//! rigid wheel.

use super::bistable::{
    Polygon, column_crossings, column_intervals, equilibrium_stable, stable_cycle_found,
    stack_columns,
};
use super::branch::{Branch, BranchEnd, BranchPoint, BranchSettings, passes_through};
use super::census::{crossing_section, cycle_of, settle};
use super::flow::FlowSettings;
use super::fold::{FoldCurve, FoldPoint, FoldSpan, FoldTracer, refine_fold};
use super::hopf::{branch_from_hopf, find_hopf_points};
use super::rigid::{RigidFamily, param};
use super::shooting::{ORBIT_NEWTON, solve_orbit_on};
use super::study::StudyFamily;
use super::trolley::trolley;
use crate::continuation::EvalError;
use serde::Serialize;
use std::collections::VecDeque;

/// A point of the Hopf boundary in (v, l).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct HopfMark {
    /// v [m/s].
    pub v_m_per_s: f64,
    /// l [m].
    pub l_m: f64,
    /// Hopf frequency [Hz].
    pub frequency_hz: f64,
    /// Δ > 0 (3.34): subcritical.
    pub subcritical: Option<bool>,
}

/// The (v, l) chart of Fig 3.8 at one b_l.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FoldChart {
    /// The Hopf boundary, column by column.
    pub hopf: Vec<HopfMark>,
    /// Fold curves of cycles.
    pub folds: Vec<FoldCurve>,
    /// The bistable region(s).
    pub bistable: Vec<Polygon>,
    /// What failed on the way (the rest was kept).
    pub notes: Vec<String>,
}

/// The window and resolution of a [`FoldChartJob`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FoldChartSpec {
    /// b_l [N s/m].
    pub bl_ns_per_m: f64,
    /// k_l [N/m].
    pub kl_n_per_m: f64,
    /// v window [m/s].
    pub v_m_per_s: (f64, f64),
    /// l window [m].
    pub l_m: (f64, f64),
    /// Columns for the Hopf boundary and the region.
    pub columns: usize,
    /// Columns of v where cycles are looked for to seed the fold curves.
    pub seed_columns: usize,
}

impl FoldChartSpec {
    /// Fig 3.8's window (v 0–8 m/s, l 0–0.1 m) at b_l.
    pub fn fig_3_8(bl_ns_per_m: f64) -> Self {
        FoldChartSpec {
            bl_ns_per_m,
            kl_n_per_m: 100.0,
            v_m_per_s: (0.05, 8.0),
            l_m: (0.001, 0.1),
            columns: 40,
            seed_columns: 4,
        }
    }

    /// The window and resolution checked, then the rigid wheel at the window's corner.
    /// Checks the window and the trolley's b_l, k_l (the accepted ranges in the error), and gives
    /// the trolley's family.
    pub fn validate(&self) -> Result<RigidFamily, EvalError> {
        let (v0, v1) = self.v_m_per_s;
        let (l0, l1) = self.l_m;
        let ok = [v0, v1, l0, l1, self.bl_ns_per_m, self.kl_n_per_m]
            .iter()
            .all(|x| x.is_finite())
            && v0 > 0.0
            && v1 > v0
            && v1 <= 100.0
            && l0 > 0.0
            && l1 > l0
            && l1 <= 2.0
            && (2..=400).contains(&self.columns)
            && (1..=32).contains(&self.seed_columns);
        if ok {
            RigidFamily::new(trolley(v0, l0, self.bl_ns_per_m, self.kl_n_per_m))
        } else {
            Err(EvalError(format!(
                "fold chart window v {:?} m/s, l {:?} m with {} columns, {} seed columns: need 0 < v_min < v_max ≤ 100, 0 < l_min < l_max ≤ 2, 2–400 columns, 1–32 seed columns",
                self.v_m_per_s, self.l_m, self.columns, self.seed_columns
            )))
        }
    }
}

/// A_ψ [rad] at which the fold chart's seed branches stop (75°: the folds of Figs 3.7–3.10 lie
/// below 1.3 rad; beyond, each shot costs up to ten times the integrator steps).
pub const SEED_AMPLITUDE_MAX_RAD: f64 = 1.35;

enum Task<F: StudyFamily> {
    Hopf(usize),
    SeedHopf(f64),
    SeedSimulation(f64, Vec<f64>),
    /// A branch, and the other direction from its start, run only if the first does not close.
    Run(Box<Branch<F>>, Option<Box<Branch<F>>>),
    Refine(Box<Branch<F>>, usize),
    Trace(Box<FoldTracer<F>>),
    Column(usize),
}

/// The Fig 3.8 chart, computed a slice at a time: columns of the first chart parameter (v),
/// each searched along the second (l).
pub struct FoldChartJob<F: StudyFamily = RigidFamily> {
    /// The window and resolution (its b_l, k_l only pick the rigid wheel in [`Self::new`]).
    spec: FoldChartSpec,
    /// The family at the window's corner.
    base: F,
    /// The chart's parameters: (the columns' v, the rows' l).
    plane: (usize, usize),
    eq: Vec<f64>,
    tasks: VecDeque<Task<F>>,
    chart: FoldChart,
    columns: Vec<Vec<(f64, f64)>>,
    hopf_by_column: Vec<Vec<f64>>,
    /// The points of the seed branches run so far (a simulated cycle on one is not run again).
    seen: Vec<Vec<BranchPoint>>,
    done_units: usize,
    columns_queued: bool,
}

impl FoldChartJob<RigidFamily> {
    /// A job for `spec` on the rigid wheel (rejected with the accepted ranges if out of range).
    pub fn new(spec: FoldChartSpec) -> Result<Self, EvalError> {
        let base = spec.validate()?;
        Ok(Self::with_family(base, (param::V, param::L), spec))
    }
}

impl<F: StudyFamily> FoldChartJob<F> {
    /// A job for the window of `spec` in the parameters `plane` = (v, l) of `base`.
    pub fn with_family(base: F, plane: (usize, usize), spec: FoldChartSpec) -> Self {
        let eq = base.equilibrium();
        let mut tasks = VecDeque::new();
        for j in 0..spec.columns {
            tasks.push_back(Task::Hopf(j));
        }
        for k in 0..spec.seed_columns {
            let (v0, v1) = spec.v_m_per_s;
            let v = v0 + (k as f64 + 0.5) / spec.seed_columns as f64 * (v1 - v0);
            tasks.push_back(Task::SeedHopf(v));
            for x0 in base.simulation_starts() {
                tasks.push_back(Task::SeedSimulation(v, x0));
            }
        }
        FoldChartJob {
            spec,
            base,
            plane,
            eq,
            tasks,
            chart: FoldChart::default(),
            columns: vec![Vec::new(); spec.columns],
            hopf_by_column: vec![Vec::new(); spec.columns],
            seen: Vec::new(),
            done_units: 0,
            columns_queued: false,
        }
    }

    fn column_v(&self, j: usize) -> f64 {
        let (v0, v1) = self.spec.v_m_per_s;
        v0 + (j as f64 + 0.5) / self.spec.columns as f64 * (v1 - v0)
    }

    fn family(&self, v: f64, l: f64) -> Result<F, EvalError> {
        self.base
            .with_param(self.plane.0, v)?
            .with_param(self.plane.1, l)
    }

    /// Whether everything is computed.
    pub fn done(&self) -> bool {
        self.tasks.is_empty()
    }

    /// Whether the Hopf boundary and the fold curves are complete (only the bistable region's
    /// columns may be left).
    pub fn folds_done(&self) -> bool {
        self.columns_queued
    }

    /// Work units done so far and a rough count of those left (for a progress bar).
    pub fn progress(&self) -> (usize, usize) {
        (self.done_units, self.tasks.len())
    }

    /// The chart so far.
    pub fn chart(&self) -> &FoldChart {
        &self.chart
    }

    /// The chart, with the fold curves still being traced included.
    pub fn chart_with_running(&self) -> FoldChart {
        let mut c = self.chart.clone();
        for t in &self.tasks {
            if let Task::Trace(tr) = t {
                c.folds.push(tr.curve());
            }
        }
        c
    }

    /// Runs to the end.
    pub fn run(mut self) -> FoldChart {
        while self.step() {}
        self.chart
    }

    fn known_fold(&self, fp: &FoldPoint) -> bool {
        let (dv, dl) = (
            self.spec.v_m_per_s.1 - self.spec.v_m_per_s.0,
            self.spec.l_m.1 - self.spec.l_m.0,
        );
        let near = |c: &FoldCurve| {
            c.points.iter().any(|p| {
                let (iv, il) = self.plane;
                ((p.params[iv] - fp.params[iv]) / dv).abs() < 0.01
                    && ((p.params[il] - fp.params[il]) / dl).abs() < 0.01
                    && (p.period_s - fp.period_s).abs() < 0.02 * fp.period_s
            })
        };
        self.chart.folds.iter().any(near)
            || self
                .tasks
                .iter()
                .any(|t| matches!(t, Task::Trace(tr) if near(&tr.curve())))
    }

    fn branch_settings(&self) -> BranchSettings {
        let mut bs =
            BranchSettings::new(self.plane.1, (self.spec.l_m.0.max(0.001), self.spec.l_m.1));
        bs.max_points = 400;
        // the seeds only have to pass the folds, which are refined from their events: long steps,
        // and no orbits swinging nearly to |ψ| = π/2
        bs.arclength.h_max = 0.25;
        bs.amplitude_max = Some((0, SEED_AMPLITUDE_MAX_RAD));
        bs
    }

    /// One slice of work (one Hopf column, one branch point, one simulation, one fold-curve point
    /// or one region column: a few milliseconds natively); `false` when done.
    pub fn step(&mut self) -> bool {
        let Some(task) = self.tasks.pop_front() else {
            return false;
        };
        self.done_units += 1;
        let (l0, l1) = self.spec.l_m;
        let (pv, pl) = self.plane;
        let eq = self.eq.clone();
        match task {
            Task::Hopf(j) => {
                let v = self.column_v(j);
                match self.family(v, l1).and_then(|f| {
                    find_hopf_points(&f, &eq, pl, (l0.max(1e-3), l1), 40).map(|hs| (f, hs))
                }) {
                    Ok((f, hs)) => {
                        for h in hs {
                            let sub = f
                                .with_param(pl, h.value)
                                .ok()
                                .and_then(|g| g.hopf_subcritical());
                            self.hopf_by_column[j].push(h.value);
                            self.chart.hopf.push(HopfMark {
                                v_m_per_s: v,
                                l_m: h.value,
                                frequency_hz: h.omega_rad_per_s / (2.0 * std::f64::consts::PI),
                                subcritical: sub,
                            });
                        }
                    }
                    Err(e) => self
                        .chart
                        .notes
                        .push(format!("Hopf column v = {v:.3} m/s: {e}")),
                }
            }
            Task::SeedHopf(v) => {
                let bs = self.branch_settings();
                if let Ok(f) = self.family(v, l1)
                    && let Ok(hs) = find_hopf_points(&f, &eq, pl, bs.range, 40)
                {
                    for h in hs {
                        match branch_from_hopf(&f, &eq, &h, 0.01, bs.clone()) {
                            Ok(b) => self.tasks.push_front(Task::Run(Box::new(b), None)),
                            Err(e) => self
                                .chart
                                .notes
                                .push(format!("Hopf branch at v = {v:.3}: {e}")),
                        }
                    }
                }
            }
            Task::SeedSimulation(v, x0) => {
                let bs = self.branch_settings();
                let l = 0.5 * (bs.range.0 + bs.range.1);
                if let Ok(f) = self.family(v, l)
                    && let Some((xc, per)) = settle(&f, &eq, &x0, 40.0, &bs.flow)
                    && let Ok(o) = solve_orbit_on(
                        &f,
                        &xc,
                        per,
                        &crossing_section(&eq),
                        &bs.flow,
                        &ORBIT_NEWTON,
                    )
                    && let Ok(c) = cycle_of(&f, o.clone())
                    && !self.seen.iter().any(|pts| {
                        pts.first().is_some_and(|p| p.params[pv] == v)
                            && passes_through(pts, pl, l, o.period_s, &c.amplitude)
                    })
                {
                    let mk = |sense: f64| {
                        Branch::from_orbit(f.clone(), &o, eq.clone(), sense, bs.clone())
                            .ok()
                            .map(Box::new)
                    };
                    if let Some(b) = mk(1.0) {
                        self.tasks.push_front(Task::Run(b, mk(-1.0)));
                    }
                }
            }
            Task::Run(mut b, other) => {
                if b.step() {
                    self.tasks.push_front(Task::Run(b, other));
                } else {
                    self.seen.push(b.points.clone());
                    if b.end != Some(BranchEnd::Closed)
                        && let Some(o) = other
                    {
                        self.tasks.push_front(Task::Run(o, None));
                    }
                    self.tasks.push_front(Task::Refine(b, 0));
                }
            }
            Task::Refine(b, k) => {
                if let Some(e) = b.events.get(k).copied() {
                    if let Ok(fp) = refine_fold(&b, &e)
                        && !self.known_fold(&fp)
                    {
                        let (v0, v1) = self.spec.v_m_per_s;
                        match FoldTracer::new(
                            b.field(),
                            &eq,
                            &fp,
                            FoldSpan::new((pl, pv), (l0.max(1e-3), l1), (v0, v1), 300),
                            FlowSettings::default(),
                        ) {
                            Ok(tr) => self.tasks.push_front(Task::Trace(Box::new(tr))),
                            Err(e) => self
                                .chart
                                .notes
                                .push(format!("fold curve from {:?}: {e}", fp.params)),
                        }
                    }
                    self.tasks.push_back(Task::Refine(b, k + 1));
                }
            }
            Task::Trace(mut tr) => {
                if tr.step() {
                    self.tasks.push_front(Task::Trace(tr));
                } else {
                    self.chart.folds.push(tr.curve());
                }
            }
            Task::Column(j) => {
                let v = self.column_v(j);
                let mut cuts: Vec<f64> = self.hopf_by_column[j].clone();
                for c in &self.chart.folds {
                    let pts: Vec<[f64; 2]> = c
                        .points
                        .iter()
                        .map(|p| [p.params[pv], p.params[pl]])
                        .collect();
                    cuts.extend(column_crossings(&pts, v));
                }
                let flow = FlowSettings::default();
                let starts = self.base.simulation_starts();
                let column = column_intervals(cuts, (l0, l1), |l| {
                    let Ok(f) = self.family(v, l) else {
                        return false;
                    };
                    equilibrium_stable(&f, &eq).unwrap_or(false)
                        && stable_cycle_found(&f, &eq, &starts, 12.0, 0.05, &flow)
                });
                self.columns[j] = column;
                if j + 1 == self.spec.columns {
                    let xs: Vec<f64> = (0..self.spec.columns).map(|j| self.column_v(j)).collect();
                    self.chart.bistable = stack_columns(&xs, &self.columns)
                        .into_iter()
                        .filter(|p| p.0.len() >= 4 && p.area() > 0.0)
                        .collect();
                }
            }
        }
        // after the seeds and curves: the region, column by column
        if !self.columns_queued && self.tasks.is_empty() {
            self.columns_queued = true;
            for j in 0..self.spec.columns {
                self.tasks.push_back(Task::Column(j));
            }
        }
        true
    }
}
