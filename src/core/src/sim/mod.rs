//! Nonlinear simulations (seed sec. 3.1, 4.1–4.3, 4.7–4.9): the rigid wheel (3.19) and the caster
//! with an elastic tyre (4.20), pure rolling or partially sliding.

pub mod rigid;
pub mod rigid_cubic;
pub mod signal;
pub mod spectrum;
pub mod sweep;
pub mod trace;
pub mod tyre;

use std::fmt;

/// What a step left the simulation in.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// Still going.
    Running,
    /// At rest on a stationary state (straight rolling or the ψs of (4.88)); stepping on is allowed.
    Settled {
        /// When it was first seen at rest [s].
        t: f64,
    },
    /// Stopped: the motion left the model's domain or blew up.
    Diverged {
        /// Why, with the numbers.
        reason: String,
        /// When [s].
        t: f64,
    },
}

/// A simulation that cannot start: its parameters or initial state are rejected.
#[derive(Clone, Debug, PartialEq)]
pub struct SimError(pub String);

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SimError {}
