//! **Contracts**: behaviour that is neither a seed fact nor a derivation nor a pin — the app's
//! state and its jobs (refining, restarting, cancelling, frame budgets), notices for bad input,
//! layouts, lessons, links, widget handles, the PNG export, the tyre scene's geometry, the fonts,
//! and the module structure read from the source.
//!
//! Run: `cargo test -p shimmy --test app contracts::`.

mod handles;
mod layout;
mod lessons;
mod locus;
mod logic;
mod module_graph;
mod nonlinear;
mod png_export;
mod pool;
mod render_scene;
mod surface_scene;
mod surfaces;
mod ticks;
mod tyre_branches;
mod tyre_nonlinear;
mod url_state;
