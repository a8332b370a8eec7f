//! Shimmy Explorer, the app: the web page (wasm32) and the native window, a thin view over the
//! numerical core (crate `shimmy-core`, re-exported here under its layers' names). The physics is
//! that of D. Takács, *Dynamics of towed wheels: nonlinear theory and experiments* (PhD
//! dissertation, 2010), written up in `docs/physics/`.
//!
//! [`app`] holds the state, the jobs that compute off the UI and the views that draw; [`render`]
//! the wgpu drawing of the deforming tyre.

pub use shimmy_core::{continuation, job, model, num, orbit, parallel, sim, stability};

pub mod app;
pub mod render;
