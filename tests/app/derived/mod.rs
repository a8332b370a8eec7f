//! **Independent derivations**: the app's jobs, advanced in frame-budget slices, against a second
//! computation — the page's locus against `shimmy locus` in one go, the chart jobs against the
//! exact per-cell counts and the rig plane's counts, a picked orbit (branch or sweep) against the
//! live simulation started on it.
//!
//! Run: `cargo test -p shimmy --test app derived::`.

mod locus;
mod logic;
mod tyre_branches;
mod tyre_nonlinear;
