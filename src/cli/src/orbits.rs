//! The nonlinear commands of the rigid wheel (seed sec. 3.3–3.4): `shimmy cycles` (every
//! periodic orbit at a point, or branches with `--continue`), `shimmy folds` (the (v, l) chart of
//! Fig 3.8: fold curves, Hopf boundary with its sense, the bistable region) and `shimmy hopf`
//! (Δ, the sense, ζ_cr and the Hopf amplitude estimate of (3.34)–(3.41)).

use super::args::{CliError, ModelArg, finite, positive};
use super::orbit_args::{ContinueArg, CyclesArgs, TrolleyPoint};
use crate::job::fold_chart_on_threads;
use crate::model::TrolleyDimensional;
use crate::orbit::BranchEvent;
use crate::orbit::branches_job::{self, BranchesJob};
use crate::orbit::fold_chart::FoldChartSpec;
use crate::orbit::rigid::param;
use crate::orbit::trolley::hopf_report;
use crate::output::cycles::{
    CyclesOutput, RigidBranch, RigidBranchEvent, RigidBranchPoint, RigidBranches, RigidCycles,
    TrolleyPointOut,
};
use crate::output::folds::{
    BistableRegion, FoldCurveOut, FoldPointOut, FoldsHopfPoint, FoldsOutput, VlPoint,
};
use crate::output::hopf::HopfOutput;
use crate::output::to_json;
use clap::Args;

/// `shimmy cycles`: every periodic orbit at the point (branches in l through it, from the Hopf
/// point and from simulated cycles), or `--continue` branches with their folds.
pub fn cycles(a: &CyclesArgs) -> Result<String, CliError> {
    if matches!(a.point.model, ModelArg::String | ModelArg::Steer) {
        return super::tyre_orbits::cycles(a);
    }
    if a.ja_plus.is_some() {
        return Err(CliError(
            "--JA-plus belongs to the tyre rig (--model steer --preset rig, M1–M4, S1–S4, Q)"
                .into(),
        ));
    }
    let t = a.point.trolley()?;
    if a.n > 5000 {
        return Err(CliError(format!("--n {} is above the bound 5000", a.n)));
    }
    let Some(which) = a.continue_in else {
        if a.from.is_some() || a.to.is_some() {
            return Err(CliError("--from/--to need --continue v|l|bl".into()));
        }
        let job = BranchesJob::new(t, param::L, 0.001, (3.0 * t.caster_m).clamp(0.3, 2.0), a.n)
            .map_err(|e| CliError(e.0))?;
        let mut job = job;
        while job.step() {}
        // the rigid wheel's branches carry no amplitude bound (they run to |psi| → pi/2); one
        // that stopped at a bound would hide the orbits beyond it, so it is reported
        let beyond = job
            .branches()
            .iter()
            .filter_map(|b| match b.end {
                Some(crate::orbit::BranchEnd::AmplitudeBound { amplitude }) => Some(amplitude),
                _ => None,
            })
            .fold(None, |m: Option<f64>, a| Some(m.map_or(a, |m| m.max(a))));
        let mut notes = job.notes().to_vec();
        if let Some(a) = beyond {
            notes.push(format!(
                "not computed beyond A_psi = {a:.4} rad: a branch stopped at its amplitude bound"
            ));
        }
        let cycles = job.cycles_here().iter().map(|(_, r)| *r).collect();
        return Ok(to_json(&CyclesOutput::RigidPoint(RigidCycles {
            point: point_out(&t),
            cycles,
            found_by: "branches in l over the window from the Hopf point and through the cycles that simulations from psi0 = 1.0 and 1.4 rad settle on (Newton from their last crossing of psi = 0), each crossing of the point refined by Newton",
            not_computed_beyond_rad: beyond,
            notes,
        })));
    };
    let p = match which {
        ContinueArg::V => param::V,
        ContinueArg::L => param::L,
        ContinueArg::Bl => param::BL,
    };
    let (Some(from), Some(to)) = (a.from, a.to) else {
        return Err(CliError("--continue needs --from and --to".into()));
    };
    let (bs, notes) = branches_job::branches(&t, p, from, to, a.n).map_err(|e| CliError(e.0))?;
    let mut folds = Vec::new();
    let branches = bs
        .iter()
        .map(|b| {
            for e in &b.events {
                let (kind, value) = match e {
                    BranchEvent::Fold { value, .. } => ("fold", value),
                    BranchEvent::PeriodDoubling { value, .. } => ("period_doubling", value),
                    BranchEvent::Torus { value, .. } => ("torus", value),
                };
                let refined = match e {
                    BranchEvent::Fold { .. } => crate::orbit::fold::refine_fold(b, e)
                        .ok()
                        .map(|f| f.params[p]),
                    _ => None,
                };
                folds.push(RigidBranchEvent {
                    kind,
                    estimate: *value,
                    refined,
                });
            }
            let points = b
                .points
                .iter()
                .map(|q| RigidBranchPoint {
                    v_m_per_s: q.params[param::V],
                    l_m: q.params[param::L],
                    bl_ns_per_m: q.params[param::BL],
                    frequency_hz: 1.0 / q.period_s,
                    amplitude_psi_rad: q.amplitude[0],
                    stable: q.stable,
                })
                .collect();
            RigidBranch {
                points,
                end: b.end.as_ref().map(|e| e.to_string()),
            }
        })
        .collect();
    Ok(to_json(&CyclesOutput::RigidBranches(RigidBranches {
        point: point_out(&t),
        branches,
        folds,
        notes,
    })))
}

