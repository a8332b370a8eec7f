//! The commands of the `shimmy` CLI: each an `Args` struct (its flags) and a function.

use super::args::{CliError, Point, Window, finite, positive, req};
use crate::model::presets::Presets;
use crate::model::{ModelKind, stationary};
use crate::output::boundary::{BoundaryCurveOut, BoundaryOutput, BoundaryPointOut, DoubleHopfOut};
use crate::output::chart::{ChartOutput, DimensionalChart, DimensionlessChart};
use crate::output::common::PointParams;
use crate::output::crossings::{CrossingDetail, CrossingsOutput};
use crate::output::presets::{PresetPoint, PresetsOutput, TrolleyPreset};
use crate::output::{
    asymptote::AsymptoteOutput, roots::RootsOutput, stationary::StationaryOutput, to_json,
};
use crate::stability::asymptote;
use crate::stability::boundary::{BoundarySpec, boundaries, frequency_ratio};
use crate::stability::chart::{ChartSpec, StabilityChart};
use crate::stability::crossings::row_crossings;
use crate::stability::plane::DimensionalPlane;
use crate::stability::{Region, spectrum};
use clap::Args;

/// `shimmy roots`.
#[derive(Args, Debug)]
pub struct RootsArgs {
    #[command(flatten)]
    pub point: Point,
    /// Left edge of the searched region Re λ > re-min.
    #[arg(long = "re-min", value_parser = finite, allow_hyphen_values = true, default_value_t = -1.0)]
    pub re_min: f64,
    /// Height of the searched region |Im λ| < im-max.
    #[arg(long = "im-max", value_parser = finite, allow_hyphen_values = true, default_value_t = 60.0)]
    pub im_max: f64,
}

/// `shimmy crossings`.
#[derive(Args, Debug)]
pub struct CrossingsArgs {
    #[command(flatten)]
    pub point: Point,
    /// Start of the row (0: start at V-max/1000).
    #[arg(long = "V-min", value_parser = finite, allow_hyphen_values = true)]
    pub v_min: Option<f64>,
    /// End of the row.
    #[arg(long = "V-max", value_parser = finite, allow_hyphen_values = true)]
    pub v_max: Option<f64>,
}

/// `shimmy chart`.
#[derive(Args, Debug)]
pub struct ChartArgs {
    #[command(flatten)]
    pub point: Point,
    #[command(flatten)]
    pub window: Window,
    /// Grid cells along V (or v).
    #[arg(long = "nV", value_parser = positive, default_value_t = 100)]
    pub n_v: usize,
    /// Grid cells along L (or l).
    #[arg(long = "nL", value_parser = positive, default_value_t = 100)]
    pub n_l: usize,
    /// CSV (`V,L,unstable` per cell) instead of JSON.
    #[arg(long)]
    pub csv: bool,
    /// A (v [m/s], l [m]) chart of --preset trolley | rig | A..K | M1..M4 | S1..S4 | Q.
    #[arg(long)]
    pub dimensional: bool,
    /// Smallest speed v [m/s] (--dimensional).
    #[arg(long = "v-min", value_parser = finite, allow_hyphen_values = true, requires = "dimensional")]
    pub v_min_m_per_s: Option<f64>,
    /// Largest speed v [m/s] (--dimensional).
    #[arg(long = "v-max", value_parser = finite, allow_hyphen_values = true, requires = "dimensional")]
    pub v_max_m_per_s: Option<f64>,
    /// Smallest caster l [m] (--dimensional).
    #[arg(long = "l-min", value_parser = finite, allow_hyphen_values = true, requires = "dimensional")]
    pub l_min_m: Option<f64>,
    /// Largest caster l [m] (--dimensional).
    #[arg(long = "l-max", value_parser = finite, allow_hyphen_values = true, requires = "dimensional")]
    pub l_max_m: Option<f64>,
    /// Trolley's lateral damping b_l [N s/m] (--dimensional --preset trolley, Fig 3.4).
    #[arg(long = "bl", value_parser = finite, allow_hyphen_values = true, requires = "dimensional")]
    pub bl: Option<f64>,
    /// Trolley's lateral stiffness k_l [N/m] (--dimensional --preset trolley).
    #[arg(long = "kl", value_parser = finite, allow_hyphen_values = true, requires = "dimensional")]
    pub kl: Option<f64>,
    /// Rig's added inertia J_A+ [kg m²] of (5.1) (--dimensional, rig presets).
    #[arg(long = "JA-plus", value_parser = finite, allow_hyphen_values = true, requires = "dimensional")]
    pub ja_plus: Option<f64>,
    /// Also the exact crossings of rows (--dimensional).
    #[arg(long, requires = "dimensional")]
    pub boundaries: bool,
    /// Rows of crossings with --boundaries.
    #[arg(long, value_parser = positive, default_value_t = 100, requires = "boundaries")]
    pub rows: usize,
}

