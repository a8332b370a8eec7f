//! [`TaskQueue`]: the pool's waiting tasks and the order its workers take them in (issue 20).
//!
//! The next task is the oldest one of the job that has had the least of the workers' time so far
//! (least attained service): a job's size is not known before it runs, and this order lets the
//! short jobs of a page (a chart's bands, the orbit branches) finish while a long one (the speed
//! sweep, its legs in short chunks) goes on, instead of queueing behind it. Between jobs that have
//! had the same time, first come, first served. A background job ([`background`]: one long task
//! that cannot be split, the sliding orbits' branch) waits until no other job's task does: it
//! would otherwise hold the worker for its whole length as soon as it is the job with no time.
//! Both pools (threads natively, Web Workers in the page) keep their waiting tasks here.

use std::collections::{HashMap, VecDeque};

/// The jobs whose time is remembered at most (the oldest are forgotten first; a forgotten job
/// counts as one that has had no time).
const JOBS_REMEMBERED: usize = 256;

/// Waiting tasks of type `T` under their ids, with their jobs' time so far.
pub struct TaskQueue<T> {
    waiting: VecDeque<(u64, u64, T)>,
    /// Each running task's job and the time it has reported so far [s].
    running: HashMap<u64, (u64, f64)>,
    /// Each job's time in its finished tasks' and running tasks' reports [s], oldest job first.
    attained: VecDeque<(u64, f64)>,
}

impl<T> Default for TaskQueue<T> {
    fn default() -> Self {
        TaskQueue {
            waiting: VecDeque::new(),
            running: HashMap::new(),
            attained: VecDeque::new(),
        }
    }
}

impl<T> TaskQueue<T> {
    /// Queues task `id` of job `job`.
    pub fn push(&mut self, id: u64, job: u64, task: T) {
        self.waiting.push_back((id, job, task));
    }

    /// The next task to hand out (it then counts as running), if any waits.
    pub fn pop(&mut self) -> Option<(u64, T)> {
        let mut best: Option<(usize, f64)> = None;
        for (k, (_, job, _)) in self.waiting.iter().enumerate() {
            // (a background job after every other: its time counts from a day on)
            let t = self.attained_s(*job) + if is_background(*job) { 86_400.0 } else { 0.0 };
            if best.is_none_or(|(_, b)| t < b) {
                best = Some((k, t));
            }
        }
        let (k, _) = best?;
        let (id, job, task) = self.waiting.remove(k)?;
        self.running.insert(id, (job, 0.0));
        Some((id, task))
    }

    /// Task `id` reported `busy_s` of work so far (its whole time: a later report replaces an
    /// earlier one); `last`: it is over.
    pub fn reported(&mut self, id: u64, busy_s: f64, last: bool) {
        let Some((job, seen)) = self.running.get_mut(&id) else {
            return;
        };
        let job = *job;
        let more = if busy_s.is_finite() {
            (busy_s - *seen).max(0.0)
        } else {
            0.0
        };
        *seen += more;
        if last {
            self.running.remove(&id);
        }
        if let Some(entry) = self.attained.iter_mut().find(|(j, _)| *j == job) {
            entry.1 += more;
        } else {
            if self.attained.len() >= JOBS_REMEMBERED {
                self.attained.pop_front();
            }
            self.attained.push_back((job, more));
        }
    }

    /// The time job `job` has had so far [s].
    pub fn attained_s(&self, job: u64) -> f64 {
        self.attained
            .iter()
            .find(|(j, _)| *j == job)
            .map_or(0.0, |(_, t)| *t)
    }

    /// Drops the waiting tasks whose ids `keep` refuses.
    pub fn retain(&mut self, keep: impl Fn(u64) -> bool) {
        self.waiting.retain(|(id, _, _)| keep(*id));
    }

    /// Forgets running task `id` (cancelled or lost: its time so far stays its job's).
    pub fn forget(&mut self, id: u64) {
        self.running.remove(&id);
    }

    /// Takes every waiting task out, oldest first.
    pub fn drain(&mut self) -> Vec<(u64, T)> {
        self.waiting.drain(..).map(|(id, _, t)| (id, t)).collect()
    }

    /// Tasks waiting.
    pub fn len(&self) -> usize {
        self.waiting.len()
    }

    /// Whether no task waits.
    pub fn is_empty(&self) -> bool {
        self.waiting.is_empty()
    }
}

/// A number for a new job's tasks, unique in the app's run ([`TaskQueue::push`]'s `job`).
pub fn new_job_id() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

/// The bit that marks a job number as a background job's.
const BACKGROUND_BIT: u64 = 1 << 63;

/// Job number `job` as a background job's: its tasks wait while any other job's task waits.
pub fn background(job: u64) -> u64 {
    job | BACKGROUND_BIT
}

/// Whether job number `job` is a background job's.
pub fn is_background(job: u64) -> bool {
    job & BACKGROUND_BIT != 0
}
