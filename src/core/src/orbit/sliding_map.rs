//! The partially sliding tyre's half-period map, shot through the simulation (sec. 4.9, Fig 5.23c's
//! micro-shimmy): the flow with sliding zones is only piecewise smooth and is not a
//! [`super::VectorField`], so the orbits of the sliding tyre are shot with the simulation itself
//! ([`TyreSim`], split sliding), on a fixed number of equal sub-steps per shot.
//!
//! The state is the orbit layer's [ψ, ψ̇, q_0 … q_m] ([`super::tyre`]); the field is odd (ψ → −ψ,
//! q → −q), so a symmetric orbit closes after half its period: G(x0) = −Φ(T/2; x0) = x0. The
//! phase condition is the section ψ(0) = 0, so the unknowns are z = [ψ̇(0), q(0) …, T/2, v].
//!
//! The map is not smooth: with µs > µd a node that reaches the static limit p_cr jumps to the
//! dynamic force p_d (4.90)–(4.95), and on discrete sub-steps the onset moves in steps. Measured at
//! v = 0.5 m/s (mesh 100): along a line in ψ̇(0) the map is piecewise linear with jumps of
//! ≈ 1e-3 relative every ≈ 5e-5 relative of the start. So the Jacobian is taken by central
//! differences at 1 % of the orbit's own size (its slope over many jumps, not across one), Newton
//! stops at a residual of [`RESIDUAL_TOL`] of the orbit's size, and an orbit is determined to that
//! level: a fuzzy fixed point, as the simulation's settled cycles are. The differences are taken
//! along smooth directions only (the dominant Floquet subspace, [`super::sliding_picard`]): along
//! a single node the map's response changes by a factor of ten between steps of 0.3 %, 1 % and
//! 3 % (measured), so a dense Jacobian by unit vectors is useless here.

use crate::continuation::EvalError;
use crate::sim::Status;
use crate::sim::tyre::{SlidingMethod, TyreSim, TyreSimConfig};

/// Relative size of the finite-difference steps (of the orbit's ψ̇(0), max |q(0)|, T/2, v).
pub const DIFFERENCE_STEP: f64 = 4e-2;
/// Newton's stopping residual: the rms of the closure residual's dominant part in units of the
/// orbit's own size ([`super::sliding_picard::Linearization::dominant_residual`]).
pub const RESIDUAL_TOL: f64 = 3e-3;
/// Simulations averaged per shot, on N, N + 1, … sub-steps: their jumps fall at different
/// starts, so the mean map's jumps are smaller and denser.
pub const ENSEMBLE: usize = 4;
/// Sub-steps per shot beyond the Courant bound at the start (the transport speed varies over it).
const SUBSTEP_MARGIN: f64 = 1.25;

/// One shot of the half-period map.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingShot {
    /// G(x0) = −Φ(T/2; x0).
    pub x_end: Vec<f64>,
    /// max |ψ| over the half period [rad].
    pub amplitude_psi_rad: f64,
    /// Mean sliding power over the half period [W].
    pub mean_sliding_power_w: f64,
    /// Largest fraction of the nodes sliding at a sub-step.
    pub max_sliding_fraction: f64,
}

/// The orbit's own size: the scales of the residual and of the difference steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitScale {
    /// ψ amplitude [rad].
    pub psi_rad: f64,
    /// |ψ̇(0)| [rad/s].
    pub psi_dot_rad_per_s: f64,
    /// max |q(0)| [m].
    pub q_m: f64,
}

impl OrbitScale {
    /// The scale of state component i.
    pub fn of(&self, i: usize) -> f64 {
        match i {
            0 => self.psi_rad,
            1 => self.psi_dot_rad_per_s,
            _ => self.q_m,
        }
    }

    /// The scale of a start z = [ψ̇(0), q(0) …, T/2, v] with amplitude `psi_rad` (floored so
    /// that an orbit shrinking into the equilibrium keeps finite steps).
    pub fn of_start(z: &[f64], psi_rad: f64) -> Self {
        let n = z.len() - 1;
        let q = z[1..n - 1].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        OrbitScale {
            psi_rad: psi_rad.max(1e-7),
            psi_dot_rad_per_s: z[0].abs().max(1e-6),
            q_m: q.max(1e-10),
        }
    }
}

