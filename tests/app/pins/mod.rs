//! **Regression pins**: none of the app's own. The values the app shows come from the core and
//! are pinned there (tests/core/pins/) and in the CLI's golden file (tests/cli/golden/); a pin the
//! app needs goes here.
//!
//! Run: `cargo test -p shimmy --test app pins::`.
