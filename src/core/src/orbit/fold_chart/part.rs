//! One part of a fold chart's stage ([`FoldPart`]), stepped a slice at a time by a
//! [`FoldPartJob`]: the parts of a stage do not depend on each other, so a pool runs them side by
//! side (issue 20), and [`super::FoldChartPlan`] joins their outputs in the parts' order, wherever
//! they ran: the chart is the same bit for bit.
//!
//! - [`FoldPart::Hopf`]: the Hopf boundary on a range of columns, with its sense (Δ of (3.34));
//! - [`FoldPart::Seed`]: one seed column's cycles (branches from its Hopf points, simulated
//!   cycles continued both ways) and the folds refined from their events (Figs 3.7, 3.9);
//! - [`FoldPart::Trace`]: the fold curves traced from those folds, each unless it lies on a curve
//!   traced before it;
//! - [`FoldPart::Region`]: the bistable region's columns, each cut at the Hopf boundary and the fold
//!   curves and classified by simulation (Fig 3.8's shading).

use super::chart::{FoldChartSpec, HopfMark, SEED_AMPLITUDE_MAX_RAD};
use crate::continuation::EvalError;
use crate::orbit::bistable::{column_intervals, equilibrium_stable, stable_cycle_found};
use crate::orbit::branch::{Branch, BranchEnd, BranchPoint, BranchSettings, passes_through};
use crate::orbit::census::{crossing_section, cycle_of, settle};
use crate::orbit::flow::FlowSettings;
use crate::orbit::fold::{FoldCurve, FoldPoint, FoldSpan, FoldTracer, refine_fold};
use crate::orbit::hopf::{branch_from_hopf, find_hopf_points};
use crate::orbit::shooting::{ORBIT_NEWTON, solve_orbit_on};
use crate::orbit::study::StudyFamily;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Most fold points a [`FoldPart::Trace`] takes (the seed columns of Fig 3.8 give a few dozen).
pub const MAX_TRACE_POINTS: usize = 2_000;

/// A part of a fold chart's stage.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum FoldPart {
    /// The Hopf boundary on the columns `from..to`.
    Hopf {
        /// First column.
        from: usize,
        /// One past the last.
        to: usize,
    },
    /// Seed column `column`'s cycles and their refined folds.
    Seed {
        /// The seed column (0 ≤ column < the spec's `seed_columns`).
        column: usize,
    },
    /// Fold curves traced from `points` in order, each unless it lies on a curve traced before
    /// (the plan hands out one point per part, side by side, and joins them with the same test).
    Trace {
        /// The seeds' folds, seed column by seed column.
        points: Vec<FoldPoint>,
    },
    /// The bistable region's columns `from..to`.
    Region {
        /// First column.
        from: usize,
        /// One past the last.
        to: usize,
        /// Each column's cuts in l [m] (its Hopf points and fold-curve crossings).
        cuts: Vec<Vec<f64>>,
    },
}

/// A part of the rigid wheel's fold chart, as a pool's task.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FoldPartTask {
    /// The chart's window.
    pub spec: FoldChartSpec,
    /// The part.
    pub part: FoldPart,
}

/// What a part found (so far, in a partial report).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FoldPartOutput {
    /// Hopf points by column index, columns in order.
    pub hopf: Vec<(usize, HopfMark)>,
    /// Refined folds of the seed branches, in the order found.
    pub fold_points: Vec<FoldPoint>,
    /// Traced fold curves (a partial report adds the one being traced).
    pub folds: Vec<FoldCurve>,
    /// The region's columns: (column index, its bistable l intervals [m]).
    pub columns: Vec<(usize, Vec<(f64, f64)>)>,
    /// What failed on the way (the rest was kept).
    pub notes: Vec<String>,
}

impl FoldPart {
    /// Whether the part fits `spec` and `family` (its columns in range; its lists bounded, finite,
    /// and its fold points of the family's parameters and state).
    pub fn check<F: StudyFamily>(&self, spec: &FoldChartSpec, family: &F) -> Result<(), EvalError> {
        let (n_params, dim) = (family.param_names().len(), family.dim());
        let ok = match self {
            FoldPart::Hopf { from, to } => from < to && *to <= spec.columns,
            FoldPart::Seed { column } => *column < spec.seed_columns,
            FoldPart::Trace { points } => {
                points.len() <= MAX_TRACE_POINTS
                    && points.iter().all(|p| {
                        p.period_s.is_finite()
                            && p.period_s > 0.0
                            && p.params.len() == n_params
                            && p.x0.len() == dim
                            && p.params.iter().all(|x| x.is_finite())
                            && p.x0.iter().all(|x| x.is_finite())
                    })
            }
            FoldPart::Region { from, to, cuts } => {
                from < to
                    && *to <= spec.columns
                    && cuts.len() == to - from
                    && cuts.iter().flatten().all(|x| x.is_finite())
            }
        };
        if ok {
            Ok(())
        } else {
            Err(EvalError(format!(
                "a fold chart part that does not fit its window ({} columns, {} seed columns)",
                spec.columns, spec.seed_columns
            )))
        }
    }
}

