//! GPU drawing of the towed tyre, of the rigid wheel's phase space and of the stability boundary
//! surfaces in (V, L, p) (wgpu, through `egui_wgpu`
//! paint callbacks).

pub mod phase_scene;
pub mod phase_view;
pub mod scene;
pub mod surface_scene;
pub mod surface_view;
pub mod tyre_view;

pub use phase_scene::{OrbitCamera, PhaseCurve};
pub use phase_view::{PhaseRenderer, phase_view_ui};
pub use scene::{TyreScene, Vertex};
pub use tyre_view::{TyreRenderer, tyre_view_ui};
