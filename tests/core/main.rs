//! The numerical core's integration tests: one binary (modules by topic), linked against
//! shimmy-core alone.

mod attractors;
mod boundaries;
mod charts;
mod continuation;
mod driver;
mod floquet_small_orbits;
mod normal_form;
mod orbit_layer;
mod orbit_trolley;
mod orbit_tyre_row;
mod pins;
mod rig_plane;
mod seed_linear;
mod sim_rigid;
mod sim_tyre;
mod sweep_fig_5_23;
mod validation;
