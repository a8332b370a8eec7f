//! The sense of a Hopf bifurcation decided by the computed branch (seed sec. 3.3 decides it by
//! the Poincaré–Lyapunov coefficient (3.34) for the rigid wheel; sec. 5.3.1 infers a subcritical
//! one for the tyre from experiment, sec. 5.3.5 leaves the computation open): the branch of
//! orbits born at the Hopf point is started, and the side of the parameter it leaves on is
//! compared with the side where the equilibrium is unstable. Cycles on the unstable side:
//! supercritical (small stable cycles); on the stable side: subcritical (small unstable cycles
//! around a stable equilibrium, the bistable case).

use super::branch::{BranchPoint, BranchSettings};
use super::field::Family;
use super::hopf::{HopfPoint, branch_from_hopf};
use crate::continuation::SolveError;
use serde::Serialize;

/// The direction in which a Hopf branch leaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// The cycles exist where the equilibrium is unstable.
    Supercritical,
    /// The cycles exist where the equilibrium is stable.
    Subcritical,
}

impl Sense {
    /// "supercritical" / "subcritical".
    pub fn name(self) -> &'static str {
        match self {
            Sense::Supercritical => "supercritical",
            Sense::Subcritical => "subcritical",
        }
    }
}

/// One Hopf point with its sense.
#[derive(Clone, Debug, PartialEq)]
pub struct Criticality {
    /// The Hopf point.
    pub hopf: HopfPoint,
    /// Its sense.
    pub sense: Sense,
    /// The branch's first point (the orbit of scaled amplitude ε).
    pub first: BranchPoint,
}

/// Starts the branch at `h` (orbits of scaled amplitude `eps` and 2`eps`) and reads its sense
/// from the first point's parameter offset p₁ − p_H against d(Re λ)/dp: the equilibrium is
/// unstable on the side sign(p − p_H) = sign(d Re λ/dp).
pub fn criticality<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    eps: f64,
    settings: BranchSettings,
) -> Result<Criticality, SolveError> {
    let b = branch_from_hopf(f, eq, h, eps, settings)?;
    let first = b.points.first().cloned().ok_or(SolveError::Singular)?;
    let dp = first.params[h.param] - h.value;
    let sense = sense_of(dp, h.re_dlambda_dp);
    Ok(Criticality {
        hopf: h.clone(),
        sense,
        first,
    })
}

/// The sense from the branch's offset p₁ − p_H and d(Re λ)/dp at the Hopf point.
pub fn sense_of(dp: f64, re_dlambda_dp: f64) -> Sense {
    if dp * re_dlambda_dp > 0.0 {
        Sense::Supercritical
    } else {
        Sense::Subcritical
    }
}
