//! The work a pool runs: a [`Task`] is a job's serialisable input, [`Task::run`] works it to its
//! end wherever it is (a Web Worker, a thread), and its [`TaskOutput`] comes back as data. In the
//! page the two cross the worker boundary as JSON (the crate `shimmy-wire`; serde_json with exact
//! float round trips, so a pooled result equals the single-thread one bit for bit).

use super::analyses::{
    RigidBranchesTask, RigidBranchesUpdate, SweepLegPiece, SweepLegTask, SweepPartTask,
    TyreBranchesTask,
};
use super::{
    BautinTask, ChartBand, ChartBandOutput, CrossingRowsTask, JobError, LocusBand, LocusBandTask,
    Progress, SenseMark, SensePointTask, SenseResult, SenseTarget, SweepPlan, SweepPlanTask,
    TaskRun, ZoneBranch, ZoneBranchTask,
};
use crate::orbit::branch_curve::BranchesUpdate;
use crate::orbit::fold_chart::{FoldPartOutput, FoldPartTask};
use crate::sim::sweep::SweepPiece;
use serde::{Deserialize, Serialize};

/// A job's input, to be run elsewhere.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Task {
    /// Rows of a stability chart.
    ChartBand(ChartBand),
    /// The Hopf and saddle-node curves of a (V, L) window.
    Boundaries(crate::stability::boundary::BoundarySpec),
    /// A band of a (v, l) chart's rows scanned for boundary crossings.
    CrossingRows(CrossingRowsTask),
    /// A band of a root locus's points.
    LocusBand(LocusBandTask),
    /// The points along a tyre chart's Hopf boundaries whose senses are wanted.
    SenseMarks(SenseTarget),
    /// The sense of one point of a tyre chart's Hopf boundaries.
    Sense(SensePointTask),
    /// The Bautin points between a chart's sensed points.
    Bautin(BautinTask),
    /// One sensed point's branch to its folds (the bistable zones).
    ZoneBranch(ZoneBranchTask),
    /// One part of a speed sweep (Fig 5.23c): a direction, or a bisection.
    SweepPart(SweepPartTask),
    /// A chunk of a sweep direction's speeds, from the speed before's end state.
    SweepLeg(SweepLegTask),
    /// A sweep's plan: its speeds' linear stability, its parts, the row's unstable speeds.
    SweepPlan(SweepPlanTask),
    /// The tyre's pure-rolling orbit branches over a speed range (Fig 5.23c's curves).
    TyreBranches(TyreBranchesTask),
    /// A part of the rigid wheel's fold chart (Fig 3.8): one of a stage's independent parts.
    FoldPart(FoldPartTask),
    /// The rigid wheel's orbit branches through a point (its bifurcation diagram).
    RigidBranches(RigidBranchesTask),
    /// The sliding tyre's orbit branch in v (Fig 5.23c's micro-shimmy).
    SlidingBranch(crate::orbit::sliding_branch::SlidingBranchSpec),
    /// The boundary surfaces in (V, L, p) (Figs 4.5, 5.8), one slice per step.
    Surface(Box<crate::stability::surface::SurfaceSpec>),
}

/// A task's result (so far, in a partial report).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TaskOutput {
    /// The rows' counts.
    ChartBand(ChartBandOutput),
    /// The curves (`None` where there are none to trace).
    Boundaries(Option<crate::stability::boundary::Boundaries>),
    /// The band's crossings so far, in row order.
    CrossingRows(Vec<crate::stability::plane::PlaneCrossing>),
    /// The locus band's points so far.
    LocusBand(LocusBand),
    /// The points along the boundaries.
    SenseMarks(Vec<SenseMark>),
    /// The point's sense.
    Sense(SenseResult),
    /// The Bautin points found so far.
    Bautin(Vec<crate::orbit::bautin::BautinPoint>),
    /// The branch, once it has ended (`None` while it runs).
    ZoneBranch(Option<ZoneBranch>),
    /// The sweep part's points or edge.
    SweepPiece(SweepPiece),
    /// The sweep chunk's points, and at its end the hand-over to the next chunk.
    SweepLeg(SweepLegPiece),
    /// The sweep's plan.
    SweepPlan(SweepPlan),
    /// What is new on the branches since the last report.
    TyreBranches(BranchesUpdate),
    /// The fold chart part's findings.
    FoldPart(FoldPartOutput),
    /// What is new on the diagram's branches (and, at the end, the orbits at the point).
    RigidBranches(Box<RigidBranchesUpdate>),
    /// The sliding branch so far (all of it: a few dozen points).
    SlidingBranch(crate::orbit::sliding_branch::SlidingBranchResult),
    /// What is new on the surfaces since the last report (slices, mesh pieces, counts; at the
    /// end the regions and the rig's surfaces).
    Surface(Box<crate::stability::surface::SurfaceUpdate>),
}

impl TaskOutput {
    /// The chart band's counts, if that is what this is.
    pub fn chart_band(self) -> Option<ChartBandOutput> {
        match self {
            TaskOutput::ChartBand(o) => Some(o),
            _ => None,
        }
    }
}

impl Task {
    /// Works the task to its end (bounded).
    pub fn run(self) -> Result<TaskOutput, JobError> {
        TaskRun::new(self)?.run_to_end()
    }
}

/// What a pool says of a task it runs: its result so far (`last`: the whole, or why there is
/// none), with the time its worker has spent on it.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The task's id (from the pool's `submit`).
    pub id: u64,
    /// Its result so far, or why there is none.
    pub result: Result<TaskOutput, JobError>,
    /// Whether this is the task's last report (finished or failed).
    pub last: bool,
    /// Time its worker has spent in its steps so far [s].
    pub busy_s: f64,
    /// Its longest step so far [s].
    pub max_step_s: f64,
    /// How far it is.
    pub progress: Progress,
}
