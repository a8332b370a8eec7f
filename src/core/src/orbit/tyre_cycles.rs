//! The tyre's periodic orbits at a point and along Hopf points (issue 10, pure rolling): the
//! stable cycle a simulation settles on, refined by shooting; the Hopf points of the
//! semi-discretised field (4.5), (4.20) in v or l with their sense ([`super::criticality`]); the
//! branches born there.

use super::branch::{Branch, BranchSettings};
use super::criticality::Criticality;
use super::flow::FlowSettings;
use super::hopf::{HopfPoint, find_hopf_points};
use super::hopf_branches::HopfBranches;
use super::shooting::{Orbit, orbit_samples, solve_orbit};
use super::tyre::{TyreFamily, equilibrium, long_branch_settings};
use super::tyre_sense::{MeshedL1, tyre_criticality};
use crate::continuation::{EvalError, NewtonSettings, SolveError};
use crate::sim::Status;
use crate::sim::tyre::{TyreSim, TyreSimConfig};

/// The rig of Table 5.4 in pure rolling (J_A(l) of (5.1) with the added inertia `extra_inertia_kgm2`)
/// at speed `v_m_per_s`, caster `caster_m`, the contact line at `mesh` intervals: the configuration
/// of the rig rows' orbit branches (Fig 5.23's row: l = 0.3 m, J_A+ = 3.17 kg m²).
pub fn rig_pure_rolling(
    v_m_per_s: f64,
    caster_m: f64,
    extra_inertia_kgm2: f64,
    mesh: usize,
) -> TyreSimConfig {
    let t = crate::model::presets::Presets::get()
        .rig
        .tyre(v_m_per_s, caster_m, extra_inertia_kgm2);
    TyreSimConfig {
        mesh,
        friction: None,
        ..TyreSimConfig::new(t)
    }
}

/// A shooting-refined cycle with its ψ amplitude.
#[derive(Clone, Debug, PartialEq)]
pub struct TyreCycle {
    /// The orbit.
    pub orbit: Orbit,
    /// max |ψ| over it [rad].
    pub amplitude_psi_rad: f64,
}

/// A start for shooting from the simulation: its state at an upward zero crossing of ψ after
/// `t_settle_s` and the time since the previous one; `Ok(None)` when it decays or stops.
pub fn simulated_start(
    cfg: &TyreSimConfig,
    t_settle_s: f64,
) -> Result<Option<(Vec<f64>, f64)>, EvalError> {
    let mut sim = TyreSim::new(TyreSimConfig {
        friction: None,
        ..*cfg
    })
    .map_err(|e| EvalError(e.0))?;
    let st = sim.advance(t_settle_s, || true);
    if !matches!(st, Status::Running) {
        return Ok(None);
    }
    // two upward crossings: the start on the orbit and the period
    let mut prev = sim.psi_rad();
    let mut crossings: Vec<(f64, Vec<f64>)> = Vec::new();
    let max_steps = (20.0 / cfg.dt_s) as usize;
    for _ in 0..max_steps {
        if !matches!(sim.step(), Status::Running) {
            return Ok(None);
        }
        let p = sim.psi_rad();
        if prev < 0.0 && p >= 0.0 {
            let mut x = vec![p, sim.psi_dot_rad_per_s()];
            x.extend_from_slice(sim.deformation_m());
            crossings.push((sim.t(), x));
            if crossings.len() == 2 {
                break;
            }
        }
        prev = p;
    }
    if crossings.len() < 2 {
        return Ok(None); // no oscillation within 20 s
    }
    let period = crossings[1].0 - crossings[0].0;
    let x0 = crossings.swap_remove(1).1;
    if x0[1].abs() < 1e-6 {
        return Ok(None); // decayed
    }
    Ok(Some((x0, period)))
}

/// The Newton settings of the shooting that refines a simulated cycle ([`settled_cycle`], and the
/// bench's tyre-orbit figure): the tyre's shot has a residual floor of ≈ 1e-6, so 1e-5.
pub const SETTLED_ORBIT_NEWTON: NewtonSettings = NewtonSettings {
    max_iterations: 10,
    tol: 1e-5,
    damped: true,
};

/// The simulation's settled cycle from the configuration's start (sec. 4.8: ψ̇(0) = −2 rad/s),
/// run for `t_settle_s`, then refined by shooting from its next upward zero crossing of ψ.
/// `Ok(None)` when the run decays to the straight rolling or stops (domain, divergence).
pub fn settled_cycle(cfg: &TyreSimConfig, t_settle_s: f64) -> Result<Option<TyreCycle>, EvalError> {
    let f = TyreFamily::new(cfg)?;
    let Some((x0, period)) = simulated_start(cfg, t_settle_s)? else {
        return Ok(None);
    };
    let o = solve_orbit(
        &f,
        &x0,
        period,
        &FlowSettings::default(),
        &SETTLED_ORBIT_NEWTON,
    )
    .map_err(|e| EvalError(format!("shooting from the simulated cycle failed: {e}")))?;
    let a = psi_amplitude(&f, &o)?;
    Ok(Some(TyreCycle {
        orbit: o,
        amplitude_psi_rad: a,
    }))
}

/// max |ψ| over an orbit.
pub fn psi_amplitude(f: &TyreFamily, o: &Orbit) -> Result<f64, EvalError> {
    let s = orbit_samples(f, &o.x0, o.period_s, 8, &FlowSettings::default())?;
    Ok(s.iter().fold(0.0f64, |m, (_, x)| m.max(x[0].abs())))
}

