//! **Regression pins**: values this program produced, kept so that a change shows. They prove
//! nothing about correctness: the seed's numbers and the independent derivations are asserted in
//! `seed` and `derived` (every nonlinear number is checked by a second method in
//! `derived::validation`), and a pin's comment names the test that bounds the same quantity. The
//! golden file of tests/cli/golden/ holds the rest.
//!
//! Run: `cargo test -p shimmy-core --test core pins::`.

mod sim_tyre;
