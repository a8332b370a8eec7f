//! The tyre's nonlinear commands (issue 10, pure rolling): `shimmy cycles --model string|steer`
//! (the stable cycle the simulation settles on, refined by shooting; or with `--continue v|l
//! --from --to` the branches born at the Hopf points of the semi-discretised field) and
//! `shimmy criticality` (the Hopf points in v or l with their sense and first branch point, or
//! with `--zeta --Sigma --V-min …` the senses along a whole dimensionless chart's Hopf boundaries).

use super::args::{CliError, ModelArg, Point, Window, finite, positive, req};
use super::orbit_args::{ContinueArg, CyclesArgs};
use super::tyre_args::{TyreFlags, rig_config, tyre_point};
use crate::orbit::BranchEvent;
use crate::orbit::bautin::{BautinSearch, bautin_points, run_to_end};
use crate::orbit::chart_sense::{ChartSenseSpec, SensePoint, bistable_zones, chart_senses};
use crate::orbit::criticality::Sense;
use crate::orbit::plane_sense::{PlaneSenseSpec, plane_senses};
use crate::orbit::tyre::LONG_BRANCH_AMPLITUDE_MAX_RAD;
use crate::orbit::tyre::param;
use crate::orbit::tyre_census::census;
use crate::orbit::tyre_cycles::{branches, criticalities};
use crate::output::criticality::{
    ChartCriticality, ChartTyre, ChartWindow, CriticalityOutput, HopfSenseDecided, HopfSenseFailed,
    HopfSenseOut, LineCriticality, MeshL1, RigChartCriticality, RigSetting, RigWindow, Senses,
};
use crate::output::cycles::{
    CyclesOutput, TyreBranch, TyreBranchEvent, TyreBranchPoint, TyreBranches, TyreCycle,
    TyreCycles, TyrePointOut,
};
use crate::output::to_json;
use crate::sim::tyre::TyreSimConfig;
use crate::stability::plane::DimensionalPlane;
use clap::{Args, ValueEnum};

fn point_out(c: &TyreSimConfig) -> TyrePointOut {
    TyrePointOut::of(c)
}

