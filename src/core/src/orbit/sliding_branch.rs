//! The branch of the sliding tyre's periodic orbits in the speed v (Fig 5.23c's micro-shimmy, the
//! seed's dashed "hypothetic" branch as a computed curve): shooting through the simulation
//! ([`super::sliding_map`]) continued from a settled cycle both ways in v, with a local
//! parameter (ψ̇(0), the amplitude at the section, or v, whichever moves more along the
//! secant: the branch turns in v at its folds and in amplitude where the stable cycles are
//! largest, and neither is a parameter all along). Each point's stability comes from the
//! Poincaré map's multipliers ([`super::sliding_map::sliding_multipliers`]); folds where the
//! secant's v changes sign; a side ends where the orbit shrinks into straight rolling (a Hopf
//! point), leaves the range, meets the point bound or cannot be corrected.
//!
//! The corrector is Newton–Picard ([`super::sliding_picard`]) with the secant as predictor; the
//! dominant subspace is carried from point to point. One point per [`SlidingBranch::step`].

use super::sliding_map::{RESIDUAL_TOL, SlidingMap};
use super::sliding_picard::{Held, Linearization, SlidingBasis};
use crate::continuation::EvalError;
use crate::sim::Status;
use crate::sim::tyre::{TyreSim, TyreSimConfig};
use serde::{Deserialize, Serialize};

/// Most points per side a branch may ask for.
pub const MAX_SLIDING_POINTS: usize = 2000;
/// A side ends where ψ̇(0) falls below this fraction of its largest value on the branch.
pub const COLLAPSE_FRACTION: f64 = 0.03;
/// Corrector iterations per try along the branch, and at the start (from a simulated state).
const CORRECTOR_ITERATIONS: usize = 8;
const START_ITERATIONS: usize = 20;
/// The closure residual's rms an orbit may keep (its dominant part must be within
/// [`RESIDUAL_TOL`]; a corrector that stalls above that on the map's jumps keeps its best
/// iterate if within twice it).
pub const ACCEPT_TOL: f64 = 3e-2;
/// Scale of v in the step's metric [m/s].
const SPEED_SCALE: f64 = 0.1;
/// Step length along the branch in the scaled (ψ̇(0), v) plane: first, smallest, largest.
const STEPS: (f64, f64, f64) = (0.04, 0.01, 0.1);
/// Simulated time before the start is taken from the settled run [s].
const SETTLE_S: f64 = 40.0;

/// What a sliding branch is asked for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SlidingBranchSpec {
    /// The sliding simulation (its friction: split sliding; its speed is replaced).
    pub base: TyreSimConfig,
    /// The speed range [m/s].
    pub from_m_per_s: f64,
    /// Upper end of the range [m/s].
    pub to_m_per_s: f64,
    /// The speed whose settled cycle starts the branch [m/s] (inside the range; there the
    /// straight rolling should be linearly unstable so the simulation finds the cycle).
    pub start_m_per_s: f64,
    /// Most points per side.
    pub max_points: usize,
}

impl SlidingBranchSpec {
    /// Rejects what cannot be traced, naming the value.
    pub fn validate(&self) -> Result<(), EvalError> {
        let (a, b, s) = (self.from_m_per_s, self.to_m_per_s, self.start_m_per_s);
        if !(a.is_finite() && b.is_finite() && 0.0 < a && a < b && b <= 100.0) {
            return Err(EvalError(format!(
                "a speed range {a:?} .. {b:?} m/s (0 < from < to ≤ 100)"
            )));
        }
        if !(s.is_finite() && a <= s && s <= b) {
            return Err(EvalError(format!(
                "a start speed {s:?} m/s outside the range {a:?} .. {b:?} m/s"
            )));
        }
        if !(1..=MAX_SLIDING_POINTS).contains(&self.max_points) {
            return Err(EvalError(format!(
                "{} points per side (1–{MAX_SLIDING_POINTS})",
                self.max_points
            )));
        }
        SlidingMap::new(self.base).map(|_| ())
    }
}

