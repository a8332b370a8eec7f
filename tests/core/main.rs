//! The numerical core's integration tests: one binary, linked against shimmy-core alone, in four
//! groups by what a test asserts.
//!
//! - [`seed`]: numbers and statements the dissertation prints, within their printed precision;
//! - [`derived`]: independent derivations (closed forms, a second method agreeing, test problems
//!   with a known solution, a job in slices against the same computation in one go);
//! - [`pins`]: regression pins, values this program produced (they prove nothing about
//!   correctness; a change shows);
//! - [`contracts`]: errors for bad input, output shapes, the simulators' state machine.
//!
//! One group: `cargo test -p shimmy-core --test core seed::` (or `derived::`, `pins::`,
//! `contracts::`).

mod common;
mod contracts;
mod derived;
mod pins;
mod seed;
