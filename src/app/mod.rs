//! The explorer app: a thin egui view over the numerical core.
//!
//! [`ExplorerState`] is what a user would call "the state" (persisted, serialisable); GPU
//! resources live in egui-wgpu's callback resources and chart work in [`ChartJob`], never in the state.

pub mod chart_job;
pub mod chart_view;
pub mod diagram_job;
pub mod explorer;
pub mod fixed_plot;
pub mod fold_job;
pub mod fonts;
pub mod handles;
pub mod layout;
pub mod lesson_progress;
pub mod lessons;
pub mod lessons_view;
pub mod locus_job;
pub mod locus_view;
pub mod nonlinear_mode;
pub mod nonlinear_state;
pub mod nonlinear_view;
pub mod params_ui;
pub mod phase_job;
/// What the app tells its host: the page (`web_hooks.rs`: URL fragment, `data-*` attributes) or nothing.
#[cfg(target_arch = "wasm32")]
#[path = "web_hooks.rs"]
pub mod platform;
/// What the app tells its host: the page (`web_hooks.rs`: URL fragment, `data-*` attributes) or nothing.
#[cfg(not(target_arch = "wasm32"))]
#[path = "native_hooks.rs"]
pub mod platform;
pub mod png_export;
pub mod point_view;
pub mod presets_ui;
pub mod rig_chart;
pub mod rigid_live;
pub mod sense_job;
pub mod sense_view;
pub mod sim_job;
pub mod sim_view;
pub mod state;
pub mod sweep_pick;
pub mod tyre_branch_job;
pub mod tyre_nonlinear_mode;
pub mod tyre_sweep_job;
pub mod tyre_sweep_state;
pub mod tyre_sweep_view;
pub mod url_state;
pub mod waterfall_view;

pub use chart_job::ChartJob;
pub use explorer::ExplorerApp;
pub use state::ExplorerState;
