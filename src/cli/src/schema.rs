//! `shimmy schema`: the JSON schema (draft 2020-12, from `schemars`) of a command's output.

use super::args::CliError;
use crate::output::{COMMANDS, schema_of, to_json_pretty};
use clap::Args;

/// Flags of `shimmy schema`.
#[derive(Args, Debug)]
pub struct SchemaArgs {
    /// The command whose output is described.
    #[arg(value_parser = clap::builder::PossibleValuesParser::new(COMMANDS.iter().map(|c| c.0)))]
    pub command: Option<String>,
    /// Every command's schema, as one object keyed by command.
    #[arg(long, conflicts_with = "command")]
    pub all: bool,
}

/// Prints the schema (indented).
pub fn schema(a: &SchemaArgs) -> Result<String, CliError> {
    let value = match (&a.command, a.all) {
        (Some(c), _) => schema_of(c)
            .ok_or_else(|| CliError(format!("no schema for `{c}`")))?
            .to_value(),
        (None, true) => serde_json::Value::Object(
            COMMANDS
                .iter()
                .map(|(name, f)| (name.to_string(), f().to_value()))
                .collect(),
        ),
        (None, false) => {
            return Err(CliError(
                "name a command (e.g. `shimmy schema roots`) or give --all".into(),
            ));
        }
    };
    to_json_pretty(&value).map_err(|e| CliError(e.to_string()))
}
