//! [`TaskGroup`]: the tasks of one app job, with the job's wall time and busy time.

use super::TaskSlot;
use crate::app::pool::WorkerPool;
use crate::job::{JobError, Report, Task, TaskOutput};
use web_time::{Duration, Instant};

/// The tasks of one job.
pub struct TaskGroup {
    /// The tasks, in the job's order.
    pub slots: Vec<TaskSlot>,
    /// The job's number in the pool's queue ([`super::task_queue::new_job_id`]).
    job: u64,
    started: Instant,
    /// Wall time from the start to the last task's end [s].
    pub finished_after_s: Option<f64>,
}

impl TaskGroup {
    /// The job's tasks, not yet started (the clock starts now).
    pub fn new(tasks: Vec<Task>) -> Self {
        TaskGroup {
            slots: tasks.into_iter().map(TaskSlot::new).collect(),
            job: super::task_queue::new_job_id(),
            started: Instant::now(),
            finished_after_s: None,
        }
    }

    /// Advances the tasks in order under `budget` (the pooled ones only start; the others step
    /// here); their reports go to `out` as (task index, output). True while it needs frames
    /// here (a task stepped here, or not started); the pooled tasks' reports come back through
    /// [`Self::receive`], waking the frame ([`WorkerPool::set_waker`]).
    pub fn advance(
        &mut self,
        budget: Duration,
        pool: &mut WorkerPool,
        out: &mut Vec<(usize, TaskOutput)>,
    ) -> bool {
        let start = Instant::now();
        let mut got = Vec::new();
        for (k, slot) in self.slots.iter_mut().enumerate() {
            if slot.over() {
                continue;
            }
            let left = budget.saturating_sub(start.elapsed());
            slot.advance(left, pool, self.job, &mut got);
            out.extend(got.drain(..).map(|o| (k, o)));
        }
        self.note_end();
        self.waiting()
    }

    /// The same, as a background job ([`super::task_queue::background`]): its tasks wait in the
    /// pool's queue while any other job's task does.
    pub fn background(tasks: Vec<Task>) -> Self {
        let mut g = Self::new(tasks);
        g.job = super::task_queue::background(g.job);
        g
    }

    /// Adds a task at the end (a task that needs what an earlier one found: a sweep leg's next
    /// chunk); its index.
    pub fn push(&mut self, task: Task) -> usize {
        self.slots.push(TaskSlot::new(task));
        self.finished_after_s = None;
        self.slots.len() - 1
    }

    /// Whether a task remains that is not out in the pool.
    pub fn waiting(&self) -> bool {
        self.slots.iter().any(|s| !s.over() && !s.pooled())
    }

    /// Takes the group's reports among the pool's.
    pub fn receive(
        &mut self,
        reports: &[Report],
        pool: &mut WorkerPool,
        out: &mut Vec<(usize, TaskOutput)>,
    ) {
        let mut got = Vec::new();
        for (k, slot) in self.slots.iter_mut().enumerate() {
            slot.receive(reports, pool, self.job, &mut got);
            out.extend(got.drain(..).map(|o| (k, o)));
        }
        self.note_end();
    }

    fn note_end(&mut self) {
        if self.finished_after_s.is_none() && self.over() {
            self.finished_after_s = Some(self.started.elapsed().as_secs_f64());
        }
    }

    /// Whether every task is over.
    pub fn over(&self) -> bool {
        self.slots.iter().all(TaskSlot::over)
    }

    /// Whether the pool's task `id` is one of the group's.
    pub fn owns(&self, id: u64) -> bool {
        self.slots.iter().any(|s| s.owns(id))
    }

    /// Stops every task.
    pub fn cancel(&mut self, pool: &mut WorkerPool) {
        for s in &mut self.slots {
            s.cancel(pool);
        }
    }

    /// The tasks' busy time, summed [s].
    pub fn busy_s(&self) -> f64 {
        self.slots.iter().map(|s| s.busy_s).sum()
    }

    /// The longest step of any task [s].
    pub fn max_step_s(&self) -> f64 {
        self.slots.iter().map(|s| s.max_step_s).fold(0.0, f64::max)
    }

    /// (units done, units in all) over the tasks, at their last reports.
    pub fn progress(&self) -> (usize, usize) {
        self.slots.iter().fold((0, 0), |(d, t), s| {
            let p = s.progress;
            (d + p.done, t + p.total)
        })
    }

    /// Steps taken on the UI thread.
    pub fn steps_here(&self) -> u64 {
        self.slots.iter().map(|s| s.steps_here).sum()
    }

    /// Whether any task runs in the pool.
    pub fn pooled(&self) -> bool {
        self.slots.iter().any(TaskSlot::pooled)
    }

    /// The tasks' errors, in order.
    pub fn errors(&self) -> impl Iterator<Item = &JobError> {
        self.slots.iter().filter_map(|s| s.error.as_ref())
    }
}
