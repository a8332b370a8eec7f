//! **Contracts**: behaviour that is neither a seed fact nor a derivation nor a pin — errors for
//! bad input naming the value, the simulators' state machine (a kick restarts a settled run, never
//! a diverged one; a blow-up is reported with its reason, never NaN), output shapes (the chart's
//! CSV), the sense studies' typed errors.
//!
//! Run: `cargo test -p shimmy-core --test core contracts::`.

mod analysis_tasks;
mod charts;
mod sense_errors;
mod sim_rigid;
mod sim_tyre;
mod surfaces;
mod tasks;