/// Whether the fold `fp` lies on one of `curves` (within 1 % of the window in v and l and 2 % in
/// period at one of their points): the test that keeps a fold curve from being traced twice.
pub fn on_curves(
    curves: &[FoldCurve],
    fp: &FoldPoint,
    spec: &FoldChartSpec,
    plane: (usize, usize),
) -> bool {
    let (dv, dl) = (spec.v_m_per_s.1 - spec.v_m_per_s.0, spec.l_m.1 - spec.l_m.0);
    let (iv, il) = plane;
    curves.iter().any(|c| {
        c.points.iter().any(|p| {
            ((p.params[iv] - fp.params[iv]) / dv).abs() < 0.01
                && ((p.params[il] - fp.params[il]) / dl).abs() < 0.01
                && (p.period_s - fp.period_s).abs() < 0.02 * fp.period_s
        })
    })
}

/// The column's v [m/s] (mid-column).
pub fn column_v(spec: &FoldChartSpec, j: usize) -> f64 {
    let (v0, v1) = spec.v_m_per_s;
    v0 + (j as f64 + 0.5) / spec.columns as f64 * (v1 - v0)
}

enum Step<F: StudyFamily> {
    Hopf(usize),
    SeedHopf(f64),
    SeedSimulation(f64, Vec<f64>),
    /// A branch, and the other direction from its start, run only if the first does not close.
    Run(Box<Branch<F>>, Option<Box<Branch<F>>>),
    Refine(Box<Branch<F>>, usize),
    Candidate(usize),
    Trace(Box<FoldTracer<F>>),
    Column(usize),
}

/// A part stepped: one Hopf column, one branch point, one simulation, one fold refined, one
/// fold-curve point or one region column per step (a few milliseconds natively).
pub struct FoldPartJob<F: StudyFamily> {
    spec: FoldChartSpec,
    base: F,
    /// The chart's parameters: (the columns' v, the rows' l).
    plane: (usize, usize),
    eq: Vec<f64>,
    part: FoldPart,
    steps: VecDeque<Step<F>>,
    out: FoldPartOutput,
    /// The points of the seed branches run so far (a simulated cycle on one is not run again).
    seen: Vec<Vec<BranchPoint>>,
    done_units: usize,
}

impl<F: StudyFamily> FoldPartJob<F> {
    /// The part's job in the parameters `plane` = (v, l) of `base` (the part checked by the caller:
    /// [`FoldPart::check`]).
    pub fn new(base: F, plane: (usize, usize), spec: FoldChartSpec, part: FoldPart) -> Self {
        let eq = base.equilibrium();
        let mut steps = VecDeque::new();
        match &part {
            FoldPart::Hopf { from, to } => steps.extend((*from..*to).map(Step::Hopf)),
            FoldPart::Seed { column } => {
                let (v0, v1) = spec.v_m_per_s;
                let v = v0 + (*column as f64 + 0.5) / spec.seed_columns as f64 * (v1 - v0);
                steps.push_back(Step::SeedHopf(v));
                for x0 in base.simulation_starts() {
                    steps.push_back(Step::SeedSimulation(v, x0));
                }
            }
            FoldPart::Trace { points } => {
                if !points.is_empty() {
                    steps.push_back(Step::Candidate(0));
                }
            }
            FoldPart::Region { from, to, .. } => steps.extend((*from..*to).map(Step::Column)),
        }
        FoldPartJob {
            spec,
            base,
            plane,
            eq,
            part,
            steps,
            out: FoldPartOutput::default(),
            seen: Vec::new(),
            done_units: 0,
        }
    }

    /// Whether the part is done.
    pub fn done(&self) -> bool {
        self.steps.is_empty()
    }

    /// (steps done, a rough count of those left).
    pub fn progress(&self) -> (usize, usize) {
        (self.done_units, self.steps.len())
    }

    /// The whole output (once done; the output so far before).
    pub fn output(&self) -> &FoldPartOutput {
        &self.out
    }

    /// The output so far, with the fold curve being traced.
    pub fn report(&self) -> FoldPartOutput {
        let mut o = self.out.clone();
        for s in &self.steps {
            if let Step::Trace(tr) = s {
                o.folds.push(tr.curve());
            }
        }
        o
    }

    fn family(&self, v: f64, l: f64) -> Result<F, EvalError> {
        self.base
            .with_param(self.plane.0, v)?
            .with_param(self.plane.1, l)
    }