/// Work bound of `shimmy chart`: argument-principle steps of all cells (≈ 50 ns each natively).
pub const MAX_CHART_STEPS: f64 = 1e9;

/// `shimmy boundary`.
#[derive(Args, Debug)]
pub struct BoundaryArgs {
    #[command(flatten)]
    pub point: Point,
    #[command(flatten)]
    pub window: Window,
    /// Largest traced frequency ω (default 8π).
    #[arg(long = "omega-max", value_parser = finite, allow_hyphen_values = true)]
    pub omega_max: Option<f64>,
}

/// `shimmy asymptote`.
#[derive(Args, Debug)]
pub struct AsymptoteArgs {
    /// brush or string.
    #[arg(long, value_enum)]
    pub model: Option<super::args::ModelArg>,
    /// Damping ratio ζ (default 0).
    #[arg(long = "zeta", value_parser = finite, allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// Relaxation length Σ (string).
    #[arg(long = "Sigma", value_parser = finite, allow_hyphen_values = true)]
    pub sigma: Option<f64>,
    /// Index j of the brush's island V = 1/(2jπ) (4.53).
    #[arg(long, value_parser = positive, default_value_t = 1)]
    pub j: usize,
}

/// `shimmy stationary`.
#[derive(Args, Debug)]
pub struct StationaryArgs {
    /// A tyre point, e.g. K.
    #[arg(long)]
    pub preset: Option<String>,
}

/// `shimmy presets`.
#[derive(Args, Debug)]
pub struct PresetsArgs {}

/// `shimmy roots`.
pub fn roots(a: &RootsArgs) -> Result<String, CliError> {
    let p = a.point.params(true)?;
    if !(a.im_max > 0.0 && a.re_min.abs() <= 1e6 && a.im_max <= 1e6) {
        return Err(CliError(format!(
            "need 0 < --im-max ≤ 1e6 and |--re-min| ≤ 1e6 (got {}, {})",
            a.im_max, a.re_min
        )));
    }
    let region = Region {
        re_min: a.re_min,
        im_max: a.im_max,
    };
    let s = spectrum(&p, region).map_err(|e| CliError(e.to_string()))?;
    if s.unstable != s.unstable_from_roots {
        return Err(CliError(format!(
            "root search incomplete: the argument principle counts {} unstable roots, the roots found in \
             Re λ > {}, |Im λ| < {} only {} (the others lie further out: raise --im-max)",
            s.unstable, region.re_min, region.im_max, s.unstable_from_roots
        )));
    }
    Ok(to_json(&RootsOutput {
        model: p.kind.name(),
        params: PointParams::of(&p),
        unstable: s.unstable,
        roots: s.roots,
    }))
}

/// `shimmy crossings`.
pub fn crossings(a: &CrossingsArgs) -> Result<String, CliError> {
    a.point
        .refuse(&["V"], "crossings scans V over (--V-min, --V-max]")?;
    let mut p = a.point.params(false)?;
    p.l = req(a.point.l, "L")?;
    let (v0, v1) = (req(a.v_min, "V-min")?, req(a.v_max, "V-max")?);
    if !(v1 > v0 && v0 >= 0.0) {
        return Err(CliError("need 0 ≤ --V-min < --V-max".into()));
    }
    // With --V-min 0 the search starts at V-max/1000 (but not below the accepted V ≥ 1e-4): the
    // crossing frequencies grow like 1/V, and for ζ = 0 the Hopf curves accumulate at V → 0
    // (4.53), so (0, b] can hold infinitely many.
    let v_floor = crate::model::params::range("V").map_or(0.0, |r| r.min);
    let start = if v0 > 0.0 {
        v0
    } else {
        (1e-3 * v1).max(v_floor)
    };
    for v in [start, v1] {
        p.at(v, p.l).check_ranges()?;
    }
    if start >= v1 {
        return Err(CliError(format!(
            "--V-max {v1} leaves no row above the search start V = {start}"
        )));
    }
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
    let detail = c
        .iter()
        .map(|x| CrossingDetail {
            v: x.v,
            omega: x.omega,
            delta: x.delta_unstable,
        })
        .collect();
    Ok(to_json(&CrossingsOutput {
        model: p.kind.name(),
        params: PointParams::of(&p),
        searched_from: start,
        crossings: vs,
        counts,
        detail,
    }))
}

