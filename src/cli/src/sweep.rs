//! `shimmy sweep`: brute-force speed sweeps of the tyre simulation, up and down, with the unstable
//! branch as the edge of straight rolling's basin (issue 10; the seed's Fig 5.23c).

use super::args::{CliError, finite, positive};
use super::simulate::FrictionFlags;
use super::tyre_args::{TyreFlags, rig_config, tyre_point};
use super::tyre_orbits::VaryArg;
use crate::model::ModelKind;
use crate::output::common::finite_or_null;
use crate::output::sweep::{
    EdgePointOut, LinearPoint, SlidingOut, SweepOutput, SweepPointOut, SweepSetting,
};
use crate::output::to_json;
use crate::sim::sweep::{SweepJob, SweepPoint, SweepResult, SweepSpec, Swept};
use crate::sim::tyre::{Friction, TyreSimConfig};
use clap::Args;

/// `shimmy sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// rig (Table 5.4 with J_A(l) of (5.1)), M1..M4, S1..S4, Q, or a Table 4.2 point A..K.
    #[arg(long, default_value = "rig")]
    pub preset: String,
    /// The rig's added inertia J_A+ [kg m²] of (5.1) (rig presets; default: the point's, 0 for `rig`).
    #[arg(long = "JA-plus", value_parser = finite, allow_hyphen_values = true)]
    pub ja_plus: Option<f64>,
    /// Caster length l [m] (required with --preset rig).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub l: Option<f64>,
    #[command(flatten)]
    pub tyre: TyreFlags,
    #[command(flatten)]
    pub friction: FrictionFlags,
    /// The swept parameter: the towing speed v, or the caster length l at the speed `--v` (on the
    /// rig J_A follows l by (5.1)).
    #[arg(long, value_enum, default_value = "v")]
    pub vary: VaryArg,
    /// The speed held while l is swept [m/s] (required with --vary l).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub v: Option<f64>,
    /// Lowest value of the swept parameter (m/s, or m with --vary l).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub from: f64,
    /// Highest value of the swept parameter.
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub to: f64,
    /// Values, equally spaced including both ends (≤ 400).
    #[arg(long, value_parser = positive, default_value_t = 15)]
    pub n: usize,
    /// Most simulated time per speed and per bisection run [s].
    #[arg(long = "max-time", value_parser = finite, allow_hyphen_values = true, default_value_t = 60.0)]
    pub max_time: f64,
    /// Relative tolerance of the bisection on the initial kick.
    #[arg(long = "bisect-tol", value_parser = finite, allow_hyphen_values = true, default_value_t = 0.01)]
    pub bisect_tol: f64,
    /// Skip the bisection (no unstable branch).
    #[arg(long = "no-unstable")]
    pub no_unstable: bool,
}

/// The first point's configuration and the linear model, from the preset and flags: speed
/// `v_m_per_s`, caster `l_m` (none: the preset's).
fn sweep_config(
    a: &SweepArgs,
    v_m_per_s: f64,
    l_m: Option<f64>,
) -> Result<(TyreSimConfig, ModelKind, bool), CliError> {
    let name = a.preset.as_str();
    let rig = rig_config(name, v_m_per_s, l_m, a.ja_plus, &a.tyre)?;
    let is_rig = rig.is_some();
    let (mut cfg, kind) = match rig {
        Some(mut cfg) => {
            // chapter 5's runs start with ψ̇(0) = −0.1 rad/s
            cfg.psi_dot0_rad_per_s = -0.1;
            (cfg, ModelKind::Steer)
        }
        None => {
            let cfg = tyre_point(
                super::args::ModelArg::String,
                Some(name),
                Some(v_m_per_s),
                l_m,
                &a.tyre,
            )?;
            (cfg, ModelKind::String)
        }
    };
    cfg.friction = a.friction.friction(if is_rig {
        Friction::rig()
    } else {
        Friction::fig_4_17()
    });
    cfg.validate().map_err(|e| CliError(e.0))?;
    Ok((cfg, kind, is_rig))
}

