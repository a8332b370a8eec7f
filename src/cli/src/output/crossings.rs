//! `shimmy crossings`.

use super::common::PointParams;
use schemars::JsonSchema;
use serde::Serialize;

/// Where the unstable count changes along a row of fixed L.
#[derive(Debug, Serialize, JsonSchema)]
pub struct CrossingsOutput {
    /// The model.
    pub model: &'static str,
    /// The row's point (its V is the search start).
    pub params: PointParams,
    /// The V the search started at (dimensionless).
    pub searched_from: f64,
    /// The V where the unstable count changes, increasing.
    pub crossings: Vec<f64>,
    /// The unstable count at the start and after each crossing.
    pub counts: Vec<i64>,
    /// Every crossing of the imaginary axis, also those that leave the count unchanged.
    pub detail: Vec<CrossingDetail>,
}

/// One crossing of the imaginary axis.
#[derive(Debug, Serialize, JsonSchema)]
pub struct CrossingDetail {
    /// V of the crossing.
    #[serde(rename = "V")]
    pub v: f64,
    /// Its dimensionless frequency ω (0: saddle-node).
    pub omega: f64,
    /// Change of the unstable count as V increases (±2 Hopf, ±1 saddle-node).
    pub delta: i32,
}
