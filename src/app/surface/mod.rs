//! The stability boundary surfaces in (V, L, p) (issue 22, Figs 4.5 and 5.8): the job that computes
//! them in the pool, and their 3-D view.

pub mod surface_job;
pub mod surface_view;
