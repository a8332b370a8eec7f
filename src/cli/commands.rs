//! The commands of the `shimmy` CLI.

use super::args::{Args, CliError};
use crate::model::presets::Presets;
use crate::model::{ModelKind, stationary};
use crate::stability::asymptote;
use crate::stability::boundary::{BoundarySpec, boundaries, frequency_ratio};
use crate::stability::chart::{ChartSpec, StabilityChart};
use crate::stability::crossings::row_crossings;
use crate::stability::plane::DimensionalPlane;
use crate::stability::{Region, spectrum};
use serde_json::{Value, json};

/// `shimmy help`.
pub const HELP: &str = "shimmy — linear stability of towed wheels (Takács 2010)

usage: shimmy <command> [--model rigid|brush|string|steer] [parameters] [--json|--csv]

parameters (dimensionless): --V --L --zeta --Sigma --K --B (tyres), --kappa --chi (rigid)
  or --preset A..K | M1..M4 | S1..S4 (dimensional points of Tables 4.2, 5.5; then flags override)

commands:
  roots       --V --L ...                       characteristic roots (Im ≥ 0), exact unstable count
  crossings   --L ... --V-min a --V-max b       V where the unstable count changes along the row
  chart       ... --V-min --V-max --nV --L-min --L-max --nL   unstable count per grid cell
  chart --dimensional --preset trolley|rig|A..K|M1..S4 --v-min --v-max --l-min --l-max [--nV --nL]
              (v [m/s], l [m]) chart; trolley: [--bl --kl] (Fig 3.4); rig: J_A(l) of (5.1) [--JA-plus]
  boundary    ... --V-min --V-max --L-min --L-max [--omega-max 8π]   Hopf / saddle-node curves, double-Hopf points
  locus       ... --vary V|L|zeta|Sigma|K|B --from a --to b [--n 50]   rightmost roots along a line
  asymptote   --model brush|string --Sigma s [--zeta z]   large-L Hopf asymptote V_cr (Fig 4.9, eq 4.53)
  stationary  --preset K                        non-trivial stationary caster angle ψs (4.88)-(4.89)
  simulate    --model rigid [--preset B3.8] [--v --l --bl --kl] [--psi0 --psi-dot0 --q0] --t-end T [--sample-hz 200]
              [--cubic]   nonlinear rigid-wheel motion (3.19), or its third-order truncation (3.23)
  simulate    --model brush|string|steer [--preset A..K|M1..M4|S1..S4 (default A)] [--v --l --a --k --b --sigma
              --JA --kt --bt (SI)] [--sliding [--coupled] --Fz --mu-s --mu-d] [--psi0 --psi-dot0] --t-end T
              [--mesh 100] [--dt 0.001] [--tails edge|rim|local|straight] [--reversal inflow|rim]
              [--sample-hz 200] [--csv]   caster with an elastic tyre (4.20), (4.5), sliding (4.90)-(4.95)
  presets                                       the seed's parameter points with their dimensionless values
  bench       [--quick]                         timings of charts, boundaries and roots
";

fn params_json(p: &crate::model::ModelParams) -> Value {
    let mut v = json!({"V": p.v, "L": p.l, "zeta": p.zeta});
    match p.kind {
        ModelKind::Rigid => {
            v["kappa"] = json!(p.kappa);
            v["chi"] = json!(p.chi);
        }
        ModelKind::Brush => {}
        ModelKind::String => v["Sigma"] = json!(p.sigma),
        ModelKind::Steer => {
            v["Sigma"] = json!(p.sigma);
            v["K"] = json!(p.k);
            v["B"] = json!(p.b);
        }
    }
    v
}

pub(super) fn out(v: &Value) -> String {
    serde_json::to_string(v).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
}

/// `shimmy roots`.
pub fn roots(a: &Args) -> Result<String, CliError> {
    let p = a.params(true)?;
    let region = Region {
        re_min: a.num("re-min")?.unwrap_or(-1.0),
        im_max: a.num("im-max")?.unwrap_or(60.0),
    };
    let s = spectrum(&p, region).map_err(|e| CliError(e.to_string()))?;
    if s.unstable != s.unstable_from_roots {
        return Err(CliError(format!(
            "root search incomplete: argument principle counts {} unstable roots, the listed roots {}",
            s.unstable, s.unstable_from_roots
        )));
    }
    let roots: Vec<Value> = s
        .roots
        .iter()
        .map(|r| json!({"re": r.re, "im": r.im}))
        .collect();
    Ok(out(
        &json!({"model": p.kind.name(), "params": params_json(&p), "unstable": s.unstable, "roots": roots}),
    ))
}

