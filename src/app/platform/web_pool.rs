//! The worker pool in the page (issue 20): Web Workers that run the core's [`Task`]s, so the
//! page's UI thread only draws. Each worker (`web/worker.js`) instantiates the page's own wasm
//! module, posted to it already compiled (`globalThis.shimmyWasm`, set by index.html: nothing is
//! downloaded twice), and answers one task at a time: JSON in, JSON out ([`shimmy_wire::run_json`]).
//!
//! A worker steps its task and yields between slices of steps, so a [`WorkerPool::cancel`] stops it
//! within one step; it reports what the task has found so far as it goes ([`Report`] with
//! `last: false`), and its busy time with each report.
//!
//! `navigator.hardwareConcurrency − 1` workers (at least 1, at most [`MAX_WORKERS`]); `?workers=N`
//! in the page's URL sets the number (0: no pool, every job on the UI thread in slices, as before).
//! Until the workers are ready, and where they cannot start, [`WorkerPool::ready`] is 0 and the
//! jobs run on the UI thread; [`WorkerPool::status`] says which. A worker that dies loses its task
//! ([`JobError::Lost`], its job hands it out again) and is started again once.

use crate::app::tasks::task_queue::TaskQueue;
use crate::job::{JobError, Progress, Report, Task};
use shimmy_wire::{JsonTaskRun, reply_of_json, task_json};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// The most workers a pool starts.
pub const MAX_WORKERS: usize = 8;

/// While the workers work, their reports wake the page's frame at most this often (a frame under
/// software rendering takes hundreds of milliseconds of a core the workers would otherwise
/// have: at 2 frames a second the UI thread leaves them most of it); the last report at once.
pub const REPORT_FRAME_INTERVAL: web_time::Duration = web_time::Duration::from_millis(500);

/// A worker's task (driven by `web/worker.js` in the worker): the task of a JSON message, stepped,
/// its result so far as JSON. Never panics on a bad message: a typed error comes back in the reply.
#[wasm_bindgen]
pub struct ShimmyTaskRun(JsonTaskRun);

#[wasm_bindgen]
impl ShimmyTaskRun {
    /// The run of the task in `message`.
    #[wasm_bindgen(constructor)]
    pub fn new(message: &str) -> ShimmyTaskRun {
        ShimmyTaskRun(JsonTaskRun::new(message))
    }

    /// One bounded step; true while work remains.
    pub fn step(&mut self) -> bool {
        self.0.step()
    }

    /// Units done.
    pub fn done_units(&self) -> usize {
        self.0.progress().done
    }

    /// Units in all (an estimate for some tasks).
    pub fn total_units(&self) -> usize {
        self.0.progress().total
    }

    /// The result so far (the whole once finished), or why there is none, as JSON.
    pub fn reply(&mut self) -> String {
        self.0.reply()
    }
}

/// A worker and what it is doing.
struct Slot {
    worker: web_sys::Worker,
    ready: bool,
    failed: Option<String>,
    running: Option<u64>,
    /// The running task was cancelled (the worker says "cancelled" within one step).
    cancelling: bool,
    restarts: u32,
}

/// What the pool's message handlers and its frame-side methods share: a worker that finishes a
/// task takes the next waiting one at once, in its message handler, so the workers do not wait
/// for the page's next frame (which software rendering can make 300 ms apart).
#[derive(Default)]
struct Shared {
    slots: Vec<Slot>,
    /// The waiting tasks (as JSON), handed out in [`TaskQueue`]'s order.
    queue: TaskQueue<String>,
    reports: Vec<Report>,
    /// Workers that died and why (the status says so).
    deaths: Vec<String>,
    /// The app's context, woken when a worker reports (so that the UI thread draws no frames
    /// while it only waits for its workers).
    waker: Option<egui::Context>,
    /// The UI thread's time in the workers' message handlers (reading their replies) [s], the
    /// longest one [s], and the replies' characters.
    heard: (f64, f64, usize),
}

