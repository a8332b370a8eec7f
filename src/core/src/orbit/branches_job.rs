//! Branches through a point of the trolley in one parameter (the bifurcation diagram of the
//! page and of `shimmy cycles --continue`), computed a slice at a time.

use super::branch::{Branch, BranchEnd, BranchSettings, passes_through};
use super::census::{crossing_section, crossings, cycle_guess, cycle_of};
use super::hopf_branches::HopfBranches;
use super::rigid::RigidFamily;
use super::shooting::{ORBIT_NEWTON, Orbit, solve_orbit_on};
use super::study::StudyFamily;
use crate::continuation::EvalError;
use crate::model::TrolleyDimensional;
use std::collections::VecDeque;

enum BranchTask<F: StudyFamily> {
    Hopf,
    Simulate(Vec<f64>),
    /// Branch i, and the other direction from its start, run only if branch i does not close.
    Run(usize, Option<Box<Branch<F>>>),
    /// Where branch i crosses the point's own parameter value between its points k and k + 1.
    Crossing(usize, usize),
}

/// Branches in parameter `p` (see [`param`](super::rigid::param)) over [from, to] through the
/// point `t`, computed at once ([`BranchesJob`] run to the end), with the notes of what failed.
pub fn branches(
    t: &TrolleyDimensional,
    p: usize,
    from: f64,
    to: f64,
    max_points: usize,
) -> Result<(Vec<Branch<RigidFamily>>, Vec<String>), EvalError> {
    Ok(BranchesJob::new(*t, p, from, to, max_points)?.run())
}

/// Branches through a point of a model family in one parameter (the bifurcation diagram of the
/// page and of `shimmy cycles --continue`), computed a slice at a time: from each Hopf point of
/// the parameter in [from, to], and through each cycle a simulation at the point settles on.
pub struct BranchesJob<F: StudyFamily = RigidFamily> {
    f: F,
    eq: Vec<f64>,
    settings: BranchSettings,
    tasks: VecDeque<BranchTask<F>>,
    branches: Vec<Branch<F>>,
    notes: Vec<String>,
    done_units: usize,
    /// The orbits at the point, with their period and first amplitude (the duplicate test).
    cycles: Vec<(Orbit, F::Report, (f64, f64))>,
    crossings_queued: bool,
    /// The branches from the Hopf points, stepped first.
    hopf: Option<HopfBranches<F>>,
}

impl BranchesJob<RigidFamily> {
    /// Branches of the trolley `t` in parameter `p` ([`param`](super::rigid::param)) over
    /// [from, to], at most `max_points` each.
    pub fn new(
        t: TrolleyDimensional,
        p: usize,
        from: f64,
        to: f64,
        max_points: usize,
    ) -> Result<Self, EvalError> {
        Self::for_family(RigidFamily::new(t)?, p, from, to, max_points)
    }
}

impl<F: StudyFamily> BranchesJob<F> {
    /// Branches of `f` in its parameter `p` over [from, to], at most `max_points` each.
    pub fn for_family(
        f: F,
        p: usize,
        from: f64,
        to: f64,
        max_points: usize,
    ) -> Result<Self, EvalError> {
        let (lo, hi) = (from.min(to), from.max(to));
        if !(lo.is_finite() && hi.is_finite() && hi > lo) || p >= f.param_names().len() {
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
            tasks.extend(f.simulation_starts().into_iter().map(BranchTask::Simulate));
        }
        let eq = f.equilibrium();
        let hopf = HopfBranches::new(f.clone(), eq.clone(), settings.clone(), 0.01, 60);
        Ok(BranchesJob {
            f,
            eq,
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
    pub fn branches(&self) -> &[Branch<F>] {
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
                    cycle_guess(&self.f, &self.eq, &x0, 40.0, &self.settings.flow)
                    && let Ok(o) = solve_orbit_on(
                        &self.f,
                        &xc,
                        per,
                        &crossing_section(&self.eq),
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
                                self.f.clone(),
                                &o,
                                self.eq.clone(),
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
                        let r = self.f.report(&c);
                        // the period and the first component's amplitude
                        let (per, amp) = (c.orbit.period_s, c.amplitude[0]);
                        let dup = self.cycles.iter().any(|(_, _, (qp, qa))| {
                            (qp - per).abs() < 1e-4 * per && (qa - amp).abs() < 1e-3 * amp
                        });
                        if !dup {
                            self.cycles.push((c.orbit, r, (per, amp)));
                            self.cycles.sort_by(|a, b| a.2.1.total_cmp(&b.2.1));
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
    pub fn run(mut self) -> (Vec<Branch<F>>, Vec<String>) {
        while self.step() {}
        (self.branches, self.notes)
    }

    /// The orbits at the point's own parameter value found so far (all of them once the job is
    /// done): every crossing of a branch with it, refined by Newton, each orbit once, smallest
    /// amplitude first.
    pub fn cycles_here(&self) -> Vec<(Orbit, F::Report)> {
        self.cycles
            .iter()
            .map(|(o, r, _)| (o.clone(), r.clone()))
            .collect()
    }
}
