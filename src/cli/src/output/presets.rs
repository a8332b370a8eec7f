//! `shimmy presets`.

use super::common::PointParams;
use crate::model::{TrolleyDimensional, TyreDimensional};
use schemars::JsonSchema;
use serde::Serialize;

/// The seed's parameter points, dimensional and dimensionless.
#[derive(Debug, Serialize, JsonSchema)]
pub struct PresetsOutput {
    /// Table 4.2's A–K, Table 5.5's M1–M4, S1–S4 and Fig 5.18's Q.
    pub tyre_points: Vec<PresetPoint>,
    /// The trolley of Table 3.1.
    pub trolley: TrolleyPreset,
}

/// One tyre point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct PresetPoint {
    /// Its name (A, …, Q).
    pub name: String,
    /// Where the seed gives it.
    pub source: &'static str,
    /// string, or steer where it has a torsional damper.
    pub model: &'static str,
    /// Its SI values.
    pub dimensional: TyreDimensional,
    /// Its dimensionless values.
    pub params: PointParams,
    /// Its natural angular frequency ω_n [rad/s].
    pub omega_n: f64,
}

/// The trolley.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TrolleyPreset {
    /// Its SI values.
    pub dimensional: TrolleyDimensional,
    /// Its dimensionless values.
    pub params: PointParams,
    /// κ and χ as printed in the seed.
    pub printed_kappa_chi: [f64; 2],
}