/// `shimmy crossings`.
pub fn crossings(a: &Args) -> Result<String, CliError> {
    let mut p = a.params(false)?;
    p.l = a.req("L")?;
    let (v0, v1) = (a.req("V-min")?, a.req("V-max")?);
    if !(v1 > v0 && v0 >= 0.0) {
        return Err(CliError("need 0 ≤ --V-min < --V-max".into()));
    }
    // With --V-min 0 the search starts at V-max/1000: the crossing frequencies grow like 1/V, and
    // for ζ = 0 the Hopf curves accumulate at V → 0 (4.53), so (0, b] can hold infinitely many.
    let start = if v0 > 0.0 { v0 } else { 1e-3 * v1 };
    let c = row_crossings(&p.at(start, p.l), start, v1)?;
    let n0 = crate::stability::chart::count_at(&p, start, p.l)
        .ok_or_else(|| CliError(format!("the start V = {start} lies on a boundary")))?;
    let mut counts = vec![i64::from(n0)];
    let mut vs = Vec::new();
    for x in c.iter().filter(|x| x.delta_unstable != 0) {
        let last = counts.last().copied().unwrap_or(0);
        vs.push(x.v);
        counts.push(last + i64::from(x.delta_unstable));
    }
    let detail: Vec<Value> = c
        .iter()
        .map(|x| json!({"V": x.v, "omega": x.omega, "delta": x.delta_unstable}))
        .collect();
    Ok(out(
        &json!({"model": p.kind.name(), "params": params_json(&p), "searched_from": start, "crossings": vs, "counts": counts, "detail": detail}),
    ))
}

/// A (V range, L range) window.
type Window = ((f64, f64), (f64, f64));

fn window(a: &Args) -> Result<Window, CliError> {
    Ok((
        (a.req("V-min")?, a.req("V-max")?),
        (a.req("L-min")?, a.req("L-max")?),
    ))
}

/// `shimmy chart --dimensional`: a (v, l) chart of a dimensional preset (Fig 3.4 for the trolley,
/// the rig with J_A(l) of (5.1), or a Table 4.2 point with its J_A).
fn dimensional_chart(a: &Args) -> Result<String, CliError> {
    let name = a.get("preset").ok_or_else(|| {
        CliError("--dimensional needs --preset (trolley, rig, A–K, M1–M4, S1–S4)".into())
    })?;
    let (v, l) = (
        (a.req("v-min")?, a.req("v-max")?),
        (a.req("l-min")?, a.req("l-max")?),
    );
    let (nv, nl) = (a.count("nV", 100)?, a.count("nL", 100)?);
    let ps = Presets::get();
    let plane = if name.eq_ignore_ascii_case("trolley") {
        let mut t = ps.trolley;
        if let Some(bl) = a.num("bl")? {
            t.lateral_damping_ns_per_m = bl;
        }
        if let Some(kl) = a.num("kl")? {
            t.lateral_stiffness_n_per_m = kl;
        }
        DimensionalPlane::Trolley(t)
    } else {
        let kind = if a.get("model").is_some() {
            a.model()?
        } else {
            ModelKind::Steer
        };
        if kind == ModelKind::Rigid {
            return Err(CliError("tyre presets need a tyre model".into()));
        }
        let rig = ps.rig;
        let is_rig = name.eq_ignore_ascii_case("rig")
            || ps
                .rig_points
                .iter()
                .any(|p| p.name.eq_ignore_ascii_case(name));
        if is_rig {
            let extra_inertia_kgm2 = match a.num("JA-plus")? {
                Some(j) => j,
                None => ps
                    .rig_points
                    .iter()
                    .find(|p| p.name.eq_ignore_ascii_case(name))
                    .map_or(0.0, |p| rig.extra_inertia_kgm2(&p.tyre)),
            };
            DimensionalPlane::Rig {
                rig,
                extra_inertia_kgm2,
                kind,
            }
        } else {
            let tyre = ps
                .tyre(name)
                .ok_or_else(|| CliError(format!("unknown --preset `{name}`")))?
                .tyre;
            DimensionalPlane::Tyre { tyre, kind }
        }
    };
    let chart = StabilityChart::new_dimensional(plane, v, l, nv, nl)?.compute_all();
    if a.has("csv") {
        return Ok(chart.to_csv());
    }
    if a.has("boundaries") {
        let rows = a.count("rows", 100)?;
        let crossings = plane.crossings(v, l, rows);
        return Ok(out(
            &json!({"preset": name, "v_m_per_s": chart.v_axis, "l_m": chart.l_axis, "unstable": chart.unstable, "crossings": crossings}),
        ));
    }
    Ok(out(
        &json!({"preset": name, "v_m_per_s": chart.v_axis, "l_m": chart.l_axis, "unstable": chart.unstable}),
    ))
}

