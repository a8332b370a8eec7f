//! Shimmy Explorer: the dynamics of towed wheels after D. Takács, *Dynamics of towed wheels:
//! nonlinear theory and experiments* (PhD dissertation, 2010; `shared/seed`).
//!
//! The numerical core — [`model`], [`stability`] — depends on no UI or web crate and is tested
//! natively and in wasm alike; `app` and `render` (feature `app`) are a thin view over it.

pub mod cli;
pub mod continuation;
pub mod model;
pub mod num;
pub mod orbit;
pub mod parallel;
pub mod sim;
pub mod stability;

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "app")]
pub mod render;
