//! **Independent derivations**: a closed form, a second method agreeing with the first (shooting
//! against simulation, the normal form against the branch, the meshed field's Hopf points against
//! the characteristic function, the locus against the chart's row crossings), a symmetry, a
//! mesh-convergence check. They hold whatever the seed prints; none compares with a stored value.
//!
//! Run: `cargo test -p shimmy-cli --test cli derived::`.

mod commands;
mod orbit_tyre;
