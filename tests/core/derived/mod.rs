//! **Independent derivations**: a closed form (Routh–Hurwitz's L_cr, the saddle-node lines, the
//! limit equation's V_cr = 1/(2jπ), l₁ against the seed's Δ (3.34)), a second method agreeing
//! (the argument principle against the root lists, the census and the branches against
//! simulation, the normal form against the branch, simulation against the characteristic roots,
//! the validation table's two methods per number), a test problem with a known solution (the
//! circle, Newton on x² = 2, the Hopf and Bautin normal forms), a job in slices against the same
//! computation in one go, mesh and step convergence, the energy balance. None compares with a
//! stored value.
//!
//! Run: `cargo test -p shimmy-core --test core derived::`.

mod attractors;
mod boundaries;
mod charts;
mod continuation;
mod driver;
mod floquet_small_orbits;
mod linear;
mod newton_picard;
mod normal_form;
mod orbit_layer;
mod orbit_tyre_row;
mod rig_plane;
mod sim_rigid;
mod sim_tyre;
mod sliding_branch;
mod surfaces;
mod validation;
