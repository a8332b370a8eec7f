//! [`TaskSlot`]: one core [`Task`] of an app job, run in the pool or here.

use crate::app::pool::WorkerPool;
use crate::job::{JobError, Progress, Report, Task, TaskOutput, TaskRun};
use web_time::{Duration, Instant};

/// Times a task lost with its worker is handed out again before its job reports the loss.
const RETRIES: u32 = 1;

/// Where a task is.
enum Place {
    /// Not started.
    Waiting,
    /// Out in the pool, under this id.
    Pool(u64),
    /// Stepped here, on the UI thread.
    Here(Box<TaskRun>),
    /// Finished, failed or cancelled.
    Over,
}

/// One task of a job, wherever it runs.
pub struct TaskSlot {
    task: Task,
    place: Place,
    /// Time spent in its steps, the pool's workers' or here [s] (the latest attempt's).
    pub busy_s: f64,
    /// Its longest step [s].
    pub max_step_s: f64,
    /// Steps taken here (none for a pooled task).
    pub steps_here: u64,
    /// Why it failed, if it did.
    pub error: Option<JobError>,
    /// How far it is (at its last report).
    pub progress: Progress,
    retries: u32,
}

impl TaskSlot {
    /// A task not yet started.
    pub fn new(task: Task) -> Self {
        TaskSlot {
            task,
            place: Place::Waiting,
            busy_s: 0.0,
            max_step_s: 0.0,
            steps_here: 0,
            error: None,
            progress: Progress { done: 0, total: 1 },
            retries: 0,
        }
    }

    /// Whether it has finished (or failed, or was cancelled).
    pub fn over(&self) -> bool {
        matches!(self.place, Place::Over)
    }

    /// Whether it runs in the pool.
    pub fn pooled(&self) -> bool {
        matches!(self.place, Place::Pool(_))
    }

    /// Whether the pool's task `id` is this one.
    pub fn owns(&self, id: u64) -> bool {
        matches!(self.place, Place::Pool(i) if i == id)
    }

    /// Starts it in the pool (as a task of job `job`) if the pool has or will have workers, else
    /// steps it here while `budget` is not spent; what it reported goes to `out` (in order). True while work remains.
    pub fn advance(
        &mut self,
        budget: Duration,
        pool: &mut WorkerPool,
        job: u64,
        out: &mut Vec<TaskOutput>,
    ) -> bool {
        if matches!(self.place, Place::Waiting) {
            self.place = if pool.usable() {
                Place::Pool(pool.submit(self.task.clone(), job))
            } else {
                match TaskRun::new(self.task.clone()) {
                    Ok(run) => Place::Here(Box::new(run)),
                    Err(e) => {
                        self.error = Some(e);
                        Place::Over
                    }
                }
            };
        }
        let Place::Here(run) = &mut self.place else {
            return !self.over();
        };
        let start = Instant::now();
        let mut finished = false;
        let mut failed = None;
        let mut stepped = false;
        // the work bound: the run's own step bound ends it
        while start.elapsed() < budget {
            let t = Instant::now();
            let step = run.step();
            stepped = true;
            self.steps_here += 1;
            self.max_step_s = self.max_step_s.max(t.elapsed().as_secs_f64());
            if let Ok(p) = &step {
                self.progress = *p;
            }
            match step {
                Ok(p) if p.finished() => {
                    finished = true;
                    break;
                }
                Ok(_) => {}
                Err(e) => {
                    failed = Some(e);
                    break;
                }
            }
        }
        self.busy_s += start.elapsed().as_secs_f64();
        // (a report only after a step, as a worker's: nothing is new without one)
        if failed.is_none() && stepped {
            out.push(run.report());
        }
        if let Some(e) = failed {
            self.error = Some(e);
            self.place = Place::Over;
        } else if finished {
            self.place = Place::Over;
        }
        !self.over()
    }

    /// Takes its reports among the pool's; a task lost with its worker is handed out again
    /// once (its reports start from scratch), then its error stays.
    pub fn receive(
        &mut self,
        reports: &[Report],
        pool: &mut WorkerPool,
        job: u64,
        out: &mut Vec<TaskOutput>,
    ) {
        for r in reports {
            if !self.owns(r.id) {
                continue;
            }
            self.busy_s = r.busy_s;
            self.max_step_s = self.max_step_s.max(r.max_step_s);
            self.progress = r.progress;
            match &r.result {
                Ok(o) => out.push(o.clone()),
                // the pool has no workers left: run here from the start
                Err(JobError::Lost(_)) if !pool.usable() => {
                    self.place = Place::Waiting;
                    continue;
                }
                Err(JobError::Lost(_)) if self.retries < RETRIES => {
                    self.retries += 1;
                    self.place = Place::Pool(pool.submit(self.task.clone(), job));
                    continue;
                }
                Err(e) => self.error = Some(e.clone()),
            }
            if r.last {
                self.place = Place::Over;
            }
        }
    }

    /// Stops it (in the pool, its worker is free within one step).
    pub fn cancel(&mut self, pool: &mut WorkerPool) {
        if let Place::Pool(id) = self.place {
            pool.cancel(id);
        }
        self.place = Place::Over;
    }
}
