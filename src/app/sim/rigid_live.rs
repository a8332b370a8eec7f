//! The rigid wheel in the live view: the third-order form (3.23) at the chart's own V, L, ζ, κ, χ
//! (so the motion belongs to the chart shown), in T = ω_n t. Times and rates are shown in seconds
//! with the Table 3.1 trolley's ω_n and lengths with its l_c (k_l = 100 N/m inferred, docs/physics/nonlinear.md).

use crate::model::ModelParams;
use crate::model::presets::Presets;
use crate::sim::Status;
use crate::sim::rigid_cubic::CubicRigidSim;
use crate::stability::rigid::Rigid;

/// Step in wall-clock-independent simulated seconds.
pub const DT_S: f64 = 1e-3;

/// A running rigid-wheel motion.
#[derive(Clone, Debug)]
pub struct RigidLive {
    /// The dimensionless simulation.
    pub sim: CubicRigidSim,
    /// ω_n used for seconds [rad/s].
    pub omega_n_rad_per_s: f64,
    /// l_c used for metres [m].
    pub length_m: f64,
    /// Steps taken.
    pub steps: u64,
    /// Towing speed v = V ω_n l_c [m/s] (3.20).
    pub speed_m_per_s: f64,
    /// Caster length l = L l_c [m].
    pub caster_m: f64,
}

impl RigidLive {
    /// Starts from ψ = 0, q = 0 with dψ/dt = `kick_rad_per_s`.
    pub fn new(p: &ModelParams, kick_rad_per_s: f64) -> Result<Self, String> {
        let t = Presets::get().trolley;
        let wn = t.omega_n_rad_per_s();
        let rigid = Rigid::of(p);
        let sim = CubicRigidSim::new(rigid, p.l, [0.0, kick_rad_per_s / wn, 0.0], DT_S * wn)
            .map_err(|e| format!("Simulation: {e}"))?;
        Ok(RigidLive {
            sim,
            omega_n_rad_per_s: wn,
            length_m: t.caster_cg_m,
            steps: 0,
            speed_m_per_s: p.v * wn * t.caster_cg_m,
            caster_m: p.l * t.caster_cg_m,
        })
    }

    /// Time [s].
    pub fn t_s(&self) -> f64 {
        self.steps as f64 * DT_S
    }
    /// ψ [rad].
    pub fn psi_rad(&self) -> f64 {
        self.sim.state[0]
    }
    /// dψ/dt [rad/s].
    pub fn psi_dot_rad_per_s(&self) -> f64 {
        self.sim.state[1] * self.omega_n_rad_per_s
    }
    /// d²ψ/dt² [rad/s²].
    pub fn psi_ddot_rad_per_s2(&self) -> f64 {
        self.sim.rhs(&self.sim.state)[1] * self.omega_n_rad_per_s * self.omega_n_rad_per_s
    }
    /// Lateral displacement of the king pin q [m].
    pub fn q_m(&self) -> f64 {
        self.sim.state[2] * self.length_m
    }
    /// One step of [`DT_S`].
    pub fn step(&mut self) -> Status {
        let s = self.sim.step();
        if s == Status::Running {
            self.steps += 1;
        }
        match s {
            Status::Diverged { reason, t } => Status::Diverged {
                reason,
                t: t / self.omega_n_rad_per_s,
            },
            other => other,
        }
    }
    /// Adds Δ(dψ/dt) [rad/s].
    pub fn kick(&mut self, delta_rad_per_s: f64) {
        if delta_rad_per_s.is_finite() && delta_rad_per_s.abs() <= 100.0 {
            self.sim.state[1] += delta_rad_per_s / self.omega_n_rad_per_s;
        }
    }
}