/// Web Workers running tasks.
pub struct WorkerPool {
    shared: Rc<RefCell<Shared>>,
    /// The workers' message and error handlers (kept alive as long as the pool).
    handlers: Vec<Handlers>,
    next_id: u64,
    /// Why there is no pool (no module, no Worker, `?workers=0`).
    unavailable: Option<String>,
}

type Handlers = (
    Closure<dyn FnMut(web_sys::MessageEvent)>,
    Closure<dyn FnMut(web_sys::ErrorEvent)>,
);

impl WorkerPool {
    /// The page's pool (its size from the URL or the browser).
    pub fn start() -> Self {
        let mut pool = WorkerPool {
            shared: Rc::new(RefCell::new(Shared::default())),
            handlers: Vec::new(),
            next_id: 1,
            unavailable: None,
        };
        let n = wanted_workers();
        if n == 0 {
            pool.unavailable = Some("workers=0 in the URL".into());
            return pool;
        }
        let Some(init) = init_message() else {
            pool.unavailable = Some("the page did not pass its wasm module".into());
            return pool;
        };
        for k in 0..n {
            match spawn(k, &init, &pool.shared) {
                Ok((slot, h)) => {
                    pool.shared.borrow_mut().slots.push(slot);
                    pool.handlers.push(h);
                }
                Err(e) => {
                    pool.unavailable = Some(format!("a Web Worker could not start: {e}"));
                    break;
                }
            }
        }
        if pool.handlers.is_empty() && pool.unavailable.is_none() {
            pool.unavailable = Some("no Web Worker started".into());
        }
        pool
    }

    /// Workers ready to take tasks (0 while they start, or without a pool: run here).
    pub fn ready(&self) -> usize {
        self.shared
            .borrow()
            .slots
            .iter()
            .filter(|s| s.ready)
            .count()
    }

    /// Wakes `ctx` (a repaint) whenever a worker reports, from now on.
    pub fn set_waker(&mut self, ctx: &egui::Context) {
        let mut sh = self.shared.borrow_mut();
        if sh.waker.is_none() {
            sh.waker = Some(ctx.clone());
        }
    }

    /// Workers it has or is starting (not those that failed).
    pub fn workers(&self) -> usize {
        if self.unavailable.is_some() {
            return 0;
        }
        self.shared
            .borrow()
            .slots
            .iter()
            .filter(|s| s.ready || s.failed.is_none())
            .count()
    }

    /// Whether tasks submitted now will run: a worker is ready, or one is still starting.
    pub fn usable(&self) -> bool {
        self.unavailable.is_none()
            && self
                .shared
                .borrow()
                .slots
                .iter()
                .any(|s| s.ready || s.failed.is_none() || s.restarts == 0)
    }

    /// The UI thread's time reading the workers' replies [s], the longest read [s], and the
    /// replies' characters, since the page started (`data-pool-ui`).
    pub fn heard_figures(&self) -> (f64, f64, usize) {
        self.shared.borrow().heard
    }

    /// What the pool is, for `data-workers` and the status line.
    pub fn status(&self) -> String {
        if let Some(why) = &self.unavailable {
            return format!("no workers ({why}): the jobs run in slices of the frame");
        }
        let sh = self.shared.borrow();
        let ready = sh.slots.iter().filter(|s| s.ready).count();
        let failed = sh.slots.iter().find_map(|s| s.failed.clone());
        let pool = match (ready, failed) {
            (0, Some(why)) => {
                return format!("no workers ({why}): the jobs run in slices of the frame");
            }
            (0, None) => format!("{} Web Workers starting", sh.slots.len()),
            (1, _) => "1 Web Worker".into(),
            (n, _) => format!("{n} Web Workers"),
        };
        match sh.deaths.last() {
            Some(why) => format!(
                "{pool} ({} died and {} restarted: {why})",
                sh.deaths.len(),
                sh.slots.iter().filter(|s| s.restarts > 0).count()
            ),
            None => pool,
        }
    }

