//! The tyre's Hopf sense with its mesh error (issue 18): l₁ of the semi-discretised contact line
//! (4.5), (4.20) at the configuration's mesh and at a second mesh (twice as fine, or half as fine
//! above mesh 200), whose difference is l₁'s error; then [`criticality_from`] decides the sense
//! from l₁ and checks it with the branch's orbit at A_ψ ≈ 0.04 rad.

use super::criticality::{Criticality, criticality_from};
use super::hopf::{HopfPoint, find_hopf_points};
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
/// [`other_mesh`] (its Hopf point found again within ±2 % of `h`).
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
    let half = 0.02 * h.value.abs().max(1e-3);
    let ho = find_hopf_points(&fo, &eqo, h.param, (h.value - half, h.value + half), 4)?
        .into_iter()
        .min_by(|a, b| {
            (a.value - h.value)
                .abs()
                .total_cmp(&(b.value - h.value).abs())
        })
        .ok_or_else(|| {
            EvalError(format!(
                "no Hopf point of the mesh-{other} contact line within ±2 % of {:.6}",
                h.value
            ))
        })?;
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

/// The sense of the tyre's Hopf point `h` at `cfg`: l₁ with its mesh error ([`meshed_l1`]),
/// checked by the branch's orbit (branch settings of [`branch_settings`] over `range`).
pub fn tyre_criticality(
    cfg: &TyreSimConfig,
    h: &HopfPoint,
    range: (f64, f64),
) -> Result<(Criticality, MeshedL1), SolveError> {
    let f = TyreFamily::new(cfg)?;
    let eq = equilibrium(f.mesh());
    let (nf, m) = meshed_l1(cfg, h)?;
    let c = criticality_from(&f, &eq, h, nf, m.error(), branch_settings(h.param, range));
    Ok((c, m))
}