/// `shimmy cycles --model string|steer`.
pub fn cycles(a: &CyclesArgs) -> Result<String, CliError> {
    let p = &a.point;
    let rig = match p.preset.as_deref() {
        Some(name) => rig_config(name, p.v.unwrap_or(0.5), p.l, a.ja_plus, &a.tyre)?,
        None if a.ja_plus.is_some() => {
            return Err(CliError(
                "--JA-plus belongs to the rig (--preset rig, M1–M4, S1–S4, Q)".into(),
            ));
        }
        None => None,
    };
    let cfg = match rig {
        Some(c) => c,
        None => tyre_point(p.model, p.preset.as_deref(), p.v, p.l, &a.tyre)?,
    };
    if a.n > 5000 {
        return Err(CliError(format!("--n {} is above the bound 5000", a.n)));
    }
    if a.friction.sliding {
        return super::sliding_orbits::cycles(a, cfg, rig.is_some());
    }
    let Some(which) = a.continue_in else {
        if a.from.is_some() || a.to.is_some() {
            return Err(CliError("--from/--to need --continue v|l".into()));
        }
        let c = census(&cfg, 24.0).map_err(|e| CliError(e.0))?;
        let cycles = c
            .cycles
            .iter()
            .map(|c| TyreCycle {
                frequency_hz: 1.0 / c.orbit.period_s,
                period_s: c.orbit.period_s,
                amplitude_psi_rad: c.amplitude_psi_rad,
                stable: c.orbit.stable(),
                floquet_max_abs: c.orbit.floquet_max_abs(),
                found: c.found,
            })
            .collect();
        let mut notes = c.notes.clone();
        if let Some(a) = c.not_computed_beyond_rad {
            notes.push(format!(
                "not computed beyond A_psi = {a:.4} rad: a branch stopped at its amplitude bound ({LONG_BRANCH_AMPLITUDE_MAX_RAD} rad; the model's limit is |psi| < pi/2)"
            ));
        }
        return Ok(to_json(&CyclesOutput::TyrePoint(TyreCycles {
            point: point_out(&cfg),
            cycles,
            window_v_m_per_s: [c.window.0, c.window.1],
            not_computed_beyond_rad: c.not_computed_beyond_rad,
            found_by: "branches in v over the window from its Hopf points, each crossing of the point refined by Newton, and the cycle a 24 s simulation (psi_dot0 = -2 rad/s) settles on (if it settles), refined by shooting, with its own branch if it lies on none of them",
            notes,
        })));
    };
    let pi = match which {
        ContinueArg::V => param::V,
        ContinueArg::L => param::L,
        ContinueArg::Bl => {
            return Err(CliError(
                "--continue bl is the rigid wheel's; the tyre continues in v or l".into(),
            ));
        }
    };
    let (Some(from), Some(to)) = (a.from, a.to) else {
        return Err(CliError("--continue needs --from and --to".into()));
    };
    if from >= to {
        return Err(CliError(format!(
            "--from {from} must be below --to {to} (cannot continue over that window)"
        )));
    }
    let (bs, mut notes) = branches(&cfg, pi, (from, to), a.n).map_err(|e| CliError(e.0))?;
    let beyond = bs
        .iter()
        .filter_map(|b| match b.end {
            Some(crate::orbit::BranchEnd::AmplitudeBound { amplitude }) => Some(amplitude),
            _ => None,
        })
        .fold(None, |m: Option<f64>, a| Some(m.map_or(a, |m| m.max(a))));
    if let Some(a) = beyond {
        notes.push(format!(
            "not computed beyond A_psi = {a:.4} rad: a branch stopped at its amplitude bound ({LONG_BRANCH_AMPLITUDE_MAX_RAD} rad; the model's limit is |psi| < pi/2)"
        ));
    }
    let mut folds = Vec::new();
    let out_b = bs
        .iter()
        .map(|b| {
            for e in &b.events {
                let (kind, value) = match e {
                    BranchEvent::Fold { value, .. } => ("fold", value),
                    BranchEvent::PeriodDoubling { value, .. } => ("period_doubling", value),
                    BranchEvent::Torus { value, .. } => ("torus", value),
                };
                folds.push(TyreBranchEvent {
                    kind,
                    estimate: *value,
                });
            }
            let points = b
                .points
                .iter()
                .map(|q| TyreBranchPoint {
                    v_m_per_s: q.params[param::V],
                    l_m: q.params[param::L],
                    frequency_hz: 1.0 / q.period_s,
                    amplitude_psi_rad: q.amplitude[0],
                    stable: q.stable,
                    floquet_max_abs: q.floquet_max_abs,
                })
                .collect();
            TyreBranch {
                points,
                end: b.end.as_ref().map(|e| e.to_string()),
            }
        })
        .collect();
    Ok(to_json(&CyclesOutput::TyreBranches(TyreBranches {
        point: point_out(&cfg),
        branches: out_b,
        folds,
        not_computed_beyond_rad: beyond,
        notes,
    })))
}

/// How the senses are decided, in the output.
const SENSE_RULE: &str = "sense: the sign of the first Lyapunov coefficient l1 (> 0 subcritical, < 0 supercritical; undecided where |l1| <= l1_error, its mesh difference); branch_sense: the side of the branch's orbit at A_psi ~ 0.04 rad (towards the linearly unstable side: supercritical; the stable side: subcritical)";

/// The parameter of `shimmy criticality --vary`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum VaryArg {
    /// Towing speed v [m/s].
    V,
    /// Caster length l [m].
    L,
}

/// `shimmy criticality`.
#[derive(Args, Debug)]
pub struct CriticalityArgs {
    /// string | steer.
    #[arg(long, value_enum, default_value = "string")]
    pub model: ModelArg,
    /// A..K (Table 4.2), M1..M4, S1..S4, Q; default A.
    #[arg(long)]
    pub preset: Option<String>,
    /// Towing speed v [m/s].
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub v: Option<f64>,
    /// Caster length l [m].
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub l: Option<f64>,
    #[command(flatten)]
    pub tyre: TyreFlags,
    /// The parameter along which the Hopf points are searched.
    #[arg(long, value_enum, default_value = "l")]
    pub vary: VaryArg,
    /// Window start (along --vary).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// Window end (along --vary).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Samples of the window (≤ 400).
    #[arg(long, value_parser = positive, default_value_t = 40)]
    pub samples: usize,
    /// Chart mode: damping ratio ζ of the dimensionless chart (4.37)–(4.78).
    #[arg(long = "zeta", value_parser = finite, allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// Chart mode: relaxation length Σ = σ/a.
    #[arg(long = "Sigma", value_parser = finite, allow_hyphen_values = true)]
    pub sigma_dimless: Option<f64>,
    /// Chart mode (steer): steering spring K = k_t/(2a³k).
    #[arg(long = "K", value_parser = finite, allow_hyphen_values = true)]
    pub k_dimless: Option<f64>,
    /// Chart mode (steer): shimmy damper B = b_t/(2a³b).
    #[arg(long = "B", value_parser = finite, allow_hyphen_values = true)]
    pub b_dimless: Option<f64>,
    /// Chart mode: the (V, L) window whose Hopf boundaries are classified.
    #[command(flatten)]
    pub window: Window,
    /// Chart mode: points spread along the Hopf curves (≤ 400).
    #[arg(long, value_parser = positive, default_value_t = 50)]
    pub points: usize,
    /// Chart mode: also follow each subcritical point's branch to its fold, and report the
    /// bistable zones (linearly stable, with a stable cycle) between the Hopf curve and the folds.
    #[arg(long)]
    pub folds: bool,
    /// Chart mode on the rig's (v, l) plane (Table 5.4, J_A(l) of (5.1), string with steering) with
    /// this added inertia J_A+ [kg m²]; --V-min/--V-max are then v [m/s], --L-min/--L-max l [m].
    #[arg(long = "rig", value_parser = finite, allow_hyphen_values = true)]
    pub rig_ja_plus: Option<f64>,
}