    /// Queues a task of job `job` (any number the job keeps for all its tasks: the queue's
    /// order goes by the jobs' time so far); its id comes back with its result from
    /// [`Self::poll`].
    pub fn submit(&mut self, task: Task, job: u64) -> u64 {
        let id = self.next_id;
        self.next_id += 1;
        let mut sh = self.shared.borrow_mut();
        sh.queue.push(id, job, task_json(&task));
        dispatch(&mut sh);
        id
    }

    /// Drops the waiting tasks whose ids `keep` refuses (a stale job's) and cancels the running
    /// ones (their workers stop within one step; nothing more is heard of them).
    pub fn retain(&mut self, keep: impl Fn(u64) -> bool) {
        let mut sh = self.shared.borrow_mut();
        sh.queue.retain(&keep);
        for slot in sh.slots.iter_mut() {
            if let Some(id) = slot.running
                && !slot.cancelling
                && !keep(id)
            {
                slot.cancelling = true;
                let _ = post_simple(&slot.worker, "cancel", id);
            }
        }
    }

    /// Cancels task `id` (waiting or running).
    pub fn cancel(&mut self, id: u64) {
        self.retain(|i| i != id);
    }

    /// Tasks handed out and not yet back (cancelled ones until their worker is free), plus those
    /// waiting.
    pub fn pending(&self) -> usize {
        let sh = self.shared.borrow();
        sh.slots.iter().filter(|s| s.running.is_some()).count() + sh.queue.len()
    }

    /// Asks worker `k` to throw (the e2e's test of a worker that dies mid-task).
    pub fn kill_worker(&mut self, k: usize) {
        if let Some(slot) = self.shared.borrow().slots.get(k) {
            let _ = post_simple(&slot.worker, "die", 0);
        }
    }

    /// What the workers said since the last call (partial and last reports); a worker that
    /// died is started again once.
    pub fn poll(&mut self) -> Vec<Report> {
        let dead: Vec<usize> = {
            let sh = self.shared.borrow();
            sh.slots
                .iter()
                .enumerate()
                .filter(|(_, s)| !s.ready && s.failed.is_some() && s.restarts == 0)
                .map(|(k, _)| k)
                .collect()
        };
        for k in dead {
            self.restart(k);
        }
        let usable = self.usable();
        let mut sh = self.shared.borrow_mut();
        if !usable {
            // no worker will take them: their jobs run them on the UI thread
            let queued: Vec<u64> = sh.queue.drain().into_iter().map(|(id, _)| id).collect();
            for id in queued {
                sh.reports.push(lost(id, "no Web Worker is left".into()));
            }
        }
        dispatch(&mut sh);
        let reports = std::mem::take(&mut sh.reports);
        // (a lost task's last report is made here, not heard: it leaves the queue's running ones)
        for r in reports.iter().filter(|r| r.last) {
            sh.queue.forget(r.id);
        }
        reports
    }

    /// Replaces worker `k` (it died) by a fresh one, once.
    fn restart(&mut self, k: usize) {
        let fresh = init_message().map(|init| spawn(k, &init, &self.shared));
        let mut sh = self.shared.borrow_mut();
        let Some(slot) = sh.slots.get_mut(k) else {
            return;
        };
        slot.worker.terminate();
        match fresh {
            Some(Ok((mut new, h))) => {
                new.restarts = slot.restarts + 1;
                *slot = new;
                if let Some(old) = self.handlers.get_mut(k) {
                    *old = h;
                }
            }
            _ => slot.restarts += 1,
        }
    }
}

/// Hands waiting tasks to the idle ready workers, one each.
fn dispatch(sh: &mut Shared) {
    let Shared {
        slots,
        queue,
        reports,
        ..
    } = sh;
    for slot in slots.iter_mut().filter(|s| s.ready && s.running.is_none()) {
        let Some((id, json)) = queue.pop() else {
            break;
        };
        match post_task(&slot.worker, id, &json) {
            Ok(()) => {
                slot.running = Some(id);
                slot.cancelling = false;
            }
            Err(e) => reports.push(lost(id, format!("posting the task: {e}"))),
        }
    }
}

