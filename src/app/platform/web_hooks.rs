//! The page side of the app (wasm only): the state in the URL fragment (a link reproduces the view),
//! and a few `data-*` attributes on `<body>` that the end-to-end tests (and curious users) read:
//! among them `widgets`, the places of the widgets the tests click by name (`handles.rs`), and
//! `wasmBytes`, the size of the wasm linear memory (the memory soak, `web/soak.mjs`, samples it).

use super::explorer::ExplorerApp;
use crate::app::state::explorer_state::ChartKey;
use crate::app::state::url_state::to_fragment;
use crate::app::tasks::PoolJob;
use crate::app::widgets::handles::Handles;

/// Offers `text` as a download called `name` (a Blob URL clicked through a temporary `<a>`).
pub fn save_text(name: &str, text: &str) -> Result<String, String> {
    save_bytes(name, "text/csv", text.as_bytes())
}

/// Offers `bytes` as a download named `name` of type `mime`; returns what happened.
pub fn save_bytes(name: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    use wasm_bindgen::JsCast as _;
    let err = |e: wasm_bindgen::JsValue| format!("download failed: {e:?}");
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts).map_err(err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(err)?;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let a = document
        .create_element("a")
        .map_err(err)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| "no <a>".to_string())?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(format!("downloaded {name}"))
}

thread_local! {
    /// The fragment this page last wrote (empty before the first frame).
    static PUBLISHED: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
    /// The widget places last written to `data-widgets`, and the zoom they were written at.
    static WIDGETS: std::cell::RefCell<(Handles, f32)> = std::cell::RefCell::new((Handles::default(), 0.0));
    /// Frames since the wasm memory's size was last read.
    static MEMORY_FRAMES: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// Frames between two readings of the wasm memory's size (it only grows, and rarely).
const MEMORY_EVERY: u32 = 30;

/// Writes `data-widgets` when the frame's widget places (or the zoom) differ from the last
/// written ones: a comparison of a few dozen rectangles per frame, a DOM write only on change.
fn publish_widgets(ds: &web_sys::DomStringMap, ctx: &egui::Context, handles: &Handles) {
    let zoom = ctx.zoom_factor();
    let changed = WIDGETS.with(|w| {
        let w = w.borrow();
        w.0 != *handles || w.1 != zoom
    });
    if changed && ds.set("widgets", &handles.to_json(zoom)).is_ok() {
        WIDGETS.with(|w| *w.borrow_mut() = (handles.clone(), zoom));
    }
}

/// Writes `data-wasm-bytes`, the byte length of the wasm memory, every [`MEMORY_EVERY`] frames.
fn publish_memory(ds: &web_sys::DomStringMap) {
    use wasm_bindgen::JsCast as _;
    let n = MEMORY_FRAMES.with(|c| {
        let n = c.get();
        c.set(if n == 0 { MEMORY_EVERY } else { n - 1 });
        n
    });
    if n != 0 {
        return;
    }
    let Ok(memory) = wasm_bindgen::memory().dyn_into::<js_sys::WebAssembly::Memory>() else {
        return;
    };
    let Ok(buffer) = memory.buffer().dyn_into::<js_sys::ArrayBuffer>() else {
        return;
    };
    let bytes = buffer.byte_length().to_string();
    if ds.get("wasmBytes").as_deref() != Some(bytes.as_str()) {
        let _ = ds.set("wasmBytes", &bytes);
    }
}

/// Repaints when the user (or a test) edits the fragment, so that [`edited_fragment`] is read
/// even while the app is idle.
pub fn watch_fragment(ctx: &egui::Context) {
    use wasm_bindgen::JsCast;
    let Some(window) = web_sys::window() else {
        return;
    };
    let ctx = ctx.clone();
    let cb = wasm_bindgen::closure::Closure::<dyn FnMut()>::new(move || ctx.request_repaint());
    if window
        .add_event_listener_with_callback("hashchange", cb.as_ref().unchecked_ref())
        .is_ok()
    {
        cb.forget(); // lives as long as the page
    }
}

/// The fragment, if it was edited since this page last wrote it (a pasted or typed link).
pub fn edited_fragment() -> Option<String> {
    let hash = web_sys::window()?.location().hash().ok()?;
    let edited = PUBLISHED.with(|p| {
        let p = p.borrow();
        !p.is_empty() && *p != hash
    });
    (edited && hash.len() > 1).then_some(hash)
}

/// A worker the e2e asks the pool to kill (`document.body.dataset.killWorker = "k"`, testing
/// the pool's restart of a worker that dies mid-task); the request is taken once.
pub fn kill_worker_request() -> Option<usize> {
    let body = web_sys::window()?.document()?.body()?;
    let ds = body.dataset();
    let k = ds.get("killWorker")?;
    ds.delete("killWorker");
    k.trim().parse().ok()
}

/// The URL fragment at start-up, if any.
pub fn initial_fragment() -> Option<String> {
    let hash = web_sys::window()?.location().hash().ok()?;
    (hash.len() > 1).then_some(hash)
}

/// The wgpu backend the page's adapter runs on ("Gl" or "BrowserWebGpu"), as `data-gpu-backend`:
/// the e2e test checks that each of the page's two builds (web/build.sh) runs on its own.
pub fn publish_gpu_backend(backend: &str) {
    if let Some(body) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.body())
    {
        let _ = body.dataset().set("gpuBackend", backend);
    }
}

