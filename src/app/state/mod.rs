//! What the explorer remembers (persisted, serialisable, linkable): the parameters, the chart
//! window, the rig, the nonlinear modes' inputs and the URL-fragment form of all of it. State only:
//! nothing here imports a job or a view (state ← jobs ← views).

pub mod explorer_state;
pub mod link_keys;
pub mod nonlinear_state;
pub mod presets;
pub mod rig_chart;
pub mod surface_state;
pub mod tyre_sweep_state;
pub mod url_state;