/// A periodic orbit of the sliding tyre on the branch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct SlidingOrbitPoint {
    /// Speed [m/s].
    pub v_m_per_s: f64,
    /// max |ψ| over the orbit [rad].
    pub amplitude_psi_rad: f64,
    /// 1 / period [Hz].
    pub frequency_hz: f64,
    /// ψ̇ at the section ψ = 0 [rad/s].
    pub psi_dot0_rad_per_s: f64,
    /// Stable: the start's cycle is (the simulation settled on it), and along the branch the
    /// stability changes at each fold (its dominant multiplier is real and passes +1 there).
    pub stable: bool,
    /// Whether the point's own dominant multipliers all lie inside the unit circle (the second
    /// verdict; the map's jumps make it noisy by about ±0.05 where |ρ| is near 1).
    pub multipliers_inside: bool,
    /// The largest |multiplier| (dominant subspace, [`super::sliding_picard`]).
    pub max_multiplier_abs: f64,
    /// Dominant multipliers outside the unit circle.
    pub unstable_multipliers: usize,
    /// Mean sliding power [W].
    pub mean_sliding_power_w: f64,
    /// Largest fraction of the nodes sliding at once.
    pub max_sliding_fraction: f64,
    /// The closure residual's rms in the orbit's units (≤ the tolerance).
    pub residual: f64,
}

/// A fold of the branch (the parabola's vertex through the three points around the turn).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct SlidingFold {
    /// Speed [m/s].
    pub v_m_per_s: f64,
    /// Amplitude there [rad].
    pub amplitude_psi_rad: f64,
}

/// Why a side of the branch ended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum SlidingEnd {
    /// The orbit shrank into straight rolling (a Hopf point) near this speed.
    StraightRolling {
        /// The last point's speed [m/s].
        v_m_per_s: f64,
    },
    /// The branch left the speed range.
    Range {
        /// The speed it left at [m/s].
        v_m_per_s: f64,
    },
    /// The point bound.
    Points,
    /// No correction at the smallest step, or the shots failed.
    Failed {
        /// Why.
        reason: String,
    },
}

/// The branch so far: points in order along the curve (the lower side reversed, then the start,
/// then the upper side).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct SlidingBranchResult {
    /// The orbits.
    pub points: Vec<SlidingOrbitPoint>,
    /// Its folds.
    pub folds: Vec<SlidingFold>,
    /// How each side ended (the one toward lower v first).
    pub ends: Vec<SlidingEnd>,
    /// Points whose own multipliers disagree with the fold-count verdict `stable`.
    pub verdicts_disagreeing: usize,
    /// Shots of the simulation so far (each an ensemble of runs, [`super::sliding_map`]).
    pub shots: usize,
}

/// A converged point with its linearization.
#[derive(Clone, Debug)]
struct Solved {
    z: Vec<f64>,
    lin: Linearization,
    point: SlidingOrbitPoint,
}

#[derive(Clone, Debug)]
enum Phase {
    Start,
    /// A side: its sense (−1: toward lower v first) and state.
    Side(Box<Side>),
    Done,
}

#[derive(Clone, Debug)]
struct Side {
    sense: f64,
    last: Solved,
    /// The accepted starts z so far (the start first).
    zs: Vec<Vec<f64>>,
    step: f64,
    points: usize,
    /// Folds passed since the start.
    folds: usize,
}

/// The branch, one point per [`Self::step`].
#[derive(Clone, Debug)]
pub struct SlidingBranch {
    spec: SlidingBranchSpec,
    map: SlidingMap,
    phase: Phase,
    start: Option<Solved>,
    lower: Vec<SlidingOrbitPoint>,
    upper: Vec<SlidingOrbitPoint>,
    /// The starts z of the points, side by side with `lower` and `upper`.
    lower_z: Vec<Vec<f64>>,
    upper_z: Vec<Vec<f64>>,
    folds: Vec<SlidingFold>,
    ends: Vec<SlidingEnd>,
    largest_psi_dot: f64,
}

/// An orbit of the branch as a start for the simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingOrbitStart {
    /// The orbit.
    pub point: SlidingOrbitPoint,
    /// Its state at the section, the orbit layer's [ψ = 0, ψ̇, q …].
    pub state: Vec<f64>,
    /// Its period [s].
    pub period_s: f64,
}

impl SlidingBranch {
    /// The branch of `spec`, once it checks out.
    pub fn new(spec: SlidingBranchSpec) -> Result<Self, EvalError> {
        spec.validate()?;
        Ok(SlidingBranch {
            map: SlidingMap::new(spec.base)?,
            spec,
            phase: Phase::Start,
            start: None,
            lower: Vec::new(),
            upper: Vec::new(),
            lower_z: Vec::new(),
            upper_z: Vec::new(),
            folds: Vec::new(),
            ends: Vec::new(),
            largest_psi_dot: 0.0,
        })
    }