impl CriticalityArgs {
    /// Whether the command asks for a whole chart's boundaries (any dimensionless flag).
    fn chart_mode(&self) -> bool {
        [
            self.zeta,
            self.sigma_dimless,
            self.k_dimless,
            self.b_dimless,
            self.window.v_min,
            self.window.v_max,
            self.window.l_min,
            self.window.l_max,
            self.rig_ja_plus,
        ]
        .iter()
        .any(Option::is_some)
    }
}

/// `shimmy criticality`: the Hopf points along v or l with their sense and first branch point.
pub fn criticality(a: &CriticalityArgs) -> Result<String, CliError> {
    if a.chart_mode() {
        return chart_criticality(a);
    }
    let cfg = tyre_point(a.model, a.preset.as_deref(), a.v, a.l, &a.tyre)?;
    let (from, to) = (req(a.from, "from")?, req(a.to, "to")?);
    if a.samples > 400 || from >= to {
        return Err(CliError(format!(
            "need --from < --to and --samples ≤ 400 (got {from} .. {to}, {})",
            a.samples
        )));
    }
    let pi = match a.vary {
        VaryArg::V => param::V,
        VaryArg::L => param::L,
    };
    let cs = criticalities(&cfg, pi, (from, to), a.samples).map_err(|e| CliError(e.0))?;
    let pts = cs
        .iter()
        .map(|(h, c)| {
            let frequency_hz = h.omega_rad_per_s / (2.0 * std::f64::consts::PI);
            match c {
                Ok((c, m)) => HopfSenseOut::Decided(HopfSenseDecided {
                    value: h.value,
                    frequency_hz,
                    re_dlambda_dp: h.re_dlambda_dp,
                    summary: c.summary(),
                    l1_by_mesh: [
                        MeshL1 {
                            mesh: m.mesh,
                            l1: m.l1,
                            hopf_value: h.value,
                        },
                        MeshL1 {
                            mesh: m.other_mesh,
                            l1: m.l1_other,
                            hopf_value: m.hopf_other,
                        },
                    ],
                    note: (c.agree() == Some(false))
                        .then_some("the normal form and the branch disagree on the sense"),
                }),
                Err(e) => HopfSenseOut::Failed(HopfSenseFailed {
                    value: h.value,
                    frequency_hz,
                    re_dlambda_dp: h.re_dlambda_dp,
                    sense: None,
                    error: e.to_string(),
                }),
            }
        })
        .collect();
    Ok(to_json(&CriticalityOutput::Line(LineCriticality {
        point: point_out(&cfg),
        vary: if pi == param::V { "v" } else { "l" },
        hopf: pts,
        sense_rule: SENSE_RULE,
    })))
}

