//! Forward-mode dual numbers a + Σ εᵢ bᵢ (εᵢεⱼ = 0): one evaluation of a right-hand side written
//! over [`Real`] gives its value and N directional derivatives, e.g. the rigid wheel's whole 3 × 3
//! Jacobian of (3.19) exactly, for the variational equations of the monodromy matrix.

use super::Real;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// a + Σ εᵢ bᵢ with N infinitesimal parts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    /// Value.
    pub re: f64,
    /// Derivatives.
    pub eps: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// The variable x with derivative seed `eps`.
    pub fn var(re: f64, eps: [f64; N]) -> Self {
        Dual { re, eps }
    }

    fn map(self, f: f64, df: f64) -> Self {
        Dual {
            re: f,
            eps: self.eps.map(|e| e * df),
        }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e += b;
        }
        Dual {
            re: self.re + o.re,
            eps,
        }
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e -= b;
        }
        Dual {
            re: self.re - o.re,
            eps,
        }
    }
}

impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let mut eps = [0.0; N];
        for (i, e) in eps.iter_mut().enumerate() {
            *e = self.eps[i] * o.re + self.re * o.eps[i];
        }
        Dual {
            re: self.re * o.re,
            eps,
        }
    }
}

impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let re = self.re * inv;
        let mut eps = [0.0; N];
        for (i, e) in eps.iter_mut().enumerate() {
            *e = (self.eps[i] - re * o.eps[i]) * inv;
        }
        Dual { re, eps }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    fn neg(self) -> Self {
        Dual {
            re: -self.re,
            eps: self.eps.map(|e| -e),
        }
    }
}

impl<const N: usize> Real for Dual<N> {
    fn cst(x: f64) -> Self {
        Dual {
            re: x,
            eps: [0.0; N],
        }
    }
    fn sin(self) -> Self {
        self.map(libm::sin(self.re), libm::cos(self.re))
    }
    fn cos(self) -> Self {
        self.map(libm::cos(self.re), -libm::sin(self.re))
    }
    fn value(self) -> f64 {
        self.re
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// d/dx of sin(x)·x / cos(x) against the closed form.
    #[test]
    fn derivative_of_a_quotient_matches_calculus() {
        let x = 0.7;
        let d = Dual::var(x, [1.0]);
        let f = d.sin() * d / d.cos();
        let exact = (x.sin() + x * x.cos()) / x.cos() + x * x.sin() * x.sin() / (x.cos() * x.cos());
        assert!((f.eps[0] - exact).abs() < 1e-14, "{} vs {exact}", f.eps[0]);
        assert_eq!(f.re, libm::sin(x) * x / libm::cos(x));
    }
}
