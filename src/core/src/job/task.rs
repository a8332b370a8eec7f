//! The work a pool runs: a [`Task`] is a job's serialisable input, [`Task::run`] works it to its
//! end wherever it is (a Web Worker, a thread), and its [`TaskOutput`] comes back as data. In the
//! page the two cross the worker boundary as JSON ([`JsonTaskRun`]; serde_json with exact float
//! round trips, so a pooled result equals the single-thread one bit for bit).

use super::analyses::{
    RigidBranchesTask, RigidBranchesUpdate, SweepLegPiece, SweepLegTask, SweepPartTask,
    TyreBranchesTask,
};
use super::{ChartBand, ChartBandOutput, JobError, Progress, SensePointTask, SenseResult, TaskRun};
use crate::orbit::branch_curve::BranchesUpdate;
use crate::orbit::fold_chart::{FoldPartOutput, FoldPartTask};
use crate::sim::sweep::SweepPiece;
use serde::{Deserialize, Serialize};

/// A job's input, to be run elsewhere.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Task {
    /// Rows of a stability chart.
    ChartBand(ChartBand),
    /// The sense of one point of a tyre chart's Hopf boundaries.
    Sense(SensePointTask),
    /// One part of a speed sweep (Fig 5.23c): a direction, or a bisection.
    SweepPart(SweepPartTask),
    /// A chunk of a sweep direction's speeds, from the speed before's end state.
    SweepLeg(SweepLegTask),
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
    /// The point's sense.
    Sense(SenseResult),
    /// The sweep part's points or edge.
    SweepPiece(SweepPiece),
    /// The sweep chunk's points, and at its end the hand-over to the next chunk.
    SweepLeg(SweepLegPiece),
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

    /// The task as a worker message.
    pub fn to_json(&self) -> String {
        // a Task holds numbers, strings and enums only: serialising it cannot fail
        serde_json::to_string(self).unwrap_or_default()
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

/// A task from a JSON message, stepped by a worker: what the page's `web/worker.js` drives
/// (through the app's wasm export). A message that is not a task, or a task whose inputs do
/// not check out, is a [`JobError::BadInput`] in its [`Self::reply`], never a panic.
pub struct JsonTaskRun {
    run: Result<TaskRun, JobError>,
}

impl JsonTaskRun {
    /// The run of the task in `message`.
    pub fn new(message: &str) -> Self {
        let run = serde_json::from_str::<Task>(message)
            .map_err(|e| JobError::BadInput(format!("not a task: {e}")))
            .and_then(TaskRun::new);
        JsonTaskRun { run }
    }

    /// One step; true while work remains (false once finished or failed).
    pub fn step(&mut self) -> bool {
        let Ok(run) = &mut self.run else {
            return false;
        };
        match run.step() {
            Ok(p) => !p.finished(),
            Err(e) => {
                self.run = Err(e);
                false
            }
        }
    }

    /// How far it is (0 of 1 when it failed).
    pub fn progress(&self) -> Progress {
        self.run
            .as_ref()
            .map_or(Progress { done: 0, total: 1 }, TaskRun::progress)
    }

    /// The result so far, or why there is none, as JSON (`{"Ok": …}` / `{"Err": …}`): the
    /// partial result while it runs, the whole once finished.
    pub fn reply(&mut self) -> String {
        let result = match &mut self.run {
            Ok(run) => Ok(run.report()),
            Err(e) => Err(e.clone()),
        };
        write_reply(&result)
    }
}

fn write_reply(result: &Result<TaskOutput, JobError>) -> String {
    serde_json::to_string(result).unwrap_or_else(|e| {
        format!("{{\"Err\":{{\"Lost\":\"the result could not be written: {e}\"}}}}")
    })
}

/// A worker's whole work at once: the task of a JSON message, run to its end, its result (or
/// why not) as JSON.
pub fn run_json(message: &str) -> String {
    let mut run = JsonTaskRun::new(message);
    while run.step() {}
    run.reply()
}

/// The result of a worker's JSON reply ([`JsonTaskRun::reply`]).
pub fn reply_of_json(reply: &str) -> Result<TaskOutput, JobError> {
    serde_json::from_str::<Result<TaskOutput, JobError>>(reply)
        .unwrap_or_else(|e| Err(JobError::Lost(format!("an unreadable reply: {e}"))))
}
