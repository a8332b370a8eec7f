//! The nonlinear picture of the towed rigid wheel (seed sec. 3.3–3.4) for the shopping trolley
//! of Table 3.1 with the inferred k_l = 100 N/m and the χ-consistent J_wy (docs/physics/nonlinear.md
//! correction 2): all periodic orbits at a point, branches, and the (v, l) chart of Fig 3.8 —
//! the Hopf boundary with its sense, the fold curves of cycles and the bistable region — as a job
//! computed in small slices ([`FoldChartJob::step`]), so the page can spread it over frames.

use super::bistable::{
    Polygon, column_crossings, column_intervals, equilibrium_stable, stable_cycle_found,
    stack_columns,
};
use super::branch::{Branch, BranchEnd, BranchPoint, BranchSettings, passes_through};
use super::census::{
    CensusSettings, Cycle, crossing_section, crossings, cycle_guess, cycle_of, cycles_at, settle,
};
use super::field::Family;
use super::flow::FlowSettings;
use super::fold::{FoldCurve, FoldPoint, FoldSpan, FoldTracer, refine_fold};
use super::hopf::{branch_from_hopf, find_hopf_points};
use super::hopf_branches::HopfBranches;
use super::rigid::{RigidFamily, param};
use super::shooting::{ORBIT_NEWTON, Orbit, solve_orbit_on};
use crate::continuation::EvalError;
use crate::model::TrolleyDimensional;
use crate::model::presets::Presets;
use crate::stability::rigid::{Rigid, zeta_cr};
use serde::Serialize;
use std::collections::VecDeque;

/// The equilibrium (straight rolling): ψ = β = q = 0.
pub const EQUILIBRIUM: [f64; 3] = [0.0; 3];

/// The trolley of Table 3.1 at (v, l, b_l, k_l), with the χ-consistent J_wy.
pub fn trolley(v_m_per_s: f64, l_m: f64, bl_ns_per_m: f64, kl_n_per_m: f64) -> TrolleyDimensional {
    let ps = Presets::get();
    TrolleyDimensional {
        speed_m_per_s: v_m_per_s,
        caster_m: l_m,
        lateral_damping_ns_per_m: bl_ns_per_m,
        lateral_stiffness_n_per_m: kl_n_per_m,
        wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2,
        ..ps.trolley
    }
}

/// Initial states of the simulations that look for stable cycles: ψ0 = 1.0 and 1.4 rad (the
/// stable cycles of Figs 3.7–3.10 reach 1–1.5 rad).
pub fn simulation_starts() -> Vec<Vec<f64>> {
    vec![vec![1.0, 0.0, 0.0], vec![1.4, 0.0, 0.0]]
}

/// One orbit, as the CLI and the page report it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CycleReport {
    /// 1/T [Hz].
    pub frequency_hz: f64,
    /// T [s].
    pub period_s: f64,
    /// max |ψ| [rad].
    pub amplitude_psi_rad: f64,
    /// max |q| [m].
    pub amplitude_q_m: f64,
    /// Orbitally stable.
    pub stable: bool,
    /// Largest nontrivial |μ|.
    pub floquet_max_abs: f64,
}

impl CycleReport {
    /// From a census cycle.
    pub fn of(c: &Cycle) -> Self {
        CycleReport {
            frequency_hz: 1.0 / c.orbit.period_s,
            period_s: c.orbit.period_s,
            amplitude_psi_rad: c.amplitude[0],
            amplitude_q_m: c.amplitude[2],
            stable: c.orbit.stable(),
            floquet_max_abs: c.orbit.floquet_max_abs(),
        }
    }
}

/// Every periodic orbit of the trolley at `t`: branches in l over (0.001, `l_max_m`) from the Hopf
/// point, and simulations from [`simulation_starts`] with their branches (module `census`).
pub fn cycles(
    t: &TrolleyDimensional,
    l_max_m: f64,
) -> Result<(Vec<Cycle>, Vec<Branch<RigidFamily>>), EvalError> {
    let f = RigidFamily::new(*t)?;
    let s = CensusSettings {
        param: param::L,
        range: (0.001, l_max_m.max(t.caster_m * 1.5)),
        hopf_samples: 60,
        starts: simulation_starts(),
        t_max_s: 40.0,
        max_points: 600,
        flow: FlowSettings::default(),
    };
    cycles_at(&f, &EQUILIBRIUM, &s)
}

