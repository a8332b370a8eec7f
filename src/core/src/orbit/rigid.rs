//! The towed rigid wheel (3.19) as a [`Family`]: state (ψ [rad], β = ψ̇ [rad/s], q [m]),
//! parameters v [m/s], l [m], b_l [N s/m], k_l [N/m] over the trolley of Table 3.1 (with the
//! inferred k_l = 100 N/m and the χ-consistent J_wy, docs/physics/nonlinear.md correction 2).

use super::field::{Family, VectorField};
use crate::continuation::EvalError;
use crate::model::TrolleyDimensional;
use crate::num::{Dual, Jet3};
use crate::sim::rigid::{PSI_LIMIT, inertia, rhs, rhs_of};

/// Parameter indices of [`RigidFamily`].
pub mod param {
    /// Towing speed v [m/s].
    pub const V: usize = 0;
    /// Caster length l [m].
    pub const L: usize = 1;
    /// Lateral damping b_l [N s/m].
    pub const BL: usize = 2;
    /// Lateral stiffness k_l [N/m].
    pub const KL: usize = 3;
}

const NAMES: [&str; 4] = ["v", "l", "bl", "kl"];

/// The rigid wheel's equations of motion at one parameter point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidFamily {
    /// The trolley and its operating point.
    pub p: TrolleyDimensional,
}

impl RigidFamily {
    /// Checks the parameters the continuation may touch: finite, v > 0, l > 0, b_l ≥ 0,
    /// k_l > 0, and a positive effective inertia D(0) (3.18).
    pub fn new(p: TrolleyDimensional) -> Result<Self, EvalError> {
        let f = RigidFamily { p };
        for i in 0..NAMES.len() {
            f.check(i, f.param(i))?;
        }
        let d0 = inertia(&p, 0.0);
        if !(d0.is_finite() && d0 > 0.0) {
            return Err(EvalError(format!(
                "the effective inertia D(0) = {d0:.3e} kg m² of (3.18) is not positive"
            )));
        }
        Ok(f)
    }

    fn outside(&self, psi: f64) -> EvalError {
        EvalError(format!(
            "the orbit left the model's domain at ψ = {psi:.4} rad (|ψ| near π/2, where (3.19) is singular)"
        ))
    }

    fn check(&self, i: usize, x: f64) -> Result<(), EvalError> {
        let ok = match i {
            param::V => x.is_finite() && x > 0.0 && x <= 1e3,
            param::L => x.is_finite() && x > 1e-6 && x <= 10.0,
            param::BL => x.is_finite() && (0.0..=1e4).contains(&x),
            param::KL => x.is_finite() && x > 1e-6 && x <= 1e8,
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            let name = NAMES.get(i).copied().unwrap_or("?");
            // 1e-200 as 1e-200, not as two hundred digits
            let x = if x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e7) {
                format!("{x:e}")
            } else {
                format!("{x}")
            };
            Err(EvalError(format!(
                "{name} = {x} is outside the rigid wheel's range (v in (0, 1000] m/s, l in (1e-6, 10] m, b_l in [0, 1e4] N s/m, k_l in (1e-6, 1e8] N/m)"
            )))
        }
    }
}

impl VectorField for RigidFamily {
    fn dim(&self) -> usize {
        3
    }

    fn rhs(&self, x: &[f64], out: &mut [f64]) -> Result<(), EvalError> {
        if x[0].abs() >= PSI_LIMIT || !x.iter().all(|v| v.is_finite()) {
            return Err(self.outside(x[0]));
        }
        let y = rhs(&self.p, &[x[0], x[1], x[2]]);
        out.copy_from_slice(&y);
        Ok(())
    }

    fn jacobian(&self, x: &[f64], out: &mut [f64]) -> Result<bool, EvalError> {
        let mut f = [0.0; 3];
        self.rhs_and_jacobian(x, &mut f, out)
    }

    /// One dual-number evaluation of (3.19): the values are the real parts (the same operations
    /// as [`Self::rhs`], so the same bits), the Jacobian the infinitesimal ones.
    fn rhs_and_jacobian(
        &self,
        x: &[f64],
        out_f: &mut [f64],
        out_j: &mut [f64],
    ) -> Result<bool, EvalError> {
        if x[0].abs() >= PSI_LIMIT || !x.iter().all(|v| v.is_finite()) {
            return Err(self.outside(x[0]));
        }
        let d = |i: usize| {
            let mut e = [0.0; 3];
            e[i] = 1.0;
            Dual::var(x[i], e)
        };
        let y = rhs_of(&self.p, [d(0), d(1), d(2)]);
        for (r, yr) in y.iter().enumerate() {
            out_f[r] = yr.re;
            out_j[3 * r..3 * r + 3].copy_from_slice(&yr.eps);
        }
        Ok(true)
    }

    /// (3.19) in Taylor jets ([`rhs_of`]): exact.
    fn directional_derivatives(
        &self,
        x: &[f64],
        u: &[f64],
        d2: &mut [f64],
        d3: &mut [f64],
    ) -> Result<bool, EvalError> {
        if x[0].abs() >= PSI_LIMIT || !x.iter().all(|v| v.is_finite()) {
            return Err(self.outside(x[0]));
        }
        let y = rhs_of(
            &self.p,
            [
                Jet3::var(x[0], u[0]),
                Jet3::var(x[1], u[1]),
                Jet3::var(x[2], u[2]),
            ],
        );
        Jet3::write_derivatives(y, d2, d3);
        Ok(true)
    }

    /// (3.19) is odd in (ψ, ψ̇, q): the wheel's shimmy is symmetric.
    fn symmetry(&self) -> Option<Vec<f64>> {
        Some(vec![-1.0; 3])
    }

    fn state_scale(&self) -> Vec<f64> {
        vec![1.0, 20.0, 0.2]
    }
}

impl Family for RigidFamily {
    fn param_names(&self) -> &'static [&'static str] {
        &NAMES
    }

    fn param(&self, i: usize) -> f64 {
        match i {
            param::V => self.p.speed_m_per_s,
            param::L => self.p.caster_m,
            param::BL => self.p.lateral_damping_ns_per_m,
            param::KL => self.p.lateral_stiffness_n_per_m,
            _ => f64::NAN,
        }
    }

    fn set_param(&mut self, i: usize, value: f64) -> Result<(), EvalError> {
        self.check(i, value)?;
        match i {
            param::V => self.p.speed_m_per_s = value,
            param::L => self.p.caster_m = value,
            param::BL => self.p.lateral_damping_ns_per_m = value,
            _ => self.p.lateral_stiffness_n_per_m = value,
        }
        Ok(())
    }

    fn param_scale(&self, i: usize) -> f64 {
        match i {
            param::V => 1.0,
            param::L => 0.02,
            param::BL => 0.1,
            _ => 10.0,
        }
    }
}
