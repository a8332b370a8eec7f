//! Nonlinear simulations (seed sec. 3.1, 4.1–4.3, 4.7–4.9). So far: the rigid wheel (3.19).

pub mod rigid;
pub mod signal;

use std::fmt;

/// What a step left the simulation in.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// Still going.
    Running,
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
