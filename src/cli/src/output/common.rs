//! Pieces several commands' outputs share.

use crate::model::{ModelKind, ModelParams};
use schemars::JsonSchema;
use serde::Serialize;

/// A dimensionless parameter point: V, L and ζ, and the parameters its model reads (κ, χ for
/// the rigid wheel; Σ for the string tyre; Σ, K, B for the string tyre with steering).
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct PointParams {
    /// Towing speed V (3.20), (4.38).
    #[serde(rename = "V")]
    pub v: f64,
    /// Caster length L = l/l_c (rigid) or l/a (tyres).
    #[serde(rename = "L")]
    pub l: f64,
    /// Damping ratio ζ.
    pub zeta: f64,
    /// κ (3.22; rigid wheel only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kappa: Option<f64>,
    /// χ (3.22; rigid wheel only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub chi: Option<f64>,
    /// Relaxation length Σ = σ/a (string and steer).
    #[serde(rename = "Sigma", skip_serializing_if = "Option::is_none")]
    pub sigma: Option<f64>,
    /// Steering spring K (steer only).
    #[serde(rename = "K", skip_serializing_if = "Option::is_none")]
    pub k: Option<f64>,
    /// Shimmy damper B (steer only).
    #[serde(rename = "B", skip_serializing_if = "Option::is_none")]
    pub b: Option<f64>,
}

impl PointParams {
    /// The values `p`'s model reads.
    pub fn of(p: &ModelParams) -> Self {
        let rigid = p.kind == ModelKind::Rigid;
        let string = matches!(p.kind, ModelKind::String | ModelKind::Steer);
        let steer = p.kind == ModelKind::Steer;
        PointParams {
            v: p.v,
            l: p.l,
            zeta: p.zeta,
            kappa: rigid.then_some(p.kappa),
            chi: rigid.then_some(p.chi),
            sigma: string.then_some(p.sigma),
            k: steer.then_some(p.k),
            b: steer.then_some(p.b),
        }
    }
}

/// A finite number, or `None` (printed as null).
pub fn finite_or_null(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// "ok" or "diverged", and why it diverged.
pub fn status(status: &crate::sim::Status) -> (&'static str, Option<String>) {
    use crate::sim::Status;
    match status {
        Status::Running | Status::Settled { .. } => ("ok", None),
        Status::Diverged { reason, t } => ("diverged", Some(format!("{reason} (t = {t:.4} s)"))),
    }
}

/// A root λ = re + i·im (dimensionless).
#[derive(Clone, Copy, Debug, Serialize, JsonSchema)]
pub struct ReIm {
    /// Re λ.
    pub re: f64,
    /// Im λ (≥ 0).
    pub im: f64,
}
