//! Univariate Taylor jets truncated after the cubic term: c₀ + c₁t + c₂t² + c₃t³. A right-hand
//! side f written over [`Real`] and evaluated at x + t u gives f(x) and its directional
//! derivatives D f(x)[u] = c₁, D² f(x)[u, u] = 2 c₂, D³ f(x)[u, u, u] = 6 c₃ exactly (to
//! rounding: no difference step), which is what the Hopf normal form's multilinear forms B and C
//! need ([`crate::orbit::normal_form`]).

use super::Real;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// c₀ + c₁t + c₂t² + c₃t³ (terms of degree ≥ 4 dropped).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet3 {
    /// The Taylor coefficients c₀ … c₃.
    pub c: [f64; 4],
}

impl Jet3 {
    /// The variable x + t u of one component.
    pub fn var(x: f64, u: f64) -> Self {
        Jet3 {
            c: [x, u, 0.0, 0.0],
        }
    }

    /// The second directional derivative D²f[u, u] = 2 c₂.
    pub fn d2(self) -> f64 {
        2.0 * self.c[2]
    }

    /// The third directional derivative D³f[u, u, u] = 6 c₃.
    pub fn d3(self) -> f64 {
        6.0 * self.c[3]
    }

    /// The line x + t u through a state, one jet per component.
    pub fn line(x: &[f64], u: &[f64]) -> Vec<Self> {
        x.iter().zip(u).map(|(&a, &b)| Jet3::var(a, b)).collect()
    }

    /// Writes the second and third directional derivatives of each of `ys` into `d2` and `d3`
    /// (what [`crate::orbit::field::VectorField::directional_derivatives`] returns).
    pub fn write_derivatives(ys: impl IntoIterator<Item = Self>, d2: &mut [f64], d3: &mut [f64]) {
        for ((y, a), b) in ys.into_iter().zip(d2.iter_mut()).zip(d3.iter_mut()) {
            *a = y.d2();
            *b = y.d3();
        }
    }

    /// The jet with its constant term set to 0 (h(t) = f(t) − f(0)).
    fn tail(self) -> Self {
        Jet3 {
            c: [0.0, self.c[1], self.c[2], self.c[3]],
        }
    }

    fn scale(self, s: f64) -> Self {
        Jet3 {
            c: self.c.map(|v| v * s),
        }
    }
}

impl Add for Jet3 {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        let mut c = self.c;
        for (a, b) in c.iter_mut().zip(o.c) {
            *a += b;
        }
        Jet3 { c }
    }
}

impl Sub for Jet3 {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        let mut c = self.c;
        for (a, b) in c.iter_mut().zip(o.c) {
            *a -= b;
        }
        Jet3 { c }
    }
}

impl Mul for Jet3 {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let (a, b) = (self.c, o.c);
        Jet3 {
            c: [
                a[0] * b[0],
                a[0] * b[1] + a[1] * b[0],
                a[0] * b[2] + a[1] * b[1] + a[2] * b[0],
                a[0] * b[3] + a[1] * b[2] + a[2] * b[1] + a[3] * b[0],
            ],
        }
    }
}

impl Div for Jet3 {
    type Output = Self;
    /// The series quotient q with q·o = self (o's constant term non-zero).
    fn div(self, o: Self) -> Self {
        let (a, b) = (self.c, o.c);
        let inv = 1.0 / b[0];
        let q0 = a[0] * inv;
        let q1 = (a[1] - q0 * b[1]) * inv;
        let q2 = (a[2] - q0 * b[2] - q1 * b[1]) * inv;
        let q3 = (a[3] - q0 * b[3] - q1 * b[2] - q2 * b[1]) * inv;
        Jet3 {
            c: [q0, q1, q2, q3],
        }
    }
}

impl Neg for Jet3 {
    type Output = Self;
    fn neg(self) -> Self {
        Jet3 {
            c: self.c.map(|v| -v),
        }
    }
}

impl Real for Jet3 {
    fn cst(x: f64) -> Self {
        Jet3 {
            c: [x, 0.0, 0.0, 0.0],
        }
    }
    /// sin(x₀ + h) = sin x₀ cos h + cos x₀ sin h with cos h = 1 − h²/2, sin h = h − h³/6 (h has
    /// no constant term, so h⁴ and beyond vanish in the truncation).
    fn sin(self) -> Self {
        let (s0, c0) = (libm::sin(self.c[0]), libm::cos(self.c[0]));
        let h = self.tail();
        let h2 = h * h;
        let h3 = h2 * h;
        let cos_h = Jet3::cst(1.0) - h2.scale(0.5);
        let sin_h = h - h3.scale(1.0 / 6.0);
        cos_h.scale(s0) + sin_h.scale(c0)
    }
    /// cos(x₀ + h) = cos x₀ cos h − sin x₀ sin h.
    fn cos(self) -> Self {
        let (s0, c0) = (libm::sin(self.c[0]), libm::cos(self.c[0]));
        let h = self.tail();
        let h2 = h * h;
        let h3 = h2 * h;
        let cos_h = Jet3::cst(1.0) - h2.scale(0.5);
        let sin_h = h - h3.scale(1.0 / 6.0);
        cos_h.scale(c0) - sin_h.scale(s0)
    }
    fn value(self) -> f64 {
        self.c[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The derivatives of sin(x)·x / cos(x) = x tan x at x = 0.7 against calculus:
    /// f′ = tan x + x sec²x, f″ = 2 sec²x + 2x sec²x tan x,
    /// f‴ = 6 sec²x tan x + 2x sec²x (sec²x + 2 tan²x)... checked here by a fourth-order central
    /// difference of the exact f″ instead of a closed form for f‴.
    #[test]
    fn derivatives_of_x_tan_x_match_calculus() {
        let x = 0.7;
        let j = Jet3::var(x, 1.0);
        let f = j.sin() * j / j.cos();
        let (t, s2) = (x.tan(), 1.0 / (x.cos() * x.cos()));
        assert!((f.c[0] - x * t).abs() < 1e-15);
        assert!((f.c[1] - (t + x * s2)).abs() < 1e-14);
        let f2 = |y: f64| {
            let (t, s2) = (y.tan(), 1.0 / (y.cos() * y.cos()));
            2.0 * s2 + 2.0 * y * s2 * t
        };
        assert!((f.d2() - f2(x)).abs() < 1e-13, "{} vs {}", f.d2(), f2(x));
        let h = 1e-3;
        let f3 =
            (-f2(x + 2.0 * h) + 8.0 * f2(x + h) - 8.0 * f2(x - h) + f2(x - 2.0 * h)) / (12.0 * h);
        assert!((f.d3() - f3).abs() < 1e-8, "{} vs {f3}", f.d3());
    }

    /// A direction u scales the k-th derivative by uᵏ: D³(x³)[u,u,u] = 6u³.
    #[test]
    fn directional_derivatives_scale_with_the_direction() {
        let j = Jet3::var(1.5, -2.0);
        let f = j * j * j;
        assert_eq!(f.d3(), 6.0 * -8.0);
        assert_eq!(f.d2(), 2.0 * 3.0 * 1.5 * 4.0);
    }
}
