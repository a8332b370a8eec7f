//! `shimmy boundary`.

use super::common::PointParams;
use crate::stability::boundary::BoundaryKind;
use schemars::JsonSchema;
use serde::Serialize;

/// The Hopf and saddle-node curves and the double-Hopf points of a (V, L) window.
#[derive(Debug, Serialize, JsonSchema)]
pub struct BoundaryOutput {
    /// The model.
    pub model: &'static str,
    /// The point whose V and L the window varies.
    pub params: PointParams,
    /// The largest traced dimensionless frequency ω.
    pub omega_max: f64,
    /// The traced curves.
    pub curves: Vec<BoundaryCurveOut>,
    /// Points where two pairs ±iω₁, ±iω₂ cross at once.
    pub double_hopf: Vec<DoubleHopfOut>,
}

/// One traced curve.
#[derive(Debug, Serialize, JsonSchema)]
pub struct BoundaryCurveOut {
    /// hopf or saddlenode.
    pub kind: BoundaryKind,
    /// Its points in order.
    pub points: Vec<BoundaryPointOut>,
}

/// One point of a curve.
#[derive(Debug, Serialize, JsonSchema)]
pub struct BoundaryPointOut {
    /// V.
    #[serde(rename = "V")]
    pub v: f64,
    /// L.
    #[serde(rename = "L")]
    pub l: f64,
    /// The crossing's dimensionless frequency ω.
    pub omega: f64,
    /// The vibration frequency relative to ω_n (ωV for the tyres, ω for the rigid wheel).
    pub omega_over_omega_n: f64,
}

/// A double-Hopf point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct DoubleHopfOut {
    /// V.
    #[serde(rename = "V")]
    pub v: f64,
    /// L.
    #[serde(rename = "L")]
    pub l: f64,
    /// The first pair's dimensionless frequency.
    pub omega1: f64,
    /// The second pair's.
    pub omega2: f64,
    /// The first pair's frequency f₁ relative to ω_n (f₁/ω_n = ω₁V/2π for the tyres, ω₁/2π rigid).
    pub f1_over_omega_n: f64,
    /// The second pair's.
    pub f2_over_omega_n: f64,
}