/// The last report of a task that was lost.
fn lost(id: u64, why: String) -> Report {
    Report {
        id,
        result: Err(JobError::Lost(why)),
        last: true,
        busy_s: 0.0,
        max_step_s: 0.0,
        progress: Progress { done: 0, total: 1 },
    }
}

/// `{type, id}` to a worker.
fn post_simple(worker: &web_sys::Worker, kind: &str, id: u64) -> Result<(), String> {
    let msg = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&msg, &JsValue::from_str(k), v);
    set("type", &JsValue::from_str(kind))
        .and_then(|_| set("id", &JsValue::from_f64(id as f64)))
        .and_then(|_| worker.post_message(&msg))
        .map_err(|e| format!("{e:?}"))
}

fn post_task(worker: &web_sys::Worker, id: u64, json: &str) -> Result<(), String> {
    let msg = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&msg, &JsValue::from_str(k), v);
    set("type", &JsValue::from_str("task"))
        .and_then(|_| set("id", &JsValue::from_f64(id as f64)))
        .and_then(|_| set("task", &JsValue::from_str(json)))
        .and_then(|_| worker.post_message(&msg))
        .map_err(|e| format!("{e:?}"))
}

/// What worker `k` said: ready, failed to start, a task's progress, a task done (then it takes
/// the next at once), a task cancelled, or it died (its task is lost; [`WorkerPool::poll`] starts
/// it again once). The characters of the reply it read.
fn heard(sh: &mut Shared, k: usize, data: &JsValue) -> usize {
    let mut chars = 0;
    let get = |key: &str| js_sys::Reflect::get(data, &JsValue::from_str(key)).ok();
    let kind = get("type").and_then(|v| v.as_string()).unwrap_or_default();
    let id = get("id").and_then(|v| v.as_f64()).unwrap_or(0.0) as u64;
    let ms = |key: &str| get(key).and_then(|v| v.as_f64()).unwrap_or(0.0) / 1e3;
    let count = |key: &str| get(key).and_then(|v| v.as_f64()).unwrap_or(0.0).max(0.0) as usize;
    let Some(slot) = sh.slots.get_mut(k) else {
        return 0;
    };
    match kind.as_str() {
        "ready" => slot.ready = true,
        "progress" | "done" => {
            let last = kind == "done";
            // a cancelled task's reports are not wanted any more
            let unwanted = slot.cancelling && slot.running == Some(id);
            if last && slot.running == Some(id) {
                slot.running = None;
                slot.cancelling = false;
            }
            sh.queue.reported(id, ms("busyMs"), last);
            if !unwanted {
                let reply = get("reply").and_then(|v| v.as_string()).unwrap_or_default();
                chars = reply.len();
                sh.reports.push(Report {
                    id,
                    result: reply_of_json(&reply),
                    last,
                    busy_s: ms("busyMs"),
                    max_step_s: ms("maxStepMs"),
                    progress: Progress {
                        done: count("done"),
                        total: count("total").max(1),
                    },
                });
            }
        }
        "cancelled" => {
            sh.queue.forget(id);
            if slot.running == Some(id) {
                slot.running = None;
            }
            slot.cancelling = false;
        }
        "failed" => {
            slot.ready = false;
            let why = get("error").and_then(|v| v.as_string()).unwrap_or_default();
            slot.failed = Some(why.clone());
            // a worker that threw says "done" (its task lost) and then "failed"; between the two
            // the pool may have handed it the next task, which it will never run: lost too
            // (else its job waits for it for ever: the e2e's killed worker left the sliding
            // branch pending)
            let handed = slot.running.take();
            let cancelled = std::mem::take(&mut slot.cancelling);
            if let Some(id) = handed
                && !cancelled
            {
                sh.reports
                    .push(lost(id, format!("its worker failed: {why}")));
            }
            sh.deaths.push(why);
        }
        other => {
            slot.ready = false;
            slot.failed = Some(format!("an unknown message `{other}`"));
        }
    }
    dispatch(sh);
    chars
}

