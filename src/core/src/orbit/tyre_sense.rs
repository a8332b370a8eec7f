//! The tyre's Hopf sense with its mesh error (issue 18): l₁ of the semi-discretised contact line
//! (4.5), (4.20) at the configuration's mesh and at a second mesh (twice as fine, or half as fine
//! above mesh 200), whose difference is l₁'s error; then [`criticality_from`] decides the sense
//! from l₁ and checks it with the branch's orbit at A_ψ ≈ 0.04 rad.

use super::criticality::{Criticality, criticality_from};
use super::field::Family;
use super::hopf::{HopfPoint, critical_eigenvalue, jacobian_matrix};
use super::normal_form::{HopfNormalForm, normal_form};
use super::tyre::{TyreFamily, branch_settings, equilibrium};
use crate::continuation::{EvalError, SolveError};
use crate::sim::tyre::TyreSimConfig;

/// l₁ at two meshes.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshedL1 {
    /// The configuration's mesh and its l₁.
    pub mesh: usize,
    /// l₁ there [1/(s rad²)].
    pub l1: f64,
    /// The second mesh.
    pub other_mesh: usize,
    /// l₁ there.
    pub l1_other: f64,
    /// The Hopf point of the second mesh (in the same parameter).
    pub hopf_other: f64,
}

impl MeshedL1 {
    /// |l₁(mesh) − l₁(other mesh)|.
    pub fn error(&self) -> f64 {
        (self.l1 - self.l1_other).abs()
    }
}

/// The mesh l₁ is compared with: twice as fine up to mesh 200, else half.
pub fn other_mesh(mesh: usize) -> usize {
    if mesh <= 200 { 2 * mesh } else { mesh / 2 }
}

/// The normal form of the tyre at `cfg`'s mesh at its Hopf point `h`, and l₁ at
/// [`other_mesh`] (its Hopf point found again next to `h`).
pub fn meshed_l1(
    cfg: &TyreSimConfig,
    h: &HopfPoint,
) -> Result<(HopfNormalForm, MeshedL1), SolveError> {
    let f = TyreFamily::new(cfg)?;
    let nf = normal_form(&f, &equilibrium(f.mesh()), h, 0)?;
    let other = other_mesh(cfg.mesh);
    let fo = TyreFamily::new(&TyreSimConfig {
        mesh: other,
        ..*cfg
    })?;
    let eqo = equilibrium(other);
    let ho = hopf_moved(&fo, &eqo, h)?;
    let nfo = normal_form(&fo, &eqo, &ho, 0)?;
    let m = MeshedL1 {
        mesh: cfg.mesh,
        l1: nf.l1,
        other_mesh: other,
        l1_other: nfo.l1,
        hopf_other: ho.value,
    };
    Ok((nf, m))
}

/// The Hopf point of `f` (another mesh of the same tyre) next to `h`: secant iterations on the
/// critical eigenvalue's real part from h's value and d(Re λ)/dp (the mesh moves a Hopf point by
/// ~1e-4 relative, so three or four eigenvalue evaluations settle), at most 20, each within
/// ±2 % of h.
fn hopf_moved(f: &TyreFamily, eq: &[f64], h: &HopfPoint) -> Result<HopfPoint, SolveError> {
    let re_at = |p: f64| -> Result<(f64, f64), SolveError> {
        let g = f.with_param(h.param, p)?;
        critical_eigenvalue(&jacobian_matrix(&g, eq)?)
            .map(|l| (l.re, l.im))
            .ok_or(SolveError::Singular)
    };
    let half = 0.02 * h.value.abs().max(1e-3);
    let (lo, hi) = (h.value - half, h.value + half);
    let (mut p0, (mut r0, _)) = (h.value, re_at(h.value)?);
    let slope = if h.re_dlambda_dp.is_finite() && h.re_dlambda_dp != 0.0 {
        h.re_dlambda_dp
    } else {
        return Err(SolveError::Singular);
    };
    let mut p1 = (p0 - r0 / slope).clamp(lo, hi);
    for _ in 0..20 {
        let (r1, w1) = re_at(p1)?;
        // settled: the step at the eigenvalue's rounding level, or Re λ at it (1e-13 of ω)
        if r1.abs() <= 1e-13 * w1.abs() || (p1 - p0).abs() <= 1e-11 * p1.abs().max(1e-3) {
            return Ok(HopfPoint {
                param: h.param,
                value: p1,
                omega_rad_per_s: w1,
                re_dlambda_dp: if p1 != p0 {
                    (r1 - r0) / (p1 - p0)
                } else {
                    slope
                },
            });
        }
        let next = if r1 != r0 {
            p1 - r1 * (p1 - p0) / (r1 - r0)
        } else {
            p1 - r1 / slope
        };
        (p0, r0) = (p1, r1);
        p1 = next.clamp(lo, hi);
    }
    Err(SolveError::Eval(EvalError(format!(
        "the Hopf point of the mesh-{} contact line near {:.6} did not settle in 20 secant steps",
        f.mesh(),
        h.value
    ))))
}

/// The sense of the tyre's Hopf point `h` at `cfg`: l₁ with its mesh error ([`meshed_l1`]),
/// with `check_orbit` checked by the branch's orbit (branch settings of [`branch_settings`] over
/// `range`).
pub fn tyre_criticality(
    cfg: &TyreSimConfig,
    h: &HopfPoint,
    range: (f64, f64),
    check_orbit: bool,
) -> Result<(Criticality, MeshedL1), SolveError> {
    let f = TyreFamily::new(cfg)?;
    let eq = equilibrium(f.mesh());
    let (nf, m) = meshed_l1(cfg, h)?;
    let settings = branch_settings(h.param, range);
    let c = criticality_from(&f, &eq, h, nf, m.error(), check_orbit.then_some(settings));
    Ok((c, m))
}
