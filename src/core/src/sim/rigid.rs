//! The rigid towed wheel with a single contact point, full geometric nonlinearity (3.19):
//! `ψ̇ = β`, `β̇ = −N(ψ, β, q)/D(ψ)`, `q̇ = v tan ψ + lβ/cos ψ`, with N (3.17) and D (3.18) as rebuilt
//! in `docs/physics/nonlinear.md` (the β-coefficient carries b_l l²/cos ψ, correction 1). q is the
//! lateral displacement of the king pin on its spring k_l and damper b_l. Classical RK4 with a fixed
//! step: deterministic, and the same operations natively and in wasm.

use super::{Divergence, SimError, Status};
use crate::model::TrolleyDimensional;
use crate::num::Real;

/// State (ψ [rad], β = ψ̇ [rad/s], q [m]).
pub type State = [f64; 3];

/// Closest approach to ψ = ±π/2, where (3.19) is singular [rad].
pub const PSI_LIMIT: f64 = std::f64::consts::FRAC_PI_2 - 1e-3;

/// A running simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidSim {
    p: TrolleyDimensional,
    /// Current state.
    pub state: State,
    /// Current time [s].
    pub t: f64,
    /// Fixed step [s].
    pub dt: f64,
}

impl RigidSim {
    /// Starts at (ψ0, ψ̇0, q0) with step `dt`; rejects non-physical input.
    pub fn new(p: TrolleyDimensional, state: State, dt: f64) -> Result<Self, SimError> {
        let fields = [
            ("v", p.speed_m_per_s),
            ("l", p.caster_m),
            ("l_c", p.caster_cg_m),
            ("m_c", p.caster_mass_kg),
            ("m_w", p.wheel_mass_kg),
            ("J_cz", p.caster_jz_kgm2),
            ("J_wy", p.wheel_jy_kgm2),
            ("J_wz", p.wheel_jz_kgm2),
            ("R", p.wheel_radius_m),
            ("k_l", p.lateral_stiffness_n_per_m),
            ("b_l", p.lateral_damping_ns_per_m),
        ];
        if let Some((n, v)) = fields.iter().find(|(_, v)| !v.is_finite()) {
            return Err(SimError(format!("{n} = {v}: must be a finite number")));
        }
        if p.wheel_radius_m <= 0.0
            || p.caster_m <= 0.0
            || p.lateral_stiffness_n_per_m < 0.0
            || p.lateral_damping_ns_per_m < 0.0
        {
            return Err(SimError("need R > 0, l > 0, k_l ≥ 0, b_l ≥ 0".into()));
        }
        if !(dt > 0.0 && dt < 0.1) {
            return Err(SimError(format!("time step {dt} s must be in (0, 0.1)")));
        }
        if !state.iter().all(|x| x.is_finite()) || state[0].abs() >= PSI_LIMIT {
            return Err(SimError(format!(
                "initial state {state:?} must be finite with |ψ| < π/2"
            )));
        }
        let sim = RigidSim {
            p,
            state,
            t: 0.0,
            dt,
        };
        let d0 = sim.inertia(state[0]);
        if d0.is_nan() || d0 <= 0.0 {
            return Err(SimError(
                "the effective inertia D(ψ) of (3.18) is not positive".into(),
            ));
        }
        Ok(sim)
    }

    /// D(ψ) of (3.18).
    pub fn inertia(&self, psi: f64) -> f64 {
        inertia(&self.p, psi)
    }

    /// The right-hand side of (3.19).
    pub fn rhs(&self, y: &State) -> State {
        rhs(&self.p, y)
    }

