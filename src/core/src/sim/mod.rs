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
        /// Why, with the numbers (its `Display` is the message the page and the CLI show).
        reason: Divergence,
        /// When [s].
        t: f64,
    },
}

/// Why a simulation stopped: the motion left the domain its model covers, or blew up.
#[derive(Clone, Debug, PartialEq)]
pub enum Divergence {
    /// A state component became NaN or infinite (`after`: the last finite state, where known).
    NonFinite { after: Option<Vec<f64>> },
    /// The rigid wheel's caster angle reached |ψ| = π/2, where (3.19) is singular.
    RigidCasterAngle { psi_rad: f64 },
    /// The caster angle left |ψ| ≤ 1 rad, the range of the cubic truncation (3.23).
    OutsideCubicRange { psi_rad: f64 },
    /// The tyre's caster angle reached ±π/2: the leading and rear points swap, which the model
    /// does not cover (sec. 4.8).
    TyreCasterAngle { psi_rad: f64 },
    /// The contact line became near-vertical, |dq/dx| = `slope` at x = `at_m` (the seed's solver
    /// stops there too, Fig 4.15 case E).
    NearVerticalContactLine { slope: f64, at_m: f64 },
    /// The transport speed along the contact line needs more sub-steps per step than allowed.
    TooManySubsteps { speed_m_per_s: f64, max: usize },
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Divergence::NonFinite { after: Some(y) } => {
                write!(f, "the state became non-finite after {y:?}")
            }
            Divergence::NonFinite { after: None } => f.write_str("the state became non-finite"),
            Divergence::RigidCasterAngle { psi_rad } => write!(
                f,
                "the caster angle reached ψ = {psi_rad:.4} rad, where (3.19) is singular (|ψ| = π/2)"
            ),
            Divergence::OutsideCubicRange { psi_rad } => write!(
                f,
                "ψ = {psi_rad:.3} rad: outside the range of the cubic truncation (3.23)"
            ),
            Divergence::TyreCasterAngle { psi_rad } => write!(
                f,
                "the caster angle reached ψ = {psi_rad:.3} rad: beyond ±π/2 the leading and rear \
                 points swap, which the model does not cover (sec. 4.8)"
            ),
            Divergence::NearVerticalContactLine { slope, at_m } => write!(
                f,
                "the contact line became near-vertical: |dq/dx| = {slope:.1} at x = {:.1} mm \
                 (the seed's solver stops here too, Fig 4.15 case E)",
                at_m * 1e3
            ),
            Divergence::TooManySubsteps { speed_m_per_s, max } => write!(
                f,
                "the transport speed {speed_m_per_s:.3e} m/s needs more than {max} sub-steps per step"
            ),
        }
    }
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
