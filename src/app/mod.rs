//! The explorer app: a thin egui view over the numerical core (`shimmy-core`).
//!
//! Folders by feature; within each, the rule is state ← jobs ← views: `state/` is what a user would
//! call "the state" (persisted, serialisable, in links) and imports no job or view; a `*_job.rs`
//! computes from the state (never inside a render function); a `*_view.rs` / `*_ui` function only
//! draws. GPU resources live in egui-wgpu's callback resources (`crate::render`), never in the state.
//!
//! - `explorer/`: the shell (`ExplorerApp`: layouts, panels, link and lesson actions)
//! - `state/`: the persisted state and its URL-fragment form
//! - `chart/`: the linear stability chart, the root locus and the operating point's roots
//! - `sim/`: the live simulation and its panels
//! - `rigid_nonlinear/`: the rigid wheel's fold chart, bifurcation diagram and phase space
//! - `tyre_nonlinear/`: the tyre's speed sweep, orbit branches and Hopf senses
//! - `surface/`: the stability boundary surfaces in (V, L, p) and their 3-D view
//! - `tasks/`: how a job's core tasks run (in the pool, or stepped here where it has no workers)
//! - `lessons/`: the guided lessons
//! - `export/`: every plot's data as CSV and its picture as PNG
//! - `widgets/`: shared widgets (parameters, presets, plots, export, fonts, widget names)
//! - `platform/`: what the app tells its host (the page or nothing), and the worker pool that
//!   runs the heavy jobs off the UI thread (Web Workers in the page, threads natively)

pub mod chart;
pub mod explorer;
pub mod export;
pub mod lessons;
/// What the app tells its host: the page (`platform/web_hooks.rs`: URL fragment, `data-*` attributes).
#[cfg(target_arch = "wasm32")]
#[path = "platform/web_hooks.rs"]
pub mod platform;
/// What the app tells its host: nothing natively (`platform/native_hooks.rs`).
#[cfg(not(target_arch = "wasm32"))]
#[path = "platform/native_hooks.rs"]
pub mod platform;
/// The worker pool in the page: Web Workers (`platform/web_pool.rs`).
#[cfg(target_arch = "wasm32")]
#[path = "platform/web_pool.rs"]
pub mod pool;
/// The worker pool natively: threads (`platform/native_pool.rs`).
#[cfg(not(target_arch = "wasm32"))]
#[path = "platform/native_pool.rs"]
pub mod pool;
pub mod rigid_nonlinear;
pub mod sim;
pub mod state;
pub mod surface;
pub mod tasks;
pub mod tyre_nonlinear;
pub mod widgets;

pub use chart::chart_job::ChartJob;
pub use explorer::ExplorerApp;
pub use state::explorer_state::ExplorerState;
