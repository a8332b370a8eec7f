//! Helpers shared by the groups.

mod cli_run;
pub use cli_run::run;

/// The golden computations, shared with tests/cli/wasm_core.rs (the browser run): the pins'
/// golden file and a few seed statements of the core.
#[path = "../golden/cases.rs"]
pub mod golden_cases;
