//! The simulation side of the validation: the library's fixed-step simulators (RK4 for the rigid
//! wheel, RK3 with CFL sub-steps for the tyre's contact line), independent of the shooting's
//! adaptive integrator, and what is measured on their runs: ψ's upward zero crossings and the
//! peak |ψ| of each period.

use crate::continuation::{EvalError, SolveError};
use crate::orbit::field::Family;
use crate::orbit::rigid::RigidFamily;
use crate::orbit::tyre::TyreFamily;
use crate::sim::rigid::RigidSim;
use crate::sim::tyre::TyreSim;
use crate::sim::{SimError, Status};

/// The rigid wheel's simulation step [s] (RK4; 1e-4 s puts its error far below 1e-6 rad).
pub const RIGID_DT_S: f64 = 1e-4;

/// Why a check of the validation could not be made (the row then says so, in these words).
#[derive(Clone, Debug, PartialEq)]
pub enum ValidationError {
    /// A start state with the wrong number of components for the model.
    StateLength {
        /// The rigid wheel (3 components), else the tyre (at least 3).
        rigid: bool,
        /// The components given.
        components: usize,
    },
    /// The simulator refused the start.
    Start(SimError),
    /// The run left the model's domain (or blew up).
    LeftDomain {
        /// When [s].
        t_s: f64,
    },
    /// The field could not take the parameter value.
    Eval(EvalError),
    /// Shooting found no orbit from the settled simulation (each try's failure, in order).
    NoOrbit(Vec<SolveError>),
    /// The perturbation off a stable orbit fell below the simulation's noise within three
    /// periods: its decay is too fast to measure.
    DecayTooFast {
        /// The leading nontrivial multiplier's modulus.
        mu_abs: f64,
    },
}

impl std::fmt::Display for ValidationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ValidationError::StateLength {
                rigid: true,
                components,
            } => write!(
                f,
                "the rigid wheel's state has 3 components, not {components}"
            ),
            ValidationError::StateLength {
                rigid: false,
                components,
            } => write!(f, "a tyre state of {components} components"),
            ValidationError::Start(e) => f.write_str(&e.0),
            ValidationError::LeftDomain { t_s } => {
                write!(f, "the simulation left the domain at t = {t_s:.3} s")
            }
            ValidationError::Eval(e) => e.fmt(f),
            ValidationError::NoOrbit(tries) => {
                let all: Vec<String> = tries.iter().map(ToString::to_string).collect();
                f.write_str(&all.join("; then "))
            }
            ValidationError::DecayTooFast { mu_abs } => write!(
                f,
                "|mu| = {mu_abs:.4}, the perturbation falls below the simulation's noise within 3 periods"
            ),
        }
    }
}

impl From<EvalError> for ValidationError {
    fn from(e: EvalError) -> Self {
        ValidationError::Eval(e)
    }
}

/// A time simulation that can be stepped.
pub trait Stepper {
    /// One step; `false` once the run left the model's domain or blew up.
    fn step(&mut self) -> bool;
    /// The time [s].
    fn t(&self) -> f64;
    /// ψ [rad].
    fn psi(&self) -> f64;
    /// The whole state in the orbit layer's order (ψ, ψ̇, …).
    fn state(&self) -> Vec<f64>;
    /// The step [s].
    fn dt(&self) -> f64;
}

impl Stepper for RigidSim {
    fn step(&mut self) -> bool {
        !matches!(RigidSim::step(self), Status::Diverged { .. })
    }
    fn t(&self) -> f64 {
        self.t
    }
    fn psi(&self) -> f64 {
        self.state[0]
    }
    fn state(&self) -> Vec<f64> {
        self.state.to_vec()
    }
    fn dt(&self) -> f64 {
        self.dt
    }
}

