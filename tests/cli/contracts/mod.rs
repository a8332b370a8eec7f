//! **Contracts**: behaviour that is neither a seed fact nor a derivation nor a pin — output shapes
//! and aliases, each command's JSON against its schema, one-line errors for bad input naming what
//! is wrong, the command line's definition, and property tests over the whole parameter space (no
//! panic, finite numbers, a typed one-line error).
//!
//! Run: `cargo test -p shimmy-cli --test cli contracts::`.

mod command_line;
mod commands;
mod orbits;
mod properties;
mod schemas;
