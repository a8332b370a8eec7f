//! Brute-force speed sweeps of the tyre simulation with partial sliding (issue 10; the seed's
//! Fig 5.23c, sec. 5.3.5): at each speed the simulation runs until its motion settles, up the
//! speed range and back down, each speed starting from the previous speed's end state so that
//! hysteresis shows; and the unstable branch that the seed draws as "hypothetic" (dashed) is
//! computed as the edge of the basin of straight rolling, by bisection on the size of the
//! initial perturbation.
//!
//! - [`settle::SpeedRun`]: one speed until settled (cycle, decayed, unsettled, diverged).
//! - [`branch::SweepBranch`]: one direction of the sweep.
//! - [`edge::BasinEdge`]: the bisection at one speed.
//! - [`job::SweepJob`]: all of them, a slice per `step()` (the page), or on threads natively.

pub mod branch;
pub mod edge;
pub mod job;
pub mod settle;

pub use branch::{LegCarry, SweepBranch};
pub use edge::BasinEdge;
pub use job::{SLICE_S, SweepJob, SweepPart, SweepPartRun, SweepPiece};
pub use settle::{Outcome, SettleSettings, SpeedRun};

use crate::model::ModelKind;
use crate::sim::tyre::TyreSimConfig;
use std::fmt;

/// Most speeds of a sweep.
pub const MAX_SPEEDS: usize = 400;

/// The parameter a sweep varies.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Swept {
    /// The towing (belt) speed v [m/s] (Fig 5.23c).
    #[default]
    Speed,
    /// The caster length l [m], the speed held at the base's; with `rig_extra_inertia_kgm2`
    /// the rig's J_A follows l by (5.1) with that added inertia J_A+ (as the rig's charts do),
    /// else J_A stays the base's.
    Caster {
        /// J_A+ of the rig's law (5.1) [kg m²], or none: J_A fixed.
        rig_extra_inertia_kgm2: Option<f64>,
    },
}

impl Swept {
    /// The swept value at a point: its speed or its caster length.
    pub fn value_at(&self, v_m_per_s: f64, l_m: f64) -> f64 {
        match self {
            Swept::Speed => v_m_per_s,
            Swept::Caster { .. } => l_m,
        }
    }

    /// The parameter's name and unit, for messages: "v [m/s]" or "l [m]".
    pub fn label(&self) -> &'static str {
        match self {
            Swept::Speed => "v [m/s]",
            Swept::Caster { .. } => "l [m]",
        }
    }
}

/// What a sweep is asked to do.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepSpec {
    /// The simulation at the first speed (its ψ(0), ψ̇(0) are the sweeps' first start and the
    /// bisection's direction of perturbation; its friction decides sliding or pure rolling).
    pub base: TyreSimConfig,
    /// The linear model used to tell where straight rolling is linearly stable (the rig: steer).
    pub linear_kind: ModelKind,
    /// The parameter swept (by default the speed).
    #[serde(default)]
    pub swept: Swept,
    /// Lowest value of the swept parameter (m/s for the speed, m for the caster).
    pub from: f64,
    /// Highest value of the swept parameter.
    pub to: f64,
    /// Values, equally spaced including both ends.
    pub n: usize,
    /// Settling tests and the time bound of every run.
    pub settle: SettleSettings,
    /// The kick Δψ̇ [rad/s] added when the previous speed decayed to straight rolling, so that a
    /// linearly unstable straight rolling shows (the belt's noise, in the experiment).
    pub small_kick_rad_per_s: f64,
    /// Relative width (hi/lo − 1) at which the bisection on the kick stops.
    pub bisect_rel_tol: f64,
    /// Whether to bisect for the unstable branch at all.
    pub bisect: bool,
}

impl SweepSpec {
    /// A speed sweep over `range` [m/s] with the defaults: settling as
    /// [`SettleSettings::default`], small kick 1e-3 rad/s, bisection to 1 %.
    pub fn new(base: TyreSimConfig, linear_kind: ModelKind, range: (f64, f64), n: usize) -> Self {
        SweepSpec {
            base,
            linear_kind,
            swept: Swept::Speed,
            from: range.0,
            to: range.1,
            n,
            settle: SettleSettings::default(),
            small_kick_rad_per_s: 1e-3,
            bisect_rel_tol: 0.01,
            bisect: true,
        }
    }

