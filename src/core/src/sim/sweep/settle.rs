//! [`SpeedRun`]: one tyre simulation at one speed, stepped in slices until its motion has settled
//! on a cycle, decayed to straight rolling, left the model's domain or used its time.
//!
//! The cycles are cut at ψ's upward zero crossings (linear interpolation between macro steps);
//! each cycle's amplitude is its largest |ψ|, its sliding heat the growth of the simulation's
//! ∫∫ p_d |v_Py| dx dt ((4.90), (4.93): the dynamic friction force density times the slip speed,
//! integrated along the contact line and in time) over the cycle.

use crate::sim::Status;
use crate::sim::tyre::TyreSim;

/// When a run counts as settled, and how long it may take.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SettleSettings {
    /// Cycles compared (the settled window) [-].
    pub window_cycles: usize,
    /// Largest relative spread (max − min)/mean of the window's amplitudes and periods.
    pub rel_tol: f64,
    /// A cycle below this amplitude is straight rolling [rad].
    pub rest_amplitude_rad: f64,
    /// Simulated time before a cycle may count (the start's transient) [s].
    pub min_time_s: f64,
    /// Most simulated time per run [s] (the work bound).
    pub max_time_s: f64,
}

impl Default for SettleSettings {
    /// 6 cycles within 0.1 %, rest below 1e-6 rad, 2 s to 60 s.
    fn default() -> Self {
        SettleSettings {
            window_cycles: 6,
            rel_tol: 1e-3,
            rest_amplitude_rad: 1e-6,
            min_time_s: 2.0,
            max_time_s: 60.0,
        }
    }
}

/// One cycle of ψ between upward zero crossings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// Start (upward crossing) [s].
    pub t_start_s: f64,
    /// Period [s].
    pub period_s: f64,
    /// Largest |ψ| in the cycle [rad].
    pub amplitude_rad: f64,
    /// Sliding heat over the cycle [J].
    pub heat_j: f64,
}

/// What a run came to.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Still running (more slices needed).
    Running,
    /// The last cycles repeat: amplitude, frequency and mean sliding power over the settled window.
    Cycle {
        /// Largest |ψ| over the window [rad].
        amplitude_rad: f64,
        /// 1 / mean period of the window [Hz].
        frequency_hz: f64,
        /// Sliding heat of the window / its duration [W].
        mean_sliding_power_w: f64,
    },
    /// Decayed to straight rolling (a cycle below the rest amplitude, or the simulation at rest):
    /// the last cycles' figures (the amplitude below the rest amplitude).
    Decayed {
        /// Largest |ψ| of the last cycle [rad] (0 if the simulation came to rest without one).
        amplitude_rad: f64,
        /// From the last cycles' mean period [Hz], if ψ crossed zero twice.
        frequency_hz: Option<f64>,
        /// Mean sliding power over them [W].
        mean_sliding_power_w: f64,
    },
    /// The time bound was reached first: the last window's figures, not settled.
    Unsettled {
        /// Largest |ψ| over the last cycles [rad].
        amplitude_rad: f64,
        /// From their mean period [Hz], if ψ still crossed zero.
        frequency_hz: Option<f64>,
        /// Mean sliding power over them [W].
        mean_sliding_power_w: f64,
    },
    /// The motion left the model's domain (|ψ| → π/2, a near-vertical contact line) or blew up.
    Diverged {
        /// The simulation's reason, with the time.
        reason: String,
    },
}

/// A simulation at one speed with its cycle record.
#[derive(Clone, Debug)]
pub struct SpeedRun {
    sim: TyreSim,
    settings: SettleSettings,
    cycles: Vec<Cycle>,
    /// (time, heat) at the last upward crossing.
    last_up: Option<(f64, f64)>,
    cycle_max: f64,
    prev: (f64, f64),
    outcome: Outcome,
}

impl SpeedRun {
    /// Wraps a fresh (or restarted) simulation.
    pub fn new(sim: TyreSim, settings: SettleSettings) -> Self {
        let prev = (sim.t(), sim.psi_rad());
        SpeedRun {
            sim,
            settings,
            cycles: Vec::new(),
            last_up: None,
            cycle_max: 0.0,
            prev,
            outcome: Outcome::Running,
        }
    }

    /// The simulation (its end state once finished).
    pub fn sim(&self) -> &TyreSim {
        &self.sim
    }
    /// The cycles so far.
    pub fn cycles(&self) -> &[Cycle] {
        &self.cycles
    }
    /// The outcome so far.
    pub fn outcome(&self) -> &Outcome {
        &self.outcome
    }

