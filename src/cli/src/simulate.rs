//! `shimmy simulate`: the nonlinear engines from the command line — the rigid wheel (3.19) and the
//! caster with an elastic tyre (4.20), pure rolling or partially sliding (sec. 4.9).

use super::args::{CliError, ModelArg, finite, positive};
use super::tyre_args::{TailsArg, TyreOverrides};
use crate::model::presets::Presets;
use crate::model::{ModelKind, TyreDimensional};
use crate::output::common::status as status_json;
use crate::output::simulate::{
    RigidSimulation, RigidSummary, SimulateOutput, Snapshot, TyreSimulation, TyreSummary,
};
use crate::output::to_json;
use crate::sim::Status;
use crate::sim::trace::record;
use crate::sim::tyre::{
    ContactModel, Friction, Reversal, SlidingMethod, TailTransport, TyreSim, TyreSimConfig,
};
use clap::{Args, ValueEnum};

/// `--reversal`: where the no-kink condition goes when the transport speed changes sign.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum ReversalArg {
    /// To whichever edge is inflow (default).
    #[default]
    Inflow,
    /// Everything moves at the rim speed.
    Rim,
}

/// The sliding flags of the elastic tyre (sec. 4.9), shared by `simulate` and `sweep`.
#[derive(Args, Debug, Clone, Default)]
pub struct FrictionFlags {
    /// Partial sliding (4.90)–(4.95).
    #[arg(long)]
    pub sliding: bool,
    /// Sliding integrated implicitly (the reference) instead of the seed's split.
    #[arg(long, requires = "sliding")]
    pub coupled: bool,
    /// Normal load F_z [N] (with --sliding).
    #[arg(long = "Fz", value_parser = finite, allow_hyphen_values = true, requires = "sliding")]
    pub fz: Option<f64>,
    /// Static friction coefficient (with --sliding).
    #[arg(long = "mu-s", value_parser = finite, allow_hyphen_values = true, requires = "sliding")]
    pub mu_s: Option<f64>,
    /// Dynamic friction coefficient (with --sliding).
    #[arg(long = "mu-d", value_parser = finite, allow_hyphen_values = true, requires = "sliding")]
    pub mu_d: Option<f64>,
}

impl FrictionFlags {
    /// The friction these flags ask for (`None` without --sliding): `base`'s values overridden.
    pub fn friction(&self, base: Friction) -> Option<Friction> {
        self.sliding.then(|| Friction {
            normal_load_n: self.fz.unwrap_or(base.normal_load_n),
            mu_static: self.mu_s.unwrap_or(base.mu_static),
            mu_dynamic: self.mu_d.unwrap_or(base.mu_dynamic),
            method: if self.coupled {
                SlidingMethod::Coupled
            } else {
                SlidingMethod::Split
            },
        })
    }
}

/// `shimmy simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// rigid: (3.19); brush | string | steer: the elastic tyre (4.20) (default string).
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// Tyres: A..K (Table 4.2), M1..M4, S1..S4 (Table 5.5), Q (Fig 5.18), default A; rigid: B3.8.
    #[arg(long)]
    pub preset: Option<String>,
    /// Simulated time [s], in (0, 3600].
    #[arg(long = "t-end", value_parser = finite, allow_hyphen_values = true)]
    pub t_end: Option<f64>,
    /// Samples per second in the output, in (0, 1e5].
    #[arg(long = "sample-hz", value_parser = finite, allow_hyphen_values = true, default_value_t = 200.0)]
    pub sample_hz: f64,
    /// Towing speed v [m/s] (overrides the preset).
    #[arg(long = "v", value_parser = finite, allow_hyphen_values = true)]
    pub v: Option<f64>,
    /// Caster length l [m].
    #[arg(long = "l", value_parser = finite, allow_hyphen_values = true)]
    pub l: Option<f64>,
    #[command(flatten)]
    pub tyre: TyreOverrides,
    /// Rigid wheel: lateral damping b_l [N s/m].
    #[arg(long = "bl", value_parser = finite, allow_hyphen_values = true)]
    pub bl: Option<f64>,
    /// Rigid wheel: lateral stiffness k_l [N/m].
    #[arg(long = "kl", value_parser = finite, allow_hyphen_values = true)]
    pub kl: Option<f64>,
    /// Initial caster angle ψ(0) [rad].
    #[arg(long = "psi0", value_parser = finite, allow_hyphen_values = true)]
    pub psi0: Option<f64>,
    /// Initial kick dψ/dt(0) [rad/s] (default −0.1 for rig presets, −2 otherwise).
    #[arg(long = "psi-dot0", value_parser = finite, allow_hyphen_values = true)]
    pub psi_dot0: Option<f64>,
    /// Rigid wheel: initial lateral displacement q(0) [m].
    #[arg(long = "q0", value_parser = finite, allow_hyphen_values = true)]
    pub q0: Option<f64>,
    /// Time step [s] (tyres: 1 ms macro steps by default; rigid: 1e-4).
    #[arg(long = "dt", value_parser = finite, allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Mesh intervals of the contact patch (tyres).
    #[arg(long, value_parser = positive, default_value_t = 100)]
    pub mesh: usize,
    /// Tail transport reading (tyres).
    #[arg(long, value_enum, default_value_t)]
    pub tails: TailsArg,
    /// Transport reversal reading (tyres).
    #[arg(long, value_enum, default_value_t)]
    pub reversal: ReversalArg,
    #[command(flatten)]
    pub friction: FrictionFlags,
    /// Rigid wheel: the third-order truncation (3.23).
    #[arg(long)]
    pub cubic: bool,
    /// CSV of the samples instead of JSON (tyres).
    #[arg(long)]
    pub csv: bool,
}