    /// Whether both sides have ended.
    pub fn done(&self) -> bool {
        matches!(self.phase, Phase::Done)
    }

    /// Points so far.
    pub fn len(&self) -> usize {
        self.lower.len() + self.upper.len() + usize::from(self.start.is_some())
    }

    /// Whether no point is there yet.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The bound on points (both sides and the start).
    pub fn max_len(&self) -> usize {
        2 * self.spec.max_points + 1
    }

    /// The branch so far.
    pub fn result(&self) -> SlidingBranchResult {
        let mut points: Vec<_> = self.lower.iter().rev().cloned().collect();
        points.extend(self.start.iter().map(|s| s.point.clone()));
        points.extend(self.upper.iter().cloned());
        let mut folds = self.folds.clone();
        folds.sort_by(|a, b| a.v_m_per_s.total_cmp(&b.v_m_per_s));
        let verdicts_disagreeing = points
            .iter()
            .filter(|p| p.stable != p.multipliers_inside)
            .count();
        SlidingBranchResult {
            points,
            folds,
            ends: self.ends.clone(),
            verdicts_disagreeing,
            shots: self.map.shots,
        }
    }

    /// The orbits so far with their states, in the order of [`Self::result`]'s points (for
    /// simulations started on them).
    pub fn orbits(&self) -> Vec<SlidingOrbitStart> {
        let start = |p: &SlidingOrbitPoint, z: &[f64]| SlidingOrbitStart {
            point: p.clone(),
            state: SlidingMap::start_state(z),
            period_s: 2.0 * z[z.len() - 2],
        };
        let mut out: Vec<_> = self
            .lower
            .iter()
            .zip(&self.lower_z)
            .rev()
            .map(|(p, z)| start(p, z))
            .collect();
        out.extend(self.start.iter().map(|s| start(&s.point, &s.z)));
        out.extend(
            self.upper
                .iter()
                .zip(&self.upper_z)
                .map(|(p, z)| start(p, z)),
        );
        out
    }

    /// One point (the start, or the next along the current side); `Ok(false)` once done. An
    /// error (no start: the simulation did not settle on a cycle) ends the branch.
    pub fn step(&mut self) -> Result<bool, EvalError> {
        match std::mem::replace(&mut self.phase, Phase::Done) {
            Phase::Done => Ok(false),
            Phase::Start => {
                let start = self.solve_start()?;
                self.largest_psi_dot = start.z[0].abs();
                self.phase = Phase::Side(Box::new(side(&start, -1.0)));
                self.start = Some(start);
                Ok(true)
            }
            Phase::Side(mut side_now) => {
                if let Some(end) = self.advance(&mut side_now) {
                    self.ends.push(end);
                    if side_now.sense < 0.0
                        && let Some(start) = &self.start
                    {
                        self.phase = Phase::Side(Box::new(side(start, 1.0)));
                    }
                } else {
                    self.phase = Phase::Side(side_now);
                }
                Ok(!self.done())
            }
        }
    }

    /// Steps to the end (bounded by the point bounds).
    pub fn run(&mut self) -> Result<SlidingBranchResult, EvalError> {
        while self.step()? {}
        Ok(self.result())
    }

    /// The settled cycle at the start speed, corrected at that speed.
    fn solve_start(&mut self) -> Result<Solved, EvalError> {
        let v = self.spec.start_m_per_s;
        let z = settled_start(&self.map.config(v))?;
        let basis = SlidingBasis::seeded(z.len() - 1);
        self.correct(z, basis, Held::Speed(v), START_ITERATIONS)
            .ok_or_else(|| EvalError(format!("no sliding orbit at the start speed {v} m/s")))
    }