    /// Simulates up to `slice_s` more seconds (fewer if it finishes); true while running.
    pub fn step(&mut self, slice_s: f64) -> bool {
        if self.outcome != Outcome::Running {
            return false;
        }
        let t_stop = (self.sim.t() + slice_s).min(self.settings.max_time_s);
        while self.sim.t() + 0.5 * self.sim.config().dt_s < t_stop {
            match self.sim.step() {
                Status::Diverged { reason, t } => {
                    self.outcome = Outcome::Diverged {
                        reason: format!("{reason} (t = {t:.3} s)"),
                    };
                    return false;
                }
                Status::Settled { .. } => {
                    self.outcome = self.decayed();
                    return false;
                }
                Status::Running => {}
            }
            if self.observe() {
                return false;
            }
        }
        if self.sim.t() + 0.5 * self.sim.config().dt_s >= self.settings.max_time_s {
            self.outcome = self.unsettled();
            return false;
        }
        true
    }

    /// Runs to the end; the outcome.
    pub fn finish(&mut self) -> &Outcome {
        while self.step(self.settings.max_time_s) {}
        &self.outcome
    }

    /// Records the macro step just taken; true once the outcome is decided.
    fn observe(&mut self) -> bool {
        let (t0, p0) = self.prev;
        let (t1, p1) = (self.sim.t(), self.sim.psi_rad());
        self.prev = (t1, p1);
        self.cycle_max = self.cycle_max.max(p1.abs());
        if !(p0 < 0.0 && p1 >= 0.0) {
            return false;
        }
        let up = t0 + p0 / (p0 - p1) * (t1 - t0);
        let heat = self.sim.sliding_heat_j();
        if let Some((t_prev, h_prev)) = self.last_up {
            self.cycles.push(Cycle {
                t_start_s: t_prev,
                period_s: up - t_prev,
                amplitude_rad: self.cycle_max,
                heat_j: heat - h_prev,
            });
        }
        self.last_up = Some((up, heat));
        self.cycle_max = p1.abs();
        self.decide()
    }

    /// The settled / decayed tests after a completed cycle.
    fn decide(&mut self) -> bool {
        let Some(last) = self.cycles.last() else {
            return false;
        };
        if last.amplitude_rad < self.settings.rest_amplitude_rad {
            self.outcome = self.decayed();
            return true;
        }
        let k = self.settings.window_cycles.max(2);
        if self.cycles.len() < k
            || self.cycles[self.cycles.len() - k].t_start_s < self.settings.min_time_s
        {
            return false;
        }
        let w = &self.cycles[self.cycles.len() - k..];
        let spread = |f: fn(&Cycle) -> f64| {
            let (lo, hi, sum) = w
                .iter()
                .map(f)
                .fold((f64::INFINITY, 0.0f64, 0.0), |(lo, hi, s), x| {
                    (lo.min(x), hi.max(x), s + x)
                });
            (hi - lo) / (sum / w.len() as f64)
        };
        if spread(|c| c.amplitude_rad) <= self.settings.rel_tol
            && spread(|c| c.period_s) <= self.settings.rel_tol
        {
            let (amp, freq, power) = window_figures(w);
            self.outcome = Outcome::Cycle {
                amplitude_rad: amp,
                frequency_hz: freq,
                mean_sliding_power_w: power,
            };
            return true;
        }
        false
    }

    /// [`Outcome::Decayed`] with the last cycles' figures.
    fn decayed(&self) -> Outcome {
        let k = self.settings.window_cycles.max(2).min(self.cycles.len());
        let w = &self.cycles[self.cycles.len() - k..];
        let (_, freq, power) = window_figures(w);
        Outcome::Decayed {
            amplitude_rad: w.last().map_or(0.0, |c| c.amplitude_rad),
            frequency_hz: (k >= 2).then_some(freq),
            mean_sliding_power_w: if k == 0 { 0.0 } else { power },
        }
    }

    /// The figures of the last window when time ran out.
    fn unsettled(&self) -> Outcome {
        let k = self.settings.window_cycles.max(2).min(self.cycles.len());
        if k == 0 {
            return Outcome::Unsettled {
                amplitude_rad: self.cycle_max,
                frequency_hz: None,
                mean_sliding_power_w: self.sim.sliding_heat_j() / self.sim.t().max(1e-9),
            };
        }
        let (amp, freq, power) = window_figures(&self.cycles[self.cycles.len() - k..]);
        Outcome::Unsettled {
            amplitude_rad: amp.max(self.cycle_max),
            frequency_hz: Some(freq),
            mean_sliding_power_w: power,
        }
    }
}

/// (largest amplitude, 1 / mean period, heat / duration) of consecutive cycles.
fn window_figures(w: &[Cycle]) -> (f64, f64, f64) {
    let duration: f64 = w.iter().map(|c| c.period_s).sum();
    let heat: f64 = w.iter().map(|c| c.heat_j).sum();
    let amp = w.iter().fold(0.0f64, |m, c| m.max(c.amplitude_rad));
    (amp, w.len() as f64 / duration, heat / duration)
}
