//! `shimmy stationary`.

use schemars::JsonSchema;
use serde::Serialize;

/// The non-trivial stationary caster angle ψs of a tyre point (4.88)–(4.89).
#[derive(Debug, Serialize, JsonSchema)]
pub struct StationaryOutput {
    /// The preset as given.
    pub preset: String,
    /// ψs [rad] (null: none).
    pub psi_s: Option<f64>,
    /// ψs from the closed form [rad] (null: none).
    pub psi_s_closed_form: Option<f64>,
}