/// The Hopf points in parameter `param` over `range` (`samples` values) at the configuration.
pub fn hopf_points(
    cfg: &TyreSimConfig,
    param: usize,
    range: (f64, f64),
    samples: usize,
) -> Result<Vec<HopfPoint>, EvalError> {
    let f = TyreFamily::new(cfg)?;
    find_hopf_points(&f, &equilibrium(f.mesh()), param, range, samples)
}

/// A Hopf point with its sense and l₁ at two meshes, or why the sense could not be computed.
pub type HopfSense = (HopfPoint, Result<(Criticality, MeshedL1), SolveError>);

/// Every Hopf point in `param` over `range` with its sense ([`tyre_criticality`]: l₁ with its
/// mesh error, checked by the branch), or why it could not be computed (the others are kept).
pub fn criticalities(
    cfg: &TyreSimConfig,
    param: usize,
    range: (f64, f64),
    samples: usize,
) -> Result<Vec<HopfSense>, EvalError> {
    let f = TyreFamily::new(cfg)?;
    let eq = equilibrium(f.mesh());
    let hs = find_hopf_points(&f, &eq, param, range, samples)?;
    Ok(hs
        .into_iter()
        .map(|h| {
            let c = tyre_criticality(cfg, &h, range, true);
            (h, c)
        })
        .collect())
}

/// The branches born at the Hopf points in `param` over `range` (40 samples), each followed
/// through its folds ([`long_branch_settings`]) to `max_points` ([`HopfBranches`] to its end; a
/// branch that comes back to a later Hopf point ends there and stands for that point's branch);
/// the notes say which could not be started and why.
pub fn branches(
    cfg: &TyreSimConfig,
    param: usize,
    range: (f64, f64),
    max_points: usize,
) -> Result<(Vec<Branch<TyreFamily>>, Vec<String>), EvalError> {
    Ok(hopf_branches(cfg, long_branch_settings(param, range, max_points))?.run())
}

/// The stepped job behind [`branches`] at the configuration: the Hopf points of the
/// semi-discretised field in `settings.param` over `settings.range` from 40 samples, each branch
/// started from orbits of A_ψ ≈ 0.02 and 0.04 rad.
pub fn hopf_branches(
    cfg: &TyreSimConfig,
    settings: BranchSettings,
) -> Result<HopfBranches<TyreFamily>, EvalError> {
    let f = TyreFamily::new(cfg)?;
    let eq = equilibrium(f.mesh());
    Ok(HopfBranches::new(f, eq, settings, 0.02, 40))
}

/// What a simulation from the configuration's start did over its last three upward zero
/// crossings of ψ after the settling time.
#[derive(Clone, Debug, PartialEq)]
pub enum SimulatedMotion {
    /// Consecutive periods and ψ peaks repeat to [`SETTLED_REPEAT`]: a cycle. The state at the
    /// last crossing and the period before it.
    Settled {
        /// A state on the cycle (at an upward crossing of ψ = 0).
        x0: Vec<f64>,
        /// Its period [s].
        period_s: f64,
        /// max |ψ| over the last period [rad].
        amplitude_psi_rad: f64,
    },
    /// Still drifting: the ψ peak changed by `drift` (relative) over the last period.
    Drifting {
        /// max |ψ| over the last period [rad].
        amplitude_psi_rad: f64,
        /// Its relative change from the period before.
        drift: f64,
    },
    /// Decayed to the straight rolling, left the domain, or no oscillation within 20 s.
    None,
}

/// Relative agreement of consecutive periods and ψ peaks for a simulation to count as settled.
pub const SETTLED_REPEAT: f64 = 1e-3;

/// The simulation of `cfg` (pure rolling) run for `t_settle_s`, then to three more upward zero
/// crossings of ψ (at most 20 s): settled, drifting or gone ([`SimulatedMotion`]).
pub fn simulated_motion(
    cfg: &TyreSimConfig,
    t_settle_s: f64,
) -> Result<SimulatedMotion, EvalError> {
    let mut sim = TyreSim::new(TyreSimConfig {
        friction: None,
        ..*cfg
    })
    .map_err(|e| EvalError(e.0))?;
    if !matches!(sim.advance(t_settle_s, || true), Status::Running) {
        return Ok(SimulatedMotion::None);
    }
    let mut prev = sim.psi_rad();
    // (time, state, max |ψ| since the crossing before)
    let mut ups: Vec<(f64, Vec<f64>, f64)> = Vec::new();
    let mut peak = 0.0f64;
    let max_steps = (20.0 / cfg.dt_s) as usize;
    for _ in 0..max_steps {
        if !matches!(sim.step(), Status::Running) {
            return Ok(SimulatedMotion::None);
        }
        let p = sim.psi_rad();
        peak = peak.max(p.abs());
        if prev < 0.0 && p >= 0.0 {
            let mut x = vec![p, sim.psi_dot_rad_per_s()];
            x.extend_from_slice(sim.deformation_m());
            ups.push((sim.t(), x, peak));
            peak = 0.0;
            if ups.len() == 3 {
                break;
            }
        }
        prev = p;
    }
    let [(t0, _, _), (t1, _, a1), (t2, x2, a2)] = ups.as_slice() else {
        return Ok(SimulatedMotion::None);
    };
    if x2[1].abs() < 1e-6 || *a2 < 1e-6 {
        return Ok(SimulatedMotion::None); // decayed
    }
    let (p1, p2) = (t1 - t0, t2 - t1);
    let drift = (a2 - a1) / a2;
    if (p2 - p1).abs() < SETTLED_REPEAT * p2 && drift.abs() < SETTLED_REPEAT {
        Ok(SimulatedMotion::Settled {
            x0: x2.clone(),
            period_s: p2,
            amplitude_psi_rad: *a2,
        })
    } else {
        Ok(SimulatedMotion::Drifting {
            amplitude_psi_rad: *a2,
            drift,
        })
    }
}
