//! The explorer state in the URL fragment, so that a link reproduces what the sender saw:
//! `#model=string&V=0.3&L=2&zeta=0.01&Sigma=2&K=0&B=0&kappa=0.203&chi=5.67&Vmin=0&Vmax=0.5&Lmin=0&Lmax=6`
//! followed by the live simulation's settings (`speed`, `sliding`, `coupled`, `Fz`, `mus`, `mud`, `kick`,
//! `wn`, `tilt`, `exag`, `waterfall`), `dim` (dimensional chart axes) and, for the rig's (v, l) chart,
//! `rig` (its added inertia J_A+ in kg m²), and the rigid wheel's nonlinear mode: `mode`
//! (`linear` | `nonlinear`), `bl` [N s/m], `nlv` [m/s], `nll` [m] (its operating point), `diagram`
//! (`v` | `l` | `bl`, the bifurcation diagram's parameter) and `psi0` [rad]; the tyre's speed sweep
//! of Fig 5.23: `sweep` (0 | 1, the panel), `swl` [m], `swja` (J_A+ [kg m²]), `swfrom`, `swto`
//! [m/s], `swn` (speeds), `swslide` (0 | 1), `swedge` (0 | 1: the unstable branch), and `senses`
//! (0 | 1: the Hopf boundaries' senses on the chart), `zones` (0 | 1: and the bistable zones).
//! The keys, their order and how each is read and written: [`LINK_KEYS`] (`link_keys.rs`).
//! Parsing never fails: unknown keys, unreadable numbers and parameters the model rejects are
//! dropped (keeping the defaults) and reported in the returned notices.

use crate::app::state::explorer_state::{ExplorerState, RigChart, SimSettings};
use crate::app::state::link_keys::{LINK_KEYS, LinkValue, link_key, truncate};
use crate::model::ModelKind;

/// Largest |value| accepted for a chart window bound.
const WINDOW_LIMIT: f64 = 1e4;

/// The fragment (without `#`) for a state: every key of [`LINK_KEYS`] in order, `key=value`.
pub fn to_fragment(s: &ExplorerState) -> String {
    let mut parts = Vec::with_capacity(LINK_KEYS.len());
    for key in LINK_KEYS {
        let value = match key.value {
            LinkValue::Number { get, .. } => get(s).map(|x| x.to_string()),
            LinkValue::Word { get, .. } => Some(get(s)),
        };
        if let Some(value) = value {
            parts.push(format!("{}={value}", key.name));
        }
    }
    parts.join("&")
}

/// Whether the simulation settings of a link can be used; the reason if not.
fn check_sim(m: &SimSettings) -> Result<(), String> {
    let within = |x: f64, lo: f64, hi: f64| x.is_finite() && x >= lo && x <= hi;
    let ok = within(m.speed, 0.01, 100.0)
        && within(m.normal_load_n, 1e-3, 1e6)
        && within(m.mu_static, 1e-3, 10.0)
        && within(m.mu_dynamic, 1e-3, m.mu_static)
        && within(m.kick_rad_per_s, -100.0, 100.0)
        && within(m.omega_n_rad_per_s, 1e-3, 1e4)
        && within(m.half_contact_m, 1e-4, 1.0)
        && within(m.stiffness_n_per_m2, 1.0, 1e9)
        && (4..=1000).contains(&m.mesh)
        && m.mesh.is_multiple_of(2)
        && within(m.tilt_deg, 0.0, 80.0)
        && within(m.exaggeration, 0.1, 100.0);
    if ok {
        Ok(())
    } else {
        Err(
            "the simulation settings in the link are out of range (speed 0.01–100, F_z > 0, \
             0 < µd ≤ µs ≤ 10, |kick| ≤ 100, 0 < a ≤ 1 m, even mesh 4–1000, tilt 0–80°): kept the defaults"
                .into(),
        )
    }
}

