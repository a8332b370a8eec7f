//! The app's tests (state, jobs, layouts, lessons, links), headless: one binary in four groups by
//! what a test asserts.
//!
//! - [`seed`]: numbers and statements the dissertation prints, seen through the app's jobs;
//! - [`derived`]: the app's jobs against a second computation (the CLI, the core's exact counts,
//!   the live simulation);
//! - [`pins`]: regression pins (none of the app's own: its values are pinned in the core's and the
//!   CLI's tests);
//! - [`contracts`]: state, jobs, layouts, lessons, links, handles, rendering, module structure.
//!
//! One group: `cargo test -p shimmy --test app seed::` (or `derived::`, `pins::`, `contracts::`).

mod common;
mod contracts;
mod derived;
mod pins;
mod seed;
