//! `shimmy asymptote`.

use schemars::JsonSchema;
use serde::Serialize;

/// The large-L Hopf asymptote V_cr (Fig 4.9, (4.53)).
#[derive(Debug, Serialize, JsonSchema)]
pub struct AsymptoteOutput {
    /// brush or string.
    pub model: &'static str,
    /// The asymptote's dimensionless speed V_cr.
    #[serde(rename = "V_cr")]
    pub v_cr: f64,
    /// The dimensionless frequency ω there.
    pub omega: f64,
    /// The residual of the touching condition (≈ 0).
    pub touch_residual: f64,
}