impl Stepper for TyreSim {
    fn step(&mut self) -> bool {
        !matches!(TyreSim::step(self), Status::Diverged { .. })
    }
    fn t(&self) -> f64 {
        TyreSim::t(self)
    }
    fn psi(&self) -> f64 {
        self.psi_rad()
    }
    fn state(&self) -> Vec<f64> {
        let mut x = vec![self.psi_rad(), self.psi_dot_rad_per_s()];
        x.extend_from_slice(self.deformation_m());
        x
    }
    fn dt(&self) -> f64 {
        self.config().dt_s
    }
}

/// A field whose time simulation the library has.
pub trait Simulated: Family {
    /// The simulation of this field (its current parameters) from state `x`.
    fn simulator(&self, x: &[f64]) -> Result<Box<dyn Stepper>, ValidationError>;
}

impl Simulated for RigidFamily {
    fn simulator(&self, x: &[f64]) -> Result<Box<dyn Stepper>, ValidationError> {
        let s: [f64; 3] = x.try_into().map_err(|_| ValidationError::StateLength {
            rigid: true,
            components: x.len(),
        })?;
        Ok(Box::new(
            RigidSim::new(self.p, s, RIGID_DT_S).map_err(ValidationError::Start)?,
        ))
    }
}

impl Simulated for TyreFamily {
    fn simulator(&self, x: &[f64]) -> Result<Box<dyn Stepper>, ValidationError> {
        if x.len() < 3 {
            return Err(ValidationError::StateLength {
                rigid: false,
                components: x.len(),
            });
        }
        Ok(Box::new(
            TyreSim::from_state(*self.config(), x[0], x[1], &x[2..])
                .map_err(ValidationError::Start)?,
        ))
    }
}

/// One period of a run: from an upward zero crossing of ψ to the next.
#[derive(Clone, Debug, PartialEq)]
pub struct Period {
    /// The (interpolated) time of the crossing that ends it [s].
    pub t_up: f64,
    /// Its length [s].
    pub length_s: f64,
    /// max |ψ| over it [rad].
    pub peak: f64,
    /// The state at the crossing's step.
    pub state: Vec<f64>,
}

/// Runs `sim` for `t_s` seconds (no measurement); `Err` if it left the domain.
pub fn advance(sim: &mut dyn Stepper, t_s: f64) -> Result<(), ValidationError> {
    let end = sim.t() + t_s;
    let max = (t_s / sim.dt()).ceil() as usize + 1;
    for _ in 0..max {
        if sim.t() + 0.5 * sim.dt() >= end {
            break;
        }
        if !sim.step() {
            return Err(ValidationError::LeftDomain { t_s: sim.t() });
        }
    }
    Ok(())
}

/// Runs `sim` until `n` whole periods have passed (the first upward crossing starts them) or
/// `t_max_s` more seconds; returns the periods seen (fewer than `n` when it decayed or the time
/// ran out).
pub fn periods(
    sim: &mut dyn Stepper,
    n: usize,
    t_max_s: f64,
) -> Result<Vec<Period>, ValidationError> {
    let mut out = Vec::with_capacity(n.min(1024));
    let mut prev = sim.psi();
    let mut prev_t = sim.t();
    let mut last_up: Option<f64> = None;
    let mut peak = 0.0f64;
    // |ψ| at the two steps before: a local maximum is refined by the parabola through three
    let (mut y0, mut y1) = (f64::NAN, prev.abs());
    let max_steps = (t_max_s / sim.dt()).ceil() as usize;
    for _ in 0..max_steps {
        if !sim.step() {
            return Err(ValidationError::LeftDomain { t_s: sim.t() });
        }
        let p = sim.psi();
        let y2 = p.abs();
        peak = peak.max(y2).max(refined_max(y0, y1, y2));
        (y0, y1) = (y1, y2);
        if prev < 0.0 && p >= 0.0 {
            let up = prev_t + prev / (prev - p) * (sim.t() - prev_t);
            if let Some(t0) = last_up {
                out.push(Period {
                    t_up: up,
                    length_s: up - t0,
                    peak,
                    state: sim.state(),
                });
                if out.len() >= n {
                    break;
                }
            }
            last_up = Some(up);
            peak = 0.0;
        }
        prev = p;
        prev_t = sim.t();
    }
    Ok(out)
}

