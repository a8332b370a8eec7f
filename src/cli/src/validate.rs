//! `shimmy validate`: the validation table ([`crate::orbit::validation`]), every nonlinear number
//! by two independent methods; markdown (or JSON with the global `--json`). Any disagreeing row
//! makes the command fail (exit status 2, the table on stderr).

use super::args::CliError;
use crate::orbit::validation::{Size, markdown, run};
use crate::output::to_json_pretty;
use crate::output::validate::{Stage, ValidateOutput};
use clap::{Args, ValueEnum};

/// The table's size.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SizeArg {
    /// CI: three points per model and kind, the tyre at mesh 20 (about a minute).
    Small,
    /// The docs' table: ≥ 10 points per model, the tyre at mesh 100.
    Full,
}

/// Flags of `shimmy validate`.
#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// How much to compute.
    #[arg(long, value_enum, default_value = "small")]
    pub size: SizeArg,
}

/// Runs the table; `Err` (with the table) if any row disagrees or a model could not be built.
/// Each stage's wall time (from `now_ms`) is printed to stderr as it ends and listed under the
/// table (JSON: `{"rows": [...], "stages": [{"stage", "seconds"}]}`).
pub fn validate(
    a: &ValidateArgs,
    json: bool,
    now_ms: &dyn Fn() -> f64,
) -> Result<String, CliError> {
    let size = match a.size {
        SizeArg::Small => Size::Small,
        SizeArg::Full => Size::Full,
    };
    let mut stages: Vec<(String, f64)> = Vec::new();
    let mut last = now_ms();
    let rows = run(size, &mut |name| {
        let t = now_ms();
        let seconds = (t - last) / 1e3;
        last = t;
        eprintln!("[validate] {name}: {seconds:.1} s");
        stages.push((name.to_string(), seconds));
    })
    .map_err(|e| CliError(format!("validation: {e}")))?;
    let text = if json {
        let stages = stages
            .iter()
            .map(|(stage, seconds)| Stage {
                stage: stage.clone(),
                seconds: *seconds,
            })
            .collect();
        let out = ValidateOutput {
            rows: rows.clone(),
            stages,
        };
        to_json_pretty(&out).map_err(|e| CliError(e.to_string()))?
    } else {
        let mut t = markdown(&rows);
        t.push_str("\nWall time by stage (one core): ");
        let parts: Vec<String> = stages
            .iter()
            .map(|(n, s)| format!("{n} {s:.1} s"))
            .collect();
        t.push_str(&parts.join(", "));
        t.push_str(".\n");
        t
    };
    let bad = rows.iter().filter(|r| !r.agree).count();
    if bad > 0 {
        Err(CliError(format!("{text}\n{bad} rows disagree")))
    } else {
        Ok(text)
    }
}
