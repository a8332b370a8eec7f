//! The nonlinear analyses as tasks (issue 20): a speed sweep's parts (Fig 5.23c), the tyre's
//! pure-rolling orbit branches of a rig row (Fig 5.23c's curves), the rigid wheel's fold chart
//! (Fig 3.8) and its bifurcation diagram (the branches through a point, sec. 3.4). Each is
//! checked first, since a worker's message may carry anything.

use super::JobError;
use crate::model::TrolleyDimensional;
use crate::orbit::branch_curve::{BranchesUpdate, UpdateCursor};
use crate::orbit::branches_job::BranchesJob;
use crate::orbit::fold_chart::{FoldPartJob, FoldPartTask};
use crate::orbit::hopf_branches::HopfBranches;
use crate::orbit::rigid::{self, RigidFamily};
use crate::orbit::shooting::Orbit;
use crate::orbit::trolley::CycleReport;
use crate::orbit::tyre::{TyreFamily, long_branch_settings, param};
use crate::orbit::tyre_cycles::hopf_branches;
use crate::sim::sweep::{
    Direction, LegCarry, SweepBranch, SweepPart, SweepPartRun, SweepPoint, SweepSpec,
};
use crate::sim::tyre::TyreSimConfig;
use serde::{Deserialize, Serialize};

/// One part of a speed sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepPartTask {
    /// The whole sweep.
    pub spec: SweepSpec,
    /// Which part.
    pub part: SweepPart,
}

impl SweepPartTask {
    /// The part's run, once the spec and the part check out.
    pub fn start(&self) -> Result<SweepPartRun, JobError> {
        self.spec
            .validate()
            .map_err(|e| JobError::BadInput(e.to_string()))?;
        if let SweepPart::Edge(v) = self.part {
            let (a, b) = (self.spec.from, self.spec.to);
            if !(v.is_finite() && v >= a && v <= b) {
                let what = self.spec.swept.label();
                return Err(JobError::BadInput(format!(
                    "a bisection at {what} = {v} outside the sweep's {a} .. {b}"
                )));
            }
        }
        Ok(SweepPartRun::new(&self.spec, self.part))
    }
}

/// Speeds `from .. to` of one sweep direction (in its order: 0 is the direction's first speed),
/// from the hand-over of the speed before (`carry`; `None`: fresh, as a direction's first speed
/// starts). The page runs a direction as a chain of such chunks, each started with the one before's
/// [`SweepLegPiece::carry`], so that a worker is never held by one long direction (issue 20's
/// queue lets a shorter job in between chunks); the chunks' points are the direction's, bit for
/// bit ([`SweepPart::Up`] / [`SweepPart::Down`] as one task).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepLegTask {
    /// The whole sweep.
    pub spec: SweepSpec,
    /// Which direction.
    pub direction: Direction,
    /// The first speed's index in the direction's order.
    pub from: usize,
    /// One past the last speed's index.
    pub to: usize,
    /// The speed before's end state (none for the direction's first chunk, or after a divergence).
    pub carry: Option<LegCarry>,
}

/// What a chunk of a sweep direction found (so far, while it runs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepLegPiece {
    /// Its speeds' points, in sweep order.
    pub points: Vec<SweepPoint>,
    /// Whether every speed of the chunk is done.
    pub done: bool,
    /// Once done: what its last speed hands to the next chunk's first.
    pub carry: Option<LegCarry>,
}

impl SweepLegTask {
    /// The chunk's run, once the spec, the range and the hand-over check out.
    pub fn start(&self) -> Result<SweepBranch, JobError> {
        self.spec
            .validate()
            .map_err(|e| JobError::BadInput(e.to_string()))?;
        if !(self.from < self.to && self.to <= self.spec.n) {
            return Err(JobError::BadInput(format!(
                "a sweep chunk of speeds {} .. {} outside the sweep's 0 .. {}",
                self.from, self.to, self.spec.n
            )));
        }
        if let Some(c) = &self.carry {
            let nodes = self.spec.base.mesh + 1;
            let finite = c.psi_rad.is_finite()
                && c.psi_dot_rad_per_s.is_finite()
                && c.q_m.iter().all(|x| x.is_finite());
            if !finite || c.q_m.len() != nodes {
                return Err(JobError::BadInput(format!(
                    "a sweep chunk's start state needs finite ψ, dψ/dt and {nodes} node values of q, got {} values",
                    c.q_m.len()
                )));
            }
        }
        Ok(SweepBranch::chunk(
            &self.spec,
            self.direction,
            self.from..self.to,
            self.carry.clone(),
        ))
    }
}

/// The pure-rolling orbit branches born at the Hopf points of a tyre configuration's speed
/// over a range ([`hopf_branches`] with [`long_branch_settings`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TyreBranchesTask {
    /// The configuration (at any speed; pure rolling).
    pub config: TyreSimConfig,
    /// The speed range [m/s].
    pub range_m_per_s: (f64, f64),
    /// Most points per branch.
    pub max_points: usize,
}

