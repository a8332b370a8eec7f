//! The page side of the app (wasm only): the state in the URL fragment (a link reproduces the view),
//! and a few `data-*` attributes on `<body>` that the end-to-end tests (and curious users) read.

use super::explorer::ExplorerApp;
use super::url_state::to_fragment;

/// The URL fragment at start-up, if any.
pub fn initial_fragment() -> Option<String> {
    let hash = web_sys::window()?.location().hash().ok()?;
    (hash.len() > 1).then_some(hash)
}

/// Writes the fragment and the attributes (only when they change).
pub fn publish(app: &ExplorerApp) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let fragment = format!("#{}", to_fragment(&app.state));
    if window.location().hash().ok().as_deref() != Some(fragment.as_str())
        && let Ok(history) = window.history()
    {
        let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&fragment));
    }
    let Some(body) = window.document().and_then(|d| d.body()) else {
        return;
    };
    let ds = body.dataset();
    let p = &app.state.params;
    let params = format!(
        "{}:V={:.6}:L={:.6}:zeta={:.6}:Sigma={:.6}",
        p.kind, p.v, p.l, p.zeta, p.sigma
    );
    let chart = match &app.chart.shown {
        Some(c) => {
            let cells: u64 = c
                .unstable
                .iter()
                .flatten()
                .map(|x| x.map_or(0, u64::from))
                .sum();
            format!(
                "{}x{}:sum={}:gen={}",
                c.v_axis.len(),
                c.l_axis.len(),
                cells,
                app.chart.generation
            )
        }
        None => "none".to_string(),
    };
    let notice = app
        .link_notice
        .clone()
        .or_else(|| app.notice.clone())
        .unwrap_or_default();
    let done = app.chart.progress().is_none().to_string();
    for (key, value) in [
        ("params", params),
        ("chart", chart),
        ("chartDone", done),
        ("notice", notice),
    ] {
        if ds.get(key).as_deref() != Some(value.as_str()) {
            let _ = ds.set(key, &value);
        }
    }
}
