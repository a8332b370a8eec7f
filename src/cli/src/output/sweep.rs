//! `shimmy sweep`.

use schemars::JsonSchema;
use serde::Serialize;

/// Speed sweeps of the tyre simulation up and down, with straight rolling's basin edge.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SweepOutput {
    /// The swept configuration.
    pub setting: SweepSetting,
    /// One settled run per speed and direction.
    pub points: Vec<SweepPointOut>,
    /// The unstable branch: the basin edge found by bisecting the initial kick.
    pub unstable: Vec<EdgePointOut>,
    /// The linear theory's verdict at each speed.
    pub linear: Vec<LinearPoint>,
    /// What was not computed, and why.
    pub notes: Vec<String>,
}

/// The configuration of a sweep.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SweepSetting {
    /// The parameter swept: "v" (the towing speed) or "l" (the caster length, the speed held).
    pub vary: &'static str,
    /// Towing speed v [m/s] (a speed sweep: its first speed).
    pub v_m_per_s: f64,
    /// Caster length l [m] (a caster sweep: its first length).
    pub l_m: f64,
    /// Caster inertia J_A [kg m²] (a caster sweep on the rig: at the first length; it follows
    /// l by (5.1)).
    #[serde(rename = "J_A_kgm2")]
    pub j_a_kgm2: f64,
    /// Mesh intervals of the contact patch.
    pub mesh: usize,
    /// The friction with `--sliding` (null: pure rolling).
    pub sliding: Option<SlidingOut>,
    /// Most simulated time per speed [s].
    pub max_time_per_speed_s: f64,
}

/// The friction of partial sliding (sec. 4.9).
#[derive(Debug, Serialize, JsonSchema)]
pub struct SlidingOut {
    /// Normal load F_z [N].
    #[serde(rename = "F_z_n")]
    pub f_z_n: f64,
    /// Static friction coefficient.
    pub mu_s: f64,
    /// Dynamic friction coefficient.
    pub mu_d: f64,
    /// Split or Coupled.
    pub method: String,
}

/// One settled run.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SweepPointOut {
    /// Towing speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// "up" or "down".
    pub sweep: &'static str,
    /// The settled ψ amplitude [rad] (null: not finite).
    pub amplitude_psi_rad: Option<f64>,
    /// Its frequency [Hz] (null: none).
    pub frequency_hz: Option<f64>,
    /// The mean sliding power [W] (null: not finite).
    pub mean_sliding_power_w: Option<f64>,
    /// Whether the run settled within the time bound.
    pub settled: bool,
    /// What it settled on.
    pub outcome: &'static str,
    /// A remark (null: none).
    pub note: Option<String>,
    /// Simulated time [s].
    pub simulated_s: f64,
}

/// A point of the basin edge (the unstable branch).
#[derive(Debug, Serialize, JsonSchema)]
pub struct EdgePointOut {
    /// Towing speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// The unstable cycle's ψ amplitude estimate [rad] (null: not finite).
    pub amplitude_psi_rad: Option<f64>,
    /// The largest initial kick that decays [rad/s].
    pub kick_decays_rad_per_s: f64,
    /// The smallest initial kick that grows [rad/s].
    pub kick_grows_rad_per_s: f64,
    /// The stable cycle's ψ amplitude it grows to [rad] (null: not finite).
    pub cycle_amplitude_psi_rad: Option<f64>,
}

/// The linear theory at one swept value.
#[derive(Debug, Serialize, JsonSchema)]
pub struct LinearPoint {
    /// Towing speed v [m/s].
    pub v_m_per_s: f64,
    /// Caster length l [m].
    pub l_m: f64,
    /// Whether straight rolling is linearly stable (null: not decided).
    pub straight_rolling_stable: Option<bool>,
}
