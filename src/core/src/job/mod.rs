//! One shape for the heavy computations (issue 20), after diffsol's `step() -> Result<..>`: a job
//! is a plain value built from its inputs; [`Job::step`] does one bounded piece of its work and
//! says how far it is ([`Progress`]) or why it cannot go on ([`JobError`]); it is cancelled by
//! dropping it between steps; [`Job::output`] is its result so far (partial until the last step).
//!
//! What runs elsewhere (a Web Worker of the page, a thread of the native window or the CLI) is a
//! [`Task`]: the serialisable input of a job, stepped by a [`TaskRun`] (or worked on to its end
//! by [`Task::run`]), whose [`TaskOutput`] comes back as data, partial while it runs. The same code computes it wherever it runs, so a pooled
//! result equals the single-thread one bit for bit.

mod analyses;
mod boundary_tasks;
mod chart_band;
mod locus_band;
mod sense_point;
mod sense_tasks;
mod sliding_task;
mod surface_task;
mod sweep_plan;
mod task;
mod task_run;
mod threads;

pub use analyses::{
    MAX_BRANCH_MESH, MAX_BRANCH_POINTS, RigidBranchesRun, RigidBranchesTask, RigidBranchesUpdate,
    SweepLegPiece, SweepLegTask, SweepPartTask, TyreBranchesRun, TyreBranchesTask,
};
pub use boundary_tasks::{CrossingRowsTask, MAX_CROSSING_ROWS};
pub use chart_band::{ChartBand, ChartBandJob, ChartBandOutput};
pub use locus_band::{LocusBand, LocusBandTask, MAX_LOCUS_POINTS};
pub use sense_point::{SenseMark, SensePointTask, SenseResult, SenseTarget};
pub use sense_tasks::{BautinTask, SensedMark, ZoneBranch, ZoneBranchTask};
pub use sliding_task::SlidingBranchRun;
pub use surface_task::SurfaceRun;
pub use sweep_plan::{SweepPlan, SweepPlanTask};
pub use task::{Report, Task, TaskOutput};
pub use task_run::{MAX_TASK_STEPS, TaskRun};
pub use threads::{fold_chart_on_threads, run_on_threads};

use serde::{Deserialize, Serialize};
use std::fmt;

/// How far a job is: `done` of `total` units (rows, points, speeds…).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Progress {
    /// Units done.
    pub done: usize,
    /// Units in all.
    pub total: usize,
}

impl Progress {
    /// Whether every unit is done.
    pub fn finished(&self) -> bool {
        self.done >= self.total
    }
}

/// Why a job cannot go on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum JobError {
    /// Its inputs are not usable (out of range, or a message that is not a task).
    BadInput(String),
    /// It ran out of its work bound without finishing.
    WorkBound {
        /// Steps taken.
        steps: usize,
    },
    /// The place it ran in failed (a worker that died, a thread that panicked).
    Lost(String),
}

impl fmt::Display for JobError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            JobError::BadInput(why) => write!(f, "bad input: {why}"),
            JobError::WorkBound { steps } => {
                write!(f, "stopped after {steps} steps without finishing")
            }
            JobError::Lost(why) => write!(f, "the worker was lost: {why}"),
        }
    }
}

impl std::error::Error for JobError {}

/// A computation advanced one bounded step at a time.
pub trait Job {
    /// The result (partial until a step reports [`Progress::finished`]).
    type Output;
    /// One bounded piece of work.
    fn step(&mut self) -> Result<Progress, JobError>;
    /// The result so far.
    fn output(&self) -> &Self::Output;
}

/// Steps `job` until it has finished, at most `max_steps` times.
pub fn run_to_end<J: Job>(job: &mut J, max_steps: usize) -> Result<Progress, JobError> {
    for _ in 0..max_steps {
        let p = job.step()?;
        if p.finished() {
            return Ok(p);
        }
    }
    Err(JobError::WorkBound { steps: max_steps })
}