    /// Newton–Picard on R(z) = 0 with `held` held, at most `iterations`; the solution with its
    /// linearization and point, or `None`.
    fn correct(
        &mut self,
        mut z: Vec<f64>,
        mut basis: SlidingBasis,
        held: Held,
        iterations: usize,
    ) -> Option<Solved> {
        self.map.freeze(&z).ok()?;
        let mut best: Option<(f64, Vec<f64>, Linearization)> = None;
        for _ in 0..iterations {
            let Ok(lin) = Linearization::at(&mut self.map, &z, &basis) else {
                break;
            };
            let residual = SlidingMap::scaled_norm(&lin.r, &lin.scale);
            let dominant = lin.dominant_residual();
            if dominant <= RESIDUAL_TOL && residual <= ACCEPT_TOL {
                return Some(solved(z, lin, residual));
            }
            let next = lin.correction(&z, held);
            basis = lin.next_basis();
            if residual <= ACCEPT_TOL && best.as_ref().is_none_or(|b| dominant < b.0) {
                best = Some((dominant, z, lin));
            }
            match next {
                Some(zn) if zn[zn.len() - 2] > 0.0 && zn[zn.len() - 1] > 0.0 => z = zn,
                _ => break,
            }
        }
        // the map's jumps can hold the residual above the tolerance: the best iterate is the
        // orbit if it is within the acceptance level
        best.filter(|b| b.0 <= 2.0 * RESIDUAL_TOL)
            .map(|(r, z, lin)| solved(z, lin, r))
    }

    /// The next point of a side, or why the side ends.
    fn advance(&mut self, side: &mut Side) -> Option<SlidingEnd> {
        if side.points >= self.spec.max_points {
            return Some(SlidingEnd::Points);
        }
        let n = side.last.z.len() - 1;
        let s_psi = self.largest_psi_dot.max(1e-9);
        loop {
            let (z_pred, held) = match side.zs.len() {
                0 | 1 => {
                    let mut z = side.last.z.clone();
                    z[n] += side.sense * side.step * SPEED_SCALE;
                    let v = z[n];
                    (z, Held::Speed(v))
                }
                k => {
                    let (a, b) = (&side.zs[k - 2], &side.zs[k - 1]);
                    let d: Vec<f64> = b.iter().zip(a).map(|(x, y)| x - y).collect();
                    let (dp, dv) = (d[0] / s_psi, d[n] / SPEED_SCALE);
                    // sqrt, not hypot: std's hypot is the platform's (glibc natively), and a last
                    // bit here moves the whole path of a noisy branch (native = wasm, the golden test)
                    let len = (dp * dp + dv * dv).sqrt();
                    if !(len.is_finite() && len > 0.0) {
                        return Some(SlidingEnd::Failed {
                            reason: "two points of the branch coincide".into(),
                        });
                    }
                    let z: Vec<f64> = b
                        .iter()
                        .zip(&d)
                        .map(|(x, y)| x + side.step * y / len)
                        .collect();
                    let held = if dp.abs() > dv.abs() {
                        Held::PsiDot(z[0])
                    } else {
                        Held::Speed(z[n])
                    };
                    (z, held)
                }
            };
            let basis = side.last.lin.next_basis();
            let pred = z_pred.clone();
            let far = |z: &[f64]| {
                let (a, b) = ((z[0] - pred[0]) / s_psi, (z[n] - pred[n]) / SPEED_SCALE);
                let moved = (a * a + b * b).sqrt();
                moved > side.step
            };
            let mut corrected = self
                .correct(z_pred.clone(), basis.clone(), held, CORRECTOR_ITERATIONS)
                .filter(|s| !far(&s.z));
            if corrected.is_none()
                && let Held::Speed(_) = held
            {
                // past a fold in v there is no orbit at the predicted speed: hold the amplitude
                corrected = self
                    .correct(z_pred, basis, Held::PsiDot(pred[0]), CORRECTOR_ITERATIONS)
                    .filter(|s| !far(&s.z));
            }
            match corrected {
                Some(solved) => {
                    side.step = (side.step * 1.3).min(STEPS.2);
                    return self.accept(side, solved);
                }
                None => {
                    side.step *= 0.5;
                    if side.step < STEPS.1 {
                        return Some(SlidingEnd::Failed {
                            reason: format!(
                                "no orbit corrected at the smallest step near v = {:.4} m/s",
                                side.last.point.v_m_per_s
                            ),
                        });
                    }
                }
            }
        }
    }

