//! `shimmy folds`.

use schemars::JsonSchema;
use serde::Serialize;

/// The rigid wheel's (v, l) chart of Fig 3.8: fold curves of cycles, the Hopf boundary with its
/// sense, the bistable region.
#[derive(Debug, Serialize, JsonSchema)]
pub struct FoldsOutput {
    /// Lateral damping b_l [N s/m].
    pub bl_ns_per_m: f64,
    /// Lateral stiffness k_l [N/m].
    pub kl_n_per_m: f64,
    /// The Hopf boundary, one point per column of v.
    pub hopf: Vec<FoldsHopfPoint>,
    /// The fold curves of cycles.
    pub folds: Vec<FoldCurveOut>,
    /// The bistable regions.
    pub bistable: Vec<BistableRegion>,
    /// What was not computed, and why.
    pub notes: Vec<String>,
}

/// A point of the Hopf boundary.
#[derive(Debug, Serialize, JsonSchema)]
pub struct FoldsHopfPoint {
    /// Speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// The Hopf frequency [Hz].
    pub frequency_hz: f64,
    /// "subcritical" or "supercritical" (null: undecided).
    pub sense: Option<&'static str>,
}

/// A fold curve of cycles.
#[derive(Debug, Serialize, JsonSchema)]
pub struct FoldCurveOut {
    /// Its points in order.
    pub points: Vec<FoldPointOut>,
    /// How it ended.
    pub end: String,
    /// Bautin points met on it.
    pub bautin: Vec<VlPoint>,
}

/// A point of a fold curve.
#[derive(Debug, Serialize, JsonSchema)]
pub struct FoldPointOut {
    /// Speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// The period of the folding cycle [s].
    pub period_s: f64,
}

/// A point of the (v, l) plane.
#[derive(Debug, Serialize, JsonSchema)]
pub struct VlPoint {
    /// Speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
}

/// A bistable region (straight rolling and a stable cycle both attract).
#[derive(Debug, Serialize, JsonSchema)]
pub struct BistableRegion {
    /// Its outline, [v m/s, l m] vertices.
    pub polygon: Vec<[f64; 2]>,
    /// Its area [m²/s].
    pub area_m2_per_s: f64,
}
