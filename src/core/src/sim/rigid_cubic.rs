//! The rigid wheel's dimensionless equations truncated at third order (3.23): `y′ = A y + c(y)` with
//! A and the cubic terms c of `stability::rigid::Rigid` (docs/physics/linear.md), state (ψ, β = dψ/dT, q/l_c)
//! in the time T = ω_n t. The normal-form analysis (3.31)–(3.41) is made on this system, so simulating
//! it shows what the Hopf calculation describes; [`super::rigid::RigidSim`] is the full (3.19).
//! Classical RK4 with a fixed step.

use super::{Divergence, SimError, Status};
use crate::stability::rigid::Rigid;
use nalgebra::Vector3;

/// A running simulation of (3.23).
#[derive(Clone, Debug, PartialEq)]
pub struct CubicRigidSim {
    rigid: Rigid,
    l: f64,
    /// State (ψ, β, q/l_c).
    pub state: Vector3<f64>,
    /// Dimensionless time T.
    pub t: f64,
    /// Step in T.
    pub dt: f64,
}

impl CubicRigidSim {
    /// Starts at `state` with step `dt` (in T = ω_n t); rejects non-finite or non-physical input.
    pub fn new(rigid: Rigid, l: f64, state: [f64; 3], dt: f64) -> Result<Self, SimError> {
        let all = [rigid.v, rigid.zeta, rigid.kappa, rigid.chi, l, dt];
        if !all.iter().chain(state.iter()).all(|x| x.is_finite()) {
            return Err(SimError(format!(
                "V, ζ, κ, χ, L, dt and the state must be finite numbers (got {all:?}, {state:?})"
            )));
        }
        if l <= 0.0 || rigid.v <= 0.0 || !(dt > 0.0 && dt < 1.0) {
            return Err(SimError(format!(
                "need L > 0, V > 0 and 0 < dt < 1 (got L = {l}, V = {}, dt = {dt})",
                rigid.v
            )));
        }
        Ok(CubicRigidSim {
            rigid,
            l,
            state: Vector3::from(state),
            t: 0.0,
            dt,
        })
    }

    /// The right-hand side of (3.23).
    pub fn rhs(&self, y: &Vector3<f64>) -> Vector3<f64> {
        self.rigid.matrix(self.l) * y + self.rigid.cubic_terms(self.l, *y)
    }

    /// One RK4 step.
    pub fn step(&mut self) -> Status {
        let (h, y) = (self.dt, self.state);
        let k1 = self.rhs(&y);
        let k2 = self.rhs(&(y + k1 * (h / 2.0)));
        let k3 = self.rhs(&(y + k2 * (h / 2.0)));
        let k4 = self.rhs(&(y + k3 * h));
        let next = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        // beyond |ψ| = 1 the third-order truncation has no meaning; stop before it blows up
        if !next.iter().all(|x| x.is_finite()) || next[0].abs() > 1.0 {
            return Status::Diverged {
                reason: Divergence::OutsideCubicRange { psi_rad: next[0] },
                t: self.t,
            };
        }
        self.state = next;
        self.t += h;
        Status::Running
    }
}
