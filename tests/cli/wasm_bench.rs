//! The benchmark's figures in the browser (wasm-bindgen-test, headless Chromium): the same
//! `shimmy_cli::bench` rows as `shimmy bench` natively, timed with `performance.now()` on one
//! thread. A measurement, not a test of the numbers (those are the golden tests of wasm_core.rs):
//! run it with `bash web/bench_wasm.sh`; CI does not (its runs are minutes of work).
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Lets the page's event loop run before a step: the runner's chromedriver polls the page, and a
/// page that does not answer for 30 s in a row makes it give up.
async fn breathe() {
    let promise = js_sys::Promise::new(&mut |resolve, _| {
        if let Some(w) = web_sys::window() {
            let _ = w.set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, 0);
        }
    });
    let _ = wasm_bindgen_futures::JsFuture::from(promise).await;
}

/// The page's clock (`performance.now()`, ms). The test runs in a browser page
/// (run_in_browser): no window.performance is a failure of the set-up, not a reason to pass
/// without measuring.
fn performance() -> web_sys::Performance {
    web_sys::window()
        .and_then(|w| w.performance())
        .expect("window.performance in the browser test page")
}

/// Steps a job to its end (`step` says whether work is left), letting the page breathe whenever
/// `breath_ms` of work has passed since the last breath (0: after every step); the work's time,
/// the steps' summed [ms].
async fn timed_steps(
    perf: &web_sys::Performance,
    breath_ms: f64,
    mut step: impl FnMut() -> bool,
) -> f64 {
    let (mut work_ms, mut since_breath) = (0.0, 0.0);
    loop {
        let t0 = perf.now();
        let more = step();
        let dt = perf.now() - t0;
        work_ms += dt;
        since_breath += dt;
        if !more {
            return work_ms;
        }
        if since_breath >= breath_ms {
            since_breath = 0.0;
            breathe().await;
        }
    }
}

/// Prints the figures under `label` (the console and the runner's output) and returns the text.
fn print_figures(figs: &[shimmy_cli::bench::Figure], label: &str) -> String {
    let text = shimmy_cli::bench::format(
        figs,
        &format!("wasm32 in headless Chromium, 1 thread{label}"),
    );
    web_sys::console::log_1(&text.clone().into());
    wasm_bindgen_test::console_log!("{}", text);
    text
}

/// Every figure measured, with a rate above `min_rate`.
fn all_measured(figs: &[shimmy_cli::bench::Figure], min_rate: f64) -> bool {
    figs.iter()
        .all(|f| f.ms.is_finite() && f.rate.is_some_and(|r| r.0 > min_rate))
}

#[wasm_bindgen_test]
async fn wasm_bench_prints_figures() {
    breathe().await;
    let perf = performance();
    let figs = shimmy_cli::bench::run_linear(&move || perf.now(), false);
    print_figures(&figs, "");
    assert_eq!(figs.len(), 12);
}

/// The periodic orbits' figures, once each (a test that blocks the page for 20 s times the
/// runner out, so they are a test of their own).
#[wasm_bindgen_test]
async fn wasm_orbit_bench_prints_figures() {
    breathe().await;
    let perf = performance();
    let figs = shimmy_cli::bench::orbit_figures(&move || perf.now(), 1);
    let text = print_figures(&figs, ", orbits");
    assert!(all_measured(&figs, 0.0), "{text}");
}

/// Issue 21's shooting figures, part one: one tyre orbit at mesh 100 and 400 (a test of its own).
#[wasm_bindgen_test]
async fn wasm_shooting_orbit_bench_prints_figures() {
    breathe().await;
    let perf = performance();
    let now = move || perf.now();
    let mut figs = Vec::new();
    for mesh in [100, 400] {
        figs.push(shimmy_cli::bench::tyre_orbit_figure(&now, 1, mesh));
        breathe().await;
    }
    let text = print_figures(&figs, ", tyre orbits");
    assert!(all_measured(&figs, 0.0), "{text}");
}

/// Issue 21's shooting figures, part two: the Fig 5.23 row's branch at mesh 20 and 100, the job
/// stepped with the page let breathe every 200 ms of work (the mesh-100 branch in one go blocks the
/// page for longer than the runner waits); the figure is the work, the steps' time summed.
#[wasm_bindgen_test]
async fn wasm_shooting_row_bench_prints_figures() {
    breathe().await;
    let perf = performance();
    let mut figs = Vec::new();
    for mesh in [20, 100] {
        let mut job = shimmy_cli::bench::tyre_row_job(mesh).expect("the row's job");
        let work_ms = timed_steps(&perf, 200.0, || job.step()).await;
        let points = job.branches().iter().map(|b| b.points.len()).sum();
        figs.push(shimmy_cli::bench::tyre_row_result(mesh, work_ms, points));
        breathe().await;
    }
    let text = print_figures(&figs, ", row branches");
    assert!(all_measured(&figs, 100.0), "{text}");
}

/// The Fig 5.23 row's sliding branch (issue 21), stepped a point at a time with the page let
/// breathe between steps.
#[wasm_bindgen_test]
async fn wasm_sliding_row_bench_prints_its_figure() {
    breathe().await;
    let perf = performance();
    let mut branch = shimmy_cli::bench::sliding_row_branch().expect("the row's sliding branch");
    let work_ms = timed_steps(&perf, 0.0, || branch.step().expect("a step of the branch")).await;
    let r = branch.result();
    web_sys::console::log_1(&format!("sliding row: folds {:?}, ends {:?}", r.folds, r.ends).into());
    let figs = [shimmy_cli::bench::sliding_row_result(work_ms, branch.len())];
    let text = print_figures(&figs, ", sliding row branch");
    assert!(all_measured(&figs, 20.0), "{text}");
}

/// The 15-speed sweep with sliding of Fig 5.23c's setting (issue 10's target: < 30 s in wasm), a
/// test of its own (it blocks the page for seconds).
#[wasm_bindgen_test]
async fn wasm_sweep_bench_prints_its_figure() {
    breathe().await;
    let perf = performance();
    let fig = shimmy_cli::bench::sweep_figure(&move || perf.now());
    let figs = [fig];
    let text = print_figures(&figs, ", sweep");
    assert!(all_measured(&figs, 0.0), "{text}");
}

/// The boundary surfaces of Fig 4.5 and Fig 5.8 (issue 22's targets: ≤ 1 s and ≤ 2 s of work in
/// wasm), stepped a slice at a time as the page's worker steps them, with the page let breathe
/// between steps; the figure is the work, the steps' time summed.
#[wasm_bindgen_test]
async fn wasm_surface_bench_prints_its_figures() {
    use shimmy_cli::bench::{SurfaceFigure, surface_job, surface_result, surface_vertices};
    breathe().await;
    let perf = performance();
    let mut figs = Vec::new();
    for f in [SurfaceFigure::Fig45, SurfaceFigure::Fig58] {
        let mut job = surface_job(f).expect("the surfaces' spec");
        let work_ms = timed_steps(&perf, 0.0, || job.step()).await;
        figs.push(surface_result(f, work_ms, surface_vertices(job.surfaces())));
    }
    let text = print_figures(&figs, ", boundary surfaces");
    assert!(all_measured(&figs, 1000.0), "{text}");
}