/// The half-period map of the sliding tyre at the speed in z, with its sub-step count frozen.
#[derive(Clone, Debug)]
pub struct SlidingMap {
    base: TyreSimConfig,
    substeps: usize,
    margin: f64,
    step: f64,
    ensemble: usize,
    /// Shots so far (work counter).
    pub shots: usize,
}

impl SlidingMap {
    /// The map of `base` (its speed replaced by each start's v); split sliding only (the coupled
    /// method carries a stick/slip memory that is not in the state).
    pub fn new(base: TyreSimConfig) -> Result<Self, EvalError> {
        match base.friction {
            Some(f) if f.method == SlidingMethod::Split => {}
            Some(_) => {
                return Err(EvalError(
                    "sliding orbits are shot with the split sliding method (the coupled one \
                     keeps a stick/slip memory outside the state)"
                        .into(),
                ));
            }
            None => {
                return Err(EvalError(
                    "sliding orbits need the friction of partial sliding".into(),
                ));
            }
        }
        base.validate().map_err(|e| EvalError(e.0))?;
        Ok(SlidingMap {
            base,
            substeps: 0,
            margin: SUBSTEP_MARGIN,
            step: DIFFERENCE_STEP,
            ensemble: ENSEMBLE,
            shots: 0,
        })
    }

    /// Sub-steps per shot as a multiple of the Courant bound (≥ 1; by default 1.25).
    pub fn set_substeps_scale(&mut self, margin: f64) {
        self.margin = margin.max(1.0);
    }

    /// Simulations averaged per shot (by default [`ENSEMBLE`]).
    pub fn set_ensemble(&mut self, k: usize) {
        self.ensemble = k.max(1);
    }

    /// The relative difference step (by default [`DIFFERENCE_STEP`]).
    pub fn set_difference_step(&mut self, step: f64) {
        self.step = step;
    }

    /// The state's dimension n = mesh + 3 (ψ, ψ̇, the mesh + 1 nodes).
    pub fn dim(&self) -> usize {
        self.base.mesh + 3
    }

    /// The configuration at speed `v_m_per_s`.
    pub fn config(&self, v_m_per_s: f64) -> TyreSimConfig {
        let mut c = self.base;
        c.tyre.speed_m_per_s = v_m_per_s;
        c
    }

    /// The state x0 = [0, ψ̇(0), q(0) …] of a start z.
    pub fn start_state(z: &[f64]) -> Vec<f64> {
        let n = z.len() - 1;
        let mut x = Vec::with_capacity(n);
        x.push(0.0);
        x.extend_from_slice(&z[..n - 1]);
        x
    }

    fn sim_at(&self, x0: &[f64], v: f64) -> Result<TyreSim, EvalError> {
        TyreSim::from_state(self.config(v), x0[0], x0[1], &x0[2..]).map_err(|e| EvalError(e.0))
    }

    /// Freezes the sub-step count for the shots near start z (the Courant bound at its start
    /// with a margin): the map is then one fixed sequence of RK3 sub-steps.
    pub fn freeze(&mut self, z: &[f64]) -> Result<(), EvalError> {
        let (th, v) = Self::time_and_speed(z)?;
        let sim = self.sim_at(&Self::start_state(z), v)?;
        let base = sim
            .substeps_for(th)
            .ok_or_else(|| EvalError(format!("no sub-step count for T/2 = {th} s")))?;
        self.substeps = ((base as f64) * self.margin).ceil() as usize;
        Ok(())
    }

    fn time_and_speed(z: &[f64]) -> Result<(f64, f64), EvalError> {
        let n = z.len();
        let (th, v) = (z[n - 2], z[n - 1]);
        if !(th.is_finite() && th > 0.0 && v.is_finite() && v > 0.0) {
            return Err(EvalError(format!(
                "a half period {th} s and a speed {v} m/s (both must be positive)"
            )));
        }
        Ok((th, v))
    }

