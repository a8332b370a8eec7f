//! The worker pool natively (issue 20): threads that run the core's [`Task`]s, so the window's
//! frame only draws. The page's pool (`web_pool.rs`) has the same interface over Web Workers.
//!
//! A thread steps its task ([`TaskRun`]), checks between steps whether it was cancelled (so a
//! [`WorkerPool::cancel`] frees it within one step) and reports what the task has found so far as
//! it goes ([`Report`] with `last: false`, at most every [`PARTIAL_EVERY`]).
//!
//! `available_parallelism − 1` threads (at least 1, at most [`MAX_WORKERS`]); `SHIMMY_WORKERS`
//! sets the number (0: no pool, every job on the UI thread in slices, as before issue 20).

use crate::app::tasks::task_queue::TaskQueue;
use crate::job::{JobError, Progress, Report, Task, TaskRun};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The most workers a pool starts.
pub const MAX_WORKERS: usize = 8;

/// While the threads work, their reports wake the window's frame at most this often.
pub const REPORT_FRAME_INTERVAL: Duration = Duration::from_millis(200);

/// Least time between two partial reports of a task.
pub const PARTIAL_EVERY: Duration = Duration::from_millis(150);

/// A task handed to the threads, with its cancel flag.
type Handed = (u64, Task, Arc<AtomicBool>);

/// Threads running tasks, fed from one queue.
pub struct WorkerPool {
    to_workers: Option<Sender<Handed>>,
    from_workers: Receiver<Report>,
    size: usize,
    /// Tasks handed to the threads and not yet back, with their cancel flags.
    running: Vec<(u64, Arc<AtomicBool>)>,
    /// Tasks waiting (kept here so that a stale one can be dropped before it starts), handed
    /// out in [`TaskQueue`]'s order.
    queue: TaskQueue<Task>,
    next_id: u64,
    /// The app's context, woken when a thread reports (shared with the threads).
    waker: Waker,
}

/// The context the threads wake after each report, once the app has given it.
type Waker = Arc<Mutex<Option<egui::Context>>>;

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
        let (to_workers, tasks) = channel::<Handed>();
        let (reports, from_workers) = channel::<Report>();
        let tasks = Arc::new(Mutex::new(tasks));
        let waker: Waker = Arc::new(Mutex::new(None));
        let mut size = 0;
        for k in 0..n {
            let tasks = Arc::clone(&tasks);
            let reports = reports.clone();
            let wake = Arc::clone(&waker);
            let spawned = std::thread::Builder::new()
                .name(format!("shimmy-worker-{k}"))
                .spawn(move || worker_loop(&tasks, &reports, &wake));
            if spawned.is_ok() {
                size += 1;
            }
        }
        WorkerPool {
            to_workers: (size > 0).then_some(to_workers),
            from_workers,
            size,
            running: Vec::new(),
            queue: TaskQueue::default(),
            next_id: 1,
            waker,
        }
    }

    /// Wakes `ctx` (a repaint) whenever a thread reports, from now on.
    pub fn set_waker(&mut self, ctx: &egui::Context) {
        if let Ok(mut w) = self.waker.lock()
            && w.is_none()
        {
            *w = Some(ctx.clone());
        }
    }

    /// Workers able to take tasks (0: run everything here).
    pub fn ready(&self) -> usize {
        self.size
    }

    /// Threads it has.
    pub fn workers(&self) -> usize {
        self.size
    }

    /// Whether tasks submitted now will run (it has threads).
    pub fn usable(&self) -> bool {
        self.size > 0
    }

    /// The UI thread's time reading the workers' replies (none here: the threads hand over their
    /// results as values), for the same figures as the page's.
    pub fn heard_figures(&self) -> (f64, f64, usize) {
        (0.0, 0.0, 0)
    }

    /// What the pool is, for the page's `data-workers` and the status line.
    pub fn status(&self) -> String {
        match self.size {
            0 => "no workers (the jobs run in slices of the frame)".into(),
            1 => "1 thread".into(),
            n => format!("{n} threads"),
        }
    }

    /// Queues a task of job `job` (any number the job keeps for all its tasks: the queue's
    /// order goes by the jobs' time so far); its id comes back with its reports from
    /// [`Self::poll`].
    pub fn submit(&mut self, task: Task, job: u64) -> u64 {
        let id = self.next_id;
        self.next_id += 1;
        self.queue.push(id, job, task);
        self.dispatch();
        id
    }

    /// Drops the waiting tasks whose ids `keep` refuses (a stale job's) and cancels the running
    /// ones (their threads stop within one step; nothing more is heard of them).
    pub fn retain(&mut self, keep: impl Fn(u64) -> bool) {
        self.queue.retain(&keep);
        for (id, flag) in &self.running {
            if !keep(*id) {
                flag.store(true, Ordering::Relaxed);
            }
        }
    }

    /// Cancels task `id` (waiting or running).
    pub fn cancel(&mut self, id: u64) {
        self.retain(|i| i != id);
    }

    /// Tasks handed out and not yet back (cancelled ones until their thread is free), plus those
    /// waiting.
    pub fn pending(&self) -> usize {
        self.running.len() + self.queue.len()
    }

    /// Threads cannot be killed (the page's e2e kills a Web Worker this way); a task that
    /// panics is caught in its thread and reported lost instead.
    pub fn kill_worker(&mut self, _k: usize) {}

    /// What the threads said since the last call (partial and last reports).
    pub fn poll(&mut self) -> Vec<Report> {
        let heard: Vec<Report> = self.from_workers.try_iter().collect();
        let cancelled = |id: u64| {
            self.running
                .iter()
                .any(|(i, f)| *i == id && f.load(Ordering::Relaxed))
        };
        let wanted: Vec<Report> = heard.iter().filter(|r| !cancelled(r.id)).cloned().collect();
        for r in &heard {
            self.queue.reported(r.id, r.busy_s, r.last);
        }
        self.running
            .retain(|(id, _)| heard.iter().all(|r| !(r.last && r.id == *id)));
        self.dispatch();
        wanted
    }

    /// Hands waiting tasks to the threads, two per thread at most in their channel (so that a
    /// stale task can still be dropped here).
    fn dispatch(&mut self) {
        let Some(tx) = &self.to_workers else { return };
        while self.running.len() < 2 * self.size {
            let Some((id, task)) = self.queue.pop() else {
                break;
            };
            let flag = Arc::new(AtomicBool::new(false));
            if tx.send((id, task, Arc::clone(&flag))).is_err() {
                break;
            }
            self.running.push((id, flag));
        }
    }
}