/// `shimmy simulate`.
pub fn simulate(a: &SimulateArgs) -> Result<String, CliError> {
    if a.model == Some(ModelArg::Rigid) {
        let tyre_only = [
            ("mesh", a.mesh != 100),
            ("tails", a.tails != TailsArg::Edge),
            ("reversal", a.reversal != ReversalArg::Inflow),
            ("sliding", a.friction.sliding),
            ("csv", a.csv),
        ];
        let set = a.tyre.given().into_iter().find(|(_, x)| x.is_some());
        let flag = set
            .map(|(n, _)| n)
            .or_else(|| tyre_only.iter().find(|f| f.1).map(|f| f.0));
        if let Some(flag) = flag {
            return Err(CliError(format!(
                "--{flag} is a flag of the elastic tyre; --model rigid (3.19) reads --v --l --bl --kl \
                 --psi0 --psi-dot0 --q0 --dt --cubic"
            )));
        }
        return simulate_rigid(a);
    }
    for (flag, given) in [
        ("bl", a.bl.is_some()),
        ("kl", a.kl.is_some()),
        ("q0", a.q0.is_some()),
        ("cubic", a.cubic),
    ] {
        if given {
            return Err(CliError(format!(
                "--{flag} is a flag of the rigid wheel (--model rigid)"
            )));
        }
    }
    let kind = super::args::model_for(a.model, a.preset.as_deref(), ModelKind::String)?;
    simulate_tyre(a, kind)
}

fn t_end_and_rate(a: &SimulateArgs) -> Result<(f64, f64), CliError> {
    let t_end = super::args::req(a.t_end, "t-end")?;
    if !(t_end > 0.0 && t_end <= 3600.0) {
        return Err(CliError("--t-end must be in (0, 3600] s".into()));
    }
    let sample_hz = a.sample_hz;
    if !(sample_hz > 0.0 && sample_hz <= 1e5) {
        return Err(CliError("--sample-hz must be in (0, 1e5]".into()));
    }
    Ok((t_end, sample_hz))
}

