//! The tyre's census (issue 18, item 4): every periodic orbit at a configuration's point, from
//! the branches through it (followed on a coarse mesh, each crossing refined at the
//! configuration's) and from the settled simulation, so no attractor is missed.

use super::branch::{Branch, BranchEnd, passes_through};
use super::census::crossings_with;
use super::field::Family;
use super::flow::FlowSettings;
use super::shooting::{Orbit, solve_orbit};
use super::tyre::param as tyre_param;
use super::tyre::{TyreFamily, equilibrium, long_branch_settings};
use super::tyre_cycles::{
    SETTLED_ORBIT_NEWTON, SimulatedMotion, hopf_branches, psi_amplitude, simulated_motion,
};
use crate::continuation::{EvalError, NewtonSettings};
use crate::sim::tyre::TyreSimConfig;

/// How a census orbit was found.
pub use super::census::Found;

/// One orbit of [`census`].
#[derive(Clone, Debug, PartialEq)]
pub struct CensusCycle {
    /// The orbit (Newton-refined at the configuration's mesh).
    pub orbit: Orbit,
    /// max |ψ| over it [rad].
    pub amplitude_psi_rad: f64,
    /// How it was found.
    pub found: Found,
}

/// Every orbit found at the configuration's point, and how far the search went.
#[derive(Clone, Debug, PartialEq)]
pub struct Census {
    /// The orbits, smallest A_ψ first.
    pub cycles: Vec<CensusCycle>,
    /// The speed window of the branches [m/s].
    pub window: (f64, f64),
    /// The largest A_ψ at which a branch stopped at its amplitude bound (orbits beyond were not
    /// computed), if one did.
    pub not_computed_beyond_rad: Option<f64>,
    /// What the simulation did, what failed and was retried (the rest was kept).
    pub notes: Vec<String>,
}

/// Half-width of the census's speed window, relative to v.
pub const CENSUS_WINDOW: f64 = 0.05;
/// Point bound of each census branch.
pub const CENSUS_MAX_POINTS: usize = 300;

/// Newton on the crossings of the census's branches with the point (the tyre's shot has a
/// residual floor of ≈ 1e-6, as for [`SETTLED_ORBIT_NEWTON`]).
pub const CROSSING_NEWTON_TYRE: NewtonSettings = NewtonSettings {
    max_iterations: 12,
    tol: 1e-5,
    damped: true,
};

/// The same orbit: periods to 1e-4 and A_ψ to 1e-3 (relative).
fn same_cycle(a: &CensusCycle, period_s: f64, amp: f64) -> bool {
    (a.orbit.period_s - period_s).abs() < 1e-4 * period_s
        && (a.amplitude_psi_rad - amp).abs() <= 1e-3 * amp.max(a.amplitude_psi_rad)
}

/// Mesh of the census's branches when the configuration's mesh is finer: the branches are followed
/// at this mesh to locate their crossings of the point, and each crossing is refined at the
/// configuration's mesh by Newton at fixed v from the coarse orbit interpolated to the fine mesh
/// ([`remesh_state`]). At mesh 20 the crossings' A_ψ at Table 4.2 point B, v = 0.376 m/s, lie
/// within 1 % of mesh 100's (0.5054 and 0.6693 against 0.5099 and 0.6698 rad); the branches cost
/// ≈ 25× less than at mesh 100.
pub const CENSUS_COARSE_MESH: usize = 20;

/// A tyre state (ψ, ψ̇, q_0..q_m) on a uniform mesh of m = `x.len()` − 3 intervals over the patch
/// [−a, a], carried to `to` intervals: ψ, ψ̇ as they are, q linearly interpolated between nodes.
pub fn remesh_state(x: &[f64], to: usize) -> Vec<f64> {
    let from = x.len().saturating_sub(3);
    if from == to || from == 0 || to == 0 {
        return x.to_vec();
    }
    let q = &x[2..];
    let mut out = Vec::with_capacity(to + 3);
    out.extend_from_slice(&x[..2]);
    for i in 0..=to {
        let s = i as f64 * from as f64 / to as f64;
        let j = (s.floor() as usize).min(from - 1);
        let t = s - j as f64;
        out.push(q[j] + t * (q[j + 1] - q[j]));
    }
    out
}

/// Every periodic orbit at the configuration's point (pure rolling), found two ways:
/// 1. the branches in v born at the Hopf points of the window v·(1 ± [`CENSUS_WINDOW`])
///    ([`long_branch_settings`], [`CENSUS_MAX_POINTS`] points), each crossing of the point refined
///    by Newton (so the unstable orbits of a bistable zone are listed with the stable ones). When
///    the configuration's mesh is finer than [`CENSUS_COARSE_MESH`], the branches are followed at
///    that mesh and each crossing (Newton-refined there) is carried to the configuration's mesh and
///    refined by Newton at fixed v; if one such refinement fails, the branches are followed again
///    at the configuration's mesh (the slow path) and their crossings taken as well;
/// 2. the cycle a `t_settle_s` simulation from the configuration's start settles on (only if
///    consecutive periods and peaks repeat, [`SimulatedMotion::Settled`]), refined by shooting
///    (default integrator and 10 iterations, then the branches' tighter integrator and 25
///    iterations); if it lies on none of the branches, its own branch both ways is continued too
///    (at the coarse mesh where the branches are, from the cycle carried there; at the
///    configuration's mesh if that fails).
///
/// A settled simulated cycle is an orbit: if every shooting from it fails and no branch orbit
/// matches it (period within 1 %, A_ψ within 3 %), the error names it.
pub fn census(cfg: &TyreSimConfig, t_settle_s: f64) -> Result<Census, EvalError> {
    let coarse_mesh = cfg.mesh.min(CENSUS_COARSE_MESH);
    census_at(cfg, t_settle_s, coarse_mesh)
}

