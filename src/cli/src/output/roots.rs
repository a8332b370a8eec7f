//! `shimmy roots`.

use super::common::PointParams;
use crate::stability::spectrum::Root;
use schemars::JsonSchema;
use serde::Serialize;

/// The characteristic roots in the searched region and the exact unstable count.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RootsOutput {
    /// The model: rigid, brush, string or steer.
    pub model: &'static str,
    /// The dimensionless point.
    pub params: PointParams,
    /// Roots with Re λ > 0, counted with multiplicity and conjugates (argument principle).
    pub unstable: usize,
    /// The roots with Im λ ≥ 0 in Re λ > --re-min, |Im λ| < --im-max (dimensionless λ).
    pub roots: Vec<Root>,
}
