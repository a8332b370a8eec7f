//! What the page tells its end-to-end tests (and curious users): a few `data-*` attributes on
//! `<body>` describing the app's state. wasm only.

use super::explorer::ExplorerApp;

/// Writes the attributes (only when they change).
pub fn publish(app: &ExplorerApp) {
    let Some(body) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.body())
    else {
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
    for (key, value) in [
        ("params", params),
        ("chart", chart),
        ("chartDone", app.chart.progress().is_none().to_string()),
    ] {
        if ds.get(key).as_deref() != Some(value.as_str()) {
            let _ = ds.set(key, &value);
        }
    }
}
