//! [`SweepBranch`]: one direction of a brute-force speed sweep; each speed starts from the previous
//! speed's end state (ψ, ψ̇ and the contact line, [`TyreSim::restart_at`]), so a cycle is followed
//! past the speed where straight rolling regains stability and hysteresis shows (Fig 5.23c).

use super::settle::{Outcome, SettleSettings, SpeedRun};
use super::{Direction, SweepPoint, SweepSpec};
use crate::sim::tyre::{TyreSim, TyreSimConfig};
use serde::{Deserialize, Serialize};

/// What one speed of a sweep hands to the next: its end state (ψ, ψ̇ and the contact line's
/// nodes q, all that [`TyreSim::restart_at`] takes) and whether it had decayed (then the next
/// speed starts with the small kick). A leg run in chunks ([`SweepBranch::chunk`]) passes it from
/// chunk to chunk, so the chunks' points are the whole leg's, bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LegCarry {
    /// ψ at the end [rad].
    pub psi_rad: f64,
    /// ψ̇ at the end [rad/s].
    pub psi_dot_rad_per_s: f64,
    /// q on the nodes at the end [m].
    pub q_m: Vec<f64>,
    /// The speed's motion had decayed.
    pub decayed: bool,
}

impl LegCarry {
    fn of(sim: &TyreSim, decayed: bool) -> Self {
        LegCarry {
            psi_rad: sim.psi_rad(),
            psi_dot_rad_per_s: sim.psi_dot_rad_per_s(),
            q_m: sim.deformation_m().to_vec(),
            decayed,
        }
    }
}

/// One sweep direction, a slice of simulated time per [`Self::step`].
#[derive(Clone, Debug)]
pub struct SweepBranch {
    configs: Vec<TyreSimConfig>,
    direction: Direction,
    settings: SettleSettings,
    small_kick: f64,
    next: usize,
    run: Option<SpeedRun>,
    /// The previous speed's end state and whether it had decayed; `None`: start fresh.
    prev: Option<LegCarry>,
    points: Vec<SweepPoint>,
}

impl SweepBranch {
    /// The sweep of a validated spec in `direction`.
    pub fn new(spec: &SweepSpec, direction: Direction) -> Self {
        Self::chunk(spec, direction, 0..spec.n, None)
    }

    /// The speeds `range` of the sweep in `direction` (indices in sweep order: 0 is the first
    /// speed of the direction), starting from `carry`, the speed before's hand-over (`None`: fresh,
    /// as the leg's first speed does). Indices past the sweep's speeds are left out.
    pub fn chunk(
        spec: &SweepSpec,
        direction: Direction,
        range: std::ops::Range<usize>,
        carry: Option<LegCarry>,
    ) -> Self {
        let mut speeds = spec.values();
        if direction == Direction::Down {
            speeds.reverse();
        }
        let end = range.end.min(speeds.len());
        let start = range.start.min(end);
        SweepBranch {
            configs: speeds[start..end].iter().map(|&v| spec.at(v)).collect(),
            direction,
            settings: spec.settle,
            small_kick: spec.small_kick_rad_per_s,
            next: 0,
            run: None,
            prev: carry,
            points: Vec::new(),
        }
    }

    /// What the last speed simulated hands to the next (`None` after a divergence or before any).
    pub fn carry(&self) -> Option<&LegCarry> {
        self.prev.as_ref()
    }

    /// Points so far, in sweep order.
    pub fn points(&self) -> &[SweepPoint] {
        &self.points
    }
    /// Speeds finished out of all.
    pub fn progress(&self) -> (usize, usize) {
        (self.points.len(), self.configs.len())
    }

    /// Simulates up to `slice_s` seconds (at most one speed's end per call); true while work is left.
    pub fn step(&mut self, slice_s: f64) -> bool {
        if self.run.is_none() {
            if self.next >= self.configs.len() {
                return false;
            }
            let cfg = self.configs[self.next];
            self.next += 1;
            match self.start(cfg) {
                Ok(run) => self.run = Some(run),
                Err(reason) => {
                    self.points
                        .push(point(cfg, self.direction, &diverged(reason), 0.0));
                    self.prev = None;
                    return self.next < self.configs.len();
                }
            }
        }
        let Some(run) = self.run.as_mut() else {
            return false;
        };
        if run.step(slice_s) {
            return true;
        }
        let Some(run) = self.run.take() else {
            return false;
        };
        let cfg = *run.sim().config();
        let outcome = run.outcome().clone();
        self.points
            .push(point(cfg, self.direction, &outcome, run.sim().t()));
        self.prev = match outcome {
            Outcome::Diverged { .. } => None,
            Outcome::Decayed { .. } => Some(LegCarry::of(run.sim(), true)),
            _ => Some(LegCarry::of(run.sim(), false)),
        };
        self.next < self.configs.len()
    }

    /// The run at `cfg`: from the previous end state (kicked by the small kick if it had decayed),
    /// or fresh from the configuration's own start (the first speed, or after a divergence).
    fn start(&self, cfg: TyreSimConfig) -> Result<SpeedRun, String> {
        let sim = match &self.prev {
            Some(end) => {
                // (what `TyreSim::restart_at` does with the end state's ψ, ψ̇ and q)
                let mut s = TyreSim::from_state(cfg, end.psi_rad, end.psi_dot_rad_per_s, &end.q_m)
                    .map_err(|e| e.0)?;
                if end.decayed {
                    s.kick(self.small_kick).map_err(|e| e.0)?;
                }
                s
            }
            None => TyreSim::new(cfg).map_err(|e| e.0)?,
        };
        Ok(SpeedRun::new(sim, self.settings))
    }
}

fn diverged(reason: String) -> Outcome {
    Outcome::Diverged { reason }
}

/// The point an outcome gives.
pub(super) fn point(
    cfg: TyreSimConfig,
    direction: Direction,
    o: &Outcome,
    simulated_s: f64,
) -> SweepPoint {
    let (amp, freq, power, settled, name, note) = match o {
        Outcome::Cycle {
            amplitude_rad,
            frequency_hz,
            mean_sliding_power_w,
        } => (
            *amplitude_rad,
            Some(*frequency_hz),
            *mean_sliding_power_w,
            true,
            "cycle",
            None,
        ),
        Outcome::Decayed {
            amplitude_rad,
            frequency_hz,
            mean_sliding_power_w,
        } => (
            *amplitude_rad,
            *frequency_hz,
            *mean_sliding_power_w,
            true,
            "decayed",
            None,
        ),
        Outcome::Unsettled {
            amplitude_rad,
            frequency_hz,
            mean_sliding_power_w,
        } => (
            *amplitude_rad,
            *frequency_hz,
            *mean_sliding_power_w,
            false,
            "unsettled",
            None,
        ),
        Outcome::Diverged { reason } => (
            f64::NAN,
            None,
            f64::NAN,
            false,
            "diverged",
            Some(format!("{reason}; the next speed starts fresh")),
        ),
        Outcome::Running => (f64::NAN, None, f64::NAN, false, "running", None),
    };
    SweepPoint {
        v_m_per_s: cfg.tyre.speed_m_per_s,
        l_m: cfg.tyre.caster_m,
        direction,
        amplitude_psi_rad: amp,
        frequency_hz: freq,
        mean_sliding_power_w: power,
        settled,
        outcome: name,
        note,
        simulated_s,
    }
}