/// Wakes the app's frame after a report: at once when no task is left, else within
/// [`REPORT_FRAME_INTERVAL`].
fn wake(sh: &Shared) {
    let Some(ctx) = &sh.waker else {
        return;
    };
    if sh.queue.is_empty() && sh.slots.iter().all(|s| s.running.is_none()) {
        ctx.request_repaint();
    } else {
        ctx.request_repaint_after(REPORT_FRAME_INTERVAL);
    }
}

fn died(sh: &mut Shared, k: usize, why: String) {
    let Some(slot) = sh.slots.get_mut(k) else {
        return;
    };
    slot.ready = false;
    if let Some(id) = slot.running.take()
        && !std::mem::take(&mut slot.cancelling)
    {
        sh.reports.push(lost(id, why.clone()));
    }
    slot.failed = Some(why.clone());
    sh.deaths.push(why);
}

/// `?workers=N`, else `navigator.hardwareConcurrency − 1`, within 1…[`MAX_WORKERS`] (N may be 0).
fn wanted_workers() -> usize {
    let Some(window) = web_sys::window() else {
        return 0;
    };
    let from_url = window.location().search().ok().and_then(|q| {
        q.trim_start_matches('?')
            .split('&')
            .find_map(|kv| kv.strip_prefix("workers="))
            .and_then(|n| n.parse::<usize>().ok())
    });
    match from_url {
        Some(n) => n.min(MAX_WORKERS),
        None => {
            let cores = window.navigator().hardware_concurrency();
            let cores = if cores.is_finite() { cores as usize } else { 1 };
            cores.saturating_sub(1).clamp(1, MAX_WORKERS)
        }
    }
}

/// The message that starts a worker: `{type: "init", module, glue}` from index.html's
/// `globalThis.shimmyWasm`.
fn init_message() -> Option<js_sys::Object> {
    let global = js_sys::global();
    let wasm = js_sys::Reflect::get(&global, &JsValue::from_str("shimmyWasm")).ok()?;
    if wasm.is_undefined() || wasm.is_null() {
        return None;
    }
    let module = js_sys::Reflect::get(&wasm, &JsValue::from_str("module")).ok()?;
    let glue = js_sys::Reflect::get(&wasm, &JsValue::from_str("glue")).ok()?;
    let msg = js_sys::Object::new();
    js_sys::Reflect::set(&msg, &JsValue::from_str("type"), &JsValue::from_str("init")).ok()?;
    js_sys::Reflect::set(&msg, &JsValue::from_str("module"), &module).ok()?;
    js_sys::Reflect::set(&msg, &JsValue::from_str("glue"), &glue).ok()?;
    Some(msg)
}

fn spawn(
    k: usize,
    init: &js_sys::Object,
    shared: &Rc<RefCell<Shared>>,
) -> Result<(Slot, Handlers), String> {
    let opts = web_sys::WorkerOptions::new();
    opts.set_type(web_sys::WorkerType::Module);
    opts.set_name(&format!("shimmy-worker-{k}"));
    let worker =
        web_sys::Worker::new_with_options("./worker.js", &opts).map_err(|e| format!("{e:?}"))?;
    let sh = Rc::clone(shared);
    let on_message =
        Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
            if let Ok(mut s) = sh.try_borrow_mut() {
                let t0 = web_time::Instant::now();
                let chars = heard(&mut s, k, &e.data());
                let dt = t0.elapsed().as_secs_f64();
                let (sum, max, n) = s.heard;
                s.heard = (sum + dt, max.max(dt), n + chars);
                wake(&s);
            }
        });
    let sh = Rc::clone(shared);
    let on_error = Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(move |e: web_sys::ErrorEvent| {
        if let Ok(mut s) = sh.try_borrow_mut() {
            died(&mut s, k, format!("the worker failed: {}", e.message()));
            wake(&s);
        }
    });
    worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
    worker.post_message(init).map_err(|e| format!("{e:?}"))?;
    Ok((
        Slot {
            worker,
            ready: false,
            failed: None,
            running: None,
            cancelling: false,
            restarts: 0,
        },
        (on_message, on_error),
    ))
}
