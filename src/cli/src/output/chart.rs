//! `shimmy chart`.

use super::common::PointParams;
use crate::stability::plane::PlaneCrossing;
use schemars::JsonSchema;
use serde::Serialize;

/// A dimensionless (V, L) chart, or with `--dimensional` a (v, l) chart of a preset.
#[derive(Debug, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum ChartOutput {
    /// The dimensionless chart.
    Dimensionless(DimensionlessChart),
    /// `--dimensional`.
    Dimensional(DimensionalChart),
}

/// Unstable count per cell of a (V, L) window.
#[derive(Debug, Serialize, JsonSchema)]
pub struct DimensionlessChart {
    /// The model.
    pub model: &'static str,
    /// The point whose V and L the window varies.
    pub params: PointParams,
    /// Cell centres along V.
    #[serde(rename = "V")]
    pub v: Vec<f64>,
    /// Cell centres along L.
    #[serde(rename = "L")]
    pub l: Vec<f64>,
    /// Unstable count per cell, `unstable[iL][iV]` (null: not computed).
    pub unstable: Vec<Vec<Option<u16>>>,
}

/// Unstable count per cell of a (v [m/s], l [m]) window of a dimensional preset.
#[derive(Debug, Serialize, JsonSchema)]
pub struct DimensionalChart {
    /// The preset as given (trolley, rig, A–K, M1–M4, S1–S4, Q).
    pub preset: String,
    /// Cell centres along the speed v [m/s].
    pub v_m_per_s: Vec<f64>,
    /// Cell centres along the caster length l [m].
    pub l_m: Vec<f64>,
    /// Unstable count per cell, `unstable[il][iv]` (null: not computed).
    pub unstable: Vec<Vec<Option<u16>>>,
    /// With `--boundaries`: the exact crossings of `--rows` rows of fixed l.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crossings: Option<Vec<PlaneCrossing>>,
}