    /// Keeps a corrected point (or ends the side there).
    fn accept(&mut self, side: &mut Side, solved: Solved) -> Option<SlidingEnd> {
        let n = solved.z.len() - 1;
        let v = solved.z[n];
        if v < self.spec.from_m_per_s || v > self.spec.to_m_per_s {
            return Some(SlidingEnd::Range { v_m_per_s: v });
        }
        if let [.., a, b] = side.zs.as_slice()
            && (b[n] - a[n]) * (solved.z[n] - b[n]) < 0.0
        {
            self.folds
                .push(vertex(a, b, &solved.z, &side.last.point, n));
            side.folds += 1;
        }
        let mut solved = solved;
        solved.point.stable = side.folds.is_multiple_of(2);
        self.largest_psi_dot = self.largest_psi_dot.max(solved.z[0].abs());
        if solved.z[0].abs() < COLLAPSE_FRACTION * self.largest_psi_dot {
            // at (or into) straight rolling, where z = 0 solves the closure too: not kept
            return Some(SlidingEnd::StraightRolling {
                v_m_per_s: collapse_speed(&side.last, &solved),
            });
        }
        side.zs.push(solved.z.clone());
        side.points += 1;
        if side.sense < 0.0 {
            self.lower.push(solved.point.clone());
            self.lower_z.push(solved.z.clone());
        } else {
            self.upper.push(solved.point.clone());
            self.upper_z.push(solved.z.clone());
        }
        side.last = solved;
        None
    }
}

/// A side from the start, heading toward lower (`sense` −1) or higher v.
fn side(start: &Solved, sense: f64) -> Side {
    Side {
        sense,
        last: start.clone(),
        zs: vec![start.z.clone()],
        step: STEPS.0,
        points: 0,
        folds: 0,
    }
}

/// Where the amplitude, extrapolated linearly in v from the last kept point through the
/// collapsed one, reaches zero (the collapsed point's speed if they do not bracket it).
fn collapse_speed(last: &Solved, collapsed: &Solved) -> f64 {
    let n = last.z.len() - 1;
    let (a0, a1) = (last.z[0], collapsed.z[0]);
    let (v0, v1) = (last.z[n], collapsed.z[n]);
    if a0 == a1 {
        return v1;
    }
    v0 + (v1 - v0) * a0 / (a0 - a1)
}

/// The point of a converged z.
fn solved(z: Vec<f64>, lin: Linearization, residual: f64) -> Solved {
    let rho = lin.multipliers().unwrap_or_default();
    let abs = |c: &crate::stability::C64| (c.re * c.re + c.im * c.im).sqrt();
    let max_abs = rho.iter().map(abs).fold(0.0, f64::max);
    let unstable = rho.iter().filter(|c| abs(c) > 1.0).count();
    let n = z.len() - 1;
    let point = SlidingOrbitPoint {
        v_m_per_s: z[n],
        amplitude_psi_rad: lin.shot.amplitude_psi_rad,
        frequency_hz: 0.5 / z[n - 1],
        psi_dot0_rad_per_s: z[0],
        // the start's verdict: the settled simulation's cycle is an attractor
        stable: true,
        multipliers_inside: !rho.is_empty() && unstable == 0,
        max_multiplier_abs: max_abs,
        unstable_multipliers: unstable,
        mean_sliding_power_w: lin.shot.mean_sliding_power_w,
        max_sliding_fraction: lin.shot.max_sliding_fraction,
        residual,
    };
    Solved { z, lin, point }
}

/// The fold through three points around the turn: the vertex of the parabola v(ψ̇(0)).
fn vertex(a: &[f64], b: &[f64], c: &[f64], at: &SlidingOrbitPoint, n: usize) -> SlidingFold {
    let (x, y) = ([a[0], b[0], c[0]], [a[n], b[n], c[n]]);
    let d = (x[0] - x[1]) * (x[0] - x[2]) * (x[1] - x[2]);
    let fallback = SlidingFold {
        v_m_per_s: y[1],
        amplitude_psi_rad: at.amplitude_psi_rad,
    };
    if d == 0.0 || !d.is_finite() {
        return fallback;
    }
    let p = (x[2] * (y[1] - y[0]) + x[1] * (y[0] - y[2]) + x[0] * (y[2] - y[1])) / d;
    let q =
        (x[2] * x[2] * (y[0] - y[1]) + x[1] * x[1] * (y[2] - y[0]) + x[0] * x[0] * (y[1] - y[2]))
            / d;
    if p == 0.0 {
        return fallback;
    }
    let xv = -q / (2.0 * p);
    let r = y[0] - p * x[0] * x[0] - q * x[0];
    let lo = x.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !(lo..=hi).contains(&xv) {
        return fallback;
    }
    SlidingFold {
        v_m_per_s: p * xv * xv + q * xv + r,
        // the amplitude scales with ψ̇(0) near the turn
        amplitude_psi_rad: at.amplitude_psi_rad * xv / b[0],
    }
}

