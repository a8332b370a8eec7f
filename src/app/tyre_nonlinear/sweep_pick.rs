//! A point picked on the sweep diagram of Fig 5.23c and the two starts of the live simulation it
//! offers, so that a user can watch a motion start just inside and just outside the unstable
//! cycle (the seed's dashed branch).
//!
//! The start is a kick from rest, ψ(0) = 0, q ≡ 0, dψ/dt(0) = −κ, the direction of the seed's
//! ch. 5 runs and of the bisection that computed the unstable branch
//! ([`crate::sim::sweep::BasinEdge`]). A start ψ(0) = c·A_ψ with an undeformed contact line is not
//! near the cycle: at v = 0.38 and 0.40 m/s it decays for c = 0.5…2 alike (its first cycle is
//! 20–40× smaller than ψ(0)), so the page scales the bisection's bracketing kicks instead:
//! "inside" is 0.9 κ_decays (it decays to straight rolling), "outside" 1.1 κ_grows (it grows to
//! the stable cycle).
//!
//! A point of a pure-rolling orbit branch ([`crate::app::tyre_nonlinear::tyre_branch_job`]) offers the orbit's own state
//! scaled by [`ORBIT_INSIDE`] and [`ORBIT_OUTSIDE`] (ψ, dψ/dt and every node of the contact line),
//! in pure rolling at the branch's mesh: on an unstable orbit the two runs part (one decays, one
//! grows), on a stable one both come back to it.

use crate::app::state::explorer_state::{ExplorerState, RigChart};
use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::orbit::branch_curve::BranchCurve;
use crate::orbit::tyre::param;
use crate::sim::sweep::{Direction, SweepResult};

/// Factor on the largest kick that decayed: the start just inside the unstable cycle.
pub const INSIDE: f64 = 0.9;
/// Factor on the smallest kick that grew: the start just outside it.
pub const OUTSIDE: f64 = 1.1;
/// Speed of the live simulation after a pick (× real time): the edge's motions take tens of
/// seconds to part.
pub const PICK_SPEED: f64 = 5.0;
/// Factor on a picked orbit's state: the start just inside it.
pub const ORBIT_INSIDE: f64 = 0.95;
/// Factor on a picked orbit's state: the start just outside it.
pub const ORBIT_OUTSIDE: f64 = 1.05;

/// Which branch a picked point is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PickBranch {
    /// A settled point of the up sweep.
    Up,
    /// A settled point of the down sweep.
    Down,
    /// The unstable branch (the basin edge).
    Unstable,
    /// A pure-rolling orbit of the continuation, stable or not.
    Orbit {
        /// Orbitally stable.
        stable: bool,
    },
}

impl PickBranch {
    /// Name on screen.
    pub fn label(self) -> &'static str {
        match self {
            PickBranch::Up => "up sweep",
            PickBranch::Down => "down sweep",
            PickBranch::Unstable => "unstable branch",
            PickBranch::Orbit { stable: true } => "stable pure-rolling orbit",
            PickBranch::Orbit { stable: false } => "unstable pure-rolling orbit",
        }
    }
}

/// A picked point and its starts.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPick {
    /// Towing speed [m/s].
    pub v_m_per_s: f64,
    /// A_ψ of the point [rad].
    pub amplitude_psi_rad: f64,
    /// The branch.
    pub branch: PickBranch,
    /// (what it is, how it starts) of the two starts offered: inside, outside.
    pub starts: [(String, SimStart); 2],
}

/// How the live simulation starts after a pick.
#[derive(Clone, Debug, PartialEq)]
pub enum SimStart {
    /// From rest with dψ/dt(0) [rad/s], the sweep's friction and mesh.
    Kick(f64),
    /// From a pure-rolling orbit's state [ψ, dψ/dt, q…] times a factor, at `mesh`.
    Orbit {
        /// The state on the orbit (the orbit layer's [ψ, dψ/dt, q_0 … q_mesh]).
        state: Vec<f64>,
        /// The factor on it.
        scale: f64,
        /// Mesh intervals of the orbit's contact line.
        mesh: usize,
    },
}

/// What a pick asks the simulation to do once the operating point is set.
#[derive(Clone, Debug, PartialEq)]
pub enum Played {
    /// Restart from the kick now in the state's settings.
    Kick,
    /// Restart from this state [ψ, dψ/dt, q…].
    FromState(Vec<f64>),
}