    /// One RK4 step.
    pub fn step(&mut self) -> Status {
        let h = self.dt;
        let y = self.state;
        let add =
            |a: &State, b: &State, f: f64| [a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2]];
        let k1 = self.rhs(&y);
        let k2 = self.rhs(&add(&y, &k1, h / 2.0));
        let k3 = self.rhs(&add(&y, &k2, h / 2.0));
        let k4 = self.rhs(&add(&y, &k3, h));
        let next = [0, 1, 2].map(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if !next.iter().all(|x| x.is_finite()) {
            return Status::Diverged {
                reason: Divergence::NonFinite {
                    after: Some(y.to_vec()),
                },
                t: self.t,
            };
        }
        if next[0].abs() >= PSI_LIMIT {
            return Status::Diverged {
                reason: Divergence::RigidCasterAngle { psi_rad: next[0] },
                t: self.t + h,
            };
        }
        self.state = next;
        self.t += h;
        Status::Running
    }

    /// Steps until `t_end`, calling `sample(t, state)` after each step; stops early on divergence.
    pub fn run_until(&mut self, t_end: f64, mut sample: impl FnMut(f64, &State)) -> Status {
        while self.t + 0.5 * self.dt < t_end {
            let s = self.step();
            if s != Status::Running {
                return s;
            }
            sample(self.t, &self.state);
        }
        Status::Running
    }
}

/// D(ψ) of (3.18), the effective yaw inertia (carries the factor cos ψ).
pub fn inertia(p: &TrolleyDimensional, psi: f64) -> f64 {
    inertia_of(p, psi)
}

/// D(ψ) of (3.18) over any [`Real`] (f64 or a dual number), in the same operation order.
fn inertia_of<T: Real>(p: &TrolleyDimensional, psi: T) -> T {
    inertia_sc(p, psi.sin(), psi.cos())
}

/// D(ψ) of (3.18) from s = sin ψ and c = cos ψ (the right-hand side has them already).
fn inertia_sc<T: Real>(p: &TrolleyDimensional, s: T, c: T) -> T {
    let (l, lc) = (p.caster_m, p.caster_cg_m);
    let r2 = p.wheel_radius_m * p.wheel_radius_m;
    let e0 = p.wheel_jz_kgm2 + p.caster_jz_kgm2 + p.caster_mass_kg * lc * (lc - 2.0 * l)
        - p.wheel_mass_kg * l * l;
    let k8 = (p.wheel_mass_kg + p.caster_mass_kg) * l * l;
    let k9 = p.wheel_jy_kgm2 * l * l / r2;
    (T::cst(e0) + (T::cst(k8) + T::cst(k9) * s * s) / (c * c)) * c
}

/// The right-hand side of (3.19): (ψ̇, β̇, q̇) = (β, −N/D, v tan ψ + lβ/cos ψ) with N of (3.17)
/// (β-coefficient b_l l²/cos ψ, docs/physics/nonlinear.md correction 1) and D of (3.18).
pub fn rhs(p: &TrolleyDimensional, y: &State) -> State {
    rhs_of(p, [y[0], y[1], y[2]])
}

/// (3.19) over any [`Real`]: with dual numbers it gives the Jacobian exactly.
pub fn rhs_of<T: Real>(p: &TrolleyDimensional, y: [T; 3]) -> [T; 3] {
    let (psi, beta, q) = (y[0], y[1], y[2]);
    let (s, c) = (psi.sin(), psi.cos());
    let tan = s / c;
    let (l, lc, v) = (p.caster_m, p.caster_cg_m, p.speed_m_per_s);
    let (mw, mc) = (p.wheel_mass_kg, p.caster_mass_kg);
    let r2 = p.wheel_radius_m * p.wheel_radius_m;
    let (kl, bl) = (p.lateral_stiffness_n_per_m, p.lateral_damping_ns_per_m);
    let k = T::cst;
    let n = (k(-(mw * l + mc * lc) * v)
        + k(p.wheel_jy_kgm2 * l * v / r2) * tan * tan
        + k((mw + mc) * l * v) / (c * c)
        + k(bl * l * l) / c)
        * beta
        + k((mw + mc) * l * l + p.wheel_jy_kgm2 * l * l / r2) * (s / (c * c)) * beta * beta
        + k(kl * l) * q
        + k(bl * l * v) * tan;
    [beta, -n / inertia_sc(p, s, c), k(v) * tan + k(l) * beta / c]
}
