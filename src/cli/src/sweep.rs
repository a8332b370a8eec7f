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
use crate::sim::sweep::{SweepJob, SweepPoint, SweepResult, SweepSpec};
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
    /// The swept parameter (the towing speed v).
    #[arg(long, value_enum, default_value = "v")]
    pub vary: VaryArg,
    /// Lowest speed [m/s].
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub from: f64,
    /// Highest speed [m/s].
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub to: f64,
    /// Speeds, equally spaced including both ends (≤ 400).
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

/// The first speed's configuration and the linear model, from the preset and flags.
fn sweep_config(a: &SweepArgs) -> Result<(TyreSimConfig, ModelKind), CliError> {
    let name = a.preset.as_str();
    let rig = rig_config(name, a.from, a.l, a.ja_plus, &a.tyre)?;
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
                Some(a.from),
                a.l,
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
    Ok((cfg, kind))
}

/// The spec a command line describes.
pub fn sweep_spec(a: &SweepArgs) -> Result<SweepSpec, CliError> {
    if a.vary != VaryArg::V {
        return Err(CliError(
            "--vary l is not swept yet: the sweep varies the towing speed (--vary v)".into(),
        ));
    }
    let (cfg, kind) = sweep_config(a)?;
    let mut spec = SweepSpec::new(cfg, kind, (a.from, a.to), a.n);
    spec.settle.max_time_s = a.max_time;
    spec.bisect_rel_tol = a.bisect_tol;
    spec.bisect = !a.no_unstable;
    spec.validate().map_err(|e| CliError(e.to_string()))?;
    Ok(spec)
}

fn point_out(p: &SweepPoint) -> SweepPointOut {
    SweepPointOut {
        v_m_per_s: p.v_m_per_s,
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
                amplitude_psi_rad: finite_or_null(e.amplitude_psi_rad),
                kick_decays_rad_per_s: e.kick_decays_rad_per_s,
                kick_grows_rad_per_s: e.kick_grows_rad_per_s,
                cycle_amplitude_psi_rad: finite_or_null(e.cycle_amplitude_psi_rad),
            })
            .collect(),
        linear: r
            .linear
            .iter()
            .map(|&(v, s)| LinearPoint {
                v_m_per_s: v,
                straight_rolling_stable: s,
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
