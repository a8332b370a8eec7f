//! `shimmy validate --json`.

use crate::orbit::validation::Row;
use schemars::JsonSchema;
use serde::Serialize;

/// The validation table (printed indented).
#[derive(Debug, Serialize, JsonSchema)]
pub struct ValidateOutput {
    /// Every compared number.
    pub rows: Vec<Row>,
    /// Wall time of each stage.
    pub stages: Vec<Stage>,
}

/// One stage's wall time.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Stage {
    /// Its name.
    pub stage: String,
    /// Its wall time [s].
    pub seconds: f64,
}