    /// A caster-length sweep over `range` [m] at the base's speed (`swept` says how J_A moves).
    pub fn caster(
        base: TyreSimConfig,
        linear_kind: ModelKind,
        range: (f64, f64),
        n: usize,
        rig_extra_inertia_kgm2: Option<f64>,
    ) -> Self {
        SweepSpec {
            swept: Swept::Caster {
                rig_extra_inertia_kgm2,
            },
            ..SweepSpec::new(base, linear_kind, range, n)
        }
    }

    /// The swept values, ascending.
    pub fn values(&self) -> Vec<f64> {
        if self.n == 1 {
            return vec![self.from];
        }
        let h = (self.to - self.from) / (self.n - 1) as f64;
        (0..self.n).map(|k| self.from + k as f64 * h).collect()
    }

    /// The configuration at the swept value `x`: speed x, or caster x (with the rig's J_A(x)).
    pub fn at(&self, x: f64) -> TyreSimConfig {
        let mut c = self.base;
        match self.swept {
            Swept::Speed => c.tyre.speed_m_per_s = x,
            Swept::Caster {
                rig_extra_inertia_kgm2,
            } => {
                c.tyre.caster_m = x;
                if let Some(extra) = rig_extra_inertia_kgm2 {
                    c.tyre.inertia_kgm2 = crate::model::presets::Presets::get()
                        .rig
                        .inertia_kgm2(x, extra);
                }
            }
        }
        c
    }

    /// Rejects a range, count or setting the sweep cannot run, naming the values.
    pub fn validate(&self) -> Result<(), SweepError> {
        let (a, b) = (self.from, self.to);
        let in_range = match self.swept {
            Swept::Speed => a > 0.0 && b <= 100.0,
            Swept::Caster { .. } => a >= -10.0 && b <= 10.0,
        };
        if !(a.is_finite() && b.is_finite() && a <= b && in_range) {
            return Err(SweepError::Range {
                swept: self.swept,
                from: a,
                to: b,
            });
        }
        if self.n == 0 || self.n > MAX_SPEEDS || (self.n == 1 && a != b) || (self.n > 1 && a == b) {
            return Err(SweepError::Count {
                swept: self.swept,
                n: self.n,
            });
        }
        let s = &self.settle;
        let ok = s.window_cycles >= 2
            && s.window_cycles <= 100
            && s.rel_tol > 0.0
            && s.rel_tol < 1.0
            && s.rest_amplitude_rad > 0.0
            && s.min_time_s >= 0.0
            && s.max_time_s > s.min_time_s
            && s.max_time_s <= 3600.0
            && self.small_kick_rad_per_s > 0.0
            && self.small_kick_rad_per_s <= 1.0
            && self.bisect_rel_tol > 0.0
            && self.bisect_rel_tol < 1.0;
        if !ok {
            return Err(SweepError::Settings(format!(
                "window {} cycles (2..100), tolerance {} (0..1), rest {} rad (> 0), time {}..{} s (≤ 3600), \
                 small kick {} rad/s (0..1], bisection tolerance {} (0..1)",
                s.window_cycles,
                s.rel_tol,
                s.rest_amplitude_rad,
                s.min_time_s,
                s.max_time_s,
                self.small_kick_rad_per_s,
                self.bisect_rel_tol
            )));
        }
        for v in [a, b] {
            self.at(v).validate().map_err(|e| SweepError::Config {
                swept: self.swept,
                value: v,
                reason: e.0,
            })?;
        }
        Ok(())
    }
}

