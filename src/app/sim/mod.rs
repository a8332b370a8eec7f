//! The live simulation: the tyre's contact line (seed sec. 4.2, 5.3) or the rigid wheel (3.23),
//! stepped a frame at a time, and its panels (tyre, ψ(t), q*(x), phase, spectrum, waterfall).

pub mod plots_view;
pub mod rigid_live;
pub mod rigid_top_view;
pub mod sim_job;
pub mod sim_view;
pub mod tyre_panel_view;
pub mod waterfall_view;
