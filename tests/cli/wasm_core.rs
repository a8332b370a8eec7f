//! The numerical core in the browser (wasm-bindgen-test, headless Chromium) against golden
//! values written by the native run (`tests/cli/golden/core.json`, checked natively by
//! `pins::golden` of tests/cli/main.rs): integer counts must be identical, roots equal to 1e-10.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[path = "golden/cases.rs"]
mod cases;

/// Lets the page's event loop run before a test: the runner's chromedriver polls the page, and a
/// page that does not answer for 30 s in a row (the tests back to back) makes it give
/// up. Every test starts with it.
async fn breathe() {
    let promise = js_sys::Promise::new(&mut |resolve, _| {
        if let Some(w) = web_sys::window() {
            let _ = w.set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, 0);
        }
    });
    let _ = wasm_bindgen_futures::JsFuture::from(promise).await;
}

#[wasm_bindgen_test]
async fn core_results_in_the_browser_equal_the_native_golden_values() {
    breathe().await;
    let golden: cases::Golden =
        serde_json::from_str(include_str!("golden/core.json")).expect("golden json");
    let now = cases::compute();
    cases::assert_same(&golden, &now);
}

/// The worker pool's path (issue 20): the golden charts counted in bands through JSON task
/// messages, in the browser, equal the native single-thread golden charts.
#[wasm_bindgen_test]
async fn charts_counted_through_task_messages_equal_the_native_golden_charts() {
    breathe().await;
    let golden: cases::Golden =
        serde_json::from_str(include_str!("golden/core.json")).expect("golden json");
    assert_eq!(cases::charts_through_task_messages(), golden.charts);
}

#[wasm_bindgen_test]
async fn seed_statements_hold_in_the_browser() {
    breathe().await;
    cases::seed_statements();
}
