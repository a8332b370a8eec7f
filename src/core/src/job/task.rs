//! The work a pool runs: a [`Task`] is a job's serialisable input, [`Task::run`] works it to its
//! end wherever it is (a Web Worker, a thread), and its [`TaskOutput`] comes back as data. In the
//! page the two cross the worker boundary as JSON ([`run_json`]; serde_json with exact float
//! round trips, so a pooled result equals the single-thread one bit for bit).

use super::{
    ChartBand, ChartBandJob, ChartBandOutput, JobError, SensePointTask, SenseResult, run_to_end,
};
use serde::{Deserialize, Serialize};

/// Steps a task may take before it is stopped ([`JobError::WorkBound`]).
const MAX_TASK_STEPS: usize = 100_000;

/// A job's input, to be run elsewhere.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Task {
    /// Rows of a stability chart.
    ChartBand(ChartBand),
    /// The sense of one point of a tyre chart's Hopf boundaries.
    Sense(SensePointTask),
}

/// A task's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum TaskOutput {
    /// The rows' counts.
    ChartBand(ChartBandOutput),
    /// The point's sense.
    Sense(SenseResult),
}

impl TaskOutput {
    /// The chart band's counts, if that is what this is.
    pub fn chart_band(self) -> Option<ChartBandOutput> {
        match self {
            TaskOutput::ChartBand(o) => Some(o),
            TaskOutput::Sense(_) => None,
        }
    }
}

impl Task {
    /// Works the task to its end (bounded).
    pub fn run(self) -> Result<TaskOutput, JobError> {
        match self {
            Task::ChartBand(band) => {
                let mut job = ChartBandJob::new(band)?;
                run_to_end(&mut job, MAX_TASK_STEPS)?;
                Ok(TaskOutput::ChartBand(job.into_output()))
            }
            // one point: a single bounded step of the sense study (its Newton solves and
            // branch are bounded there)
            Task::Sense(t) => {
                t.validate()?;
                Ok(TaskOutput::Sense(SenseResult::compute(&t.target, &t.mark)))
            }
        }
    }

    /// The task as a worker message.
    pub fn to_json(&self) -> String {
        // a Task holds numbers and enums only: serialising it cannot fail
        serde_json::to_string(self).unwrap_or_default()
    }
}

/// A worker's whole work: the task of a JSON message, run, its result (or why not) as JSON
/// (`{"Ok": …}` / `{"Err": …}`). A message that is not a task is a [`JobError::BadInput`], never a
/// panic.
pub fn run_json(message: &str) -> String {
    let result = serde_json::from_str::<Task>(message)
        .map_err(|e| JobError::BadInput(format!("not a task: {e}")))
        .and_then(Task::run);
    serde_json::to_string(&result).unwrap_or_else(|e| {
        format!("{{\"Err\":{{\"Lost\":\"the result could not be written: {e}\"}}}}")
    })
}

/// The result of a worker's JSON reply ([`run_json`]).
pub fn reply_of_json(reply: &str) -> Result<TaskOutput, JobError> {
    serde_json::from_str::<Result<TaskOutput, JobError>>(reply)
        .unwrap_or_else(|e| Err(JobError::Lost(format!("an unreadable reply: {e}"))))
}
