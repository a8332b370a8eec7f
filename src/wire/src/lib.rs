//! The worker messages of the job pool (issue 20): shimmy-core's [`Task`]s and their results as
//! JSON, the page's messages between its UI thread and its Web Workers (`web/worker.js`).
//!
//! serde_json with exact float round trips (its `float_roundtrip`), so a pooled result equals
//! the single-thread one bit for bit; the numbers JSON cannot carry (NaN, ±∞) go as strings
//! (`shimmy_core::num::wire`).
//!
//! Its own crate so that the page's build (`--profile web`) compiles the messages' serialisers,
//! which are instantiated here where they are called, for size (opt-level "z", about 7 % of the
//! page's code at shimmy-core's opt-level 3), while the numerics keep opt-level 3.

use shimmy_core::job::{JobError, Progress, Task, TaskOutput, TaskRun};

/// The task as a worker message.
pub fn task_json(task: &Task) -> String {
    // a Task holds numbers, strings and enums only: serialising it cannot fail
    serde_json::to_string(task).unwrap_or_default()
}

/// The task in a worker message, or why it is none ([`JobError::BadInput`]).
pub fn task_of_json(message: &str) -> Result<Task, JobError> {
    serde_json::from_str::<Task>(message)
        .map_err(|e| JobError::BadInput(format!("not a task: {e}")))
}

/// A task's result (or why there is none) as a worker's reply (`{"Ok": …}` / `{"Err": …}`).
pub fn reply_json(result: &Result<TaskOutput, JobError>) -> String {
    serde_json::to_string(result).unwrap_or_else(|e| {
        format!("{{\"Err\":{{\"Lost\":\"the result could not be written: {e}\"}}}}")
    })
}

/// The result of a worker's reply ([`JsonTaskRun::reply`]); an unreadable one is
/// [`JobError::Lost`].
pub fn reply_of_json(reply: &str) -> Result<TaskOutput, JobError> {
    serde_json::from_str::<Result<TaskOutput, JobError>>(reply)
        .unwrap_or_else(|e| Err(JobError::Lost(format!("an unreadable reply: {e}"))))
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
        JsonTaskRun {
            run: task_of_json(message).and_then(TaskRun::new),
        }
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

    /// The result so far, or why there is none, as JSON: the partial result while it runs, the
    /// whole once finished.
    pub fn reply(&mut self) -> String {
        let result = match &mut self.run {
            Ok(run) => Ok(run.report()),
            Err(e) => Err(e.clone()),
        };
        reply_json(&result)
    }
}

/// A worker's whole work at once: the task of a JSON message, run to its end, its result (or
/// why not) as JSON.
pub fn run_json(message: &str) -> String {
    let mut run = JsonTaskRun::new(message);
    while run.step() {}
    run.reply()
}
