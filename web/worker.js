// A worker of Shimmy Explorer's pool (issue 20; src/app/platform/web_pool.rs starts it): the
// page's own wasm module, posted here already compiled, instantiated once; then one task at a
// time, stepped (ShimmyTaskRun, the core's job::JsonTaskRun): between slices of steps the worker
// yields to its event loop, so that a "cancel" gets in within one step, and it posts what the
// task found so far ("progress") whenever a unit of it is done, at most every PARTIAL_MS. Its
// busy time (in the task's steps) and longest step go with every message. The module's main()
// sees no window here and returns at once.
const SLICE_MS = 40;
const PARTIAL_MS = 150;
let Run = null;
let current = null;
const tick = new MessageChannel();
tick.port1.onmessage = () => pump();

function post(type, c, extra) {
  self.postMessage(Object.assign({ type, id: c.id, busyMs: c.busyMs, maxStepMs: c.maxStepMs }, extra || {}));
}

function pump() {
  const c = current;
  if (!c) return;
  if (c.cancelled) {
    c.run.free();
    current = null;
    post('cancelled', c);
    return;
  }
  const start = performance.now();
  let going = true;
  try {
    if (c.die) throw new Error('asked to die');
    while (going && performance.now() - start < SLICE_MS) {
      const t = performance.now();
      going = c.run.step();
      const dt = performance.now() - t;
      c.busyMs += dt;
      if (dt > c.maxStepMs) c.maxStepMs = dt;
    }
  } catch (e) {
    // a trap leaves the module unusable: the task is lost, and the pool starts a fresh worker
    current = null;
    post('done', c, { reply: JSON.stringify({ Err: { Lost: `the task threw: ${e}` } }) });
    self.postMessage({ type: 'failed', error: `a task threw: ${e}` });
    return;
  }
  if (!going) {
    const t = performance.now();
    const reply = c.run.reply();
    c.busyMs += performance.now() - t;
    const done = c.run.done_units();
    const total = c.run.total_units();
    c.run.free();
    current = null;
    post('done', c, { reply, done, total });
    return;
  }
  const done = c.run.done_units();
  const now = performance.now();
  if (done !== c.lastDone && now - c.lastPost >= PARTIAL_MS) {
    c.lastDone = done;
    c.lastPost = now;
    // writing the partial result is the worker's time on the task too
    const reply = c.run.reply();
    c.busyMs += performance.now() - now;
    post('progress', c, { reply, done, total: c.run.total_units() });
  }
  tick.port2.postMessage(0);
}

self.onmessage = async (event) => {
  const m = event.data || {};
  if (m.type === 'init') {
    try {
      const glue = await import(m.glue);
      await glue.default({ module_or_path: m.module });
      Run = glue.ShimmyTaskRun || null;
      self.postMessage({ type: Run ? 'ready' : 'failed', error: Run ? '' : 'the module exports no ShimmyTaskRun' });
    } catch (e) {
      self.postMessage({ type: 'failed', error: String(e) });
    }
    return;
  }
  if (m.type === 'task') {
    if (!Run) {
      self.postMessage({ type: 'done', id: m.id, busyMs: 0, maxStepMs: 0, reply: JSON.stringify({ Err: { Lost: 'the worker has no module' } }) });
      return;
    }
    current = { id: m.id, run: new Run(String(m.task)), cancelled: false, busyMs: 0, maxStepMs: 0, lastDone: 0, lastPost: performance.now() };
    pump();
    return;
  }
  if (m.type === 'cancel') {
    if (current && current.id === m.id) current.cancelled = true;
    return;
  }
  if (m.type === 'die') {
    // the e2e's way to kill a worker mid-task (testing the pool's restart): its task fails as a
    // trap would fail it, and the worker says it is unusable
    if (current) current.die = true;
    else self.postMessage({ type: 'failed', error: 'asked to die' });
  }
};