/// The vertex of the parabola through three equally spaced samples when the middle one is a local
/// maximum (else `NAN`): the peak between sampling steps, its error O(h⁴) instead of O(h²).
fn refined_max(y0: f64, y1: f64, y2: f64) -> f64 {
    let curv = y0 - 2.0 * y1 + y2;
    if y1 >= y0 && y1 >= y2 && curv < 0.0 {
        y1 - (y0 - y2) * (y0 - y2) / (8.0 * curv)
    } else {
        f64::NAN
    }
}

/// The settled motion of a run: after `t_settle_s`, `n` periods; the last one's peak and the mean
/// length of the last `n − 1`, with the relative drift of the peak over the last period.
#[derive(Clone, Debug, PartialEq)]
pub struct Settled {
    /// max |ψ| over the last period [rad].
    pub amplitude_psi_rad: f64,
    /// 1 / mean period [Hz].
    pub frequency_hz: f64,
    /// (peak_last − peak_before) / peak_last.
    pub drift: f64,
    /// The state at the last upward crossing and the last period's length (a shooting start).
    pub start: (Vec<f64>, f64),
    /// Simulated time [s].
    pub t_s: f64,
}

/// [`Settled`] of `sim` after `t_settle_s`, measured over `n ≥ 3` periods (at most 40 s);
/// `Ok(None)` when it does not oscillate (decayed to the straight rolling).
pub fn settled(
    sim: &mut dyn Stepper,
    t_settle_s: f64,
    n: usize,
) -> Result<Option<Settled>, ValidationError> {
    advance(sim, t_settle_s)?;
    let ps = periods(sim, n.max(3), 40.0)?;
    let Some(last) = ps.last() else {
        return Ok(None);
    };
    if ps.len() < 3 || last.peak < 1e-5 {
        return Ok(None);
    }
    let before = &ps[ps.len() - 2];
    let mean = (last.t_up - ps[0].t_up) / (ps.len() - 1) as f64;
    Ok(Some(Settled {
        amplitude_psi_rad: last.peak,
        frequency_hz: 1.0 / mean,
        drift: (last.peak - before.peak) / last.peak,
        start: (last.state.clone(), last.length_s),
        t_s: sim.t(),
    }))
}

/// The per-period ratio of the peak's successive changes of a run started off a stable orbit:
/// Δ_k = peak_{k+1} − peak_k decays as |μ|^k (μ the leading nontrivial multiplier), so |μ| is
/// the exponential of the least-squares slope of ln|Δ_k| in k, over the periods after `skip`
/// (the fast modes) up to the last where |Δ| stands above `floor` (the simulation's noise).
/// Returns (estimate, periods used); `None` with fewer than three such periods.
pub fn decay_ratio(peaks: &[f64], skip: usize, floor: f64) -> Option<(f64, usize)> {
    let d: Vec<f64> = peaks.windows(2).map(|w| w[1] - w[0]).collect();
    let last = d.iter().rposition(|x| x.abs() > floor)?;
    let pts: Vec<(f64, f64)> = (skip..=last)
        .filter(|&k| d[k].abs() > floor)
        .map(|k| (k as f64, d[k].abs().ln()))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, my) = (sx / n, sy / n);
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |a, p| {
        (a.0 + (p.0 - mx) * (p.1 - my), a.1 + (p.0 - mx) * (p.0 - mx))
    });
    let r = (sxy / sxx).exp();
    r.is_finite().then_some((r, pts.len()))
}

/// Peaks of `n` periods of the field `f`'s simulation from `x` (fewer if it decays).
pub fn peaks_from<F: Simulated>(
    f: &F,
    x: &[f64],
    n: usize,
    t_max_s: f64,
) -> Result<Vec<f64>, ValidationError> {
    let mut sim = f.simulator(x)?;
    Ok(periods(sim.as_mut(), n, t_max_s)?
        .into_iter()
        .map(|p| p.peak)
        .collect())
}
