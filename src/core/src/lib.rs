//! The numerical core of Shimmy Explorer: the dynamics of towed wheels after D. Takács, *Dynamics
//! of towed wheels: nonlinear theory and experiments* (PhD dissertation, 2010; the physics the
//! code cites is written up in `docs/physics/`).
//!
//! No UI, web or platform crate: the page, the native window and the `shimmy` command are thin
//! views over it (crates `shimmy` and `shimmy-cli`), and it is tested natively and in wasm alike.
//! - [`model`]: parameters, presets (Tables 3.1, 4.1, 4.2, 5.4, 5.5), stationary rolling;
//! - [`stability`]: characteristic functions, roots, D-subdivision charts and their boundaries;
//! - [`sim`]: time simulations (rigid wheel, contact-line tyre with partial sliding);
//! - [`orbit`]: periodic orbits, Floquet multipliers, branches, folds, normal forms, censuses;
//! - [`continuation`]: Newton and pseudo-arclength continuation;
//! - [`job`]: the heavy computations as stepped jobs and serialisable tasks for a worker pool;
//! - [`num`]: dual numbers and Taylor jets for exact derivatives;
//! - [`parallel`]: independent work items on every core (one after the other where there are no
//!   threads).

pub mod continuation;
pub mod job;
pub mod model;
pub mod num;
pub mod orbit;
pub mod parallel;
pub mod sim;
pub mod stability;
