//! The `shimmy` command's tests, and the golden values the browser run of the core compares
//! against (tests/cli/wasm_core.rs): one binary, modules by topic.

mod cli_orbits;
mod command_line;
mod commands;
mod golden;
mod orbit_tyre;
mod properties;
mod schemas;
