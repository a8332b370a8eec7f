// A worker of Shimmy Explorer's pool (issue 20; src/app/platform/web_pool.rs starts it): the
// page's own wasm module, posted here already compiled, instantiated once; then one task at a
// time: JSON in, JSON out (shimmy_run_task, the core's job::run_json), so that the page's UI
// thread only draws. The module's main() sees no window here and returns at once.
let run = null;
self.onmessage = async (event) => {
  const m = event.data || {};
  if (m.type === 'init') {
    try {
      const glue = await import(m.glue);
      await glue.default({ module_or_path: m.module });
      run = glue.shimmy_run_task;
      self.postMessage({ type: run ? 'ready' : 'failed', error: run ? '' : 'the module exports no shimmy_run_task' });
    } catch (e) {
      self.postMessage({ type: 'failed', error: String(e) });
    }
    return;
  }
  if (m.type === 'task') {
    let reply;
    try {
      reply = run ? run(String(m.task)) : JSON.stringify({ Err: { Lost: 'the worker has no module' } });
    } catch (e) {
      reply = JSON.stringify({ Err: { Lost: `the task threw: ${e}` } });
    }
    self.postMessage({ type: 'done', id: m.id, reply });
  }
};