/// The tyre configuration a command line describes: `--preset` (Table 4.2 A–K, Table 5.5 M1–M4,
/// S1–S4, Fig 5.18 Q; default A), then the dimensional flags, the options and the initial kick.
pub fn tyre_config(a: &SimulateArgs, kind: ModelKind) -> Result<TyreSimConfig, CliError> {
    let ps = Presets::get();
    let name = a.preset.as_deref().unwrap_or("A");
    let preset = ps
        .tyre(name)
        .ok_or_else(|| CliError(format!("unknown --preset `{name}` (A–K, M1–M4, S1–S4, Q)")))?;
    let rig = preset.is_rig();
    let mut t: TyreDimensional = preset.tyre;
    t.speed_m_per_s = a.v.unwrap_or(t.speed_m_per_s);
    t.caster_m = a.l.unwrap_or(t.caster_m);
    a.tyre.apply(&mut t);
    let mut cfg = TyreSimConfig::new(t);
    cfg.contact = if kind == ModelKind::Brush {
        ContactModel::Brush
    } else {
        ContactModel::String
    };
    // Chapter 5's runs start with ψ̇(0) = −0.1 rad/s, chapter 4's with −2 rad/s.
    cfg.psi_dot0_rad_per_s = a.psi_dot0.unwrap_or(if rig { -0.1 } else { -2.0 });
    cfg.psi0_rad = a.psi0.unwrap_or(0.0);
    cfg.mesh = a.mesh;
    cfg.dt_s = a.dt.unwrap_or(cfg.dt_s);
    cfg.tails = match a.tails {
        TailsArg::Rim => TailTransport::Rim,
        TailsArg::Local => TailTransport::TailLocal,
        TailsArg::Edge => TailTransport::Edge,
        TailsArg::Straight => TailTransport::Straight,
    };
    cfg.reversal = match a.reversal {
        ReversalArg::Inflow => Reversal::InflowEdge,
        ReversalArg::Rim => Reversal::RimSpeed,
    };
    cfg.friction = a.friction.friction(if rig {
        Friction::rig()
    } else {
        Friction::fig_4_17()
    });
    cfg.validate().map_err(|e| CliError(e.to_string()))?;
    Ok(cfg)
}

/// `shimmy simulate --model brush|string|steer`.
fn simulate_tyre(a: &SimulateArgs, kind: ModelKind) -> Result<String, CliError> {
    let cfg = tyre_config(a, kind)?;
    let (t_end, sample_hz) = t_end_and_rate(a)?;
    let mut sim = TyreSim::new(cfg).map_err(|e| CliError(e.to_string()))?;
    let every = ((1.0 / sample_hz) / cfg.dt_s).round().max(1.0) as u64;
    let (status, trace) = record(&mut sim, t_end, every);
    let (status_s, reason) = status_json(&status);
    let summary = trace.summary();
    if a.csv {
        return Ok(trace.to_csv());
    }
    let line = sim.line();
    let x_snap: Vec<f64> = (0..=120)
        .map(|j| -3.0 * line.a + 4.5 * line.a * j as f64 / 120.0)
        .collect();
    let q_snap: Vec<f64> = x_snap.iter().map(|&x| sim.deformation_at_m(x)).collect();
    Ok(to_json(&SimulateOutput::Tyre(TyreSimulation {
        model: kind.name(),
        status: status_s,
        reason,
        settled: matches!(status, Status::Settled { .. }),
        summary: summary.map(|s| TyreSummary {
            psi_final_rad: s.psi_final_rad,
            amplitude_psi_rad: s.amplitude_rad,
            // the keys before units were in the names: aliases for one release
            psi_final: s.psi_final_rad,
            amplitude: s.amplitude_rad,
            frequency_hz: s.frequency_hz,
            max_deformation_m: s.max_deformation_m,
            max_tangential_acceleration_m_per_s2: s.max_tangential_acceleration_m_per_s2,
            mean_sliding_power_w: s.mean_sliding_power_w,
        }),
        t_end: sim.t(),
        energy_residual_j: sim.caster_energy_residual_j(),
        sliding_heat_j: sim.sliding_heat_j(),
        steps: sim.step_counts().0,
        substeps: sim.step_counts().1,
        snapshot: Snapshot {
            x_m: x_snap,
            q_m: q_snap,
        },
        t: trace.t_s,
        psi: trace.psi_rad,
    })))
}

