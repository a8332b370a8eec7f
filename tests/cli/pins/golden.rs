//! The golden values that the browser test (tests/cli/wasm_core.rs) compares against must be what
//! the native build computes. Regenerate with
//! `SHIMMY_BLESS=1 cargo test -p shimmy-cli --test cli pins::golden`.
//!
//! `tests/cli/golden/core.json` holds **regression pins**: values this program produced (counts,
//! roots, crossings, simulation bits), which guard native = wasm and against unintended change but
//! prove nothing about correctness. The seed's own statements are asserted apart, in
//! `seed::statements` (the same `golden_cases::seed_statements` the browser runs).

use crate::common::golden_cases as cases;

#[test]
fn golden_file_matches_the_native_results() {
    let now = cases::compute();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/cli/golden/core.json"
    );
    if std::env::var("SHIMMY_BLESS").is_ok() {
        std::fs::write(path, serde_json::to_string_pretty(&now).expect("json"))
            .expect("write golden");
    }
    let golden: cases::Golden =
        serde_json::from_str(&std::fs::read_to_string(path).expect("golden file (bless it first)"))
            .expect("parse");
    cases::assert_same(&golden, &now);
}

/// The golden charts counted as the worker pool counts them (bands through JSON task messages)
/// equal the single-thread ones natively too; the browser's run checks the same in wasm.
#[test]
fn charts_counted_through_task_messages_equal_the_golden_charts() {
    assert_eq!(
        cases::charts_through_task_messages(),
        cases::compute().charts
    );
}
