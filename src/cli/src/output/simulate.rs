//! `shimmy simulate`.

use schemars::JsonSchema;
use serde::Serialize;

/// A simulation's result: the elastic tyre (4.20) or the rigid wheel (3.19)/(3.23).
#[derive(Debug, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum SimulateOutput {
    /// `--model brush|string|steer`.
    Tyre(TyreSimulation),
    /// `--model rigid` (and `--cubic`).
    Rigid(RigidSimulation),
}

/// The caster with an elastic tyre.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreSimulation {
    /// brush, string or steer.
    pub model: &'static str,
    /// "ok" or "diverged".
    pub status: &'static str,
    /// Why it diverged (null: it did not).
    pub reason: Option<String>,
    /// Whether the motion settled (the run stopped early).
    pub settled: bool,
    /// The settled motion's figures (null: no samples).
    pub summary: Option<TyreSummary>,
    /// The simulated time reached [s].
    pub t_end: f64,
    /// The caster's energy balance residual [J].
    pub energy_residual_j: f64,
    /// Heat of sliding [J] (0 in pure rolling).
    pub sliding_heat_j: f64,
    /// Macro steps taken.
    pub steps: u64,
    /// Sub-steps taken.
    pub substeps: u64,
    /// The tyre's lateral deformation at the end.
    pub snapshot: Snapshot,
    /// Sample times [s].
    pub t: Vec<f64>,
    /// The caster angle ψ at those times [rad].
    pub psi: Vec<f64>,
}

/// Figures of the tyre's settled motion (the last part of the run).
#[derive(Debug, Serialize, JsonSchema)]
pub struct TyreSummary {
    /// ψ at the end [rad].
    pub psi_final_rad: f64,
    /// Half the peak-to-peak ψ [rad].
    pub amplitude_psi_rad: f64,
    /// Old name of `psi_final_rad` (kept for one release).
    pub psi_final: f64,
    /// Old name of `amplitude_psi_rad` (kept for one release).
    pub amplitude: f64,
    /// The oscillation's frequency [Hz] (null: none measured).
    pub frequency_hz: Option<f64>,
    /// The largest lateral deformation [m].
    pub max_deformation_m: f64,
    /// The largest tangential acceleration of the contact line [m/s²].
    pub max_tangential_acceleration_m_per_s2: f64,
    /// The mean sliding power [W].
    pub mean_sliding_power_w: f64,
}

/// The contact line's deformation q(x) at the end of the run.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Snapshot {
    /// Positions along the wheel's centre plane [m] (121 points over −3a … 1.5a).
    pub x_m: Vec<f64>,
    /// Lateral deformation there [m].
    pub q_m: Vec<f64>,
}

/// The rigid wheel (3.19), or with `--cubic` its third-order truncation (3.23).
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigidSimulation {
    /// "rigid".
    pub model: &'static str,
    /// "cubic (3.23)" with `--cubic` (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub form: Option<&'static str>,
    /// "ok" or "diverged".
    pub status: &'static str,
    /// Why it diverged (null: it did not).
    pub reason: Option<String>,
    /// Figures of the motion.
    pub summary: RigidSummary,
    /// Sample times [s].
    pub t: Vec<f64>,
    /// The caster angle ψ at those times [rad].
    pub psi: Vec<f64>,
}

/// Figures of the rigid wheel's motion (the settled part: the last 30 % of the run).
#[derive(Debug, Serialize, JsonSchema)]
pub struct RigidSummary {
    /// ψ at the end [rad].
    pub psi_final_rad: f64,
    /// The settled oscillation's ψ amplitude [rad] (null: it did not settle).
    pub amplitude_psi_rad: Option<f64>,
    /// Its frequency [Hz] (null: it did not settle).
    pub frequency_hz: Option<f64>,
    /// The lateral displacement q at the end [m].
    pub q_final_m: f64,
    /// Old name of `psi_final_rad` (kept for one release).
    pub psi_final: f64,
    /// Old name of `amplitude_psi_rad` (kept for one release).
    pub amplitude: Option<f64>,
}
