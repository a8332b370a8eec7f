//! Sampled time series of a tyre simulation and the summary of its settled motion.

use super::signal::amplitude_and_frequency;
use super::tyre::TyreSim;

/// Tangential acceleration arm of sec. 5.3.2: a_t = l_p ψ̈ with l_p = 0.5 m.
pub const ARM_LP_M: f64 = 0.5;

/// Samples of one run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    /// Time [s].
    pub t_s: Vec<f64>,
    /// ψ [rad].
    pub psi_rad: Vec<f64>,
    /// ψ̇ [rad/s].
    pub psi_dot_rad_per_s: Vec<f64>,
    /// ψ̈ [rad/s²].
    pub psi_ddot_rad_per_s2: Vec<f64>,
    /// Largest |q| on the patch [m].
    pub max_deformation_m: Vec<f64>,
    /// Sliding power ∫ p_d |v_Py| dx [W].
    pub sliding_power_w: Vec<f64>,
    /// Fraction of the patch sliding.
    pub sliding_fraction: Vec<f64>,
}

/// What a run came to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// ψ at the end [rad].
    pub psi_final_rad: f64,
    /// Largest |ψ| over the last 30 % of the run [rad].
    pub amplitude_rad: f64,
    /// Mean frequency of ψ's upward zero crossings over the last 30 % [Hz], if it oscillates.
    pub frequency_hz: Option<f64>,
    /// Largest |q| over the last 30 % [m].
    pub max_deformation_m: f64,
    /// Largest |a_t| = l_p|ψ̈| over the last 30 % [m/s²].
    pub max_tangential_acceleration_m_per_s2: f64,
    /// Mean sliding power over the last 30 % [W].
    pub mean_sliding_power_w: f64,
}

impl Trace {
    /// Appends the current state of `sim`.
    pub fn push(&mut self, sim: &TyreSim) {
        let max_q = sim
            .deformation_m()
            .iter()
            .fold(0.0f64, |m, q| m.max(q.abs()));
        self.push_caster(
            sim.t(),
            [
                sim.psi_rad(),
                sim.psi_dot_rad_per_s(),
                sim.psi_ddot_rad_per_s2(),
            ],
            max_q,
        );
        if let (Some(p), Some(f)) = (
            self.sliding_power_w.last_mut(),
            self.sliding_fraction.last_mut(),
        ) {
            *p = sim.sliding_power_w();
            *f = sim.sliding_fraction();
        }
    }

    /// Appends a sample of the caster alone: time [s], (ψ, dψ/dt, d²ψ/dt²) and the largest |q| [m]
    /// (no sliding).
    pub fn push_caster(&mut self, t_s: f64, psi: [f64; 3], max_q_m: f64) {
        self.t_s.push(t_s);
        self.psi_rad.push(psi[0]);
        self.psi_dot_rad_per_s.push(psi[1]);
        self.psi_ddot_rad_per_s2.push(psi[2]);
        self.max_deformation_m.push(max_q_m);
        self.sliding_power_w.push(0.0);
        self.sliding_fraction.push(0.0);
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// Whether nothing was sampled.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// Drops the oldest samples so at most `keep` remain (the app's rolling window).
    pub fn keep_last(&mut self, keep: usize) {
        let drop = self.len().saturating_sub(keep);
        if drop == 0 {
            return;
        }
        for v in [
            &mut self.t_s,
            &mut self.psi_rad,
            &mut self.psi_dot_rad_per_s,
            &mut self.psi_ddot_rad_per_s2,
            &mut self.max_deformation_m,
            &mut self.sliding_power_w,
            &mut self.sliding_fraction,
        ] {
            v.drain(..drop);
        }
    }

    /// The samples as CSV with a header row (SI units in the column names).
    pub fn to_csv(&self) -> String {
        let mut s = String::from(
            "t_s,psi_rad,psi_dot_rad_per_s,psi_ddot_rad_per_s2,a_t_m_per_s2,max_q_m,sliding_power_w,sliding_fraction\n",
        );
        for i in 0..self.len() {
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{}\n",
                self.t_s[i],
                self.psi_rad[i],
                self.psi_dot_rad_per_s[i],
                self.psi_ddot_rad_per_s2[i],
                ARM_LP_M * self.psi_ddot_rad_per_s2[i],
                self.max_deformation_m[i],
                self.sliding_power_w[i],
                self.sliding_fraction[i]
            ));
        }
        s
    }

    /// a_t = l_p ψ̈ [m/s²] (sec. 5.3.2).
    pub fn tangential_acceleration_m_per_s2(&self) -> Vec<f64> {
        self.psi_ddot_rad_per_s2
            .iter()
            .map(|a| ARM_LP_M * a)
            .collect()
    }

    /// The settled motion: statistics over the last 30 % of the samples (`None` if empty).
    pub fn summary(&self) -> Option<Summary> {
        let (&t_last, &psi_final) = (self.t_s.last()?, self.psi_rad.last()?);
        let from = 0.7 * t_last;
        let start = self.t_s.iter().position(|&t| t >= from).unwrap_or(0);
        let tail = |v: &[f64]| v[start..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let af = amplitude_and_frequency(&self.t_s, &self.psi_rad, from);
        let n = (self.len() - start).max(1) as f64;
        Some(Summary {
            psi_final_rad: psi_final,
            amplitude_rad: tail(&self.psi_rad),
            frequency_hz: af.map(|x| x.1),
            max_deformation_m: tail(&self.max_deformation_m),
            max_tangential_acceleration_m_per_s2: ARM_LP_M * tail(&self.psi_ddot_rad_per_s2),
            mean_sliding_power_w: self.sliding_power_w[start..].iter().sum::<f64>() / n,
        })
    }
}

/// Runs `sim` to `t_end` [s], sampling every `every` macro steps (and at the start); stops early
/// when it diverges. Returns the last status and the samples.
pub fn record(sim: &mut TyreSim, t_end: f64, every: u64) -> (super::Status, Trace) {
    let every = every.max(1);
    let mut trace = Trace::default();
    trace.push(sim);
    let mut status = sim.status().clone();
    let dt = sim.config().dt_s;
    while sim.t() + 0.5 * dt < t_end {
        status = sim.step();
        if matches!(status, super::Status::Diverged { .. }) {
            trace.push(sim);
            break;
        }
        if sim.step_counts().0.is_multiple_of(every) {
            trace.push(sim);
        }
    }
    (status, trace)
}
