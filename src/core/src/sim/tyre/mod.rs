//! The caster with an elastic tyre (seed sec. 4.1–4.3, 4.7–4.9): the caster angle ψ(t) by (4.20),
//! the contact line q(x, t) by the kinematic PDE (4.5) on the patch, brush (4.26) or stretched
//! string (4.28)–(4.30), with or without partial sliding (4.90)–(4.95).

pub mod config;
pub mod contact;
pub mod sim;
pub mod sliding;

pub use config::{ContactModel, Friction, Reversal, SlidingMethod, TailTransport, TyreSimConfig};
pub use sim::TyreSim;
