//! The rigid wheel's nonlinear mode (seed sec. 3.3–3.4, Table 3.1's trolley): the fold chart of
//! Fig 3.8, the bifurcation diagram and the phase space, each a job, and their view.

pub mod diagram_job;
pub mod fold_job;
pub mod nonlinear_mode;
pub mod nonlinear_view;
pub mod phase_job;
