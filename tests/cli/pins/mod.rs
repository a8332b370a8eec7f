//! **Regression pins**: values this program produced, kept so that a change shows. They prove
//! nothing about correctness (where a seed value or a derivation bounds the same quantity, its test
//! is in `seed` or `derived`, and the pin's comment says so). The golden file
//! `tests/cli/golden/core.json` is the largest; the browser run compares against it too
//! (tests/cli/wasm_core.rs).
//!
//! Run: `cargo test -p shimmy-cli --test cli pins::`.

mod commands;
mod golden;
mod orbits;
