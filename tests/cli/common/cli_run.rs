//! Runs one `shimmy` command line in-process: its JSON (or its text), or the one-line error.

use serde_json::Value;

/// `args` split on whitespace, through `shimmy_cli::run` with a zero clock.
pub fn run(args: &str) -> Result<Value, String> {
    let argv: Vec<String> = args.split_whitespace().map(String::from).collect();
    let clock = || 0.0;
    shimmy_cli::run(&argv, &clock)
        .map_err(|e| e.0)
        .map(|s| serde_json::from_str(&s).unwrap_or(Value::String(s)))
}
