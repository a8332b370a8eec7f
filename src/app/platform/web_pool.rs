//! The worker pool in the page (issue 20): Web Workers that run the core's [`Task`]s, so the
//! page's UI thread only draws. Each worker (`web/worker.js`) instantiates the page's own wasm
//! module, posted to it already compiled (`globalThis.shimmyWasm`, set by index.html: nothing is
//! downloaded twice), and answers one task at a time: JSON in, JSON out ([`crate::job::run_json`]).
//!
//! `navigator.hardwareConcurrency − 1` workers (at least 1, at most [`MAX_WORKERS`]); `?workers=N`
//! in the page's URL sets the number (0: no pool, every job on the UI thread in slices, as before).
//! Until the workers are ready, and where they cannot start, [`WorkerPool::ready`] is 0 and the
//! jobs run on the UI thread; [`WorkerPool::status`] says which. A worker that dies loses its task
//! ([`JobError::Lost`], its job hands it out again) and is started again once.

use crate::job::{JobError, Task, TaskOutput, reply_of_json};
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// The most workers a pool starts.
pub const MAX_WORKERS: usize = 8;

/// A finished task: its id and its result.
pub type Finished = (u64, Result<TaskOutput, JobError>);

/// A worker's whole work (called by `web/worker.js` in the worker): the task of a JSON message,
/// run, its result as JSON. Never panics on a bad message: a typed error comes back.
#[wasm_bindgen]
pub fn shimmy_run_task(message: &str) -> String {
    crate::job::run_json(message)
}

/// What a worker said.
enum Said {
    Ready,
    Failed(String),
    Done(u64, String),
    Died(String),
}

struct Slot {
    worker: web_sys::Worker,
    ready: bool,
    failed: Option<String>,
    running: Option<(u64, String)>,
    restarts: u32,
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    _on_error: Closure<dyn FnMut(web_sys::ErrorEvent)>,
}

/// Web Workers running tasks.
pub struct WorkerPool {
    slots: Vec<Slot>,
    inbox: Rc<RefCell<Vec<(usize, Said)>>>,
    queue: VecDeque<(u64, String)>,
    next_id: u64,
    /// Why there is no pool (no module, no Worker, `?workers=0`).
    unavailable: Option<String>,
    finished: Vec<Finished>,
}

impl WorkerPool {
    /// The page's pool (its size from the URL or the browser).
    pub fn start() -> Self {
        let mut pool = WorkerPool {
            slots: Vec::new(),
            inbox: Rc::new(RefCell::new(Vec::new())),
            queue: VecDeque::new(),
            next_id: 1,
            unavailable: None,
            finished: Vec::new(),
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
            match spawn(k, &init, &pool.inbox) {
                Ok(slot) => pool.slots.push(slot),
                Err(e) => {
                    pool.unavailable = Some(format!("a Web Worker could not start: {e}"));
                    break;
                }
            }
        }
        if pool.slots.is_empty() && pool.unavailable.is_none() {
            pool.unavailable = Some("no Web Worker started".into());
        }
        pool
    }

    /// Workers ready to take tasks (0 while they start, or without a pool: run here).
    pub fn ready(&self) -> usize {
        self.slots.iter().filter(|s| s.ready).count()
    }

    /// What the pool is, for `data-workers` and the status line.
    pub fn status(&self) -> String {
        if let Some(why) = &self.unavailable {
            return format!("no workers ({why}): the jobs run in slices of the frame");
        }
        let ready = self.ready();
        let failed: Vec<&String> = self
            .slots
            .iter()
            .filter_map(|s| s.failed.as_ref())
            .collect();
        match (ready, failed.first()) {
            (0, Some(why)) => format!("no workers ({why}): the jobs run in slices of the frame"),
            (0, None) => format!("{} Web Workers starting", self.slots.len()),
            (n, _) => format!("{n} Web Workers"),
        }
    }

    /// Queues a task; its id comes back with its result from [`Self::poll`].
    pub fn submit(&mut self, task: Task) -> u64 {
        let id = self.next_id;
        self.next_id += 1;
        self.queue.push_back((id, task.to_json()));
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
        self.slots.iter().filter(|s| s.running.is_some()).count() + self.queue.len()
    }