    fn known_fold(&self, fp: &FoldPoint) -> bool {
        on_curves(&self.out.folds, fp, &self.spec, self.plane)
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

    /// One slice of work; `false` when done.
    pub fn step(&mut self) -> bool {
        let Some(step) = self.steps.pop_front() else {
            return false;
        };
        self.done_units += 1;
        match step {
            Step::Hopf(j) => self.hopf_column(j),
            Step::SeedHopf(v) => self.seed_hopf(v),
            Step::SeedSimulation(v, x0) => self.seed_simulation(v, &x0),
            Step::Run(mut b, other) => {
                if b.step() {
                    self.steps.push_front(Step::Run(b, other));
                } else {
                    self.seen.push(b.points.clone());
                    if b.end != Some(BranchEnd::Closed)
                        && let Some(o) = other
                    {
                        self.steps.push_front(Step::Run(o, None));
                    }
                    self.steps.push_front(Step::Refine(b, 0));
                }
            }
            Step::Refine(b, k) => {
                if let Some(e) = b.events.get(k).copied() {
                    if let Ok(fp) = refine_fold(&b, &e) {
                        self.out.fold_points.push(fp);
                    }
                    self.steps.push_front(Step::Refine(b, k + 1));
                }
            }
            Step::Candidate(i) => self.candidate(i),
            Step::Trace(mut tr) => {
                if tr.step() {
                    self.steps.push_front(Step::Trace(tr));
                } else {
                    self.out.folds.push(tr.curve());
                }
            }
            Step::Column(j) => self.region_column(j),
        }
        true
    }

    fn hopf_column(&mut self, j: usize) {
        let (l0, l1) = self.spec.l_m;
        let pl = self.plane.1;
        let v = column_v(&self.spec, j);
        match self.family(v, l1).and_then(|f| {
            find_hopf_points(&f, &self.eq, pl, (l0.max(1e-3), l1), 40).map(|hs| (f, hs))
        }) {
            Ok((f, hs)) => {
                for h in hs {
                    let sub = f
                        .with_param(pl, h.value)
                        .ok()
                        .and_then(|g| g.hopf_subcritical());
                    self.out.hopf.push((
                        j,
                        HopfMark {
                            v_m_per_s: v,
                            l_m: h.value,
                            frequency_hz: h.omega_rad_per_s / (2.0 * std::f64::consts::PI),
                            subcritical: sub,
                        },
                    ));
                }
            }
            Err(e) => self
                .out
                .notes
                .push(format!("Hopf column v = {v:.3} m/s: {e}")),
        }
    }

    fn seed_hopf(&mut self, v: f64) {
        let bs = self.branch_settings();
        let pl = self.plane.1;
        let l1 = self.spec.l_m.1;
        if let Ok(f) = self.family(v, l1)
            && let Ok(hs) = find_hopf_points(&f, &self.eq, pl, bs.range, 40)
        {
            for h in hs {
                match branch_from_hopf(&f, &self.eq, &h, 0.01, bs.clone()) {
                    Ok(b) => self.steps.push_front(Step::Run(Box::new(b), None)),
                    Err(e) => self
                        .out
                        .notes
                        .push(format!("Hopf branch at v = {v:.3}: {e}")),
                }
            }
        }
    }

    fn seed_simulation(&mut self, v: f64, x0: &[f64]) {
        let bs = self.branch_settings();
        let (pv, pl) = self.plane;
        let eq = &self.eq;
        let l = 0.5 * (bs.range.0 + bs.range.1);
        if let Ok(f) = self.family(v, l)
            && let Some((xc, per)) = settle(&f, eq, x0, 40.0, &bs.flow)
            && let Ok(o) =
                solve_orbit_on(&f, &xc, per, &crossing_section(eq), &bs.flow, &ORBIT_NEWTON)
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
                self.steps.push_front(Step::Run(b, mk(-1.0)));
            }
        }
    }

    fn candidate(&mut self, i: usize) {
        let FoldPart::Trace { points } = &self.part else {
            return;
        };
        let Some(fp) = points.get(i).cloned() else {
            return;
        };
        if i + 1 < points.len() {
            self.steps.push_back(Step::Candidate(i + 1));
        }
        if self.known_fold(&fp) {
            return;
        }
        let (l0, l1) = self.spec.l_m;
        let (v0, v1) = self.spec.v_m_per_s;
        let (pv, pl) = self.plane;
        // the tracer takes every parameter from the fold point
        match FoldTracer::new(
            &self.base,
            &self.eq,
            &fp,
            FoldSpan::new((pl, pv), (l0.max(1e-3), l1), (v0, v1), 300),
            FlowSettings::default(),
        ) {
            Ok(tr) => self.steps.push_front(Step::Trace(Box::new(tr))),
            Err(e) => self
                .out
                .notes
                .push(format!("fold curve from {:?}: {e}", fp.params)),
        }
    }

    fn region_column(&mut self, j: usize) {
        let FoldPart::Region { from, cuts, .. } = &self.part else {
            return;
        };
        let cuts = cuts.get(j - from).cloned().unwrap_or_default();
        let v = column_v(&self.spec, j);
        let flow = FlowSettings::default();
        let starts = self.base.simulation_starts();
        let column = column_intervals(cuts, self.spec.l_m, |l| {
            let Ok(f) = self.family(v, l) else {
                return false;
            };
            equilibrium_stable(&f, &self.eq).unwrap_or(false)
                && stable_cycle_found(&f, &self.eq, &starts, 12.0, 0.05, &flow)
        });
        self.out.columns.push((j, column));
    }
}
