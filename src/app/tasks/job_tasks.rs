//! [`JobTasks`]: what every pool job does with its tasks, in one place (issue 20): the task group
//! advanced and received, and the figures the page publishes of it (busy time, longest step,
//! steps here, wall time, progress) with its first error under the job's name.

use super::TaskGroup;
use crate::app::pool::WorkerPool;
use crate::job::{Report, Task, TaskOutput};
use web_time::Duration;

/// A job's tasks (none before its first start, after a stop or a bad input) and their figures.
#[derive(Default)]
pub struct JobTasks {
    /// The job's name, first in its errors ("Sweep", "Orbit branches").
    name: &'static str,
    group: Option<TaskGroup>,
    /// Why the job cannot go on, for a notice.
    pub error: Option<String>,
    /// Time spent in its tasks' steps, by the pool's workers or here [s].
    pub busy_s: f64,
    /// Its longest step [s].
    pub max_step_s: f64,
    /// Steps taken on the UI thread (none for pooled tasks).
    pub steps_here: u64,
    /// Wall time from the start to the last task's end [s].
    pub finished_after_s: Option<f64>,
    /// (units done, units in all) at the last reports.
    pub progress: (usize, usize),
}

impl JobTasks {
    /// The tasks of job `name`, not yet started (the clock starts now).
    pub fn start(name: &'static str, tasks: Vec<Task>) -> Self {
        JobTasks {
            name,
            group: Some(TaskGroup::new(tasks)),
            ..JobTasks::default()
        }
    }

    /// The same, as a background job: its one long task waits in the pool's queue while any
    /// other job's task does ([`super::task_queue::background`]).
    pub fn start_background(name: &'static str, tasks: Vec<Task>) -> Self {
        JobTasks {
            name,
            group: Some(TaskGroup::background(tasks)),
            ..JobTasks::default()
        }
    }

    /// Job `name`, which cannot start: why, for its notice.
    pub fn failed(name: &'static str, why: impl std::fmt::Display) -> Self {
        JobTasks {
            name,
            error: Some(format!("{name}: {why}")),
            ..JobTasks::default()
        }
    }

    /// Drops the tasks (the frame cancels those out in the pool); the figures stay.
    pub fn stop(&mut self) {
        self.group = None;
    }

    /// The task group, if there is one.
    pub fn group(&self) -> Option<&TaskGroup> {
        self.group.as_ref()
    }

    /// Adds a task to the group (one that needs what an earlier task found); its index, or
    /// `None` when the job has no group (stopped).
    pub fn push(&mut self, task: Task) -> Option<usize> {
        let k = self.group.as_mut().map(|g| g.push(task));
        self.note();
        k
    }

    /// Whether a task remains.
    pub fn pending(&self) -> bool {
        self.group.as_ref().is_some_and(|g| !g.over())
    }

    /// Whether a task remains that is not out in the pool (it needs frames here).
    pub fn waiting(&self) -> bool {
        self.group.as_ref().is_some_and(TaskGroup::waiting)
    }

    /// Whether the pool's task `id` is one of the job's.
    pub fn owns(&self, id: u64) -> bool {
        self.group.as_ref().is_some_and(|g| g.owns(id))
    }

    /// [`TaskGroup::advance`]: whether it needs frames here, and the outputs to apply.
    pub fn advance(
        &mut self,
        budget: Duration,
        pool: &mut WorkerPool,
    ) -> (bool, Vec<(usize, TaskOutput)>) {
        let mut out = Vec::new();
        let going = self
            .group
            .as_mut()
            .is_some_and(|g| g.advance(budget, pool, &mut out));
        self.note();
        (going, out)
    }

    /// [`TaskGroup::receive`]: the outputs to apply.
    pub fn receive(
        &mut self,
        reports: &[Report],
        pool: &mut WorkerPool,
    ) -> Vec<(usize, TaskOutput)> {
        let mut out = Vec::new();
        if let Some(g) = self.group.as_mut() {
            g.receive(reports, pool, &mut out);
        }
        self.note();
        out
    }

    /// The group's figures and its first error, kept.
    fn note(&mut self) {
        let Some(g) = self.group.as_ref() else {
            return;
        };
        self.busy_s = g.busy_s();
        self.max_step_s = g.max_step_s();
        self.steps_here = g.steps_here();
        self.finished_after_s = g.finished_after_s;
        self.progress = g.progress();
        if let Some(e) = g.errors().next() {
            self.error = Some(format!("{}: {e}", self.name));
        }
    }
}

/// A job whose tasks are [`JobTasks`]: it says what their outputs do; the rest (whether work
/// remains, whose task a report is, advancing and receiving) is the same for every job.
pub trait PoolJob {
    /// Its tasks.
    fn tasks(&self) -> &JobTasks;
    /// Its tasks, to advance.
    fn tasks_mut(&mut self) -> &mut JobTasks;
    /// Applies its tasks' outputs (partial while they run).
    fn apply(&mut self, out: Vec<(usize, TaskOutput)>);

    /// Whether work remains.
    fn pending(&self) -> bool {
        self.tasks().pending()
    }

    /// Whether the pool's task `id` is this job's.
    fn owns(&self, id: u64) -> bool {
        self.tasks().owns(id)
    }

    /// Hands its tasks to the pool where it has workers, else steps them here while `budget` is
    /// not spent (a step once begun runs to its end); true while it needs frames here (its pooled
    /// tasks' reports wake the frame; [`Self::pending`] says whether work remains).
    fn advance(&mut self, budget: Duration, pool: &mut WorkerPool) -> bool {
        let (going, out) = self.tasks_mut().advance(budget, pool);
        self.apply(out);
        // (applying may have added a task: a sweep chunk's successor)
        going || self.tasks().waiting()
    }

    /// Takes its tasks' reports among the pool's.
    fn receive(&mut self, reports: &[Report], pool: &mut WorkerPool) {
        let out = self.tasks_mut().receive(reports, pool);
        self.apply(out);
    }
}