    /// The tasks finished since the last call (and what the workers said meanwhile).
    pub fn poll(&mut self) -> Vec<Finished> {
        let said: Vec<(usize, Said)> = std::mem::take(&mut *self.inbox.borrow_mut());
        for (k, s) in said {
            self.heard(k, s);
        }
        self.dispatch();
        std::mem::take(&mut self.finished)
    }

    fn heard(&mut self, k: usize, said: Said) {
        let Some(slot) = self.slots.get_mut(k) else {
            return;
        };
        match said {
            Said::Ready => slot.ready = true,
            Said::Failed(why) => {
                slot.ready = false;
                slot.failed = Some(why);
            }
            Said::Done(id, reply) => {
                if slot.running.as_ref().is_some_and(|(r, _)| *r == id) {
                    slot.running = None;
                }
                self.finished.push((id, reply_of_json(&reply)));
            }
            Said::Died(why) => {
                slot.ready = false;
                if let Some((id, _)) = slot.running.take() {
                    self.finished.push((id, Err(JobError::Lost(why.clone()))));
                }
                slot.worker.terminate();
                if slot.restarts == 0
                    && let Some(init) = init_message()
                    && let Ok(mut fresh) = spawn(k, &init, &self.inbox)
                {
                    fresh.restarts = 1;
                    *slot = fresh;
                } else {
                    slot.failed = Some(why);
                }
            }
        }
    }

    /// Hands waiting tasks to the idle ready workers, one each.
    fn dispatch(&mut self) {
        for slot in self
            .slots
            .iter_mut()
            .filter(|s| s.ready && s.running.is_none())
        {
            let Some((id, json)) = self.queue.pop_front() else {
                break;
            };
            let msg = js_sys::Object::new();
            let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&msg, &JsValue::from_str(k), v);
            let posted = set("type", &JsValue::from_str("task"))
                .and_then(|_| set("id", &JsValue::from_f64(id as f64)))
                .and_then(|_| set("task", &JsValue::from_str(&json)))
                .and_then(|_| slot.worker.post_message(&msg));
            match posted {
                Ok(()) => slot.running = Some((id, json)),
                Err(e) => self
                    .finished
                    .push((id, Err(JobError::Lost(format!("posting the task: {e:?}"))))),
            }
        }
    }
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
    inbox: &Rc<RefCell<Vec<(usize, Said)>>>,
) -> Result<Slot, String> {
    let opts = web_sys::WorkerOptions::new();
    opts.set_type(web_sys::WorkerType::Module);
    opts.set_name(&format!("shimmy-worker-{k}"));
    let worker =
        web_sys::Worker::new_with_options("./worker.js", &opts).map_err(|e| format!("{e:?}"))?;
    let to = Rc::clone(inbox);
    let on_message =
        Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
            let data = e.data();
            let get = |key: &str| js_sys::Reflect::get(&data, &JsValue::from_str(key)).ok();
            let kind = get("type").and_then(|v| v.as_string()).unwrap_or_default();
            let said = match kind.as_str() {
                "ready" => Said::Ready,
                "failed" => {
                    Said::Failed(get("error").and_then(|v| v.as_string()).unwrap_or_default())
                }
                "done" => Said::Done(
                    get("id").and_then(|v| v.as_f64()).unwrap_or(0.0) as u64,
                    get("reply").and_then(|v| v.as_string()).unwrap_or_default(),
                ),
                other => Said::Failed(format!("an unknown message `{other}`")),
            };
            to.borrow_mut().push((k, said));
        });
    let to = Rc::clone(inbox);
    let on_error = Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(move |e: web_sys::ErrorEvent| {
        to.borrow_mut()
            .push((k, Said::Died(format!("the worker failed: {}", e.message()))));
    });
    worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
    worker.post_message(init).map_err(|e| format!("{e:?}"))?;
    Ok(Slot {
        worker,
        ready: false,
        failed: None,
        running: None,
        restarts: 0,
        _on_message: on_message,
        _on_error: on_error,
    })
}
