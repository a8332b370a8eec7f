//! The worker pool natively (issue 20): threads that run the core's [`Task`]s, so the window's
//! frame only draws. The page's pool (`web_pool.rs`) has the same interface over Web Workers.
//!
//! `available_parallelism − 1` threads (at least 1, at most [`MAX_WORKERS`]); `SHIMMY_WORKERS`
//! sets the number (0: no pool, every job on the UI thread in slices, as before issue 20).

use crate::job::{JobError, Task, TaskOutput};
use std::collections::VecDeque;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};

/// The most workers a pool starts.
pub const MAX_WORKERS: usize = 8;

/// A finished task: its id and its result.
pub type Finished = (u64, Result<TaskOutput, JobError>);

/// Threads running tasks, fed from one queue.
pub struct WorkerPool {
    to_workers: Option<Sender<(u64, Task)>>,
    from_workers: Receiver<Finished>,
    size: usize,
    /// Ids handed to the threads and not yet back.
    running: Vec<u64>,
    /// Tasks waiting (kept here so that a stale one can be dropped before it starts).
    queue: VecDeque<(u64, Task)>,
    next_id: u64,
}

impl WorkerPool {
    /// The pool of the platform's size (or `SHIMMY_WORKERS`).
    pub fn start() -> Self {
        let wanted = std::env::var("SHIMMY_WORKERS")
            .ok()
            .and_then(|s| s.trim().parse::<usize>().ok())
            .unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, |n| n.get().saturating_sub(1).max(1))
            });
        Self::with_workers(wanted)
    }

    /// A pool of `n` threads (clamped to [`MAX_WORKERS`]; 0: none).
    pub fn with_workers(n: usize) -> Self {
        let n = n.min(MAX_WORKERS);
        let (to_workers, tasks) = channel::<(u64, Task)>();
        let (results, from_workers) = channel::<Finished>();
        let tasks = Arc::new(Mutex::new(tasks));
        let mut size = 0;
        for k in 0..n {
            let tasks = Arc::clone(&tasks);
            let results = results.clone();
            let spawned = std::thread::Builder::new()
                .name(format!("shimmy-worker-{k}"))
                .spawn(move || worker_loop(&tasks, &results));
            if spawned.is_ok() {
                size += 1;
            }
        }
        WorkerPool {
            to_workers: (size > 0).then_some(to_workers),
            from_workers,
            size,
            running: Vec::new(),
            queue: VecDeque::new(),
            next_id: 1,
        }
    }

    /// Workers able to take tasks (0: run everything here).
    pub fn ready(&self) -> usize {
        self.size
    }

    /// What the pool is, for the page's `data-workers` and the status line.
    pub fn status(&self) -> String {
        match self.size {
            0 => "no workers (the jobs run in slices of the frame)".into(),
            1 => "1 thread".into(),
            n => format!("{n} threads"),
        }
    }

    /// Queues a task; its id comes back with its result from [`Self::poll`].
    pub fn submit(&mut self, task: Task) -> u64 {
        let id = self.next_id;
        self.next_id += 1;
        self.queue.push_back((id, task));
        self.dispatch();
        id
    }

    /// Drops the waiting tasks whose ids `keep` refuses (a stale job's); a running one finishes
    /// and its result is ignored by its job.
    pub fn retain_queued(&mut self, keep: impl Fn(u64) -> bool) {
        self.queue.retain(|(id, _)| keep(*id));
    }

    /// Tasks handed out and not yet back, plus those waiting.
    pub fn pending(&self) -> usize {
        self.running.len() + self.queue.len()
    }

    /// The tasks finished since the last call.
    pub fn poll(&mut self) -> Vec<Finished> {
        let done: Vec<Finished> = self.from_workers.try_iter().collect();
        self.running.retain(|id| done.iter().all(|(d, _)| d != id));
        self.dispatch();
        done
    }

    /// Hands waiting tasks to the threads, two per thread at most in their channel (so that a
    /// stale task can still be dropped here).
    fn dispatch(&mut self) {
        let Some(tx) = &self.to_workers else { return };
        while self.running.len() < 2 * self.size {
            let Some((id, task)) = self.queue.pop_front() else {
                break;
            };
            if tx.send((id, task)).is_err() {
                break;
            }
            self.running.push(id);
        }
    }
}

fn worker_loop(tasks: &Mutex<Receiver<(u64, Task)>>, results: &Sender<Finished>) {
    loop {
        let next = match tasks.lock() {
            Ok(rx) => rx.recv(),
            Err(_) => return,
        };
        let Ok((id, task)) = next else { return };
        let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| task.run()))
            .unwrap_or_else(|_| Err(JobError::Lost("the task panicked".into())));
        if results.send((id, out)).is_err() {
            return;
        }
    }
}
