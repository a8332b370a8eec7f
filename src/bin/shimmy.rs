//! The `shimmy` command-line tool (see README).
fn main() {}
