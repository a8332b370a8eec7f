//! The `shimmy` command's tests, and the golden values the browser run of the core compares
//! against (tests/cli/wasm_core.rs): one binary in four groups by what a test asserts.
//!
//! - [`seed`]: numbers and statements the dissertation prints, within their printed precision;
//! - [`derived`]: independent derivations (closed forms, a second method agreeing, symmetries);
//! - [`pins`]: regression pins, values this program produced (they prove nothing about
//!   correctness; a change shows);
//! - [`contracts`]: output shapes, schemas, errors for bad input, property tests.
//!
//! One group: `cargo test -p shimmy-cli --test cli seed::` (or `derived::`, `pins::`,
//! `contracts::`).

mod common;
mod contracts;
mod derived;
mod pins;
mod seed;
