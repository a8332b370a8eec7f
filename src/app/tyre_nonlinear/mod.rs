//! The elastic tyre's nonlinear mode (seed sec. 5.3.5, Fig 5.23): the speed sweep, the pure-rolling
//! orbit branches, the senses of the chart's Hopf boundaries, and a point picked on the diagram.

pub mod sense_job;
pub mod sense_view;
pub mod sliding_branch_job;
pub mod sweep_pick;
pub mod sweep_plots_view;
pub mod tyre_branch_job;
pub mod tyre_nonlinear_mode;
pub mod tyre_sweep_job;
pub mod tyre_sweep_view;
