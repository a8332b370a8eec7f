//! The `shimmy` command-line interface: scripted sweeps over the numerical core, JSON (or CSV)
//! on stdout. [`run`] is the whole tool minus process I/O, so it is tested in-process.

pub mod args;
pub mod bench;
pub mod commands;
pub mod simulate;

pub use args::{Args, CliError};

/// Runs one command line (without the program name); returns what to print. `now_ms` is the
/// clock of `shimmy bench` (milliseconds, any origin).
pub fn run(argv: &[String], now_ms: &dyn Fn() -> f64) -> Result<String, CliError> {
    let Some((cmd, rest)) = argv.split_first() else {
        return Ok(commands::HELP.to_string());
    };
    let args = Args::parse(rest)?;
    match cmd.as_str() {
        "roots" => commands::roots(&args),
        "crossings" => commands::crossings(&args),
        "chart" => commands::chart(&args),
        "boundary" => commands::boundary(&args),
        "locus" => commands::locus(&args),
        "asymptote" => commands::asymptote(&args),
        "stationary" => commands::stationary(&args),
        "presets" => commands::presets(&args),
        "simulate" => simulate::simulate(&args),
        "bench" => Ok(bench::format(
            &bench::run(now_ms, args.has("quick")),
            "1 thread",
        )),
        "help" | "--help" | "-h" => Ok(commands::HELP.to_string()),
        other => Err(CliError(format!(
            "unknown command `{other}` (try `shimmy help`)"
        ))),
    }
}
