//! The typed outputs of the commands: one module per command, each with its main output type
//! (`#[derive(Serialize, JsonSchema)]`), and the table of their JSON schemas (`shimmy schema`).
//!
//! Output is printed through [`serde_json::to_value`] first: serde_json's maps are sorted (its
//! `preserve_order` feature is off), so every object's keys come out in alphabetical order,
//! whatever the order of the fields in the structs. That is the order the CLI has always printed.

pub mod asymptote;
pub mod boundary;
pub mod chart;
pub mod common;
pub mod criticality;
pub mod crossings;
pub mod cycles;
pub mod folds;
pub mod hopf;
pub mod locus;
pub mod presets;
pub mod roots;
pub mod simulate;
pub mod stationary;
pub mod surface;
pub mod sweep;
pub mod validate;

use schemars::generate::SchemaSettings;
use schemars::{JsonSchema, Schema};
use serde::Serialize;

/// `v` as compact JSON with sorted keys (through [`serde_json::Value`]).
pub fn to_json<T: Serialize>(v: &T) -> String {
    match serde_json::to_value(v) {
        Ok(v) => serde_json::to_string(&v).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}")),
        Err(e) => format!("{{\"error\":\"{e}\"}}"),
    }
}

/// `v` as indented JSON with sorted keys (through [`serde_json::Value`]).
pub fn to_json_pretty<T: Serialize>(v: &T) -> Result<String, serde_json::Error> {
    serde_json::to_string_pretty(&serde_json::to_value(v)?)
}

/// Builds one output type's schema.
pub type SchemaFn = fn() -> Schema;

/// Every command whose output is JSON, with the schema of its output type. `bench` prints text;
/// `chart --csv`, `simulate --csv` and `validate` without `--json` print CSV or markdown, which
/// these schemas do not describe.
pub const COMMANDS: &[(&str, SchemaFn)] = &[
    ("roots", schema::<roots::RootsOutput>),
    ("crossings", schema::<crossings::CrossingsOutput>),
    ("chart", schema::<chart::ChartOutput>),
    ("boundary", schema::<boundary::BoundaryOutput>),
    ("locus", schema::<locus::LocusOutput>),
    ("asymptote", schema::<asymptote::AsymptoteOutput>),
    ("stationary", schema::<stationary::StationaryOutput>),
    ("presets", schema::<presets::PresetsOutput>),
    ("simulate", schema::<simulate::SimulateOutput>),
    ("cycles", schema::<cycles::CyclesOutput>),
    ("folds", schema::<folds::FoldsOutput>),
    ("hopf", schema::<hopf::HopfOutput>),
    ("criticality", schema::<criticality::CriticalityOutput>),
    ("sweep", schema::<sweep::SweepOutput>),
    ("surface", schema::<surface::SurfaceOutput>),
    ("validate", schema::<validate::ValidateOutput>),
];

/// `T`'s schema as serialised (schemars' serialize contract: a field skipped when empty or `None`
/// is optional, an `Option` field without skipping is required and may be null).
fn schema<T: JsonSchema>() -> Schema {
    SchemaSettings::draft2020_12()
        .for_serialize()
        .into_generator()
        .into_root_schema_for::<T>()
}

/// The schema of `command`'s output (`None`: no such command, or it prints no JSON).
pub fn schema_of(command: &str) -> Option<Schema> {
    COMMANDS
        .iter()
        .find(|(name, _)| *name == command)
        .map(|(_, f)| f())
}