/// Most points per branch a task may ask for.
pub const MAX_BRANCH_POINTS: usize = 5000;
/// The finest mesh a branch task may ask for (each shooting step builds the dense monodromy
/// matrix: its cost grows with the square of the mesh).
pub const MAX_BRANCH_MESH: usize = 400;

impl TyreBranchesTask {
    /// The job, once the task checks out ([`Self::validate`]; the start finds the row's Hopf
    /// points on the meshed field, a worker's work).
    pub fn start(&self) -> Result<TyreBranchesRun, JobError> {
        self.validate()?;
        let settings = long_branch_settings(param::V, self.range_m_per_s, self.max_points);
        let job = hopf_branches(&self.config, settings).map_err(|e| JobError::BadInput(e.0))?;
        Ok(TyreBranchesRun {
            job,
            cursor: UpdateCursor::default(),
        })
    }

    /// Checks the task's inputs (cheap: no solve), so that a page can say at once what is wrong.
    pub fn validate(&self) -> Result<(), JobError> {
        let (a, b) = self.range_m_per_s;
        if !(a.is_finite() && b.is_finite() && 0.0 < a && a < b && b <= 100.0) {
            return Err(JobError::BadInput(format!(
                "a branch range {a} .. {b} m/s (0 < from < to ≤ 100)"
            )));
        }
        if !(1..=MAX_BRANCH_POINTS).contains(&self.max_points) {
            return Err(JobError::BadInput(format!(
                "{} points per branch (1–{MAX_BRANCH_POINTS})",
                self.max_points
            )));
        }
        if !(4..=MAX_BRANCH_MESH).contains(&self.config.mesh) {
            return Err(JobError::BadInput(format!(
                "orbit branches at mesh {} (4–{MAX_BRANCH_MESH})",
                self.config.mesh
            )));
        }
        if self.config.friction.is_some() {
            return Err(JobError::BadInput(
                "orbit branches of a sliding tyre (pure rolling only)".into(),
            ));
        }
        self.config.validate().map_err(|e| JobError::BadInput(e.0))
    }
}

/// The branches stepped, with what of them has been reported.
pub struct TyreBranchesRun {
    /// The job.
    pub job: HopfBranches<TyreFamily>,
    cursor: UpdateCursor,
}

impl TyreBranchesRun {
    /// What is new since the last report.
    pub fn update(&mut self) -> BranchesUpdate {
        self.cursor.update(&self.job)
    }
}

/// Checks a fold chart part (its window, then the part against it) and starts it.
pub fn start_fold_part(task: FoldPartTask) -> Result<FoldPartJob<RigidFamily>, JobError> {
    let bad = |e: crate::continuation::EvalError| JobError::BadInput(e.0);
    let base = task.spec.validate().map_err(bad)?;
    task.part.check(&task.spec, &base).map_err(bad)?;
    Ok(FoldPartJob::new(
        base,
        (rigid::param::V, rigid::param::L),
        task.spec,
        task.part,
    ))
}

/// The rigid wheel's orbit branches through a point in one parameter (the nonlinear mode's
/// bifurcation diagram): [`BranchesJob`] of the trolley.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidBranchesTask {
    /// The trolley at the point.
    pub trolley: TrolleyDimensional,
    /// The parameter ([`crate::orbit::rigid::param`]).
    pub param: usize,
    /// Its range.
    pub range: (f64, f64),
    /// Most points per branch.
    pub max_points: usize,
}

impl RigidBranchesTask {
    /// The job, once the task checks out.
    pub fn start(&self) -> Result<RigidBranchesRun, JobError> {
        if !(1..=MAX_BRANCH_POINTS).contains(&self.max_points) {
            return Err(JobError::BadInput(format!(
                "{} points per branch (1–{MAX_BRANCH_POINTS})",
                self.max_points
            )));
        }
        let (a, b) = self.range;
        let job = BranchesJob::new(self.trolley, self.param, a, b, self.max_points)
            .map_err(|e| JobError::BadInput(e.0))?;
        Ok(RigidBranchesRun {
            job,
            cursor: UpdateCursor::default(),
        })
    }
}

/// What is new on the diagram's branches; once the job is done, the orbits at the point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidBranchesUpdate {
    /// The branches' news.
    pub branches: BranchesUpdate,
    /// The orbits at the point's own parameter value, smallest first (`None` until done).
    pub cycles: Option<Vec<(Orbit, CycleReport)>>,
}

/// The diagram's branches stepped, with what of them has been reported.
pub struct RigidBranchesRun {
    /// The job.
    pub job: BranchesJob,
    cursor: UpdateCursor,
}

impl RigidBranchesRun {
    /// What is new since the last report.
    pub fn update(&mut self) -> RigidBranchesUpdate {
        RigidBranchesUpdate {
            branches: self
                .cursor
                .update_from(self.job.branches(), Vec::new(), self.job.notes()),
            cycles: self.job.done().then(|| self.job.cycles_here()),
        }
    }
}