    /// G at the state x0 (any ψ(0)), the half period and speed of z.
    pub fn shoot_state(&mut self, x0: &[f64], z: &[f64]) -> Result<SlidingShot, EvalError> {
        let (th, v) = Self::time_and_speed(z)?;
        if self.substeps == 0 {
            self.freeze(z)?;
        }
        let k = self.ensemble.max(1);
        let mut mean = SlidingShot {
            x_end: vec![0.0; x0.len()],
            amplitude_psi_rad: 0.0,
            mean_sliding_power_w: 0.0,
            max_sliding_fraction: 0.0,
        };
        for e in 0..k {
            let shot = self.one_shot(x0, th, v, self.substeps + e)?;
            let w = 1.0 / k as f64;
            mean.x_end
                .iter_mut()
                .zip(&shot.x_end)
                .for_each(|(m, x)| *m += w * x);
            mean.amplitude_psi_rad += w * shot.amplitude_psi_rad;
            mean.mean_sliding_power_w += w * shot.mean_sliding_power_w;
            mean.max_sliding_fraction = mean.max_sliding_fraction.max(shot.max_sliding_fraction);
        }
        self.shots += 1;
        Ok(mean)
    }

    /// One simulation over the half period in `substeps` sub-steps.
    fn one_shot(
        &self,
        x0: &[f64],
        th: f64,
        v: f64,
        substeps: usize,
    ) -> Result<SlidingShot, EvalError> {
        let mut sim = self.sim_at(x0, v)?;
        let h = th / substeps as f64;
        let (mut amp, mut frac) = (0.0f64, 0.0f64);
        for _ in 0..substeps {
            if let Status::Diverged { reason, .. } = sim.advance_in(h, 1) {
                return Err(EvalError(format!("the shot diverged: {reason}")));
            }
            amp = amp.max(sim.psi_rad().abs());
            frac = frac.max(sim.sliding_fraction());
        }
        let mut x_end = Vec::with_capacity(x0.len());
        x_end.push(-sim.psi_rad());
        x_end.push(-sim.psi_dot_rad_per_s());
        x_end.extend(sim.deformation_m().iter().map(|q| -q));
        Ok(SlidingShot {
            x_end,
            amplitude_psi_rad: amp,
            mean_sliding_power_w: sim.sliding_heat_j() / th,
            max_sliding_fraction: frac,
        })
    }

    /// The closure residual R(z) = G(x0) − x0 and the shot.
    pub fn residual(&mut self, z: &[f64]) -> Result<(Vec<f64>, SlidingShot), EvalError> {
        let x0 = Self::start_state(z);
        let shot = self.shoot_state(&x0, z)?;
        let r = shot.x_end.iter().zip(&x0).map(|(g, x)| g - x).collect();
        Ok((r, shot))
    }

    /// The rms of R in the orbit's units.
    pub fn scaled_norm(r: &[f64], scale: &OrbitScale) -> f64 {
        let s: f64 = r
            .iter()
            .enumerate()
            .map(|(i, v)| (v / scale.of(i)).powi(2))
            .sum();
        (s / r.len() as f64).sqrt()
    }

    /// G at z's start state moved by `dx` (state components, ψ's included), at z's T/2 and v
    /// moved by `dt` and `dv`.
    pub fn shoot_moved(
        &mut self,
        z: &[f64],
        dx: &[f64],
        dt: f64,
        dv: f64,
    ) -> Result<Vec<f64>, EvalError> {
        let mut x0 = Self::start_state(z);
        x0.iter_mut().zip(dx).for_each(|(x, d)| *x += d);
        let mut zz = z.to_vec();
        let n = zz.len();
        zz[n - 2] += dt;
        zz[n - 1] += dv;
        Ok(self.shoot_state(&x0, &zz)?.x_end)
    }

    /// The relative difference step.
    pub fn difference_step(&self) -> f64 {
        self.step
    }
}