/// [`census`] with its branches followed at `branch_mesh` intervals (the configuration's mesh: the
/// slow path, no refinement across meshes).
pub fn census_at(
    cfg: &TyreSimConfig,
    t_settle_s: f64,
    branch_mesh: usize,
) -> Result<Census, EvalError> {
    let f = TyreFamily::new(cfg)?;
    let eq = equilibrium(f.mesh());
    let coarse = branch_mesh != cfg.mesh;
    let ccfg = TyreSimConfig {
        mesh: branch_mesh,
        ..*cfg
    };
    let fc = TyreFamily::new(&ccfg)?;
    let eqc = equilibrium(fc.mesh());
    let v = f.param(tyre_param::V);
    let window = ((1.0 - CENSUS_WINDOW) * v, (1.0 + CENSUS_WINDOW) * v);
    let bs = long_branch_settings(tyre_param::V, window, CENSUS_MAX_POINTS);
    let mut out = Census {
        cycles: Vec::new(),
        window,
        not_computed_beyond_rad: None,
        notes: Vec::new(),
    };
    let add = |out: &mut Census, o: Orbit, found: Found| -> Result<(), EvalError> {
        let a = psi_amplitude(&f, &o)?;
        if !out.cycles.iter().any(|c| same_cycle(c, o.period_s, a)) {
            out.cycles.push(CensusCycle {
                orbit: o,
                amplitude_psi_rad: a,
                found,
            });
        }
        Ok(())
    };
    let note_end = |out: &mut Census, b: &Branch<TyreFamily>| {
        if let Some(BranchEnd::AmplitudeBound { amplitude }) = b.end {
            out.not_computed_beyond_rad = Some(
                out.not_computed_beyond_rad
                    .map_or(amplitude, |m: f64| m.max(amplitude)),
            );
        }
    };
    // a branch at the configuration's mesh: its crossings refined by Newton there
    let take_fine = |out: &mut Census, b: &Branch<TyreFamily>, found: Found| {
        note_end(out, b);
        for o in crossings_with(
            &f,
            &b.points,
            tyre_param::V,
            v,
            &bs.flow,
            &CROSSING_NEWTON_TYRE,
        ) {
            if let Err(e) = add(out, o, found) {
                out.notes.push(format!("an orbit's amplitude: {e}"));
            }
        }
    };
    // a branch at the coarse mesh: each crossing refined there, carried to the configuration's
    // mesh and refined at fixed v; false if a refinement at the configuration's mesh failed
    let take_coarse = |out: &mut Census, b: &Branch<TyreFamily>, found: Found| -> bool {
        note_end(out, b);
        let mut all = true;
        for w in b.points.windows(2) {
            let (pa, pb) = (w[0].params[tyre_param::V], w[1].params[tyre_param::V]);
            if (pa - v) * (pb - v) > 0.0 || pa == pb {
                continue;
            }
            let t = (v - pa) / (pb - pa);
            let x0: Vec<f64> = w[0]
                .x0
                .iter()
                .zip(&w[1].x0)
                .map(|(x, y)| x + t * (y - x))
                .collect();
            let per = w[0].period_s + t * (w[1].period_s - w[0].period_s);
            // the crossing at the coarse mesh (its interpolated point if Newton fails there)
            let (xc, pc) = match solve_orbit(&fc, &x0, per, &bs.flow, &CROSSING_NEWTON_TYRE) {
                Ok(o) => (o.x0, o.period_s),
                Err(_) => (x0, per),
            };
            match solve_orbit(
                &f,
                &remesh_state(&xc, f.mesh()),
                pc,
                &bs.flow,
                &CROSSING_NEWTON_TYRE,
            ) {
                Ok(o) => {
                    if let Err(e) = add(out, o, found) {
                        out.notes.push(format!("an orbit's amplitude: {e}"));
                    }
                }
                Err(e) => {
                    all = false;
                    out.notes.push(format!(
                        "a crossing of the mesh-{branch_mesh} branch (period {pc:.4} s) did not refine at mesh {}: {e}",
                        f.mesh()
                    ));
                }
            }
        }
        all
    };
    let (branches, notes) = hopf_branches(&ccfg, bs.clone())?.run();
    out.notes.extend(notes);
    let mut refined_all = true;
    for b in &branches {
        if coarse {
            refined_all &= take_coarse(&mut out, b, Found::HopfBranch);
        } else {
            take_fine(&mut out, b, Found::HopfBranch);
        }
    }
    if !refined_all {
        // the slow path for the branches: followed at the configuration's mesh
        out.notes.push(format!(
            "the branches were followed again at mesh {} (a crossing did not refine)",
            f.mesh()
        ));
        let (fine, notes) = hopf_branches(cfg, bs.clone())?.run();
        out.notes.extend(notes);
        for b in &fine {
            take_fine(&mut out, b, Found::HopfBranch);
        }
    }
    match simulated_motion(cfg, t_settle_s)? {
        SimulatedMotion::None => out.notes.push(format!(
            "the {t_settle_s} s simulation (psi_dot0 = {} rad/s) decayed or stopped",
            cfg.psi_dot0_rad_per_s
        )),
        SimulatedMotion::Drifting {
            amplitude_psi_rad,
            drift,
        } => out.notes.push(format!(
            "the {t_settle_s} s simulation (psi_dot0 = {} rad/s) had not settled: A_psi = {amplitude_psi_rad:.4} rad, changing by {:.2} % per period (a transient, not taken for a cycle)",
            cfg.psi_dot0_rad_per_s,
            100.0 * drift
        )),
        SimulatedMotion::Settled {
            x0,
            period_s,
            amplitude_psi_rad,
        } => {
            let tries = [
                (FlowSettings::default(), SETTLED_ORBIT_NEWTON),
                (
                    bs.flow,
                    NewtonSettings {
                        max_iterations: 25,
                        ..SETTLED_ORBIT_NEWTON
                    },
                ),
            ];
            let mut errors = Vec::new();
            let mut solved = None;
            for (flow, ns) in &tries {
                match solve_orbit(&f, &x0, period_s, flow, ns) {
                    Ok(o) => {
                        solved = Some(o);
                        break;
                    }
                    Err(e) => errors.push(e.to_string()),
                }
            }
            match solved {
                Some(o) => {
                    let a = psi_amplitude(&f, &o)?;
                    let known = out.cycles.iter().any(|c| same_cycle(c, o.period_s, a));
                    // on a Hopf branch already (A_psi compared: `passes_through` zips the
                    // amplitudes with the one given)
                    let on_known = branches
                        .iter()
                        .any(|b| passes_through(&b.points, tyre_param::V, v, o.period_s, &[a]));
                    if !known {
                        add(&mut out, o.clone(), Found::Simulation)?;
                    }
                    if !on_known {
                        // its own branch both ways: the unstable partner of an isola (at the
                        // branches' mesh, from the cycle carried there; else at the configuration's)
                        let at_coarse = if coarse {
                            solve_orbit(
                                &fc,
                                &remesh_state(&o.x0, fc.mesh()),
                                o.period_s,
                                &bs.flow,
                                &CROSSING_NEWTON_TYRE,
                            )
                            .ok()
                        } else {
                            None
                        };
                        let mut fine_too = at_coarse.is_none();
                        if let Some(oc) = &at_coarse {
                            for sense in [1.0, -1.0] {
                                match Branch::from_orbit(
                                    fc.clone(),
                                    oc,
                                    eqc.clone(),
                                    sense,
                                    bs.clone(),
                                ) {
                                    Ok(mut b) => {
                                        b.run();
                                        fine_too |=
                                            !take_coarse(&mut out, &b, Found::SimulatedBranch);
                                    }
                                    Err(e) => {
                                        fine_too = true;
                                        out.notes
                                            .push(format!("the simulated cycle's branch: {e}"))
                                    }
                                }
                            }
                        }
                        if fine_too {
                            for sense in [1.0, -1.0] {
                                match Branch::from_orbit(
                                    f.clone(),
                                    &o,
                                    eq.clone(),
                                    sense,
                                    bs.clone(),
                                ) {
                                    Ok(mut b) => {
                                        b.run();
                                        take_fine(&mut out, &b, Found::SimulatedBranch);
                                    }
                                    Err(e) => out
                                        .notes
                                        .push(format!("the simulated cycle's branch: {e}")),
                                }
                            }
                        }
                    }
                }
                None => {
                    let matched = out.cycles.iter().any(|c| {
                        (c.orbit.period_s - period_s).abs() < 0.01 * period_s
                            && (c.amplitude_psi_rad - amplitude_psi_rad).abs()
                                < 0.03 * amplitude_psi_rad
                    });
                    if matched {
                        out.notes.push(format!(
                            "shooting from the simulated cycle (A_psi = {amplitude_psi_rad:.4} rad, period {period_s:.4} s) failed ({}); the branch's orbit there stands for it",
                            errors.join("; ")
                        ));
                    } else {
                        return Err(EvalError(format!(
                            "the simulation settled on a cycle of A_psi = {amplitude_psi_rad:.4} rad and period {period_s:.4} s, but shooting from it failed every way ({}) and no branch in v over [{:.4}, {:.4}] m/s passes through it",
                            errors.join("; "),
                            window.0,
                            window.1
                        )));
                    }
                }
            }
        }
    }
    out.cycles
        .sort_by(|a, b| a.amplitude_psi_rad.total_cmp(&b.amplitude_psi_rad));
    Ok(out)
}
