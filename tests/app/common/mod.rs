//! Helpers shared by the groups, one file per topic; no tests.

pub mod chart;
pub mod locus;
pub mod pool;
pub mod tyre_branches;
pub mod tyre_nonlinear;
