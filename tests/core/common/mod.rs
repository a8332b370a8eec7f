//! Helpers shared by the groups (set-ups of the seed's points, small utilities), one file per
//! topic; no tests.

pub mod charts;
pub mod linear;
pub mod normal_form;
pub mod rig_plane;
pub mod sim_rigid;
pub mod sim_tyre;
