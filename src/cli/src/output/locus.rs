//! `shimmy locus`.

use super::common::{PointParams, ReIm};
use schemars::JsonSchema;
use serde::Serialize;

/// The rightmost roots along a line of one parameter, or with `--rig` against the belt speed.
#[derive(Debug, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum LocusOutput {
    /// `--vary`.
    Line(LineLocus),
    /// `--rig`.
    Rig(RigLocus),
}

/// Roots along a line of the dimensionless parameter `vary`.
#[derive(Debug, Serialize, JsonSchema)]
pub struct LineLocus {
    /// The model.
    pub model: &'static str,
    /// The point (its `vary` parameter runs from --from to --to).
    pub params: PointParams,
    /// The varied parameter: V, L, zeta, Sigma, K or B.
    pub vary: &'static str,
    /// One row per point of the line.
    pub locus: Vec<LocusRow>,
}

/// One point of the line: the varied parameter's value under its own name (one of V, L, zeta,
/// Sigma, K, B).
#[derive(Debug, Default, Serialize, JsonSchema)]
pub struct LocusRow {
    /// V (with --vary V).
    #[serde(rename = "V", skip_serializing_if = "Option::is_none")]
    pub v: Option<f64>,
    /// L (with --vary L).
    #[serde(rename = "L", skip_serializing_if = "Option::is_none")]
    pub l: Option<f64>,
    /// ζ (with --vary zeta).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub zeta: Option<f64>,
    /// Σ (with --vary Sigma).
    #[serde(rename = "Sigma", skip_serializing_if = "Option::is_none")]
    pub sigma: Option<f64>,
    /// K (with --vary K).
    #[serde(rename = "K", skip_serializing_if = "Option::is_none")]
    pub k: Option<f64>,
    /// B (with --vary B).
    #[serde(rename = "B", skip_serializing_if = "Option::is_none")]
    pub b: Option<f64>,
    /// The exact unstable count there.
    pub unstable: usize,
    /// The rightmost roots (Im λ ≥ 0), rightmost first.
    pub roots: Vec<ReIm>,
}

/// The Table 5.4 rig's rightmost roots at a fixed caster length against the belt speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigLocus {
    /// The rig's added inertia J_A+ [kg m²] (5.1).
    pub rig_extra_inertia_kgm2: f64,
    /// The caster length l [m].
    pub l_m: f64,
    /// The natural angular frequency ω_n at l [rad/s].
    pub omega_n_rad_per_s: f64,
    /// f_n = ω_n/2π [Hz].
    pub f_n_hz: f64,
    /// The dimensionless point at v = 1 m/s.
    pub params: PointParams,
    /// One row per belt speed.
    pub locus: Vec<RigLocusRow>,
}

/// One belt speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigLocusRow {
    /// The belt speed v [m/s].
    pub v_m_per_s: f64,
    /// The exact unstable count.
    pub unstable: usize,
    /// The rightmost roots, rightmost first.
    pub roots: Vec<RigRoot>,
}

/// A root of the rig.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigRoot {
    /// Re λ (dimensionless).
    pub re: f64,
    /// Im λ (dimensionless).
    pub im: f64,
    /// Its frequency f [Hz].
    pub f_hz: f64,
    /// f/f_n = Im λ · V.
    pub f_over_fn: f64,
}
