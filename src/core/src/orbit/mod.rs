//! The nonlinear theory: periodic orbits of an autonomous vector field, their Floquet stability,
//! their branches in one parameter and the folds of those branches in two (seed sec. 3.3–3.4,
//! Figs 3.6–3.10; the open question of sec. 5.3.5 for the tyre). Generic over [`Family`], so the
//! rigid wheel (3.19) and the tyre's semi-discretised contact line use the same code; continued
//! by the one pseudo-arclength routine of [`crate::continuation`].

pub mod bautin;
pub mod bistable;
pub mod branch;
pub mod branch_curve;
pub mod branch_point;
pub mod branches_job;
pub mod census;
pub mod chart_sense;
pub mod criticality;
pub mod dominant;
pub mod field;
pub mod floquet;
pub mod flow;
pub mod fold;
pub mod fold_chart;
pub mod hopf;
pub mod hopf_branches;
pub mod intervals;
pub mod normal_form;
pub mod plane_sense;
pub mod rigid;
pub mod sense_error;
pub mod shooting;
pub mod sliding_branch;
pub mod sliding_map;
pub mod sliding_picard;
pub mod study;
pub mod trolley;
pub mod tyre;
pub mod tyre_census;
pub mod tyre_cycles;
pub mod tyre_sense;
pub mod validation;

pub use branch::{Branch, BranchEnd, BranchEvent, BranchPoint, BranchSettings};
pub use field::{Family, SparseJacobian, VectorField};
pub use flow::{FlowSettings, integrate};
pub use hopf::{HopfPoint, branch_from_hopf, find_hopf_points};
pub use shooting::{Orbit, solve_orbit};
