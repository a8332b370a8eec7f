//! `shimmy cycles --model steer --preset rig … --continue v --from A --to B --sliding`: the
//! sliding tyre's periodic orbits continued in the speed (Fig 5.23c's micro-shimmy), shot through
//! the simulation ([`crate::orbit::sliding_branch`]).

use super::args::CliError;
use super::orbit_args::{ContinueArg, CyclesArgs};
use crate::orbit::sliding_branch::{SlidingBranch, SlidingBranchSpec, SlidingEnd};
use crate::output::cycles::{CyclesOutput, SlidingCycles, TyrePointOut};
use crate::output::sweep::SlidingOut;
use crate::output::to_json;
use crate::sim::tyre::{Friction, TyreSimConfig};

/// The branch the flags ask for (`cfg`: the tyre at the point, friction not yet set).
pub fn cycles(a: &CyclesArgs, mut cfg: TyreSimConfig, is_rig: bool) -> Result<String, CliError> {
    if a.continue_in != Some(ContinueArg::V) {
        return Err(CliError(
            "--sliding continues the sliding orbits in v: add --continue v --from --to".into(),
        ));
    }
    let (Some(from), Some(to)) = (a.from, a.to) else {
        return Err(CliError("--continue needs --from and --to".into()));
    };
    cfg.friction = a.friction.friction(if is_rig {
        Friction::rig()
    } else {
        Friction::fig_4_17()
    });
    let start = a.point.v.unwrap_or(0.5 * (from + to));
    cfg.tyre.speed_m_per_s = start;
    let spec = SlidingBranchSpec {
        base: cfg,
        from_m_per_s: from,
        to_m_per_s: to,
        start_m_per_s: start,
        max_points: a.n,
    };
    let mut branch = SlidingBranch::new(spec).map_err(|e| CliError(e.0))?;
    let result = branch.run().map_err(|e| CliError(e.0))?;
    let mut notes = Vec::new();
    for e in &result.ends {
        if let SlidingEnd::Failed { reason } = e {
            notes.push(format!("a side ended early: {reason}"));
        }
    }
    if result.verdicts_disagreeing > 0 {
        notes.push(format!(
            "{} point(s) whose own dominant multipliers disagree with the fold count's verdict (the map's jumps make |rho| noisy by about 0.05; near a fold both are near 1)",
            result.verdicts_disagreeing
        ));
    }
    let f = cfg.friction.unwrap_or_else(Friction::rig);
    Ok(to_json(&CyclesOutput::SlidingBranch(SlidingCycles {
        point: TyrePointOut::of(&cfg),
        sliding: SlidingOut {
            f_z_n: f.normal_load_n,
            mu_s: f.mu_static,
            mu_d: f.mu_dynamic,
            method: format!("{:?}", f.method),
        },
        start_m_per_s: start,
        branch: result,
        method: "the half-period map x0 -> -x(T/2) of the sliding simulation (split sliding, frozen sub-steps, mean of 4 sub-step counts), Newton-Picard on the Poincare map's 5-dimensional dominant subspace by central differences at 4 % of the orbit's size, continued in v from the cycle the simulation settles on at the start speed with the local parameter psi_dot(0) or v; stable: the start's cycle is, and the stability changes at each fold; the points' own dominant multipliers are the second verdict",
        notes,
    })))
}