/// Branches in parameter `p` (see [`param`]) over [from, to] through the point `t`, computed at
/// once ([`BranchesJob`] run to the end), with the notes of what failed.
pub fn branches(
    t: &TrolleyDimensional,
    p: usize,
    from: f64,
    to: f64,
    max_points: usize,
) -> Result<(Vec<Branch<RigidFamily>>, Vec<String>), EvalError> {
    Ok(BranchesJob::new(*t, p, from, to, max_points)?.run())
}

/// The Hopf results of sec. 3.3 at a dimensionless point (ω_n = 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct HopfReport {
    /// L_cr(V) of (3.25).
    pub l_cr: f64,
    /// The Hopf frequency ω/ω_n (3.29).
    pub omega: Option<f64>,
    /// Poincaré–Lyapunov coefficient Δ (3.34).
    pub delta: Option<f64>,
    /// Δ in the seed's printed normalisation (3.35), the curve of Fig 3.5.
    pub delta_seed: Option<f64>,
    /// "subcritical" (Δ > 0: unstable cycles around the stable rolling) or "supercritical".
    pub sense: Option<&'static str>,
    /// ζ where Δ changes sign at this V, κ, χ (Fig 3.5), searched where the Hopf frequency exists.
    pub zeta_cr: Option<f64>,
    /// Its upper estimate (3.36).
    pub zeta_cr_est: f64,
    /// Hopf amplitude estimate A_ψ (3.41) at the given L, where a cycle exists on that side.
    pub amplitude_psi_rad: Option<f64>,
}

/// [`HopfReport`] at (V, L, ζ, κ, χ).
pub fn hopf_report(v: f64, l: f64, zeta: f64, kappa: f64, chi: f64) -> HopfReport {
    let r = Rigid {
        v,
        zeta,
        kappa,
        chi,
    };
    let delta = r.delta();
    HopfReport {
        l_cr: r.l_cr(),
        omega: r.hopf_omega(),
        delta,
        delta_seed: r.delta_seed(),
        sense: delta.map(|d| {
            if d > 0.0 {
                "subcritical"
            } else {
                "supercritical"
            }
        }),
        // ζ up to where the Hopf frequency (3.29) exists: 4ζ² + 2κVζ < 1
        zeta_cr: zeta_cr(
            v,
            kappa,
            chi,
            1e-6,
            0.999 * ((kappa * kappa * v * v + 4.0).sqrt() - kappa * v) / 4.0,
        ),
        zeta_cr_est: r.zeta_cr_est(),
        amplitude_psi_rad: r.hopf_amplitudes(l).map(|a| a.1),
    }
}

