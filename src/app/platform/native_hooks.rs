//! Native counterpart of `web_hooks.rs`: no page to talk to.

use super::explorer::ExplorerApp;
use crate::app::widgets::handles::Handles;

/// Nothing to publish natively.
pub fn publish(_app: &ExplorerApp, _ctx: &egui::Context, _handles: &Handles) {}

/// Nothing to publish natively.
pub fn publish_gpu_backend(_backend: &str) {}

/// Writes `text` to `name` in the working directory; returns where it went.
pub fn save_text(name: &str, text: &str) -> Result<String, String> {
    save_bytes(name, "text/csv", text.as_bytes())
}

/// Writes `bytes` to `name` in the working directory; returns where it went.
pub fn save_bytes(name: &str, _mime: &str, bytes: &[u8]) -> Result<String, String> {
    std::fs::write(name, bytes).map_err(|e| format!("could not write {name}: {e}"))?;
    Ok(format!("saved {name} in the working directory"))
}

/// No URL natively.
pub fn initial_fragment() -> Option<String> {
    None
}

/// No URL natively.
pub fn edited_fragment() -> Option<String> {
    None
}

/// No page to ask natively.
pub fn kill_worker_request() -> Option<usize> {
    None
}

/// No URL natively.
pub fn watch_fragment(_ctx: &egui::Context) {}

/// Full screen: natively the window's own (a viewport command).
pub fn set_fullscreen(ctx: &egui::Context, on: bool) {
    ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(on));
}
