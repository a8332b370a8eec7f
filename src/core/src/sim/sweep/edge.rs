//! [`BasinEdge`]: the unstable branch of Fig 5.23c at one speed, computed as the edge of the basin
//! of straight rolling. Where straight rolling is linearly stable (sec. 5.3.5: "the linearly stable
//! stationary rolling coexists with the tiny stable periodic motion with microslips") a small start
//! decays and a large one grows to the stable cycle; the size of the start, a kick ψ̇(0) = −κ from
//! rest (ψ(0) = 0, q ≡ 0; the direction of the seed's ch. 5 runs, ψ̇(0) = −0.1 rad/s), is bisected
//! between the two (geometrically, until κ_grows/κ_decays − 1 ≤ the tolerance).
//!
//! A run near the edge lingers near the unstable cycle before it leaves for rest or for the stable
//! cycle. The edge's amplitude reported is the per-cycle max |ψ| (cycles between ψ's upward zero
//! crossings, the first one after the kick skipped) of the two bracketing runs at the last cycle
//! where they still agree within [`AGREE`], averaged: the amplitude at which the motion from the
//! edge stays longest before the two sides part.
//!
//! Classification of a run: it *grows* once a cycle reaches [`GROWN`] × the stable cycle's
//! amplitude; it *decays* once a cycle falls below the largest amplitude of the small start that
//! was seen to decay (it is then where that start was), or it comes to rest.

use super::EdgePoint;
use super::settle::{Outcome, SettleSettings, SpeedRun};
use crate::sim::tyre::{TyreSim, TyreSimConfig};

/// Relative agreement of the bracketing runs' cycle amplitudes that counts as "still together".
pub const AGREE: f64 = 0.05;
/// Fraction of the stable cycle's amplitude at which a run counts as grown to it.
pub const GROWN: f64 = 0.9;
/// Kicks tried, in order, for a start that reaches a stable cycle [rad/s].
pub const LARGE_KICKS: [f64; 3] = [0.1, 0.3, 1.0];
/// Simulated time per [`BasinEdge::step`] slice [s].
const SLICE_S: f64 = 1.0;

#[derive(Clone, Debug)]
enum Phase {
    /// The small kick: must decay.
    Small,
    /// The i-th large kick: looking for the stable cycle.
    Large(usize),
    /// Bisecting (lo decays, hi grows).
    Bisect,
    Done,
}

/// How a bisection run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Verdict {
    Decays,
    Grows,
}

/// The bisection at one speed; a slice of simulated time per [`Self::step`].
#[derive(Clone, Debug)]
pub struct BasinEdge {
    cfg: TyreSimConfig,
    settings: SettleSettings,
    /// The bisection runs' settings: they never "settle" on a repeating window, they are
    /// classified here.
    bisect_settings: SettleSettings,
    rel_tol: f64,
    phase: Phase,
    run: Option<(f64, SpeedRun)>,
    small_kick: f64,
    /// Largest amplitude of the small start that decayed [rad].
    small_amp: f64,
    /// The stable cycle's amplitude [rad].
    cycle_amp: f64,
    lo: (f64, Vec<f64>),
    hi: (f64, Vec<f64>),
    result: Option<Result<EdgePoint, String>>,
}

impl BasinEdge {
    /// The bisection at `cfg`'s speed (straight rolling linearly stable there, checked by the caller).
    pub fn new(
        cfg: TyreSimConfig,
        settings: SettleSettings,
        small_kick: f64,
        rel_tol: f64,
    ) -> Self {
        BasinEdge {
            cfg,
            settings,
            bisect_settings: SettleSettings {
                rel_tol: 1e-12,
                ..settings
            },
            rel_tol,
            phase: Phase::Small,
            run: None,
            small_kick,
            small_amp: 0.0,
            cycle_amp: 0.0,
            lo: (small_kick, Vec::new()),
            hi: (f64::NAN, Vec::new()),
            result: None,
        }
    }

    /// The speed [m/s].
    pub fn speed_m_per_s(&self) -> f64 {
        self.cfg.tyre.speed_m_per_s
    }

    /// The edge, or why there is none here (`None` while running).
    pub fn result(&self) -> Option<&Result<EdgePoint, String>> {
        self.result.as_ref()
    }

    /// Simulates up to one slice; true while work is left.
    pub fn step(&mut self) -> bool {
        if matches!(self.phase, Phase::Done) {
            return false;
        }
        let kick = match self.phase {
            Phase::Small => self.small_kick,
            Phase::Large(i) => LARGE_KICKS[i],
            Phase::Bisect => (self.lo.0 * self.hi.0).sqrt(),
            Phase::Done => return false,
        };
        if self.run.is_none() {
            let cfg = TyreSimConfig {
                psi0_rad: 0.0,
                psi_dot0_rad_per_s: -kick,
                ..self.cfg
            };
            match TyreSim::new(cfg) {
                Ok(sim) => {
                    let settings = if matches!(self.phase, Phase::Bisect) {
                        self.bisect_settings
                    } else {
                        self.settings
                    };
                    self.run = Some((kick, SpeedRun::new(sim, settings)));
                }
                Err(e) => return self.fail(format!("kick {kick} rad/s: {}", e.0)),
            }
        }
        let Some((_, run)) = self.run.as_mut() else {
            return false;
        };
        let going = run.step(SLICE_S);
        let amps: Vec<f64> = run.cycles().iter().map(|c| c.amplitude_rad).collect();
        let outcome = run.outcome().clone();
        match self.classify(&amps, &outcome, going) {
            None => true,
            Some(v) => {
                self.run = None;
                self.conclude(self.phase.clone(), kick, v, amps, &outcome)
            }
        }
    }