/// Writes the fragment and the attributes (only when they change); `handles` are the places of
/// this frame's marked widgets.
pub fn publish(app: &ExplorerApp, ctx: &egui::Context, handles: &Handles) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let fragment = format!(
        "#{}{}",
        to_fragment(&app.state),
        app.lessons.fragment_suffix()
    );
    if window.location().hash().ok().as_deref() != Some(fragment.as_str())
        && let Ok(history) = window.history()
    {
        let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&fragment));
    }
    PUBLISHED.with(|p| {
        if *p.borrow() != fragment {
            *p.borrow_mut() = fragment.clone();
        }
    });
    let Some(body) = window.document().and_then(|d| d.body()) else {
        return;
    };
    let ds = body.dataset();
    publish_widgets(&ds, ctx, handles);
    publish_memory(&ds);
    let p = &app.state.params;
    let params = format!(
        "{}:V={:.6}:L={:.6}:zeta={:.6}:Sigma={:.6}",
        p.kind, p.v, p.l, p.zeta, p.sigma
    );
    let chart = match &app.chart.shown {
        Some(c) => {
            let cells: u64 = c
                .unstable
                .iter()
                .flatten()
                .map(|x| x.map_or(0, u64::from))
                .sum();
            let plane = match app.chart.key() {
                ChartKey::Rig(r) => format!(
                    ":rig={}:crossings={}:lines={}:caps={}",
                    r.extra_inertia_kgm2,
                    app.chart.crossings.len(),
                    app.chart.crossing_lines.len(),
                    app.chart
                        .crossing_lines
                        .iter()
                        .filter(|c| c.points.len() == 2 && c.points[0][1] == c.points[1][1])
                        .count()
                ),
                ChartKey::Dimensionless(..) => String::new(),
            };
            format!(
                "{}x{}:sum={}:gen={}{plane}",
                c.v_axis.len(),
                c.l_axis.len(),
                cells,
                app.chart.generation
            )
        }
        None => "none".to_string(),
    };
    let notice = app
        .link_notice
        .clone()
        .or_else(|| app.notice.clone())
        .unwrap_or_default();
    let done = (app.chart.progress().is_none() && !app.chart.lines_pending()).to_string();
    // the chart job's own wall time (its start to its finest grid in, the frame showing it not
    // included) and its bands' time on the workers
    let chart_job = format!(
        "ms={}:poolBusyMs={:.0}",
        app.chart
            .finished_after_s
            .map_or("-".to_string(), |s| format!("{:.0}", 1e3 * s)),
        1e3 * app.chart.pool_busy_s
    );
    // The live simulation: time, the largest |ψ| of the recent samples, playing, status.
    let sim = match app.sim.time_s() {
        Some(t) => format!(
            "t={:.3}:psimax={:.5}:psirecent={:.5}:playing={}:status={}",
            t,
            app.sim
                .trace
                .psi_rad
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs())),
            app.sim.recent_amplitude_rad(1.0),
            app.sim.playing,
            match &app.sim.status {
                crate::sim::Status::Running => "running",
                crate::sim::Status::Settled { .. } => "settled",
                crate::sim::Status::Diverged { .. } => "diverged",
            }
        ),
        None => app.sim.error.clone().unwrap_or_default(),
    };
    // The nonlinear mode: its b_l, restarts, what the chart holds, done flags, the orbits found,
    // the trajectory's recent amplitude and the longest frame spent in its jobs.
    let nonlinear = match &app.nonlinear {
        Some(m) => format!(
            "bl={}:restarts={}:hopf={}:folds={}:bistable={}:foldDone={}:branches={}:diagramDone={}:cycles={}:t={:.2}:psirecent={:.4}:maxJobMs={:.1}:foldS={:.2}:foldBusyS={:.2}",
            m.fold.bl_ns_per_m(),
            m.fold.restarts,
            m.fold.chart.hopf.len(),
            m.fold.chart.folds.len(),
            m.fold.chart.bistable.len(),
            !m.fold.pending() && m.fold.tasks.error.is_none(),
            m.diagram.branches().len(),
            !m.diagram.pending(),
            m.phase.orbits.len(),
            m.phase.t_s(),
            m.phase.recent_amplitude_rad,
            1e3 * m.max_frame_s,
            m.fold.finished_after_s.unwrap_or(-1.0),
            m.fold.busy_s,
        ),
        None => "off".to_string(),
    };
    // The tyre's nonlinear picture: the sweep's progress and findings, the senses' progress.
    let tyre = match &app.tyre_nl {
        Some(m) => {
            let (done, all) = m.sweep.progress();
            let (sup, sub, none) = m.senses.counts();
            format!(
                "sweep={}/{}:pending={}:cancelled={}:points={}:unstable={}:sweepS={:.2}:sweepBusyS={:.2}:maxStepMs={:.1}:restarts={}:senses={}/{}:super={}:sub={}:none={}:bautin={}:zones={}:senseMaxS={:.2}:sensesS={:.2}:maxJobMs={:.1}:branches={}:branchPoints={}:branchesPending={}:branchBusyS={:.2}:branchS={:.2}:branchMaxStepMs={:.1}:sliding={}:slidingPoints={}:slidingFolds={}:slidingPending={}:slidingBusyS={:.2}:slidingS={:.2}:pick={}",
                done,
                all,
                m.sweep.pending(),
                m.sweep.cancelled,
                m.sweep.result.points.len(),
                m.sweep.result.unstable.len(),
                m.sweep.tasks.finished_after_s.unwrap_or(-1.0),
                m.sweep.tasks.busy_s,
                1e3 * m.sweep.tasks.max_step_s,
                m.sweep.restarts,
                m.senses.done,
                // "?" while the points along the boundaries are still coming (their task), so
                // that "senses=0/0" never reads as all done
                if m.senses.points.is_empty() && m.senses.pending() {
                    "?".to_string()
                } else {
                    m.senses.points.len().to_string()
                },
                sup,
                sub,
                none,
                m.senses.bautin_points.len(),
                m.senses.zones.len(),
                m.senses.tasks.max_step_s,
                m.senses.tasks.finished_after_s.unwrap_or(-1.0),
                1e3 * m.max_frame_s,
                m.branches.branches().len(),
                m.branches.points(),
                m.branches.pending(),
                m.branches.tasks.busy_s,
                m.branches.tasks.finished_after_s.unwrap_or(-1.0),
                1e3 * m.branches.tasks.max_step_s,
                m.sliding.active(),
                m.sliding.result.points.len(),
                m.sliding.result.folds.len(),
                m.sliding.pending(),
                m.sliding.tasks.busy_s,
                m.sliding.tasks.finished_after_s.unwrap_or(-1.0),
                m.pick
                    .as_ref()
                    .map_or("none".to_string(), |p| p.branch.label().replace(' ', "-")),
            )
        }
        None => "off".to_string(),
    };
    // the boundary surfaces: slices done, triangles drawn, the last scene build's CPU time, the
    // camera (a drag turns it) and the slice plane's p
    let surface = if app.state.surface.on {
        let (done, all) = app.surface.progress();
        let cam = app.surface_view.camera.unwrap_or_default();
        format!(
            "slices={done}/{all}:pending={}:triangles={}:buildMs={:.2}:builds={}:yaw={:.3}:pitch={:.3}:zoom={:.3}:slice={:.5}:busyS={:.2}:surfaceS={:.2}:intersections={}:error={}",
            app.surface.pending(),
            app.surface_view.triangles,
            app.surface_view.build_ms,
            app.surface_view.builds,
            cam.yaw_rad,
            cam.pitch_rad,
            cam.zoom,
            app.state.surface.third.get(&app.state.params),
            app.surface.tasks.busy_s,
            app.surface.tasks.finished_after_s.unwrap_or(-1.0),
            app.surface.surfaces.as_ref().map_or(0, |s| s
                .parameter_surfaces
                .iter()
                .map(|p| p.intersections.len())
                .sum::<usize>()),
            app.surface.tasks.error.is_some(),
        )
    } else {
        "off".to_string()
    };
    let locus = &app.locus;
    let locus = format!(
        "points={}/{}:done={}:busyMs={:.1}:maxStepMs={:.1}",
        locus.locus.points.len(),
        locus.locus.n,
        locus.is_complete(),
        1e3 * locus.tasks.busy_s,
        1e3 * locus.tasks.max_step_s
    );
    let layout = format!(
        "{}:tab={}:hero={:?}",
        match app.layout {
            crate::app::widgets::layout::LayoutKind::Wide => "wide",
            crate::app::widgets::layout::LayoutKind::Tabs => "tabs",
        },
        app.tab.label(),
        app.hero
    );
    for (key, value) in [
        ("tyre", tyre),
        ("locus", locus),
        ("surface", surface),
        ("layout", layout),
        ("nonlinear", nonlinear),
        ("params", params),
        ("chart", chart),
        ("chartDone", done),
        ("chartJob", chart_job),
        ("poolUi", {
            let (sum, max, chars) = app.pool.heard_figures();
            format!(
                "heardMs={:.1}:maxHeardMs={:.1}:chars={chars}",
                1e3 * sum,
                1e3 * max
            )
        }),
        ("notice", notice),
        ("sim", sim),
        ("frameMs", format!("{:.2}", 1e3 * app.frame_cpu_s)),
        // the frame's number: the end-to-end tests wait for frames, not for milliseconds
        ("frame", ctx.cumulative_frame_nr().to_string()),
        ("workers", app.pool.status()),
        ("links", app.links_applied.to_string()),
        ("lesson", app.lessons.status()),
    ] {
        if ds.get(key).as_deref() != Some(value.as_str()) {
            let _ = ds.set(key, &value);
        }
    }
}

/// The browser's full screen for the page (asked in the frame after the click, within the
/// click's transient activation); a refusal is ignored: the view still fills the window.
pub fn set_fullscreen(_ctx: &egui::Context, on: bool) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if on {
        if let Some(el) = document.document_element() {
            let _ = el.request_fullscreen();
        }
    } else if document.fullscreen_element().is_some() {
        document.exit_fullscreen();
    }
}
