//! The phase-space picture at the operating point (Fig 3.7b): the computed orbits as closed curves
//! in (ψ, ψ̇, q), and a live trajectory of (3.19) from (ψ0, 0, 0) that shows on which side of the
//! unstable orbit the motion ends. Everything is computed here, in the update step.

use crate::app::state::nonlinear_state::NonlinearSettings;
use crate::orbit::flow::FlowSettings;
use crate::orbit::rigid::RigidFamily;
use crate::orbit::shooting::{Orbit, orbit_samples};
use crate::sim::Status;
use crate::sim::rigid::RigidSim;
use web_time::{Duration, Instant};

/// Step of the live trajectory [s].
pub const DT_S: f64 = 1e-3;
/// Points kept of the live trajectory (one every [`TRAIL_EVERY`] steps).
pub const TRAIL_POINTS: usize = 4000;
/// Steps between two kept points.
pub const TRAIL_EVERY: u64 = 4;
/// Longest simulated time of one run [s] (the motion has settled long before).
pub const T_MAX_S: f64 = 120.0;

/// One computed orbit as a closed curve.
#[derive(Clone, Debug, PartialEq)]
pub struct OrbitCurve {
    /// Points (ψ [rad], ψ̇ [rad/s], q [m]).
    pub points: Vec<[f64; 3]>,
    /// Orbitally stable.
    pub stable: bool,
    /// Frequency [Hz].
    pub frequency_hz: f64,
    /// max |ψ| [rad].
    pub amplitude_psi_rad: f64,
}

/// The orbits and the live run.
#[derive(Default)]
pub struct PhaseJob {
    key: Option<NonlinearSettings>,
    orbits_generation: u64,
    /// The orbits drawn.
    pub orbits: Vec<OrbitCurve>,
    sim: Option<RigidSim>,
    steps: u64,
    /// Recent points of the live trajectory (ψ, ψ̇, q).
    pub trail: Vec<[f64; 3]>,
    /// Why the run stopped or could not start.
    pub status: Option<String>,
    /// Largest |ψ| over the last simulated second [rad].
    pub recent_amplitude_rad: f64,
    recent: Vec<f64>,
}

impl PhaseJob {
    /// Restarts the live run if anything it depends on changed.
    pub fn sync(&mut self, s: &NonlinearSettings) {
        if self.key == Some(*s) {
            return;
        }
        self.key = Some(*s);
        self.restart(s);
    }

    /// Starts the run again from (ψ0, 0, 0).
    pub fn restart(&mut self, s: &NonlinearSettings) {
        self.trail.clear();
        self.recent.clear();
        self.steps = 0;
        self.recent_amplitude_rad = 0.0;
        let made = s.check().and_then(|()| {
            RigidSim::new(s.trolley(), [s.psi0_rad, 0.0, 0.0], DT_S).map_err(|e| e.to_string())
        });
        match made {
            Ok(sim) => {
                self.trail.push(sim.state);
                self.sim = Some(sim);
                self.status = None;
            }
            Err(e) => {
                self.sim = None;
                self.status = Some(format!("Trajectory: {e}"));
            }
        }
    }

    /// Replaces the orbits by `cycles` (once per generation of the diagram's cycles).
    pub fn set_orbits(
        &mut self,
        s: &NonlinearSettings,
        cycles: &[(Orbit, crate::orbit::trolley::CycleReport)],
        generation: u64,
    ) {
        if generation == self.orbits_generation {
            return;
        }
        self.orbits_generation = generation;
        self.orbits.clear();
        let Ok(f) = RigidFamily::new(s.trolley()) else {
            return;
        };
        for (o, r) in cycles {
            match orbit_samples(&f, &o.x0, o.period_s, 8, &FlowSettings::default()) {
                Ok(pts) => self.orbits.push(OrbitCurve {
                    points: pts
                        .iter()
                        .filter(|(_, x)| x.len() == 3)
                        .map(|(_, x)| [x[0], x[1], x[2]])
                        .collect(),
                    stable: r.stable,
                    frequency_hz: r.frequency_hz,
                    amplitude_psi_rad: r.amplitude_psi_rad,
                }),
                Err(e) => self.status = Some(format!("Orbit samples: {e}")),
            }
        }
    }

    /// Advances the live run by `wall_dt_s` of real time, at most for `budget`; true while running.
    pub fn frame(&mut self, wall_dt_s: f64, budget: Duration) -> bool {
        let Some(sim) = self.sim.as_mut() else {
            return false;
        };
        if sim.t >= T_MAX_S {
            return false;
        }
        let start = Instant::now();
        let n = (wall_dt_s.clamp(0.0, 0.1) / DT_S).ceil() as u64;
        for _ in 0..n {
            match sim.step() {
                Status::Running | Status::Settled { .. } => {}
                Status::Diverged { reason, t } => {
                    self.status = Some(format!("Trajectory stopped at t = {t:.2} s: {reason}"));
                    self.sim = None;
                    return false;
                }
            }
            self.steps += 1;
            self.recent.push(sim.state[0].abs());
            if self.steps.is_multiple_of(TRAIL_EVERY) {
                self.trail.push(sim.state);
                if self.trail.len() > TRAIL_POINTS {
                    let extra = self.trail.len() - TRAIL_POINTS;
                    self.trail.drain(..extra);
                }
            }
            if start.elapsed() >= budget {
                break;
            }
        }
        let keep = (1.0 / DT_S) as usize;
        if self.recent.len() > 2 * keep {
            let extra = self.recent.len() - keep;
            self.recent.drain(..extra);
        }
        self.recent_amplitude_rad = self.recent.iter().fold(0.0, |m, x| m.max(*x));
        true
    }

    /// Simulated time of the live run [s].
    pub fn t_s(&self) -> f64 {
        self.steps as f64 * DT_S
    }
}