/// `shimmy chart`.
pub fn chart(a: &Args) -> Result<String, CliError> {
    if a.has("dimensional") {
        return dimensional_chart(a);
    }
    let p = a.params(false)?;
    let (v, l) = window(a)?;
    let spec = ChartSpec {
        base: p,
        v_range: v,
        l_range: l,
        n_v: a.count("nV", 100)?,
        n_l: a.count("nL", 100)?,
    };
    let c = StabilityChart::new(&spec)?.compute_all();
    if a.has("csv") {
        return Ok(c.to_csv());
    }
    Ok(out(
        &json!({"model": p.kind.name(), "params": params_json(&p), "V": c.v_axis, "L": c.l_axis, "unstable": c.unstable}),
    ))
}

/// `shimmy boundary`.
pub fn boundary(a: &Args) -> Result<String, CliError> {
    let p = a.params(false)?;
    let (v, l) = window(a)?;
    let mut spec = BoundarySpec::new(p, v, l);
    if let Some(w) = a.num("omega-max")? {
        spec.omega_max = w;
    }
    let b = boundaries(&spec)?;
    let curves: Vec<Value> = b
        .curves
        .iter()
        .map(|c| {
            let pts: Vec<Value> = c.points.iter().map(|q| json!({"V": q.v, "L": q.l, "omega": q.omega, "omega_over_omega_n": frequency_ratio(&p, q)})).collect();
            json!({"kind": c.kind, "points": pts})
        })
        .collect();
    let dh: Vec<Value> = b
        .double_hopf
        .iter()
        .map(|d| json!({"V": d.v, "L": d.l, "omega1": d.omega1, "omega2": d.omega2,
            "f1_over_omega_n": if p.kind.is_tyre() { d.omega1 * d.v } else { d.omega1 } / (2.0 * std::f64::consts::PI),
            "f2_over_omega_n": if p.kind.is_tyre() { d.omega2 * d.v } else { d.omega2 } / (2.0 * std::f64::consts::PI)}))
        .collect();
    Ok(out(
        &json!({"model": p.kind.name(), "params": params_json(&p), "omega_max": spec.omega_max, "curves": curves, "double_hopf": dh}),
    ))
}

/// `shimmy locus`.
pub fn locus(a: &Args) -> Result<String, CliError> {
    if a.get("rig").is_some() {
        return rig_locus(a);
    }
    let p = a.params(false)?;
    let vary = a
        .get("vary")
        .ok_or_else(|| CliError("missing --vary (V, L, zeta, Sigma, K, B)".into()))?;
    let (from, to) = (a.req("from")?, a.req("to")?);
    let n = a.count("n", 50)?.max(2);
    let keep = a.count("roots", 6)?;
    let mut rows = Vec::new();
    for k in 0..n {
        let x = from + (to - from) * k as f64 / (n - 1) as f64;
        let mut q = p;
        match vary {
            "V" => q.v = x,
            "L" => q.l = x,
            "zeta" => q.zeta = x,
            "Sigma" => q.sigma = x,
            "K" => q.k = x,
            "B" => q.b = x,
            other => return Err(CliError(format!("cannot vary `{other}`"))),
        }
        let s = spectrum(&q, Region::default())
            .map_err(|e| CliError(format!("at {vary} = {x}: {e}")))?;
        let roots: Vec<Value> = s
            .roots
            .iter()
            .take(keep)
            .map(|r| json!({"re": r.re, "im": r.im}))
            .collect();
        rows.push(json!({vary: x, "unstable": s.unstable, "roots": roots}));
    }
    Ok(out(
        &json!({"model": p.kind.name(), "params": params_json(&p), "vary": vary, "locus": rows}),
    ))
}