/// `shimmy chart --dimensional`: a (v, l) chart of a dimensional preset (Fig 3.4 for the trolley,
/// the rig with J_A(l) of (5.1), or a Table 4.2 point with its J_A).
fn dimensional_chart(a: &ChartArgs) -> Result<String, CliError> {
    let name = a.point.preset.as_deref().ok_or_else(|| {
        CliError("--dimensional needs --preset (trolley, rig, A–K, M1–M4, S1–S4)".into())
    })?;
    a.point.refuse(
        &["V", "L", "zeta", "Sigma", "K", "B", "kappa", "chi"],
        "a --dimensional chart takes its parameters from --preset (and --v-min … --l-max)",
    )?;
    for (given, flag) in [
        (a.window.v_min, "V-min"),
        (a.window.v_max, "V-max"),
        (a.window.l_min, "L-min"),
        (a.window.l_max, "L-max"),
    ] {
        if given.is_some() {
            return Err(CliError(format!(
                "--{flag} is not read by --dimensional (its window is --v-min, --v-max [m/s], --l-min, --l-max [m])"
            )));
        }
    }
    let trolley = name.eq_ignore_ascii_case("trolley");
    if !trolley && (a.bl.is_some() || a.kl.is_some()) {
        return Err(CliError(
            "--bl and --kl belong to the trolley (--preset trolley)".into(),
        ));
    }
    let (v, l) = (
        (
            req(a.v_min_m_per_s, "v-min")?,
            req(a.v_max_m_per_s, "v-max")?,
        ),
        (req(a.l_min_m, "l-min")?, req(a.l_max_m, "l-max")?),
    );
    let (nv, nl) = (a.n_v, a.n_l);
    let ps = Presets::get();
    let plane = if trolley {
        let mut t = ps.trolley;
        if let Some(bl) = a.bl {
            t.lateral_damping_ns_per_m = bl;
        }
        if let Some(kl) = a.kl {
            t.lateral_stiffness_n_per_m = kl;
        }
        DimensionalPlane::Trolley(t)
    } else {
        let kind = if name.eq_ignore_ascii_case("rig") {
            super::args::model_for(a.point.model, Some("M1"), ModelKind::Steer)?
        } else {
            super::args::model_for(a.point.model, Some(name), ModelKind::Steer)?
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
        if !is_rig && a.ja_plus.is_some() {
            return Err(CliError(
                "--JA-plus belongs to the rig (--preset rig, M1–M4, S1–S4, Q)".into(),
            ));
        }
        if is_rig {
            let extra_inertia_kgm2 = match a.ja_plus {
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
    if a.csv {
        return Ok(chart.to_csv());
    }
    let crossings = a.boundaries.then(|| plane.crossings(v, l, a.rows));
    Ok(to_json(&ChartOutput::Dimensional(DimensionalChart {
        preset: name.to_string(),
        v_m_per_s: chart.v_axis,
        l_m: chart.l_axis,
        unstable: chart.unstable,
        crossings,
    })))
}

/// `shimmy chart`.
pub fn chart(a: &ChartArgs) -> Result<String, CliError> {
    if a.dimensional {
        return dimensional_chart(a);
    }
    a.point.refuse(
        &["V", "L"],
        "the chart's window (--V-min … --L-max) sets them",
    )?;
    let p = a.point.params(false)?;
    let (v, l) = a.window.get()?;
    let spec = ChartSpec {
        base: p,
        v_range: v,
        l_range: l,
        n_v: a.n_v,
        n_l: a.n_l,
    };
    spec.validate()?;
    let (va, la) = (spec.v_axis(), spec.l_axis());
    for (cv, cl) in [(va[0], la[0]), (va[va.len() - 1], la[la.len() - 1])] {
        p.at(cv, cl).check_ranges().map_err(|e| {
            CliError(format!(
                "the chart's cell at V = {cv:.4e}, L = {cl:.4e}: invalid parameter: {e}"
            ))
        })?;
    }
    let steps = spec.estimated_steps();
    if steps > MAX_CHART_STEPS {
        return Err(CliError(format!(
            "the chart would take about {steps:.2e} argument-principle steps (limit {MAX_CHART_STEPS:.0e}): \
             use fewer cells or a window away from small V and large |L|"
        )));
    }
    let c = StabilityChart::new(&spec)?.compute_all();
    if a.csv {
        return Ok(c.to_csv());
    }
    Ok(to_json(&ChartOutput::Dimensionless(DimensionlessChart {
        model: p.kind.name(),
        params: PointParams::of(&p),
        v: c.v_axis,
        l: c.l_axis,
        unstable: c.unstable,
    })))
}

/// `shimmy boundary`.
pub fn boundary(a: &BoundaryArgs) -> Result<String, CliError> {
    a.point
        .refuse(&["V", "L"], "the window (--V-min … --L-max) sets them")?;
    let p = a.point.params(false)?;
    let (v, l) = a.window.get()?;
    if !(v.0 >= 0.0 && v.1 > v.0 && l.1 > l.0) {
        return Err(CliError(
            "need 0 ≤ --V-min < --V-max and --L-min < --L-max".into(),
        ));
    }
    for (cv, cl) in [(v.1, l.0), (v.1, l.1)] {
        p.at(cv, cl).check_ranges()?;
    }
    if let Some(w) = a.omega_max
        && !(w > 0.0 && w <= 1e3)
    {
        return Err(CliError(format!(
            "--omega-max {w} is outside the accepted range (0, 1000]"
        )));
    }
    let mut spec = BoundarySpec::new(p, v, l);
    if let Some(w) = a.omega_max {
        spec.omega_max = w;
    }
    let b = boundaries(&spec)?;
    let curves = b
        .curves
        .iter()
        .map(|c| BoundaryCurveOut {
            kind: c.kind,
            points: c
                .points
                .iter()
                .map(|q| BoundaryPointOut {
                    v: q.v,
                    l: q.l,
                    omega: q.omega,
                    omega_over_omega_n: frequency_ratio(&p, q),
                })
                .collect(),
        })
        .collect();
    let f_over_omega_n = |omega: f64, v: f64| {
        (if p.kind.is_tyre() { omega * v } else { omega }) / (2.0 * std::f64::consts::PI)
    };
    let double_hopf = b
        .double_hopf
        .iter()
        .map(|d| DoubleHopfOut {
            v: d.v,
            l: d.l,
            omega1: d.omega1,
            omega2: d.omega2,
            f1_over_omega_n: f_over_omega_n(d.omega1, d.v),
            f2_over_omega_n: f_over_omega_n(d.omega2, d.v),
        })
        .collect();
    Ok(to_json(&BoundaryOutput {
        model: p.kind.name(),
        params: PointParams::of(&p),
        omega_max: spec.omega_max,
        curves,
        double_hopf,
    }))
}

/// `shimmy asymptote`.
pub fn asymptote(a: &AsymptoteArgs) -> Result<String, CliError> {
    let kind = a.model.map_or(ModelKind::String, ModelKind::from);
    let zeta = a.zeta.unwrap_or(0.0);
    let res = match kind {
        ModelKind::Brush => {
            let j = a.j as f64;
            let t = 1.0 / (2.0 * j * std::f64::consts::PI);
            asymptote::v_cr(
                kind,
                zeta,
                0.0,
                (0.7 * t, 1.3 * t),
                (1.0, 2.0 * j * std::f64::consts::PI + 6.0),
            )
        }
        ModelKind::String => {
            asymptote::v_cr(kind, zeta, req(a.sigma, "Sigma")?, (0.16, 0.4), (1.0, 8.0))
        }
        _ => {
            return Err(CliError(
                "asymptote is defined for --model brush or string".into(),
            ));
        }
    };
    let r = res.ok_or_else(|| CliError("no asymptote found in the search window".into()))?;
    Ok(to_json(&AsymptoteOutput {
        model: kind.name(),
        v_cr: r.v_cr,
        omega: r.omega,
        touch_residual: r.residual,
    }))
}

/// `shimmy stationary`.
pub fn stationary(a: &StationaryArgs) -> Result<String, CliError> {
    let name = a
        .preset
        .as_deref()
        .ok_or_else(|| CliError("missing --preset (a tyre point, e.g. K)".into()))?;
    let t = Presets::get()
        .tyre(name)
        .ok_or_else(|| CliError(format!("unknown --preset `{name}`")))?
        .tyre;
    Ok(to_json(&StationaryOutput {
        preset: name.to_string(),
        psi_s: stationary::psi_s(&t),
        psi_s_closed_form: stationary::psi_s_closed_form(&t),
    }))
}

/// `shimmy presets`.
pub fn presets(_a: &PresetsArgs) -> Result<String, CliError> {
    let ps = Presets::get();
    let mut list = Vec::new();
    for t in ps.table_4_2.iter().chain(ps.rig_points.iter()) {
        let kind = if t.tyre.torsional_damping_nms_per_rad > 0.0 {
            ModelKind::Steer
        } else {
            ModelKind::String
        };
        let p = t.tyre.to_params(kind)?;
        list.push(PresetPoint {
            name: t.name.clone(),
            source: t.source,
            model: kind.name(),
            dimensional: t.tyre,
            params: PointParams::of(&p),
            omega_n: t.tyre.omega_n_rad_per_s(kind),
        });
    }
    let trolley = ps.trolley.to_params()?;
    Ok(to_json(&PresetsOutput {
        tyre_points: list,
        trolley: TrolleyPreset {
            dimensional: ps.trolley,
            params: PointParams::of(&trolley),
            printed_kappa_chi: [ps.trolley_kappa_chi.0, ps.trolley_kappa_chi.1],
        },
    }))
}
