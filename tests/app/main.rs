//! The app's tests (state, jobs, layouts, lessons, links): one binary, modules by topic.

mod handles;
mod layout;
mod lessons;
mod locus;
mod logic;
mod module_graph;
mod nonlinear;
mod png_export;
mod render_scene;
mod tyre_branches;
mod tyre_nonlinear;
mod url_state;