/// `shimmy locus --rig J_A+ --l <m> --from <m/s> --to <m/s>`: the rightmost roots of the Table 5.4
/// rig at a fixed caster length against the belt speed, as the modal tests of Figs 5.15–5.17 show
/// them: each root's real part and its frequency f = Im λ · v/(4πa) [Hz] and f/f_n = Im λ · V.
fn rig_locus(a: &Args) -> Result<String, CliError> {
    let extra = a.req("rig")?;
    if !(0.0..=100.0).contains(&extra) {
        return Err(CliError(format!(
            "--rig {extra}: J_A+ must be in 0..100 kg m²"
        )));
    }
    let plane = DimensionalPlane::rig(extra);
    let l = a.req("l")?;
    let (from, to) = (a.req("from")?, a.req("to")?);
    if !(from > 0.0 && to > from) {
        return Err(CliError(
            "need 0 < --from < --to (belt speeds in m/s)".into(),
        ));
    }
    let n = a.count("n", 50)?.max(2);
    let keep = a.count("roots", 6)?;
    let omega_n = plane.omega_n_rad_per_s(l);
    let mut rows = Vec::new();
    for k in 0..n {
        let v = from + (to - from) * k as f64 / (n - 1) as f64;
        let p = plane.params_at(v, l)?;
        let s = spectrum(&p, Region::default())
            .map_err(|e| CliError(format!("at v = {v} m/s: {e}")))?;
        let roots: Vec<Value> = s
            .roots
            .iter()
            .filter(|r| r.im >= 0.0)
            .take(keep)
            .map(|r| {
                json!({"re": r.re, "im": r.im, "f_hz": r.im * p.v * omega_n / (2.0 * std::f64::consts::PI),
                       "f_over_fn": r.im * p.v})
            })
            .collect();
        rows.push(json!({"v_m_per_s": v, "unstable": s.unstable, "roots": roots}));
    }
    Ok(out(&json!({
        "rig_extra_inertia_kgm2": extra, "l_m": l, "omega_n_rad_per_s": omega_n,
        "f_n_hz": omega_n / (2.0 * std::f64::consts::PI), "params": params_json(&plane.params_at(1.0, l)?),
        "locus": rows
    })))
}

/// `shimmy asymptote`.
pub fn asymptote(a: &Args) -> Result<String, CliError> {
    let kind = a.model()?;
    let zeta = a.num("zeta")?.unwrap_or(0.0);
    let res = match kind {
        ModelKind::Brush => {
            let j = a.count("j", 1)? as f64;
            let t = 1.0 / (2.0 * j * std::f64::consts::PI);
            asymptote::v_cr(
                kind,
                zeta,
                0.0,
                (0.7 * t, 1.3 * t),
                (1.0, 2.0 * j * std::f64::consts::PI + 6.0),
            )
        }
        ModelKind::String => asymptote::v_cr(kind, zeta, a.req("Sigma")?, (0.16, 0.4), (1.0, 8.0)),
        _ => {
            return Err(CliError(
                "asymptote is defined for --model brush or string".into(),
            ));
        }
    };
    let r = res.ok_or_else(|| CliError("no asymptote found in the search window".into()))?;
    Ok(out(
        &json!({"model": kind.name(), "V_cr": r.v_cr, "omega": r.omega, "touch_residual": r.residual}),
    ))
}

/// `shimmy stationary`.
pub fn stationary(a: &Args) -> Result<String, CliError> {
    let name = a
        .get("preset")
        .ok_or_else(|| CliError("missing --preset (a tyre point, e.g. K)".into()))?;
    let t = Presets::get()
        .tyre(name)
        .ok_or_else(|| CliError(format!("unknown --preset `{name}`")))?
        .tyre;
    let psi = stationary::psi_s(&t);
    Ok(out(
        &json!({"preset": name, "psi_s": psi, "psi_s_closed_form": stationary::psi_s_closed_form(&t)}),
    ))
}

/// `shimmy presets`.
pub fn presets(_a: &Args) -> Result<String, CliError> {
    let ps = Presets::get();
    let mut list = Vec::new();
    for t in ps.table_4_2.iter().chain(ps.rig_points.iter()) {
        let kind = if t.tyre.torsional_damping_nms_per_rad > 0.0 {
            ModelKind::Steer
        } else {
            ModelKind::String
        };
        let p = t.tyre.to_params(kind)?;
        list.push(json!({"name": t.name, "source": t.source, "model": kind.name(), "dimensional": t.tyre, "params": params_json(&p),
            "omega_n": t.tyre.omega_n_rad_per_s(kind)}));
    }
    let trolley = ps.trolley.to_params()?;
    Ok(out(
        &json!({"tyre_points": list, "trolley": {"dimensional": ps.trolley, "params": params_json(&trolley),
        "printed_kappa_chi": [ps.trolley_kappa_chi.0, ps.trolley_kappa_chi.1]}}),
    ))
}
