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
//! Parsing never fails: unknown keys, unreadable numbers and parameters the model rejects are
//! dropped (keeping the defaults) and reported in the returned notices.

use super::nonlinear_state::DiagramParam;
use super::state::{ChartWindow, ExplorerState, RigChart, SimSettings};
use crate::model::{ModelKind, ModelParams};

/// Largest |value| accepted for a chart window bound.
const WINDOW_LIMIT: f64 = 1e4;

/// The fragment (without `#`) for a state.
pub fn to_fragment(s: &ExplorerState) -> String {
    let p = &s.params;
    let w = &s.window;
    let m = &s.sim;
    let flag = |b: bool| u8::from(b);
    format!(
        "model={}&V={}&L={}&zeta={}&Sigma={}&K={}&B={}&kappa={}&chi={}&Vmin={}&Vmax={}&Lmin={}&Lmax={}\
         &speed={}&sliding={}&coupled={}&Fz={}&mus={}&mud={}&kick={}&wn={}&a={}&ktyre={}&mesh={}\
         &tilt={}&exag={}&waterfall={}&dim={}{}&mode={}&bl={}&nlv={}&nll={}&diagram={}&psi0={}\
         &sweep={}&swl={}&swja={}&swfrom={}&swto={}&swn={}&swslide={}&swedge={}&swbr={}&swbm={}&senses={}&zones={}",
        p.kind.name(),
        p.v,
        p.l,
        p.zeta,
        p.sigma,
        p.k,
        p.b,
        p.kappa,
        p.chi,
        w.v.0,
        w.v.1,
        w.l.0,
        w.l.1,
        m.speed,
        flag(m.sliding),
        flag(m.coupled),
        m.normal_load_n,
        m.mu_static,
        m.mu_dynamic,
        m.kick_rad_per_s,
        m.omega_n_rad_per_s,
        m.half_contact_m,
        m.stiffness_n_per_m2,
        m.mesh,
        m.tilt_deg,
        m.exaggeration,
        flag(m.waterfall),
        flag(s.dimensional_axes),
        s.rig_chart
            .map_or(String::new(), |r| format!("&rig={}", r.extra_inertia_kgm2)),
        if s.nonlinear_mode {
            "nonlinear"
        } else {
            "linear"
        },
        s.nonlinear.bl_ns_per_m,
        s.nonlinear.v_m_per_s,
        s.nonlinear.l_m,
        s.nonlinear.diagram.name(),
        s.nonlinear.psi0_rad,
        flag(s.tyre_sweep_on),
        s.tyre_sweep.caster_m,
        s.tyre_sweep.extra_inertia_kgm2,
        s.tyre_sweep.from_m_per_s,
        s.tyre_sweep.to_m_per_s,
        s.tyre_sweep.speeds,
        flag(s.tyre_sweep.sliding),
        flag(s.tyre_sweep.unstable_branch),
        flag(s.tyre_branches.on),
        s.tyre_branches.mesh,
        flag(s.senses_on),
        flag(s.zones_on),
    )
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
    let mut p: ModelParams = state.params;
    let mut w: ChartWindow = state.window;
    let mut m: SimSettings = state.sim;
    let flag = |b: bool| f64::from(u8::from(b));
    let mut mesh = m.mesh as f64;
    // J_A+ of the rig chart; NaN: no rig chart
    let mut rig = state.rig_chart.map_or(f64::NAN, |r| r.extra_inertia_kgm2);
    let (mut sliding, mut coupled, mut waterfall, mut dim) = (
        flag(m.sliding),
        flag(m.coupled),
        flag(m.waterfall),
        flag(state.dimensional_axes),
    );
    let mut nl = state.nonlinear;
    let mut nonlinear_mode = state.nonlinear_mode;
    let mut sw = state.tyre_sweep;
    let (mut br_on, mut br_mesh) = (
        flag(state.tyre_branches.on),
        state.tyre_branches.mesh as f64,
    );
    let (mut sweep_on, mut senses_on, mut zones_on, mut sw_n, mut sw_slide, mut sw_edge) = (
        flag(state.tyre_sweep_on),
        flag(state.senses_on),
        flag(state.zones_on),
        sw.speeds as f64,
        flag(sw.sliding),
        flag(sw.unstable_branch),
    );
    for (k, v) in pairs {
        match k {
            "model" => continue,
            "mode" => {
                match v {
                    "nonlinear" => nonlinear_mode = true,
                    "linear" => nonlinear_mode = false,
                    _ => notices.push(format!(
                        "mode = `{}` is neither `linear` nor `nonlinear`: kept {}",
                        truncate(v),
                        if nonlinear_mode {
                            "nonlinear"
                        } else {
                            "linear"
                        }
                    )),
                }
                continue;
            }
            "diagram" => {
                match DiagramParam::parse(v) {
                    Some(d) => nl.diagram = d,
                    None => notices.push(format!(
                        "diagram = `{}` is not v, l or bl: kept {}",
                        truncate(v),
                        nl.diagram.name()
                    )),
                }
                continue;
            }
            _ => {}
        }
        let slot: Option<&mut f64> = match k {
            "V" => Some(&mut p.v),
            "L" => Some(&mut p.l),
            "zeta" => Some(&mut p.zeta),
            "Sigma" => Some(&mut p.sigma),
            "K" => Some(&mut p.k),
            "B" => Some(&mut p.b),
            "kappa" => Some(&mut p.kappa),
            "chi" => Some(&mut p.chi),
            "Vmin" => Some(&mut w.v.0),
            "Vmax" => Some(&mut w.v.1),
            "Lmin" => Some(&mut w.l.0),
            "Lmax" => Some(&mut w.l.1),
            "speed" => Some(&mut m.speed),
            "sliding" => Some(&mut sliding),
            "coupled" => Some(&mut coupled),
            "Fz" => Some(&mut m.normal_load_n),
            "mus" => Some(&mut m.mu_static),
            "mud" => Some(&mut m.mu_dynamic),
            "kick" => Some(&mut m.kick_rad_per_s),
            "wn" => Some(&mut m.omega_n_rad_per_s),
            "a" => Some(&mut m.half_contact_m),
            "ktyre" => Some(&mut m.stiffness_n_per_m2),
            "mesh" => Some(&mut mesh),
            "tilt" => Some(&mut m.tilt_deg),
            "exag" => Some(&mut m.exaggeration),
            "waterfall" => Some(&mut waterfall),
            "dim" => Some(&mut dim),
            "rig" => Some(&mut rig),
            "bl" => Some(&mut nl.bl_ns_per_m),
            "nlv" => Some(&mut nl.v_m_per_s),
            "nll" => Some(&mut nl.l_m),
            "psi0" => Some(&mut nl.psi0_rad),
            "sweep" => Some(&mut sweep_on),
            "swl" => Some(&mut sw.caster_m),
            "swja" => Some(&mut sw.extra_inertia_kgm2),
            "swfrom" => Some(&mut sw.from_m_per_s),
            "swto" => Some(&mut sw.to_m_per_s),
            "swn" => Some(&mut sw_n),
            "swslide" => Some(&mut sw_slide),
            "swedge" => Some(&mut sw_edge),
            "swbr" => Some(&mut br_on),
            "swbm" => Some(&mut br_mesh),
            "senses" => Some(&mut senses_on),
            "zones" => Some(&mut zones_on),
            _ => None,
        };
        match (slot, v.parse::<f64>()) {
            (None, _) => notices.push(format!("ignored unknown key `{}`", truncate(k))),
            (Some(_), Err(_)) => notices.push(format!(
                "{k} = `{}` is not a number: kept the default",
                truncate(v)
            )),
            (Some(_), Ok(x)) if !x.is_finite() => {
                notices.push(format!("{k} = {x} is not finite: kept the default"))
            }
            (Some(slot), Ok(x)) => *slot = x,
        }
    }
    let window_ok = [w.v.0, w.v.1, w.l.0, w.l.1]
        .iter()
        .all(|x| x.abs() <= WINDOW_LIMIT)
        && w.v.1 > w.v.0
        && w.v.0 >= 0.0
        && w.l.1 > w.l.0;
    if !window_ok {
        notices.push("the chart window in the link is not usable: kept the model's window".into());
        w = defaults.window;
    }
    if let Err(e) = p.check_ranges() {
        notices.push(format!(
            "parameters in the link rejected ({e}): kept the defaults"
        ));
        p = defaults.params;
    }
    m.mesh = whole_count(mesh); // 0 is rejected by check_sim below
    m.sliding = sliding != 0.0;
    m.coupled = coupled != 0.0;
    m.waterfall = waterfall != 0.0;
    if let Err(e) = check_sim(&m) {
        notices.push(e);
        m = defaults.sim;
    }
    if let Err(e) = nl.check() {
        notices.push(format!(
            "nonlinear settings in the link rejected ({e}): kept the defaults"
        ));
        nl = defaults.nonlinear;
    }
    sw.speeds = whole_count(sw_n); // 0 is rejected by check below
    sw.sliding = sw_slide != 0.0;
    sw.unstable_branch = sw_edge != 0.0;
    if let Err(e) = sw.check() {
        notices.push(format!(
            "sweep settings in the link rejected ({e}): kept the defaults"
        ));
        sw = defaults.tyre_sweep;
    }
    state.tyre_sweep = sw;
    let br = super::tyre_branch_job::TyreBranchSettings {
        on: br_on != 0.0,
        mesh: whole_count(br_mesh),
    };
    match br.check() {
        Ok(()) => state.tyre_branches = br,
        Err(e) => {
            notices.push(format!(
                "orbit branch settings in the link rejected ({e}): kept the defaults"
            ));
            state.tyre_branches = defaults.tyre_branches;
        }
    }
    state.tyre_sweep_on = sweep_on != 0.0;
    state.senses_on = senses_on != 0.0;
    state.zones_on = zones_on != 0.0;
    state.nonlinear = nl;
    state.nonlinear_mode = nonlinear_mode;
    state.params = p;
    state.window = w;
    state.sim = m;
    state.dimensional_axes = dim != 0.0;
    state.rig_chart = if rig.is_nan() {
        None
    } else {
        let r = RigChart::fig_5_10(rig);
        if r.is_usable() {
            Some(r)
        } else {
            notices.push(format!(
                "rig = {rig} is not a usable added inertia (0–{} kg m²): no rig chart",
                RigChart::MAX_EXTRA_INERTIA_KGM2
            ));
            None
        }
    };
    (state, notices)
}