/// The point of `r` nearest to (v, A_ψ) in the plot's scale (`span` = the plot's (v, A) extent),
/// with its starts: at a speed with a basin edge, 0.9 κ_decays and 1.1 κ_grows; elsewhere (no
/// edge: straight rolling linearly unstable, where both grow to the cycle, or a bisection not
/// run, cancelled or without a cycle) a tiny kick of 1e-3 rad/s and the seed's 0.1 rad/s.
///
/// The points of `branches` (the pure-rolling orbits, at `mesh`) are candidates too.
pub fn pick_at(
    r: &SweepResult,
    branches: &[BranchCurve],
    mesh: usize,
    v: f64,
    a: f64,
    span: (f64, f64),
) -> Option<SweepPick> {
    let (sv, sa) = (span.0.abs().max(1e-9), span.1.abs().max(1e-12));
    let dist = |pv: f64, pa: f64| ((pv - v) / sv).powi(2) + ((pa - a) / sa).powi(2);
    let mut best: Option<(f64, f64, f64, PickBranch)> = None;
    let mut orbit: Option<&[f64]> = None;
    let mut consider = |pv: f64, pa: f64, b: PickBranch| {
        let better = pa.is_finite() && best.is_none_or(|x| dist(pv, pa) < x.0);
        if better {
            best = Some((dist(pv, pa), pv, pa, b));
        }
        better
    };
    for p in &r.points {
        let b = match p.direction {
            Direction::Up => PickBranch::Up,
            Direction::Down => PickBranch::Down,
        };
        consider(p.v_m_per_s, p.amplitude_psi_rad, b);
    }
    for e in &r.unstable {
        consider(e.v_m_per_s, e.amplitude_psi_rad, PickBranch::Unstable);
    }
    for p in branches.iter().flat_map(|b| &b.points) {
        let (pv, pa) = (p.params[param::V], p.amplitude[0]);
        if consider(pv, pa, PickBranch::Orbit { stable: p.stable }) {
            orbit = Some(&p.x0);
        }
    }
    let (_, pv, pa, branch) = best?;
    if let (PickBranch::Orbit { stable }, Some(x0)) = (branch, orbit) {
        let what = if stable { "stable" } else { "unstable" };
        let start = |scale: f64| SimStart::Orbit {
            state: x0.to_vec(),
            scale,
            mesh,
        };
        return Some(SweepPick {
            v_m_per_s: pv,
            amplitude_psi_rad: pa,
            branch,
            starts: [
                (
                    format!("inside: {ORBIT_INSIDE} × the {what} orbit"),
                    start(ORBIT_INSIDE),
                ),
                (
                    format!("outside: {ORBIT_OUTSIDE} × the {what} orbit"),
                    start(ORBIT_OUTSIDE),
                ),
            ],
        });
    }
    let edge = r.unstable.iter().find(|e| (e.v_m_per_s - pv).abs() < 1e-9);
    let starts = match edge {
        Some(e) => [
            (
                format!(
                    "inside: dψ/dt(0) = −{:.4} rad/s (0.9 × the largest kick that decayed)",
                    INSIDE * e.kick_decays_rad_per_s
                ),
                SimStart::Kick(-INSIDE * e.kick_decays_rad_per_s),
            ),
            (
                format!(
                    "outside: dψ/dt(0) = −{:.4} rad/s (1.1 × the smallest kick that grew)",
                    OUTSIDE * e.kick_grows_rad_per_s
                ),
                SimStart::Kick(-OUTSIDE * e.kick_grows_rad_per_s),
            ),
        ],
        None => [
            (
                "small: dψ/dt(0) = −0.001 rad/s".to_string(),
                SimStart::Kick(-1e-3),
            ),
            (
                "the seed's: dψ/dt(0) = −0.1 rad/s".to_string(),
                SimStart::Kick(-0.1),
            ),
        ],
    };
    Some(SweepPick {
        v_m_per_s: pv,
        amplitude_psi_rad: pa,
        branch,
        starts,
    })
}

/// Puts the operating point on the rig at the pick's v and the sweep's l, J_A+ (the rig chart
/// shown) and the simulation's settings for the start `which` (0 inside, 1 outside): a kick with
/// the sweep's friction and mesh, or an orbit's state in pure rolling at its mesh. What the
/// caller then restarts the simulation from; `None` (nothing changed) where the rig rejects the
/// point.
pub fn apply_pick(
    state: &mut ExplorerState,
    s: &TyreSweepSettings,
    pick: &SweepPick,
    which: usize,
) -> Option<Played> {
    let (_, start) = pick.starts.get(which)?;
    if !state.show_rig_chart(
        RigChart::fig_5_10(s.extra_inertia_kgm2),
        pick.v_m_per_s,
        s.caster_m,
    ) {
        return None;
    }
    let f = crate::sim::tyre::Friction::rig();
    let m = &mut state.sim;
    m.coupled = false;
    m.normal_load_n = f.normal_load_n;
    m.mu_static = f.mu_static;
    m.mu_dynamic = f.mu_dynamic;
    m.speed = PICK_SPEED;
    Some(match start {
        SimStart::Kick(kick) => {
            m.sliding = s.sliding;
            m.mesh = TyreSweepSettings::MESH;
            m.kick_rad_per_s = *kick;
            Played::Kick
        }
        SimStart::Orbit {
            state: x,
            scale,
            mesh,
        } => {
            m.sliding = false;
            m.mesh = *mesh;
            m.kick_rad_per_s = 0.0;
            Played::FromState(x.iter().map(|c| c * scale).collect())
        }
    })
}
