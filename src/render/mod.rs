//! GPU drawing of the towed tyre (wgpu, through an `egui_wgpu` paint callback).

pub mod scene;
pub mod tyre_view;

pub use scene::{TyreScene, Vertex};
pub use tyre_view::{TyreRenderer, tyre_view_ui};