fn truncate(s: &str) -> String {
    s.chars().take(24).collect()
}

/// A link's count: a whole number in 0..=1e6, else 0 (which the settings' checks reject).
fn whole_count(x: f64) -> usize {
    if x.fract() == 0.0 && (0.0..=1e6).contains(&x) {
        x as usize
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_survives_the_round_trip_exactly() {
        let mut s = ExplorerState::for_model(ModelKind::Steer);
        s.params.v = 0.123456789012345;
        s.params.k = 3.5;
        s.params.b = 260.0;
        s.window.l = (-1.0, 7.5);
        s.sim.sliding = true;
        s.sim.normal_load_n = 180.0;
        s.sim.mu_static = 1.5;
        s.sim.mu_dynamic = 1.0;
        s.sim.kick_rad_per_s = -0.1;
        s.sim.omega_n_rad_per_s = 7.25;
        s.sim.tilt_deg = 35.0;
        s.dimensional_axes = true;
        let (back, notices) = from_fragment(&to_fragment(&s), &ExplorerState::default());
        assert!(notices.is_empty(), "{notices:?}");
        assert_eq!(back, s);
    }

    #[test]
    fn the_rig_chart_survives_the_round_trip_and_a_bad_inertia_is_refused() {
        let mut s = ExplorerState::for_model(ModelKind::Steer);
        let rig = RigChart::fig_5_10(3.17);
        assert!(s.set_rig_point(&rig, 0.7, 0.14));
        s.rig_chart = Some(rig);
        let (back, notices) = from_fragment(&to_fragment(&s), &ExplorerState::default());
        assert!(notices.is_empty(), "{notices:?}");
        assert_eq!(back, s);
        let (bad, notices) = from_fragment("#model=steer&rig=-4", &ExplorerState::default());
        assert_eq!(bad.rig_chart, None);
        assert!(notices.iter().any(|n| n.contains("rig")), "{notices:?}");
    }

    #[test]
    fn garbage_is_reported_and_never_applied() {
        let base = ExplorerState::default();
        let (s, n) = from_fragment("#model=rigid&V=abc&zeta=NaN&L=0&foo=1&Vmin=5&Vmax=1", &base);
        assert_eq!(s.params.kind, ModelKind::Rigid);
        assert!(s.params.validate().is_ok());
        assert_eq!(s.window, ChartWindow::default_for(ModelKind::Rigid));
        assert!(n.len() >= 4, "{n:?}");
        assert!(
            n.iter().any(|x| x.contains("foo")) && n.iter().any(|x| x.contains("not a number"))
        );
        let (s3, n3) = from_fragment("#sliding=1&mus=0.5&mud=0.9&speed=1e9", &base);
        assert_eq!(s3.sim, base.sim);
        assert!(
            n3.iter().any(|x| x.contains("simulation settings")),
            "{n3:?}"
        );
        let (s2, n2) = from_fragment("model=hovercraft&V=1e308&L=-1e308", &base);
        assert_eq!(s2.params.kind, base.params.kind);
        assert!(!n2.is_empty() && s2.params.validate().is_ok());
    }
}