fn point_out(t: &TrolleyDimensional) -> TrolleyPointOut {
    TrolleyPointOut {
        v_m_per_s: t.speed_m_per_s,
        l_m: t.caster_m,
        bl_ns_per_m: t.lateral_damping_ns_per_m,
        kl_n_per_m: t.lateral_stiffness_n_per_m,
    }
}

/// `shimmy folds`.
#[derive(Args, Debug)]
pub struct FoldsArgs {
    /// The model (rigid only).
    #[arg(long, value_enum, default_value = "rigid")]
    pub model: ModelArg,
    /// Lateral damping b_l [N s/m].
    #[arg(long, value_parser = finite, allow_hyphen_values = true, default_value_t = 0.5)]
    pub bl: f64,
    /// Lateral stiffness k_l [N/m].
    #[arg(long, value_parser = finite, allow_hyphen_values = true, default_value_t = 100.0)]
    pub kl: f64,
    /// Speed window [m/s].
    #[arg(long = "v-min", value_parser = finite, allow_hyphen_values = true, default_value_t = 0.05)]
    pub v_min: f64,
    /// Speed window [m/s].
    #[arg(long = "v-max", value_parser = finite, allow_hyphen_values = true, default_value_t = 8.0)]
    pub v_max: f64,
    /// Caster window [m].
    #[arg(long = "l-min", value_parser = finite, allow_hyphen_values = true, default_value_t = 0.001)]
    pub l_min: f64,
    /// Caster window [m].
    #[arg(long = "l-max", value_parser = finite, allow_hyphen_values = true, default_value_t = 0.1)]
    pub l_max: f64,
    /// Columns of v for the Hopf boundary and the region.
    #[arg(long, value_parser = positive, default_value_t = 40)]
    pub columns: usize,
}

/// `shimmy folds`: the fold curves of cycles, the Hopf boundary with its sense and the bistable
/// region (Fig 3.8) in (v, l).
pub fn folds(a: &FoldsArgs) -> Result<String, CliError> {
    if a.model != ModelArg::Rigid {
        return Err(CliError(
            "fold curves are computed for --model rigid only so far".into(),
        ));
    }
    let spec = FoldChartSpec {
        bl_ns_per_m: a.bl,
        kl_n_per_m: a.kl,
        v_m_per_s: (a.v_min, a.v_max),
        l_m: (a.l_min, a.l_max),
        columns: a.columns,
        ..FoldChartSpec::fig_3_8(a.bl)
    };
    // the chart's parts on every core: the same chart as one thread's, bit for bit
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let chart = fold_chart_on_threads(spec, threads).map_err(|e| CliError(e.to_string()))?;
    let folds = chart
        .folds
        .iter()
        .map(|c| FoldCurveOut {
            points: c
                .points
                .iter()
                .map(|p| FoldPointOut {
                    v_m_per_s: p.params[param::V],
                    l_m: p.params[param::L],
                    period_s: p.period_s,
                })
                .collect(),
            end: c.end.to_string(),
            bautin: c
                .bautin
                .iter()
                .map(|p| VlPoint {
                    v_m_per_s: p.params[param::V],
                    l_m: p.params[param::L],
                })
                .collect(),
        })
        .collect();
    let hopf = chart
        .hopf
        .iter()
        .map(|h| FoldsHopfPoint {
            v_m_per_s: h.v_m_per_s,
            l_m: h.l_m,
            frequency_hz: h.frequency_hz,
            sense: h
                .subcritical
                .map(|s| if s { "subcritical" } else { "supercritical" }),
        })
        .collect();
    let bistable = chart
        .bistable
        .iter()
        .map(|p| BistableRegion {
            polygon: p.0.clone(),
            area_m2_per_s: p.area(),
        })
        .collect();
    Ok(to_json(&FoldsOutput {
        bl_ns_per_m: a.bl,
        kl_n_per_m: a.kl,
        hopf,
        folds,
        bistable,
        notes: chart.notes,
    }))
}

