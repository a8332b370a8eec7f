//! `shimmy cycles`.

use crate::orbit::census::Found;
use crate::orbit::trolley::CycleReport;
use schemars::JsonSchema;
use serde::Serialize;

/// Periodic orbits at a point, or branches with `--continue`: the rigid wheel or the tyre.
#[derive(Debug, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum CyclesOutput {
    /// `--model rigid`: every orbit at the point.
    RigidPoint(RigidCycles),
    /// `--model rigid --continue v|l|bl`.
    RigidBranches(RigidBranches),
    /// `--model string|steer`: every orbit at the point.
    TyrePoint(TyreCycles),
    /// `--model string|steer --continue v|l`.
    TyreBranches(TyreBranches),
    /// `--model string|steer --continue v --sliding`.
    SlidingBranch(SlidingCycles),
}

/// The sliding tyre's orbit branch in v (Fig 5.23c's micro-shimmy).
#[derive(Debug, Serialize, JsonSchema)]
pub struct SlidingCycles {
    /// The point (its v: the start's).
    pub point: TyrePointOut,
    /// The friction.
    pub sliding: super::sweep::SlidingOut,
    /// The speed whose settled cycle started the branch [m/s].
    pub start_m_per_s: f64,
    /// The branch: its orbits in order along the curve, folds, how each side ended.
    pub branch: crate::orbit::sliding_branch::SlidingBranchResult,
    /// How it was computed.
    pub method: &'static str,
    /// What was not computed, and why.
    pub notes: Vec<String>,
}

/// The rigid wheel's point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TrolleyPointOut {
    /// Speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// Lateral damping b_l [N s/m].
    pub bl_ns_per_m: f64,
    /// Lateral stiffness k_l [N/m].
    pub kl_n_per_m: f64,
}

/// The tyre's point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyrePointOut {
    /// Speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// Mesh intervals of the contact patch.
    pub mesh: usize,
    /// The tail transport reading (Rim, TailLocal, Edge, Straight).
    pub tails: String,
}

impl TyrePointOut {
    /// The point of a tyre configuration.
    pub fn of(c: &crate::sim::tyre::TyreSimConfig) -> Self {
        let t = &c.tyre;
        TyrePointOut {
            v_m_per_s: t.speed_m_per_s,
            l_m: t.caster_m,
            mesh: c.mesh,
            tails: format!("{:?}", c.tails),
        }
    }
}

/// Every periodic orbit of the rigid wheel at the point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigidCycles {
    /// The point.
    pub point: TrolleyPointOut,
    /// The orbits.
    pub cycles: Vec<CycleReport>,
    /// How they were found.
    pub found_by: &'static str,
    /// The largest amplitude bound a branch stopped at [rad] (null: none).
    pub not_computed_beyond_rad: Option<f64>,
    /// What was not computed, and why.
    pub notes: Vec<String>,
}

/// Branches of the rigid wheel's cycles.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigidBranches {
    /// The point the continuation starts from.
    pub point: TrolleyPointOut,
    /// The branches.
    pub branches: Vec<RigidBranch>,
    /// The events met along them.
    pub folds: Vec<RigidBranchEvent>,
    /// What was not computed, and why.
    pub notes: Vec<String>,
}

/// One branch of the rigid wheel.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigidBranch {
    /// Its orbits in order.
    pub points: Vec<RigidBranchPoint>,
    /// How it ended (null: it did not).
    pub end: Option<String>,
}

/// One orbit of a rigid wheel's branch.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigidBranchPoint {
    /// Speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// Lateral damping b_l [N s/m].
    pub bl_ns_per_m: f64,
    /// Frequency [Hz].
    pub frequency_hz: f64,
    /// ψ amplitude A_ψ [rad].
    pub amplitude_psi_rad: f64,
    /// Orbitally stable.
    pub stable: bool,
}

/// A fold, period doubling or torus point met on a rigid wheel's branch.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigidBranchEvent {
    /// fold, period_doubling or torus.
    pub kind: &'static str,
    /// The continued parameter's value between the two points (SI).
    pub estimate: f64,
    /// A fold's value refined by Newton (null: not refined).
    pub refined: Option<f64>,
}

/// Every periodic orbit of the tyre at the point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreCycles {
    /// The point.
    pub point: TyrePointOut,
    /// The orbits.
    pub cycles: Vec<TyreCycle>,
    /// The window of v searched [m/s].
    pub window_v_m_per_s: [f64; 2],
    /// The largest amplitude bound a branch stopped at [rad] (null: none).
    pub not_computed_beyond_rad: Option<f64>,
    /// How they were found.
    pub found_by: &'static str,
    /// What was not computed, and why.
    pub notes: Vec<String>,
}

/// One orbit of the tyre.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreCycle {
    /// Frequency [Hz].
    pub frequency_hz: f64,
    /// Period [s].
    pub period_s: f64,
    /// ψ amplitude A_ψ [rad].
    pub amplitude_psi_rad: f64,
    /// Orbitally stable.
    pub stable: bool,
    /// The largest nontrivial Floquet multiplier's modulus.
    pub floquet_max_abs: f64,
    /// How it was found.
    pub found: Found,
}

/// Branches of the tyre's cycles.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreBranches {
    /// The point.
    pub point: TyrePointOut,
    /// The branches born at the Hopf points.
    pub branches: Vec<TyreBranch>,
    /// The events met along them.
    pub folds: Vec<TyreBranchEvent>,
    /// The largest amplitude bound a branch stopped at [rad] (null: none).
    pub not_computed_beyond_rad: Option<f64>,
    /// What was not computed, and why.
    pub notes: Vec<String>,
}

/// One branch of the tyre.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreBranch {
    /// Its orbits in order.
    pub points: Vec<TyreBranchPoint>,
    /// How it ended (null: it did not).
    pub end: Option<String>,
}

/// One orbit of a tyre's branch.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreBranchPoint {
    /// Speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// Frequency [Hz].
    pub frequency_hz: f64,
    /// ψ amplitude A_ψ [rad].
    pub amplitude_psi_rad: f64,
    /// Orbitally stable.
    pub stable: bool,
    /// The largest nontrivial Floquet multiplier's modulus.
    pub floquet_max_abs: f64,
}

/// A fold, period doubling or torus point met on a tyre's branch.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreBranchEvent {
    /// fold, period_doubling or torus.
    pub kind: &'static str,
    /// The continued parameter's value between the two points (SI).
    pub estimate: f64,
}