/// A point of the Hopf boundary in (v, l).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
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
#[derive(Clone, Debug, Default, PartialEq)]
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
#[derive(Clone, Copy, Debug, PartialEq)]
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

    fn validate(&self) -> Result<(), EvalError> {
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
            RigidFamily::new(trolley(v0, l0, self.bl_ns_per_m, self.kl_n_per_m)).map(|_| ())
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

enum Task {
    Hopf(usize),
    SeedHopf(f64),
    SeedSimulation(f64, Vec<f64>),
    /// A branch, and the other direction from its start, run only if the first does not close.
    Run(Box<Branch<RigidFamily>>, Option<Box<Branch<RigidFamily>>>),
    Refine(Box<Branch<RigidFamily>>, usize),
    Trace(Box<FoldTracer<RigidFamily>>),
    Column(usize),
}

/// The Fig 3.8 chart, computed a slice at a time.
pub struct FoldChartJob {
    spec: FoldChartSpec,
    tasks: VecDeque<Task>,
    chart: FoldChart,
    columns: Vec<Vec<(f64, f64)>>,
    hopf_by_column: Vec<Vec<f64>>,
    /// The points of the seed branches run so far (a simulated cycle on one is not run again).
    seen: Vec<Vec<BranchPoint>>,
    done_units: usize,
    columns_queued: bool,
}

impl FoldChartJob {
    /// A job for `spec` (rejected with the accepted ranges if out of range).
    pub fn new(spec: FoldChartSpec) -> Result<Self, EvalError> {
        spec.validate()?;
        let mut tasks = VecDeque::new();
        for j in 0..spec.columns {
            tasks.push_back(Task::Hopf(j));
        }
        for k in 0..spec.seed_columns {
            let (v0, v1) = spec.v_m_per_s;
            let v = v0 + (k as f64 + 0.5) / spec.seed_columns as f64 * (v1 - v0);
            tasks.push_back(Task::SeedHopf(v));
            for x0 in simulation_starts() {
                tasks.push_back(Task::SeedSimulation(v, x0));
            }
        }
        Ok(FoldChartJob {
            spec,
            tasks,
            chart: FoldChart::default(),
            columns: vec![Vec::new(); spec.columns],
            hopf_by_column: vec![Vec::new(); spec.columns],
            seen: Vec::new(),
            done_units: 0,
            columns_queued: false,
        })
    }

    fn column_v(&self, j: usize) -> f64 {
        let (v0, v1) = self.spec.v_m_per_s;
        v0 + (j as f64 + 0.5) / self.spec.columns as f64 * (v1 - v0)
    }

    fn family(&self, v: f64, l: f64) -> Result<RigidFamily, EvalError> {
        RigidFamily::new(trolley(v, l, self.spec.bl_ns_per_m, self.spec.kl_n_per_m))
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
                ((p.params[0] - fp.params[0]) / dv).abs() < 0.01
                    && ((p.params[1] - fp.params[1]) / dl).abs() < 0.01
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
        let mut bs = BranchSettings::new(param::L, (self.spec.l_m.0.max(0.001), self.spec.l_m.1));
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
        match task {
            Task::Hopf(j) => {
                let v = self.column_v(j);
                match self.family(v, l1).and_then(|f| {
                    find_hopf_points(&f, &EQUILIBRIUM, param::L, (l0.max(1e-3), l1), 40)
                }) {
                    Ok(hs) => {
                        for h in hs {
                            let t =
                                trolley(v, h.value, self.spec.bl_ns_per_m, self.spec.kl_n_per_m);
                            let sub = t
                                .to_params()
                                .ok()
                                .and_then(|p| Rigid::of(&p).delta())
                                .map(|d| d > 0.0);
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
                    && let Ok(hs) = find_hopf_points(&f, &EQUILIBRIUM, param::L, bs.range, 40)
                {
                    for h in hs {
                        match branch_from_hopf(&f, &EQUILIBRIUM, &h, 0.01, bs.clone()) {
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
                    && let Some((xc, per)) = settle(&f, &EQUILIBRIUM, &x0, 40.0, &bs.flow)
                    && let Ok(o) = solve_orbit_on(
                        &f,
                        &xc,
                        per,
                        &crossing_section(&EQUILIBRIUM),
                        &bs.flow,
                        &ORBIT_NEWTON,
                    )
                    && let Ok(c) = cycle_of(&f, o.clone())
                    && !self.seen.iter().any(|pts| {
                        pts.first().is_some_and(|p| p.params[param::V] == v)
                            && passes_through(pts, param::L, l, o.period_s, &c.amplitude)
                    })
                {
                    let mk = |sense: f64| {
                        Branch::from_orbit(f, &o, EQUILIBRIUM.to_vec(), sense, bs.clone())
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
                            &EQUILIBRIUM,
                            &fp,
                            FoldSpan {
                                params: (param::L, param::V),
                                range1: (l0.max(1e-3), l1),
                                range2: (v0, v1),
                                max_points: 300,
                            },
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
                        .map(|p| [p.params[0], p.params[1]])
                        .collect();
                    cuts.extend(column_crossings(&pts, v));
                }
                let (bl, kl) = (self.spec.bl_ns_per_m, self.spec.kl_n_per_m);
                let flow = FlowSettings::default();
                self.columns[j] = column_intervals(cuts, (l0, l1), |l| {
                    let Ok(f) = RigidFamily::new(trolley(v, l, bl, kl)) else {
                        return false;
                    };
                    equilibrium_stable(&f, &EQUILIBRIUM).unwrap_or(false)
                        && stable_cycle_found(
                            &f,
                            &EQUILIBRIUM,
                            &simulation_starts(),
                            12.0,
                            0.05,
                            &flow,
                        )
                });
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

enum BranchTask {
    Hopf,
    Simulate(Vec<f64>),
    /// Branch i, and the other direction from its start, run only if branch i does not close.
    Run(usize, Option<Box<Branch<RigidFamily>>>),
    /// Where branch i crosses the point's own parameter value between its points k and k + 1.
    Crossing(usize, usize),
}

/// Branches through a point of the trolley in one parameter (the bifurcation diagram of the
/// page and of `shimmy cycles --continue`), computed a slice at a time: from each Hopf point of
/// the parameter in [from, to], and through each cycle a simulation at the point settles on.
pub struct BranchesJob {
    f: RigidFamily,
    settings: BranchSettings,
    tasks: VecDeque<BranchTask>,
    branches: Vec<Branch<RigidFamily>>,
    notes: Vec<String>,
    done_units: usize,
    cycles: Vec<(Orbit, CycleReport)>,
    crossings_queued: bool,
    /// The branches from the Hopf points, stepped first.
    hopf: Option<HopfBranches<RigidFamily>>,
}

impl BranchesJob {
    /// Branches of `t` in parameter `p` ([`param`]) over [from, to], at most `max_points` each.
    pub fn new(
        t: TrolleyDimensional,
        p: usize,
        from: f64,
        to: f64,
        max_points: usize,
    ) -> Result<Self, EvalError> {
        let f = RigidFamily::new(t)?;
        let (lo, hi) = (from.min(to), from.max(to));
        if !(lo.is_finite() && hi.is_finite() && hi > lo) || p > param::KL {
            return Err(EvalError(format!(
                "cannot continue parameter {p} over [{from}, {to}]"
            )));
        }
        f.with_param(p, lo)?;
        f.with_param(p, hi)?;
        let mut settings = BranchSettings::new(p, (lo, hi));
        settings.max_points = max_points.clamp(2, 5000);
        let mut tasks = VecDeque::from([BranchTask::Hopf]);
        let here = f.param(p);
        if here >= lo && here <= hi {
            tasks.extend(simulation_starts().into_iter().map(BranchTask::Simulate));
        }
        let hopf = HopfBranches::new(f, EQUILIBRIUM.to_vec(), settings.clone(), 0.01, 60);
        Ok(BranchesJob {
            f,
            settings,
            tasks,
            branches: Vec::new(),
            notes: Vec::new(),
            done_units: 0,
            cycles: Vec::new(),
            crossings_queued: false,
            hopf: Some(hopf),
        })
    }

    /// The branches so far (while the Hopf points' branches run, which come first, theirs).
    pub fn branches(&self) -> &[Branch<RigidFamily>] {
        match &self.hopf {
            Some(h) => h.branches(),
            None => &self.branches,
        }
    }

    /// What failed on the way (the rest was kept).
    pub fn notes(&self) -> &[String] {
        match &self.hopf {
            Some(h) => h.notes(),
            None => &self.notes,
        }
    }

    /// Units done and left (a branch point, a simulation, the Hopf search).
    pub fn progress(&self) -> (usize, usize) {
        (self.done_units, self.tasks.len())
    }

    /// Whether all is computed (the branches and their crossings of the point).
    pub fn done(&self) -> bool {
        self.tasks.is_empty() && self.crossings_queued
    }

    /// One slice of work; `false` when done. After the branches, each of their crossings of the
    /// point's own parameter value is refined in a slice of its own ([`Self::cycles_here`]).
    pub fn step(&mut self) -> bool {
        let p = self.settings.param;
        let Some(task) = self.tasks.pop_front() else {
            if self.crossings_queued {
                return false;
            }
            self.crossings_queued = true;
            let here = self.f.param(p);
            for (i, b) in self.branches.iter().enumerate() {
                for (k, w) in b.points.windows(2).enumerate() {
                    let (pa, pb) = (w[0].params[p], w[1].params[p]);
                    if (pa - here) * (pb - here) <= 0.0 && pa != pb {
                        self.tasks.push_back(BranchTask::Crossing(i, k));
                    }
                }
            }
            return true;
        };
        self.done_units += 1;
        match task {
            BranchTask::Hopf => {
                // the Hopf points' branches, one slice per step (the shared job), then moved here
                if let Some(h) = self.hopf.as_mut() {
                    if h.step() {
                        self.tasks.push_front(BranchTask::Hopf);
                    } else {
                        let (bs, notes) = h.take();
                        self.branches.extend(bs);
                        self.notes.extend(notes);
                        self.hopf = None;
                    }
                }
            }
            BranchTask::Simulate(x0) => {
                let here = self.f.param(p);
                // the last crossing whether or not it repeated to 1e-4: Newton decides
                if let Some((xc, per)) =
                    cycle_guess(&self.f, &EQUILIBRIUM, &x0, 40.0, &self.settings.flow)
                    && let Ok(o) = solve_orbit_on(
                        &self.f,
                        &xc,
                        per,
                        &crossing_section(&EQUILIBRIUM),
                        &self.settings.flow,
                        &ORBIT_NEWTON,
                    )
                {
                    let amp = cycle_of(&self.f, o.clone())
                        .map(|c| c.amplitude)
                        .unwrap_or_default();
                    let known = self
                        .branches
                        .iter()
                        .any(|b| passes_through(&b.points, p, here, o.period_s, &amp));
                    if !known {
                        let mk = |sense: f64| {
                            Branch::from_orbit(
                                self.f,
                                &o,
                                EQUILIBRIUM.to_vec(),
                                sense,
                                self.settings.clone(),
                            )
                        };
                        match (mk(1.0), mk(-1.0)) {
                            (Ok(b), other) => {
                                self.branches.push(b);
                                let i = self.branches.len() - 1;
                                self.tasks
                                    .push_front(BranchTask::Run(i, other.ok().map(Box::new)));
                            }
                            (Err(e), _) => self
                                .notes
                                .push(format!("branch of the simulated cycle: {e}")),
                        }
                    }
                }
            }
            BranchTask::Crossing(i, k) => {
                let here = self.f.param(p);
                if let Some(b) = self.branches.get(i)
                    && let Some(seg) = b.points.get(k..k + 2)
                {
                    for o in crossings(&self.f, seg, p, here, &self.settings.flow) {
                        let Ok(c) = cycle_of(&self.f, o) else {
                            continue;
                        };
                        let r = CycleReport::of(&c);
                        let dup = self.cycles.iter().any(|(_, q)| {
                            (q.period_s - r.period_s).abs() < 1e-4 * r.period_s
                                && (q.amplitude_psi_rad - r.amplitude_psi_rad).abs()
                                    < 1e-3 * r.amplitude_psi_rad
                        });
                        if !dup {
                            self.cycles.push((c.orbit, r));
                            self.cycles.sort_by(|a, b| {
                                a.1.amplitude_psi_rad.total_cmp(&b.1.amplitude_psi_rad)
                            });
                        }
                    }
                }
            }
            BranchTask::Run(i, other) => {
                let Some(b) = self.branches.get_mut(i) else {
                    return true;
                };
                if b.step() {
                    self.tasks.push_front(BranchTask::Run(i, other));
                } else if b.end != Some(BranchEnd::Closed)
                    && let Some(o) = other
                {
                    self.branches.push(*o);
                    let j = self.branches.len() - 1;
                    self.tasks.push_front(BranchTask::Run(j, None));
                }
            }
        }
        true
    }

    /// Runs to the end.
    pub fn run(mut self) -> (Vec<Branch<RigidFamily>>, Vec<String>) {
        while self.step() {}
        (self.branches, self.notes)
    }

    /// The orbits at the point's own parameter value found so far (all of them once the job is
    /// done): every crossing of a branch with it, refined by Newton, each orbit once, smallest
    /// amplitude first.
    pub fn cycles_here(&self) -> Vec<(Orbit, CycleReport)> {
        self.cycles.clone()
    }
}