/// `shimmy criticality --zeta … --Sigma … --V-min … --V-max … --L-min … --L-max …`: the sense of
/// `--points` points along the Hopf boundaries of the dimensionless (V, L) chart, each on a
/// dimensional tyre of Table 4.1 (a = 0.0395 m, k = 62600 N/m², ω_n = 4π rad/s; `--a`, `--k`
/// override a and k) at `--mesh` intervals ([`crate::orbit::chart_sense`]).
fn chart_criticality(a: &CriticalityArgs) -> Result<String, CliError> {
    if a.preset.is_some() || a.v.is_some() || a.l.is_some() || a.from.is_some() || a.to.is_some() {
        return Err(CliError(
            "chart mode (--zeta/--Sigma/--K/--B/--V-min…) reads a dimensionless point and window; \
             leave out --preset, --v, --l, --from and --to"
                .into(),
        ));
    }
    if let Some(extra) = a.rig_ja_plus {
        return rig_chart_criticality(a, extra);
    }
    let point = Point {
        model: Some(a.model),
        zeta: a.zeta,
        sigma: a.sigma_dimless,
        k: a.k_dimless,
        b: a.b_dimless,
        ..Point::default()
    };
    let base = point.params(false)?;
    let (v_range, l_range) = a.window.get()?;
    let mut spec = ChartSenseSpec::new(base, v_range, l_range, a.points);
    if let Some(m) = a.tyre.mesh {
        spec.mesh = m;
    }
    if let Some(x) = a.tyre.set.a {
        spec.half_contact_m = x;
    }
    if let Some(x) = a.tyre.set.k {
        spec.stiffness_n_per_m2 = x;
    }
    spec.folds = a.folds;
    let pts = chart_senses(&spec)?;
    let (bautin, bautin_failed) = bautin_points(&spec, &pts)?;
    Ok(to_json(&CriticalityOutput::Chart(ChartCriticality {
        model: base.kind.name(),
        params: base,
        window: ChartWindow {
            v: [v_range.0, v_range.1],
            l: [l_range.0, l_range.1],
        },
        tyre: ChartTyre {
            a_m: spec.half_contact_m,
            k_n_per_m2: spec.stiffness_n_per_m2,
            omega_n_rad_per_s: spec.omega_n_rad_per_s,
            mesh: spec.mesh,
        },
        senses: senses(pts, bautin, bautin_failed),
    })))
}

/// `shimmy criticality --rig J_A+ --V-min … --V-max … --L-min … --L-max …`: the sense of
/// `--points` points of the rig's (v, l) chart's Hopf boundaries ([`crate::orbit::plane_sense`]).
fn rig_chart_criticality(a: &CriticalityArgs, extra: f64) -> Result<String, CliError> {
    if !(0.0..=100.0).contains(&extra) {
        return Err(CliError(format!(
            "--rig {extra}: J_A+ must be in 0..100 kg m²"
        )));
    }
    if [a.zeta, a.sigma_dimless, a.k_dimless, a.b_dimless]
        .iter()
        .any(Option::is_some)
        || a.tyre.set.a.is_some()
        || a.tyre.set.k.is_some()
    {
        return Err(CliError(
            "--rig charts the Table 5.4 rig: leave out --zeta, --Sigma, --K, --B, --a and --k"
                .into(),
        ));
    }
    let (v_range, l_range) = a.window.get()?;
    let mut spec = PlaneSenseSpec::new(DimensionalPlane::rig(extra), v_range, l_range, a.points);
    if let Some(m) = a.tyre.mesh {
        spec.mesh = m;
    }
    spec.folds = a.folds;
    let pts = plane_senses(&spec)?;
    let (bautin, bautin_failed) = run_to_end(BautinSearch::for_plane(&spec, &pts));
    Ok(to_json(&CriticalityOutput::RigChart(RigChartCriticality {
        model: "steer",
        rig: RigSetting {
            extra_inertia_kgm2: extra,
            mesh: spec.mesh,
            rows: spec.rows,
        },
        window: RigWindow {
            v_m_per_s: [v_range.0, v_range.1],
            l_m: [l_range.0, l_range.1],
        },
        units: "points' V is v [m/s], L is l [m]; hopf_value and fold values are v [m/s]",
        senses: senses(pts, bautin, bautin_failed),
    })))
}

/// The senses of a chart: the points, the counts, the bistable zones, the Bautin points and a
/// note when the window holds no Hopf boundary.
fn senses(
    pts: Vec<SensePoint>,
    bautin: Vec<crate::orbit::bautin::BautinPoint>,
    bautin_failed: Vec<crate::orbit::sense_error::BracketFailure>,
) -> Senses {
    let count = |s: Sense| pts.iter().filter(|p| p.sense == Some(s)).count();
    let zones: Vec<Vec<[f64; 2]>> = bistable_zones(&pts).into_iter().map(|p| p.0).collect();
    Senses {
        supercritical: count(Sense::Supercritical),
        subcritical: count(Sense::Subcritical),
        failed: pts.iter().filter(|p| p.sense.is_none()).count(),
        bistable_zones: zones,
        sense_rule: SENSE_RULE,
        note: pts.is_empty().then_some(
            "no Hopf boundary of the linear theory was traced in this window (it holds none, or it \
             is so wide that the tracer's grid misses the islands: narrow it)",
        ),
        points: pts,
        bautin,
        bautin_failed: bautin_failed.iter().map(ToString::to_string).collect(),
    }
}