/// The state a fragment describes, starting from `base`, and what was wrong with it.
pub fn from_fragment(fragment: &str, base: &ExplorerState) -> (ExplorerState, Vec<String>) {
    let fragment = fragment.trim_start_matches('#');
    let mut notices = Vec::new();
    let pairs: Vec<(&str, &str)> = fragment
        .split('&')
        .filter(|s| !s.is_empty())
        .map(|kv| kv.split_once('=').unwrap_or((kv, "")))
        .collect();
    let mut state = base.clone();
    // the model first: it resets the state to the model's defaults
    if let Some((_, m)) = pairs.iter().find(|(k, _)| *k == "model") {
        match ModelKind::parse(m) {
            Some(kind) => {
                state = ExplorerState {
                    show_counts: base.show_counts,
                    ..ExplorerState::for_model(kind)
                }
            }
            None => notices.push(format!("unknown model `{}` in the link", truncate(m))),
        }
    }
    let defaults = state.clone();
    for (k, v) in pairs {
        if k == "model" {
            continue;
        }
        match link_key(k).map(|key| key.value) {
            None => notices.push(format!("ignored unknown key `{}`", truncate(k))),
            Some(LinkValue::Word { set, .. }) => {
                if let Err(e) = set(&mut state, v) {
                    notices.push(e);
                }
            }
            Some(LinkValue::Number { set, .. }) => match v.parse::<f64>() {
                Err(_) => notices.push(format!(
                    "{k} = `{}` is not a number: kept the default",
                    truncate(v)
                )),
                Ok(x) if !x.is_finite() => {
                    notices.push(format!("{k} = {x} is not finite: kept the default"))
                }
                Ok(x) => set(&mut state, x),
            },
        }
    }
    // each group checked as a whole: one that is not usable falls back to the defaults
    let w = state.window;
    let window_ok = [w.v.0, w.v.1, w.l.0, w.l.1]
        .iter()
        .all(|x| x.abs() <= WINDOW_LIMIT)
        && w.v.1 > w.v.0
        && w.v.0 >= 0.0
        && w.l.1 > w.l.0;
    if !window_ok {
        notices.push("the chart window in the link is not usable: kept the model's window".into());
        state.window = defaults.window;
    }
    if let Err(e) = state.params.check_ranges() {
        notices.push(format!(
            "parameters in the link rejected ({e}): kept the defaults"
        ));
        state.params = defaults.params;
    }
    if let Err(e) = check_sim(&state.sim) {
        notices.push(e);
        state.sim = defaults.sim;
    }
    if let Err(e) = state.nonlinear.check() {
        notices.push(format!(
            "nonlinear settings in the link rejected ({e}): kept the defaults"
        ));
        state.nonlinear = defaults.nonlinear;
    }
    if let Err(e) = state.tyre_sweep.check() {
        notices.push(format!(
            "sweep settings in the link rejected ({e}): kept the defaults"
        ));
        state.tyre_sweep = defaults.tyre_sweep;
    }
    if let Err(e) = state.tyre_branches.check() {
        notices.push(format!(
            "orbit branch settings in the link rejected ({e}): kept the defaults"
        ));
        state.tyre_branches = defaults.tyre_branches;
    }
    if let Err(e) = state.surface.check(state.params.kind) {
        if state.surface.on {
            notices.push(format!(
                "boundary surfaces in the link rejected ({e}): kept the defaults"
            ));
        }
        state.surface = crate::app::state::surface_state::SurfaceSettings {
            on: state.surface.on,
            ..defaults.surface.clone()
        };
    }
    if !crate::app::state::explorer_state::CHART_CELLS.contains(&state.chart_cells) {
        notices.push(format!(
            "cells = {} is not a chart resolution offered ({:?}): kept {}",
            state.chart_cells,
            crate::app::state::explorer_state::CHART_CELLS,
            defaults.chart_cells
        ));
        state.chart_cells = defaults.chart_cells;
    }
    if let Some(rig) = state.rig_chart
        && !rig.is_usable()
    {
        notices.push(format!(
            "rig = {} is not a usable added inertia (0–{} kg m²): no rig chart",
            rig.extra_inertia_kgm2,
            RigChart::MAX_EXTRA_INERTIA_KGM2
        ));
        state.rig_chart = None;
    }
    (state, notices)
}
