//! `shimmy hopf`.

use schemars::JsonSchema;
use serde::Serialize;

/// The Hopf bifurcation of the rigid wheel at a dimensionless point (3.34)–(3.41), ω_n = 1.
#[derive(Debug, Serialize, JsonSchema)]
pub struct HopfOutput {
    /// Towing speed V.
    #[serde(rename = "V")]
    pub v: f64,
    /// Caster length L (the Hopf point is at `L_cr`).
    #[serde(rename = "L")]
    pub l: f64,
    /// Damping ratio ζ.
    pub zeta: f64,
    /// κ (3.22).
    pub kappa: f64,
    /// χ (3.22).
    pub chi: f64,
    /// The critical caster length L_cr at V.
    #[serde(rename = "L_cr")]
    pub l_cr: f64,
    /// The Hopf frequency ω/ω_n (null: none).
    pub omega_over_omega_n: Option<f64>,
    /// Δ (3.34) (null: not computed).
    pub delta: Option<f64>,
    /// Δ as the seed prints it.
    pub delta_seed: Option<f64>,
    /// "subcritical" or "supercritical" (null: undecided).
    pub sense: Option<&'static str>,
    /// The critical damping ratio ζ_cr (Fig 3.5).
    pub zeta_cr: Option<f64>,
    /// Its estimate ζ_cr^est (3.36).
    pub zeta_cr_est: f64,
    /// The Hopf amplitude estimate A_ψ (3.41) [rad].
    pub hopf_amplitude_psi_rad: Option<f64>,
}