/// `shimmy simulate --model rigid`: the rigid wheel (3.19).
fn simulate_rigid(a: &SimulateArgs) -> Result<String, CliError> {
    use crate::sim::rigid::RigidSim;
    use crate::sim::signal::SettledMotion;
    let ps = Presets::get();
    // Table 3.1 with the inferred k_l = 100 N/m; `--preset B3.8` is point B of Fig 3.8
    // (v = 3 m/s, l = 0.1 m, b_l = 0.5 N s/m) with the χ-consistent J_wy.
    let mut t = crate::model::TrolleyDimensional {
        wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2,
        ..ps.trolley
    };
    match a.preset.as_deref() {
        None => {}
        Some(p) if p.eq_ignore_ascii_case("B3.8") => {
            t.speed_m_per_s = 3.0;
            t.caster_m = 0.1;
            t.lateral_damping_ns_per_m = 0.5;
        }
        Some(p) => {
            return Err(CliError(format!(
                "unknown rigid-wheel --preset `{p}` (B3.8)"
            )));
        }
    }
    for (given, slot) in [
        (a.v, &mut t.speed_m_per_s as &mut f64),
        (a.l, &mut t.caster_m),
        (a.bl, &mut t.lateral_damping_ns_per_m),
        (a.kl, &mut t.lateral_stiffness_n_per_m),
    ] {
        if let Some(x) = given {
            *slot = x;
        }
    }
    let y0 = [
        a.psi0.unwrap_or(0.0),
        a.psi_dot0.unwrap_or(-2.0),
        a.q0.unwrap_or(0.0),
    ];
    let (t_end, sample_hz) = t_end_and_rate(a)?;
    if a.cubic {
        return simulate_rigid_cubic(&t, y0, t_end, sample_hz);
    }
    let mut sim =
        RigidSim::new(t, y0, a.dt.unwrap_or(1e-4)).map_err(|e| CliError(e.to_string()))?;
    // streaming: memory is the samples --sample-hz asks for, not the integration steps
    let (mut ts, mut psi) = (Vec::new(), Vec::new());
    let mut motion = SettledMotion::new(0.7 * t_end);
    let mut next_sample = 0.0;
    let status = sim.run_until(t_end, |tt, y| {
        motion.push(tt, y[0]);
        if tt + 1e-12 >= next_sample {
            ts.push(tt);
            psi.push(y[0]);
            next_sample += 1.0 / sample_hz;
        }
    });
    let settled = motion.result();
    let (status_s, reason) = status_json(&status);
    Ok(to_json(&SimulateOutput::Rigid(RigidSimulation {
        model: "rigid",
        form: None,
        status: status_s,
        reason,
        summary: RigidSummary {
            psi_final_rad: sim.state[0],
            amplitude_psi_rad: settled.map(|x| x.0),
            frequency_hz: settled.map(|x| x.1),
            q_final_m: sim.state[2],
            psi_final: sim.state[0],
            amplitude: settled.map(|x| x.0),
        },
        t: ts,
        psi,
    })))
}

/// `shimmy simulate --model rigid --cubic`: the third-order truncation (3.23) of the same trolley,
/// integrated in T = ω_n t with q/l_c and reported in seconds and metres.
fn simulate_rigid_cubic(
    t: &crate::model::TrolleyDimensional,
    y0: [f64; 3],
    t_end: f64,
    sample_hz: f64,
) -> Result<String, CliError> {
    use crate::sim::rigid_cubic::CubicRigidSim;
    use crate::sim::signal::SettledMotion;
    use crate::stability::rigid::Rigid;
    let p = t.to_params()?;
    let wn = t.omega_n_rad_per_s();
    let lc = t.caster_cg_m;
    let rigid = Rigid::of(&p);
    let dt_dimless = 1e-4 * wn;
    let mut sim = CubicRigidSim::new(rigid, p.l, [y0[0], y0[1] / wn, y0[2] / lc], dt_dimless)
        .map_err(|e| CliError(e.to_string()))?;
    let (mut ts, mut psi) = (Vec::new(), Vec::new());
    let mut motion = SettledMotion::new(0.7 * t_end);
    let mut next_sample = 0.0;
    let mut status = Status::Running;
    while sim.t / wn + 0.5 * 1e-4 < t_end {
        status = sim.step();
        if status != Status::Running {
            break;
        }
        let tt = sim.t / wn;
        motion.push(tt, sim.state[0]);
        if tt + 1e-12 >= next_sample {
            ts.push(tt);
            psi.push(sim.state[0]);
            next_sample += 1.0 / sample_hz;
        }
    }
    let settled = motion.result();
    let (status_s, reason) = status_json(&status);
    Ok(to_json(&SimulateOutput::Rigid(RigidSimulation {
        model: "rigid",
        form: Some("cubic (3.23)"),
        status: status_s,
        reason,
        summary: RigidSummary {
            psi_final_rad: sim.state[0],
            amplitude_psi_rad: settled.map(|x| x.0),
            frequency_hz: settled.map(|x| x.1),
            q_final_m: sim.state[2] * lc,
            psi_final: sim.state[0],
            amplitude: settled.map(|x| x.0),
        },
        t: ts,
        psi,
    })))
}