/// The spec a command line describes.
pub fn sweep_spec(a: &SweepArgs) -> Result<SweepSpec, CliError> {
    let mut spec = match a.vary {
        VaryArg::V => {
            if a.v.is_some() {
                return Err(CliError(
                    "--v holds the speed while l is swept (--vary l); a speed sweep takes --from/--to"
                        .into(),
                ));
            }
            let (cfg, kind, _) = sweep_config(a, a.from, a.l)?;
            SweepSpec::new(cfg, kind, (a.from, a.to), a.n)
        }
        VaryArg::L => {
            let v =
                a.v.ok_or_else(|| CliError("--vary l needs the speed held, --v V [m/s]".into()))?;
            if a.l.is_some() {
                return Err(CliError(
                    "--vary l sweeps l over --from/--to: drop --l".into(),
                ));
            }
            let (cfg, kind, is_rig) = sweep_config(a, v, Some(a.from))?;
            // on the rig J_A follows l by (5.1) with the point's J_A+, unless --JA fixed it
            let extra = (is_rig && a.tyre.set.ja.is_none()).then(|| {
                crate::model::presets::Presets::get()
                    .rig
                    .extra_inertia_kgm2(&cfg.tyre)
            });
            SweepSpec::caster(cfg, kind, (a.from, a.to), a.n, extra)
        }
    };
    spec.settle.max_time_s = a.max_time;
    spec.bisect_rel_tol = a.bisect_tol;
    spec.bisect = !a.no_unstable;
    spec.validate().map_err(|e| CliError(e.to_string()))?;
    Ok(spec)
}

fn point_out(p: &SweepPoint) -> SweepPointOut {
    SweepPointOut {
        v_m_per_s: p.v_m_per_s,
        l_m: p.l_m,
        sweep: p.direction.name(),
        amplitude_psi_rad: finite_or_null(p.amplitude_psi_rad),
        frequency_hz: p.frequency_hz.and_then(finite_or_null),
        mean_sliding_power_w: finite_or_null(p.mean_sliding_power_w),
        settled: p.settled,
        outcome: p.outcome,
        note: p.note.clone(),
        simulated_s: p.simulated_s,
    }
}

/// The output of a sweep's result.
pub fn result_output(spec: &SweepSpec, r: &SweepResult) -> SweepOutput {
    let t = &spec.base.tyre;
    SweepOutput {
        setting: SweepSetting {
            vary: match spec.swept {
                Swept::Speed => "v",
                Swept::Caster { .. } => "l",
            },
            v_m_per_s: t.speed_m_per_s,
            l_m: t.caster_m,
            j_a_kgm2: t.inertia_kgm2,
            mesh: spec.base.mesh,
            sliding: spec.base.friction.map(|f| SlidingOut {
                f_z_n: f.normal_load_n,
                mu_s: f.mu_static,
                mu_d: f.mu_dynamic,
                method: format!("{:?}", f.method),
            }),
            max_time_per_speed_s: spec.settle.max_time_s,
        },
        points: r.points.iter().map(point_out).collect(),
        unstable: r
            .unstable
            .iter()
            .map(|e| EdgePointOut {
                v_m_per_s: e.v_m_per_s,
                l_m: e.l_m,
                amplitude_psi_rad: finite_or_null(e.amplitude_psi_rad),
                kick_decays_rad_per_s: e.kick_decays_rad_per_s,
                kick_grows_rad_per_s: e.kick_grows_rad_per_s,
                cycle_amplitude_psi_rad: finite_or_null(e.cycle_amplitude_psi_rad),
            })
            .collect(),
        linear: r
            .linear
            .iter()
            .map(|&(x, s)| {
                let c = spec.at(x);
                LinearPoint {
                    v_m_per_s: c.tyre.speed_m_per_s,
                    l_m: c.tyre.caster_m,
                    straight_rolling_stable: s,
                }
            })
            .collect(),
        notes: r.notes.clone(),
    }
}

/// `shimmy sweep`.
pub fn sweep(a: &SweepArgs) -> Result<String, CliError> {
    let spec = sweep_spec(a)?;
    let job = SweepJob::new(&spec).map_err(|e| CliError(e.to_string()))?;
    Ok(to_json(&result_output(&spec, &job.run())))
}