    /// The verdict on a run so far (`None`: keep going). Before the stable cycle is known (small
    /// and large starts) only the run's own outcome decides.
    fn classify(&self, amps: &[f64], o: &Outcome, going: bool) -> Option<Result<Verdict, String>> {
        if let Outcome::Diverged { reason } = o {
            return Some(Err(reason.clone()));
        }
        let later = amps.get(1..).unwrap_or(&[]);
        let bisecting = matches!(self.phase, Phase::Bisect);
        if bisecting && later.iter().any(|&a| a >= GROWN * self.cycle_amp) {
            return Some(Ok(Verdict::Grows));
        }
        // below the small start that decayed: it is where that start was (not for the small start)
        let below_small = self.small_amp > 0.0 && later.last().is_some_and(|&a| a < self.small_amp);
        if !matches!(self.phase, Phase::Small)
            && (below_small || (bisecting && matches!(o, Outcome::Decayed { .. })))
        {
            return Some(Ok(Verdict::Decays));
        }
        if going {
            return None;
        }
        Some(Ok(match o {
            Outcome::Decayed { .. } => Verdict::Decays,
            Outcome::Cycle { .. } => Verdict::Grows,
            // out of time: the trend of the cycle amplitudes decides
            _ => match (amps.get(1), amps.last()) {
                (Some(a), Some(b)) if b > a => Verdict::Grows,
                _ => Verdict::Decays,
            },
        }))
    }

    fn conclude(
        &mut self,
        phase: Phase,
        kick: f64,
        v: Result<Verdict, String>,
        amps: Vec<f64>,
        o: &Outcome,
    ) -> bool {
        let v = match v {
            Ok(v) => v,
            Err(reason) => {
                return self.fail(format!("the start κ = {kick:.4e} rad/s diverged: {reason}"));
            }
        };
        match phase {
            Phase::Small => {
                if v != Verdict::Decays {
                    return self.fail(format!(
                        "the small start κ = {kick:.1e} rad/s does not decay"
                    ));
                }
                self.small_amp = amps.iter().fold(0.0f64, |m, a| m.max(*a));
                self.lo = (kick, amps);
                self.phase = Phase::Large(0);
            }
            Phase::Large(i) => {
                let cycle = match o {
                    Outcome::Unsettled { amplitude_rad, .. } if v == Verdict::Grows => {
                        Some(*amplitude_rad)
                    }
                    Outcome::Cycle { amplitude_rad, .. } => Some(*amplitude_rad),
                    _ => None,
                };
                match cycle {
                    Some(a) if a > self.small_amp => {
                        self.cycle_amp = a;
                        self.hi = (kick, amps);
                        self.phase = Phase::Bisect;
                    }
                    _ if i + 1 < LARGE_KICKS.len() => self.phase = Phase::Large(i + 1),
                    _ => {
                        return self.fail(format!(
                            "no start up to κ = {kick} rad/s reaches a cycle: straight rolling only"
                        ));
                    }
                }
            }
            Phase::Bisect => {
                if v == Verdict::Grows {
                    self.hi = (kick, amps);
                } else {
                    self.lo = (kick, amps);
                }
            }
            Phase::Done => return false,
        }
        if matches!(self.phase, Phase::Bisect) && self.hi.0 / self.lo.0 - 1.0 <= self.rel_tol {
            self.finish();
            return false;
        }
        true
    }

    /// The edge from the bracketing runs (see the module's doc).
    fn finish(&mut self) {
        let (a, b) = (&self.lo.1, &self.hi.1);
        let n = a.len().min(b.len());
        let together = |j: usize| (a[j] - b[j]).abs() <= AGREE * a[j].max(b[j]);
        let j = (1..n).take_while(|&j| together(j)).last().unwrap_or(0);
        let amp = if n == 0 {
            f64::NAN
        } else {
            0.5 * (a[j] + b[j])
        };
        self.phase = Phase::Done;
        self.result = Some(if amp.is_finite() {
            Ok(EdgePoint {
                v_m_per_s: self.speed_m_per_s(),
                l_m: self.cfg.tyre.caster_m,
                amplitude_psi_rad: amp,
                kick_decays_rad_per_s: self.lo.0,
                kick_grows_rad_per_s: self.hi.0,
                cycle_amplitude_psi_rad: self.cycle_amp,
            })
        } else {
            Err("the bracketing runs completed no cycle".into())
        });
    }

    fn fail(&mut self, why: String) -> bool {
        self.phase = Phase::Done;
        self.run = None;
        self.result = Some(Err(format!(
            "v = {:.4} m/s, l = {:.4} m: {why}",
            self.speed_m_per_s(),
            self.cfg.tyre.caster_m
        )));
        false
    }
}
