//! The seed's statements computed by the core directly (the same function runs in the browser:
//! tests/cli/wasm_core.rs).

use crate::common::golden_cases;

/// ζ_cr = 0.117 (sec. 3.3, Fig 3.5), its estimate 0.132 (3.36), ψs = 0.718 rad at K (4.89), and
/// Table 4.2's points: A unstable, B and J stable, K statically unstable (an odd count: a real
/// root).
#[test]
fn seed_statements_hold_natively() {
    golden_cases::seed_statements();
}
