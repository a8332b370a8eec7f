//! Native counterpart of `web_hooks.rs`: no page to talk to.

use super::explorer::ExplorerApp;

/// Nothing to publish natively.
pub fn publish(_app: &ExplorerApp) {}

/// Writes `text` to `name` in the working directory; returns where it went.
pub fn save_text(name: &str, text: &str) -> Result<String, String> {
    std::fs::write(name, text).map_err(|e| format!("could not write {name}: {e}"))?;
    Ok(format!("saved {name} in the working directory"))
}

/// No URL natively.
pub fn initial_fragment() -> Option<String> {
    None
}