fn worker_loop(tasks: &Mutex<Receiver<Handed>>, to_pool: &Sender<Report>, waker: &Waker) {
    // every report wakes the app's frame (once it has given its context)
    let send = |r: Report| {
        let last = r.last;
        let sent = to_pool.send(r).is_ok();
        if let Ok(w) = waker.lock()
            && let Some(ctx) = w.as_ref()
        {
            if last {
                ctx.request_repaint();
            } else {
                ctx.request_repaint_after(REPORT_FRAME_INTERVAL);
            }
        }
        sent
    };
    loop {
        let next = match tasks.lock() {
            Ok(rx) => rx.recv(),
            Err(_) => return,
        };
        let Ok((id, task, cancel)) = next else { return };
        let sent = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            work(id, task, &cancel, &send)
        }));
        let ok = sent.unwrap_or_else(|_| {
            send(Report {
                id,
                result: Err(JobError::Lost("the task panicked".into())),
                last: true,
                busy_s: 0.0,
                max_step_s: 0.0,
                progress: Progress { done: 0, total: 1 },
            })
        });
        if !ok {
            return;
        }
    }
}

/// Steps one task to its end (or its cancel), reporting as it goes; false once nobody listens.
fn work(id: u64, task: Task, cancel: &AtomicBool, send: &dyn Fn(Report) -> bool) -> bool {
    let report = |result, last, busy: Duration, longest: Duration, progress| Report {
        id,
        result,
        last,
        busy_s: busy.as_secs_f64(),
        max_step_s: longest.as_secs_f64(),
        progress,
    };
    let nothing = Progress { done: 0, total: 1 };
    let mut run = match TaskRun::new(task) {
        Ok(run) => run,
        Err(e) => {
            return send(report(
                Err(e),
                true,
                Duration::ZERO,
                Duration::ZERO,
                nothing,
            ));
        }
    };
    let (mut busy, mut longest) = (Duration::ZERO, Duration::ZERO);
    let mut last_post = Instant::now();
    let mut last_done = 0;
    loop {
        if cancel.load(Ordering::Relaxed) {
            // the pool drops anything a cancelled task says: its last word frees its place
            return send(report(
                Err(JobError::Lost("cancelled".into())),
                true,
                busy,
                longest,
                run.progress(),
            ));
        }
        let t = Instant::now();
        let step = run.step();
        let dt = t.elapsed();
        busy += dt;
        longest = longest.max(dt);
        match step {
            Err(e) => {
                return send(report(Err(e), true, busy, longest, nothing));
            }
            Ok(p) if p.finished() => {
                return send(report(Ok(run.report()), true, busy, longest, p));
            }
            Ok(p) => {
                if p.done != last_done && last_post.elapsed() >= PARTIAL_EVERY {
                    last_done = p.done;
                    last_post = Instant::now();
                    if !send(report(Ok(run.report()), false, busy, longest, p)) {
                        return false;
                    }
                }
            }
        }
    }
}