/// `shimmy hopf`.
#[derive(Args, Debug)]
pub struct HopfArgs {
    #[command(flatten)]
    pub point: TrolleyPoint,
    /// Dimensionless towing speed V (with --L --zeta --kappa --chi instead of the SI flags).
    #[arg(long = "V", value_parser = finite, allow_hyphen_values = true)]
    pub v_dimless: Option<f64>,
    /// Dimensionless caster length L.
    #[arg(long = "L", value_parser = finite, allow_hyphen_values = true)]
    pub l_dimless: Option<f64>,
    /// Damping ratio ζ.
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// κ (3.22).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub kappa: Option<f64>,
    /// χ (3.22).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub chi: Option<f64>,
}

/// `shimmy hopf`: Δ (3.34), the sense, ζ_cr (Fig 3.5), ζ_cr^est (3.36) and A_ψ (3.41).
pub fn hopf(a: &HopfArgs) -> Result<String, CliError> {
    let dimless = [a.v_dimless, a.l_dimless, a.zeta, a.kappa, a.chi];
    let (v, l, zeta, kappa, chi) = if dimless.iter().any(Option::is_some) {
        if a.point.v.is_some()
            || a.point.l.is_some()
            || a.point.bl.is_some()
            || a.point.preset.is_some()
        {
            return Err(CliError("give either --V --L --zeta --kappa --chi or the SI flags --v --l --bl --kl / --preset, not both".into()));
        }
        let t = crate::model::presets::Presets::get().trolley_kappa_chi;
        (
            a.v_dimless
                .ok_or_else(|| CliError("--V is needed".into()))?,
            a.l_dimless
                .ok_or_else(|| CliError("--L is needed".into()))?,
            a.zeta.ok_or_else(|| CliError("--zeta is needed".into()))?,
            a.kappa.unwrap_or(t.0),
            a.chi.unwrap_or(t.1),
        )
    } else {
        let t = a.point.trolley()?;
        let p = t.to_params()?;
        (p.v, p.l, p.zeta, p.kappa, p.chi)
    };
    let ok = [v, l, zeta, kappa, chi].iter().all(|x| x.is_finite())
        && v > 0.0
        && v <= 1e4
        && l > 0.0
        && l <= 1e4
        && (0.0..1.0).contains(&zeta)
        && kappa.abs() <= 1e3
        && chi.abs() <= 1e4;
    if !ok {
        return Err(CliError(format!(
            "(V, L, ζ, κ, χ) = ({v}, {l}, {zeta}, {kappa}, {chi}): need 0 < V ≤ 1e4, 0 < L ≤ 1e4, 0 ≤ ζ < 1, |κ| ≤ 1e3, |χ| ≤ 1e4"
        )));
    }
    let r = hopf_report(v, l, zeta, kappa, chi);
    Ok(to_json(&HopfOutput {
        v,
        l,
        zeta,
        kappa,
        chi,
        l_cr: r.l_cr,
        omega_over_omega_n: r.omega,
        delta: r.delta,
        delta_seed: r.delta_seed,
        sense: r.sense,
        zeta_cr: r.zeta_cr,
        zeta_cr_est: r.zeta_cr_est,
        hopf_amplitude_psi_rad: r.amplitude_psi_rad,
    }))
}
