//! `shimmy criticality`.

use super::cycles::TyrePointOut;
use crate::model::ModelParams;
use crate::orbit::bautin::BautinPoint;
use crate::orbit::chart_sense::SensePoint;
use crate::orbit::criticality::{Sense, SenseSummary};
use schemars::JsonSchema;
use serde::Serialize;

/// The sense of the tyre's Hopf points: along v or l, or along a whole chart's Hopf boundaries.
#[derive(Debug, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum CriticalityOutput {
    /// `--vary v|l --from --to`: the Hopf points along a line.
    Line(LineCriticality),
    /// `--zeta --Sigma … --V-min …`: a dimensionless chart's boundaries.
    Chart(ChartCriticality),
    /// `--rig J_A+ --V-min …`: the rig's (v, l) chart's boundaries.
    RigChart(RigChartCriticality),
}

/// The Hopf points along v or l.
#[derive(Debug, Serialize, JsonSchema)]
pub struct LineCriticality {
    /// The point.
    pub point: TyrePointOut,
    /// "v" or "l".
    pub vary: &'static str,
    /// The Hopf points.
    pub hopf: Vec<HopfSenseOut>,
    /// How the senses are decided.
    pub sense_rule: &'static str,
}

/// One Hopf point with its sense, or why the sense was not computed.
#[derive(Debug, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum HopfSenseOut {
    /// The sense.
    Decided(HopfSenseDecided),
    /// No sense.
    Failed(HopfSenseFailed),
}

/// A Hopf point with its sense.
#[derive(Debug, Serialize, JsonSchema)]
pub struct HopfSenseDecided {
    /// The Hopf point in the varied parameter (v [m/s] or l [m]).
    pub value: f64,
    /// Its frequency [Hz].
    pub frequency_hz: f64,
    /// d Re λ / dp there.
    pub re_dlambda_dp: f64,
    /// l₁, its error, both senses, the check orbit.
    #[serde(flatten)]
    pub summary: SenseSummary,
    /// l₁ at the configuration's mesh and at a second one.
    pub l1_by_mesh: [MeshL1; 2],
    /// Present where the normal form and the branch disagree on the sense.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<&'static str>,
}

/// l₁ at one mesh.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MeshL1 {
    /// Mesh intervals.
    pub mesh: usize,
    /// l₁ [1/(s rad²)].
    pub l1: f64,
    /// The Hopf point at that mesh (in the varied parameter).
    pub hopf_value: f64,
}

/// A Hopf point whose sense could not be computed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct HopfSenseFailed {
    /// The Hopf point in the varied parameter (v [m/s] or l [m]).
    pub value: f64,
    /// Its frequency [Hz].
    pub frequency_hz: f64,
    /// d Re λ / dp there.
    pub re_dlambda_dp: f64,
    /// Always null here.
    pub sense: Option<Sense>,
    /// Why.
    pub error: String,
}

/// The senses along a chart's Hopf boundaries, their counts and the bistable zones.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Senses {
    /// The points with their senses.
    pub points: Vec<SensePoint>,
    /// How many are supercritical.
    pub supercritical: usize,
    /// How many are subcritical.
    pub subcritical: usize,
    /// How many have no sense.
    pub failed: usize,
    /// Linearly stable with a stable cycle: polygons of [V, L] (rig: [v m/s, l m]) vertices.
    pub bistable_zones: Vec<Vec<[f64; 2]>>,
    /// How the senses are decided.
    pub sense_rule: &'static str,
    /// Present when the window holds no traced Hopf boundary.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<&'static str>,
    /// The Bautin points (l₁ = 0) between points of opposite sense.
    pub bautin: Vec<BautinPoint>,
    /// Brackets whose Bautin point was not found, and why (absent when none).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub bautin_failed: Vec<String>,
}

/// A dimensionless chart's senses.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ChartCriticality {
    /// string or steer.
    pub model: &'static str,
    /// The chart's point (its V and L are not read).
    pub params: ModelParams,
    /// The window.
    pub window: ChartWindow,
    /// The dimensional tyre the senses are computed on.
    pub tyre: ChartTyre,
    /// The senses.
    #[serde(flatten)]
    pub senses: Senses,
}

/// A dimensionless window.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ChartWindow {
    /// [V-min, V-max].
    #[serde(rename = "V")]
    pub v: [f64; 2],
    /// [L-min, L-max].
    #[serde(rename = "L")]
    pub l: [f64; 2],
}

/// The tyre of a dimensionless chart's senses.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ChartTyre {
    /// Half contact length a [m].
    pub a_m: f64,
    /// Lateral stiffness k [N/m²].
    pub k_n_per_m2: f64,
    /// ω_n [rad/s].
    pub omega_n_rad_per_s: f64,
    /// Mesh intervals.
    pub mesh: usize,
}

/// The rig's chart's senses.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigChartCriticality {
    /// "steer".
    pub model: &'static str,
    /// The rig.
    pub rig: RigSetting,
    /// The window.
    pub window: RigWindow,
    /// The units of the points.
    pub units: &'static str,
    /// The senses.
    #[serde(flatten)]
    pub senses: Senses,
}

/// The rig of a chart's senses.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigSetting {
    /// Added inertia J_A+ [kg m²] (5.1).
    pub extra_inertia_kgm2: f64,
    /// Mesh intervals.
    pub mesh: usize,
    /// Rows of the linear chart.
    pub rows: usize,
}

/// A dimensional window.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigWindow {
    /// [v-min, v-max] [m/s].
    pub v_m_per_s: [f64; 2],
    /// [l-min, l-max] [m].
    pub l_m: [f64; 2],
}
