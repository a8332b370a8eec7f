//! The sense of a Hopf bifurcation decided by the computed branch (seed sec. 3.3 decides it by
//! the Poincaré–Lyapunov coefficient (3.34) for the rigid wheel; sec. 5.3.1 infers a subcritical
//! one for the tyre from experiment, sec. 5.3.5 leaves the computation open): the branch of
//! orbits born at the Hopf point is started, and the side of the parameter it leaves on is
//! compared with the side where the equilibrium is unstable. Cycles on the unstable side:
//! supercritical (small stable cycles); on the stable side: subcritical (small unstable cycles
//! around a stable equilibrium, the bistable case).

use super::branch::{BranchPoint, BranchSettings};
use super::field::Family;
use super::hopf::{HopfPoint, hopf_closure, small_orbit_on};
use super::shooting::{Orbit, orbit_samples, shoot};
use crate::continuation::{EvalError, SolveError};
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
    /// The branch's first point (the orbit of scaled amplitude ε), with its multipliers.
    pub first: BranchPoint,
}

/// Computes the orbit of scaled amplitude `eps` born at `h` (the branch's first point,
/// [`small_orbit_on`]) and reads the sense from its parameter offset p₁ − p_H against
/// d(Re λ)/dp: the equilibrium is unstable on the side sign(p − p_H) = sign(d Re λ/dp). One more
/// shot with the monodromy matrix gives the orbit's multipliers. (The whole branch is not
/// needed: its first point decides.)
pub fn criticality<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    eps: f64,
    settings: BranchSettings,
) -> Result<Criticality, SolveError> {
    let n = f.dim();
    let (u, _) = small_orbit_on(f, eq, h, eps, &settings)?;
    let g = f.with_param(h.param, u[n + 1])?;
    let x0: Vec<f64> = u.rows(0, n).iter().copied().collect();
    let closure = hopf_closure(f, eq);
    let shot = shoot(&g, &x0, u[n], &closure, true, &[], &settings.flow)?;
    let m = shot
        .map_jacobian
        .ok_or_else(|| EvalError("no return-map Jacobian".into()))?;
    let orbit = Orbit::from_map_jacobian(x0.clone(), u[n], &m, closure)?;
    let mut amplitude = vec![0.0f64; n];
    for (_, x) in orbit_samples(&g, &x0, u[n], 4, &settings.flow)? {
        for i in 0..n {
            amplitude[i] = amplitude[i].max((x[i] - eq[i]).abs());
        }
    }
    let first = BranchPoint {
        params: (0..g.param_names().len()).map(|i| g.param(i)).collect(),
        period_s: u[n],
        x0,
        amplitude,
        floquet_max_abs: orbit.floquet_max_abs(),
        unstable_multipliers: orbit.unstable_multipliers(),
        stable: orbit.stable(),
        multipliers: orbit.nontrivial_multipliers(),
    };
    let dp = first.params[h.param] - h.value;
    Ok(Criticality {
        hopf: h.clone(),
        sense: sense_of(dp, h.re_dlambda_dp),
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