/// A sweep that cannot start.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepError {
    /// The swept range.
    Range {
        /// The parameter swept.
        swept: Swept,
        /// Lowest value.
        from: f64,
        /// Highest value.
        to: f64,
    },
    /// The number of values (speeds or caster lengths).
    Count {
        /// The parameter swept.
        swept: Swept,
        /// Values asked for.
        n: usize,
    },
    /// Settling or bisection settings.
    Settings(String),
    /// The simulation's parameters at a swept value.
    Config {
        /// The parameter swept.
        swept: Swept,
        /// Its value.
        value: f64,
        /// The simulation's reason.
        reason: String,
    },
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SweepError::Range {
                swept: Swept::Speed,
                from,
                to,
            } => write!(
                f,
                "speed range {from} .. {to} m/s: need 0 < from ≤ to ≤ 100 m/s"
            ),
            SweepError::Range { from, to, .. } => write!(
                f,
                "caster range {from} .. {to} m: need −10 ≤ from ≤ to ≤ 10 m"
            ),
            SweepError::Count { swept, n } => write!(
                f,
                "{n} {}: need 1..{MAX_SPEEDS}, and 1 exactly when from = to",
                match swept {
                    Swept::Speed => "speeds",
                    Swept::Caster { .. } => "caster lengths",
                }
            ),
            SweepError::Settings(s) => write!(f, "sweep settings out of range: {s}"),
            SweepError::Config {
                swept,
                value,
                reason,
            } => write!(f, "at {} = {value}: {reason}", swept.label()),
        }
    }
}

impl std::error::Error for SweepError {}

/// Which way a sweep went.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Direction {
    /// Increasing speed.
    Up,
    /// Decreasing speed.
    Down,
}

impl Direction {
    /// "up" | "down".
    pub fn name(self) -> &'static str {
        match self {
            Direction::Up => "up",
            Direction::Down => "down",
        }
    }
}

/// One speed (or caster length) of a sweep.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepPoint {
    /// Towing speed [m/s].
    pub v_m_per_s: f64,
    /// Caster length [m].
    pub l_m: f64,
    /// Which sweep.
    pub direction: Direction,
    /// Largest |ψ| over the settled window (the last window when not settled; the last cycle's
    /// when decayed) [rad]; NaN where the run diverged.
    #[serde(with = "crate::num::wire::f64_any")]
    pub amplitude_psi_rad: f64,
    /// From the mean period between ψ's upward zero crossings over the window [Hz].
    pub frequency_hz: Option<f64>,
    /// Sliding heat ∫∫ p_d |v_Py| dx dt over the window / its duration [W].
    #[serde(with = "crate::num::wire::f64_any")]
    pub mean_sliding_power_w: f64,
    /// True when the window repeated (or the motion decayed) within the time bound.
    pub settled: bool,
    /// "cycle" | "decayed" | "unsettled" | "diverged".
    #[serde(deserialize_with = "outcome_name")]
    pub outcome: OutcomeName,
    /// Why a diverged speed stopped, or why a start was fresh.
    pub note: Option<String>,
    /// Simulated time spent at this speed [s].
    pub simulated_s: f64,
}

/// A [`SweepPoint`]'s outcome, one of a few fixed names. (An alias, so that serde's derive does
/// not take the field for a string borrowed from the message: it is read by [`outcome_name`].)
pub type OutcomeName = &'static str;

/// The outcome's name as [`SweepPoint::outcome`] holds it (read back from a worker's message).
fn outcome_name<'de, D: serde::Deserializer<'de>>(d: D) -> Result<OutcomeName, D::Error> {
    let s = <String as serde::Deserialize>::deserialize(d)?;
    ["cycle", "decayed", "unsettled", "diverged", "running"]
        .into_iter()
        .find(|n| *n == s)
        .ok_or_else(|| serde::de::Error::custom(format!("not a sweep outcome: {s:?}")))
}

/// One point of the unstable branch: the edge of straight rolling's basin at one speed.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EdgePoint {
    /// Towing speed [m/s].
    pub v_m_per_s: f64,
    /// Caster length [m].
    pub l_m: f64,
    /// The edge motion's amplitude (see [`edge::BasinEdge`]) [rad].
    pub amplitude_psi_rad: f64,
    /// Largest kick found to decay [rad/s].
    pub kick_decays_rad_per_s: f64,
    /// Smallest kick found to grow to the cycle [rad/s].
    pub kick_grows_rad_per_s: f64,
    /// The stable cycle the large start reached [rad].
    pub cycle_amplitude_psi_rad: f64,
}

/// Everything a sweep found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepResult {
    /// The up sweep's points (ascending v), then the down sweep's (descending v).
    pub points: Vec<SweepPoint>,
    /// The unstable branch, ascending v.
    pub unstable: Vec<EdgePoint>,
    /// Linear stability of straight rolling per swept value (ascending): `Some(true)` stable.
    pub linear: Vec<(f64, Option<bool>)>,
    /// Speeds where the bisection could not run or failed, and why.
    pub notes: Vec<String>,
}
