//! Native counterpart of `web_hooks.rs`: no page to talk to.

use super::explorer::ExplorerApp;

/// Nothing to publish natively.
pub fn publish(_app: &ExplorerApp) {}

/// No URL natively.
pub fn initial_fragment() -> Option<String> {
    None
}
