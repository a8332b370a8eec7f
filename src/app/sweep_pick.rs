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

use super::state::{ExplorerState, RigChart};
use super::tyre_sweep_state::TyreSweepSettings;
use crate::sim::sweep::{Direction, SweepResult};

/// Factor on the largest kick that decayed: the start just inside the unstable cycle.
pub const INSIDE: f64 = 0.9;
/// Factor on the smallest kick that grew: the start just outside it.
pub const OUTSIDE: f64 = 1.1;
/// Speed of the live simulation after a pick (× real time): the edge's motions take tens of
/// seconds to part.
pub const PICK_SPEED: f64 = 5.0;

/// Which branch a picked point is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PickBranch {
    /// A settled point of the up sweep.
    Up,
    /// A settled point of the down sweep.
    Down,
    /// The unstable branch (the basin edge).
    Unstable,
}

impl PickBranch {
    /// Name on screen.
    pub fn label(self) -> &'static str {
        match self {
            PickBranch::Up => "up sweep",
            PickBranch::Down => "down sweep",
            PickBranch::Unstable => "unstable branch",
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
    /// (what it is, dψ/dt(0) [rad/s]) of the two starts offered: inside, outside.
    pub starts: [(String, f64); 2],
}

/// The point of `r` nearest to (v, A_ψ) in the plot's scale (`span` = the plot's (v, A) extent),
/// with its starts: at a speed with a basin edge, 0.9 κ_decays and 1.1 κ_grows; elsewhere (no
/// edge: straight rolling linearly unstable, where both grow to the cycle, or a bisection not
/// run, cancelled or without a cycle) a tiny kick of 1e-3 rad/s and the seed's 0.1 rad/s.
pub fn pick_at(r: &SweepResult, v: f64, a: f64, span: (f64, f64)) -> Option<SweepPick> {
    let (sv, sa) = (span.0.abs().max(1e-9), span.1.abs().max(1e-12));
    let dist = |pv: f64, pa: f64| ((pv - v) / sv).powi(2) + ((pa - a) / sa).powi(2);
    let mut best: Option<(f64, f64, f64, PickBranch)> = None;
    let mut consider = |pv: f64, pa: f64, b: PickBranch| {
        if pa.is_finite() && best.is_none_or(|x| dist(pv, pa) < x.0) {
            best = Some((dist(pv, pa), pv, pa, b));
        }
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
    let (_, pv, pa, branch) = best?;
    let edge = r.unstable.iter().find(|e| (e.v_m_per_s - pv).abs() < 1e-9);
    let starts = match edge {
        Some(e) => [
            (
                format!(
                    "inside: dψ/dt(0) = −{:.4} rad/s (0.9 × the largest kick that decayed)",
                    INSIDE * e.kick_decays_rad_per_s
                ),
                -INSIDE * e.kick_decays_rad_per_s,
            ),
            (
                format!(
                    "outside: dψ/dt(0) = −{:.4} rad/s (1.1 × the smallest kick that grew)",
                    OUTSIDE * e.kick_grows_rad_per_s
                ),
                -OUTSIDE * e.kick_grows_rad_per_s,
            ),
        ],
        None => [
            ("small: dψ/dt(0) = −0.001 rad/s".to_string(), -1e-3),
            ("the seed's: dψ/dt(0) = −0.1 rad/s".to_string(), -0.1),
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
/// shown), the simulation's friction, mesh and start as the sweep's, and the start `which`
/// (0 inside, 1 outside); the caller resets and plays the simulation. False (nothing changed)
/// where the rig rejects the point.
pub fn apply_pick(
    state: &mut ExplorerState,
    s: &TyreSweepSettings,
    pick: &SweepPick,
    which: usize,
) -> bool {
    let Some((_, kick)) = pick.starts.get(which) else {
        return false;
    };
    if !state.show_rig_chart(
        RigChart::fig_5_10(s.extra_inertia_kgm2),
        pick.v_m_per_s,
        s.caster_m,
    ) {
        return false;
    }
    let f = crate::sim::tyre::Friction::rig();
    let m = &mut state.sim;
    m.sliding = s.sliding;
    m.coupled = false;
    m.normal_load_n = f.normal_load_n;
    m.mu_static = f.mu_static;
    m.mu_dynamic = f.mu_dynamic;
    m.mesh = TyreSweepSettings::MESH;
    m.kick_rad_per_s = *kick;
    m.speed = PICK_SPEED;
    true
}