/// The start z = [ψ̇(0), q(0) …, T/2, v] of a settled sliding run at `cfg`'s speed: the state at
/// an upward zero crossing of ψ after [`SETTLE_S`] (a kick ψ̇ = −0.1 rad/s from rest, as the
/// seed's runs), the half period to the next downward crossing.
pub fn settled_start(cfg: &TyreSimConfig) -> Result<Vec<f64>, EvalError> {
    let v = cfg.tyre.speed_m_per_s;
    let mut sim = TyreSim::new(TyreSimConfig {
        psi0_rad: 0.0,
        psi_dot0_rad_per_s: -0.1,
        ..*cfg
    })
    .map_err(|e| EvalError(e.0))?;
    let no_cycle = |why: &str| {
        EvalError(format!(
            "no settled cycle at v = {v} m/s to start from: {why}"
        ))
    };
    if !matches!(sim.advance(SETTLE_S, || true), Status::Running) {
        return Err(no_cycle("the run came to rest or diverged"));
    }
    let dt = cfg.dt_s;
    let bound = (10.0 / dt) as usize;
    let crossing = |up: bool, sim: &mut TyreSim| -> Result<(Vec<f64>, f64), EvalError> {
        let mut prev = sim.psi_rad();
        for _ in 0..bound {
            if !matches!(sim.step(), Status::Running) {
                return Err(no_cycle("the run stopped"));
            }
            let now = sim.psi_rad();
            if (up && prev < 0.0 && now >= 0.0) || (!up && prev > 0.0 && now <= 0.0) {
                let mut z = vec![sim.psi_dot_rad_per_s()];
                z.extend_from_slice(sim.deformation_m());
                // the crossing's time, interpolated within the step
                return Ok((z, sim.t() - dt * now / (now - prev)));
            }
            prev = now;
        }
        Err(no_cycle("ψ did not cross zero in 10 s"))
    };
    let (mut z, t0) = crossing(true, &mut sim)?;
    let (_, t1) = crossing(false, &mut sim)?;
    z.push(t1 - t0);
    z.push(v);
    Ok(z)
}

/// Fig 5.23's row (l = 0.3 m, J_A+ = 3.17 kg m², the rig's friction, split, mesh 100, 0.2–0.9
/// m/s) from the cycle settled at 0.5 m/s: the bench's and the golden test's branch.
pub fn fig_5_23_spec(max_points: usize) -> SlidingBranchSpec {
    let t = crate::model::presets::Presets::get()
        .rig
        .tyre(0.5, 0.3, 3.17);
    SlidingBranchSpec {
        base: TyreSimConfig {
            friction: Some(crate::sim::tyre::Friction::rig()),
            ..TyreSimConfig::new(t)
        },
        from_m_per_s: 0.2,
        to_m_per_s: 0.9,
        start_m_per_s: 0.5,
        max_points,
    }
}

/// The sliding branch of a rig row (Table 5.4's rig with J_A(l) of (5.1), the rig's friction,
/// split sliding, `mesh` intervals) over `range` [m/s], started from the cycle the simulation
/// settles on in the middle of the row's first linearly unstable interval (the linear theory's
/// Hopf crossings), where a small kick grows to it.
pub fn rig_row_spec(
    caster_m: f64,
    extra_inertia_kgm2: f64,
    range: (f64, f64),
    mesh: usize,
    max_points: usize,
) -> Result<SlidingBranchSpec, EvalError> {
    let crossings = crate::stability::plane::DimensionalPlane::rig(extra_inertia_kgm2)
        .row_crossings(caster_m, range)
        .map_err(|e| EvalError(e.to_string()))?;
    let start = crossings
        .iter()
        .position(|c| c.delta_unstable > 0)
        .map(|i| {
            let a = crossings[i].speed_m_per_s;
            let b = crossings.get(i + 1).map_or(range.1, |c| c.speed_m_per_s);
            0.5 * (a + b)
        })
        .ok_or_else(|| {
            EvalError(format!(
                "straight rolling is linearly stable over {} .. {} m/s at l = {caster_m} m: no growing motion to start the sliding branch from",
                range.0, range.1
            ))
        })?;
    let t = crate::model::presets::Presets::get()
        .rig
        .tyre(start, caster_m, extra_inertia_kgm2);
    Ok(SlidingBranchSpec {
        base: TyreSimConfig {
            friction: Some(crate::sim::tyre::Friction::rig()),
            mesh,
            ..TyreSimConfig::new(t)
        },
        from_m_per_s: range.0,
        to_m_per_s: range.1,
        start_m_per_s: start,
        max_points,
    })
}
