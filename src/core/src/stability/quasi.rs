//! Quasi-polynomials: the common form of every characteristic function in the seed.
//!
//! Each model's characteristic function is written as
//! `D(λ) = P(λ) + Q(λ)·e^{−λ} + r1·e1(λ) + r2·e2(λ)` with real polynomials P (degree n, the
//! leading term) and Q (degree < n: a *retarded* equation), and the entire functions
//! `e1(λ) = (1 − e^{−λ})/λ = ∫₀¹ e^{−λs} ds` and `e2(λ) = (e^{−λ} − 1 + λ)/λ² = ∫₀¹ (1−s) e^{−λs} ds`,
//! which absorb the removable singularities of (4.45), (4.70) and (4.81) at λ = 0.
//! On Re λ ≥ 0 the integral forms give |e^{−λ}| ≤ 1, |e1| ≤ 1, |e2| ≤ ½, |e1'| ≤ ½, |e2'| ≤ ⅙:
//! the bounds that make the root count of [`crate::stability::count`] rigorous.

use nalgebra::Complex;

/// Complex number type used throughout the stability engine.
pub type C64 = Complex<f64>;

/// Maximum polynomial degree (the string models are cubic).
pub const MAX_DEGREE: usize = 3;

/// `D(λ) = Σ p_k λ^k + e^{−λ} Σ q_k λ^k + r1·e1(λ) + r2·e2(λ)`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct QuasiPoly {
    /// Coefficients of P, lowest degree first.
    pub p: [f64; MAX_DEGREE + 1],
    /// Coefficients of Q (the discrete-delay part), lowest degree first.
    pub q: [f64; MAX_DEGREE + 1],
    /// Weight of e1(λ).
    pub r1: f64,
    /// Weight of e2(λ).
    pub r2: f64,
}

/// The dominance radius makes |p_n λ^n| exceed the rest of D by this factor (Rouché with margin).
pub const ROUCHE_MARGIN: f64 = 1.0001;

/// Below this modulus e1 and e2 are summed from their Taylor series (no cancellation).
const SERIES_RADIUS: f64 = 0.5;

/// `(e1(λ), e2(λ), e1'(λ), e2'(λ))`.
pub fn e12(lambda: C64) -> (C64, C64, C64, C64) {
    if lambda.norm() < SERIES_RADIUS {
        // e1 = Σ (−λ)^k/(k+1)!, e2 = Σ (−λ)^k/(k+2)!
        let mut term = C64::new(1.0, 0.0); // (−λ)^k
        let mut fact = 1.0; // (k+1)!
        let (mut e1, mut e2, mut d1, mut d2) = (
            C64::default(),
            C64::default(),
            C64::default(),
            C64::default(),
        );
        let mut prev = C64::default(); // (−λ)^{k−1}
        for k in 0..18 {
            let kf = k as f64;
            let f1 = fact; // (k+1)!
            let f2 = fact * (kf + 2.0); // (k+2)!
            e1 += term / f1;
            e2 += term / f2;
            if k > 0 {
                // d/dλ (−λ)^k = −k (−λ)^{k−1}
                d1 -= prev * (kf / f1);
                d2 -= prev * (kf / f2);
            }
            prev = term;
            term *= -lambda;
            fact *= kf + 2.0;
        }
        (e1, e2, d1, d2)
    } else {
        let e = (-lambda).exp();
        let e1 = (C64::new(1.0, 0.0) - e) / lambda;
        let e2 = (e - 1.0 + lambda) / (lambda * lambda);
        // e1' = (e − e1)/λ ; e2' = (1 − e − 2 λ e2)/λ²·... computed from the definitions:
        let d1 = (e - e1) / lambda;
        let d2 = (C64::new(1.0, 0.0) - e - 2.0 * lambda * e2) / (lambda * lambda);
        (e1, e2, d1, d2)
    }
}

fn poly(c: &[f64; MAX_DEGREE + 1], x: C64) -> (C64, C64) {
    let mut v = C64::default();
    let mut d = C64::default();
    for k in (0..=MAX_DEGREE).rev() {
        d = d * x + v;
        v = v * x + c[k];
    }
    (v, d)
}

/// The functions a quasi-polynomial combines, evaluated once at λ so that several
/// quasi-polynomials (e.g. the V-coefficients of [`crate::stability::CharFnInV`]) share one `exp`.
#[derive(Clone, Copy, Debug)]
pub struct Basis {
    pow: [C64; MAX_DEGREE + 1],
    e: C64,
    e1: C64,
    e2: C64,
}

impl Basis {
    /// λ^k, e^{−λ}, e1(λ), e2(λ).
    pub fn new(lambda: C64) -> Basis {
        let mut pow = [C64::new(1.0, 0.0); MAX_DEGREE + 1];
        for k in 1..=MAX_DEGREE {
            pow[k] = pow[k - 1] * lambda;
        }
        let (e1, e2, _, _) = e12(lambda);
        Basis {
            pow,
            e: (-lambda).exp(),
            e1,
            e2,
        }
    }
}

impl QuasiPoly {
    /// D(λ) from a precomputed [`Basis`].
    pub fn eval_basis(&self, b: &Basis) -> C64 {
        let mut pv = C64::default();
        let mut qv = C64::default();
        for k in 0..=MAX_DEGREE {
            pv += b.pow[k] * self.p[k];
            qv += b.pow[k] * self.q[k];
        }
        pv + qv * b.e + b.e1 * self.r1 + b.e2 * self.r2
    }

    /// Degree of P (index of the highest non-zero coefficient).
    pub fn degree(&self) -> usize {
        (0..=MAX_DEGREE)
            .rev()
            .find(|&k| self.p[k] != 0.0)
            .unwrap_or(0)
    }

    /// D(λ).
    pub fn eval(&self, lambda: C64) -> C64 {
        self.eval_basis(&Basis::new(lambda))
    }

    /// (D(λ), D'(λ)).
    pub fn eval_with_derivative(&self, lambda: C64) -> (C64, C64) {
        let (pv, pd) = poly(&self.p, lambda);
        let (qv, qd) = poly(&self.q, lambda);
        let e = (-lambda).exp();
        let mut v = pv + qv * e;
        let mut d = pd + (qd - qv) * e;
        if self.r1 != 0.0 || self.r2 != 0.0 {
            let (e1, e2, d1, d2) = e12(lambda);
            v += e1 * self.r1 + e2 * self.r2;
            d += d1 * self.r1 + d2 * self.r2;
        }
        (v, d)
    }

    /// D(iω) in real arithmetic (one `sin_cos`): the inner loop of the argument-principle count.
    pub fn eval_axis(&self, w: f64) -> C64 {
        let w2 = w * w;
        let p = &self.p;
        let q = &self.q;
        let p_re = p[0] - p[2] * w2;
        let p_im = w * (p[1] - p[3] * w2);
        let q_re = q[0] - q[2] * w2;
        let q_im = w * (q[1] - q[3] * w2);
        let (s, c) = w.sin_cos();
        // e^{−iω} = c − i s
        let mut re = p_re + q_re * c + q_im * s;
        let mut im = p_im + q_im * c - q_re * s;
        if self.r1 != 0.0 || self.r2 != 0.0 {
            // e1(iω) = sin ω/ω + i (cos ω − 1)/ω ;  e2(iω) = (1 − cos ω)/ω² − i (ω − sin ω)/ω²
            let (e1r, e1i, e2r, e2i) = if w.abs() < 0.1 {
                let w4 = w2 * w2;
                (
                    1.0 - w2 / 6.0 + w4 / 120.0 - w4 * w2 / 5040.0,
                    w * (-0.5 + w2 / 24.0 - w4 / 720.0 + w4 * w2 / 40320.0),
                    0.5 - w2 / 24.0 + w4 / 720.0 - w4 * w2 / 40320.0,
                    -w * (1.0 / 6.0 - w2 / 120.0 + w4 / 5040.0 - w4 * w2 / 362880.0),
                )
            } else {
                (s / w, (c - 1.0) / w, (1.0 - c) / w2, -(w - s) / w2)
            };
            re += self.r1 * e1r + self.r2 * e2r;
            im += self.r1 * e1i + self.r2 * e2i;
        }
        C64::new(re, im)
    }

    /// D(0), exactly (e1(0) = 1, e2(0) = ½).
    pub fn at_zero(&self) -> f64 {
        self.p[0] + self.q[0] + self.r1 + 0.5 * self.r2
    }

    /// Linear combination `a·self + b·other` (D is affine in each coefficient).
    pub fn combine(&self, a: f64, other: &QuasiPoly, b: f64) -> QuasiPoly {
        let mut out = QuasiPoly {
            r1: a * self.r1 + b * other.r1,
            r2: a * self.r2 + b * other.r2,
            ..Default::default()
        };
        for k in 0..=MAX_DEGREE {
            out.p[k] = a * self.p[k] + b * other.p[k];
            out.q[k] = a * self.q[k] + b * other.q[k];
        }
        out
    }

    /// Upper bound of |D(λ) − p_n λ^n| for Re λ ≥ 0 and |λ| ≤ r (triangle inequality).
    pub fn tail_bound(&self, r: f64) -> f64 {
        let n = self.degree();
        let mut s = self.r1.abs() + 0.5 * self.r2.abs();
        let mut rk = 1.0;
        for k in 0..=MAX_DEGREE {
            if k < n {
                s += self.p[k].abs() * rk;
            }
            s += self.q[k].abs() * rk;
            rk *= r;
        }
        s
    }

    /// Upper bound of |d/dω D(iω)| for 0 ≤ ω ≤ w.
    pub fn axis_slope_bound(&self, w: f64) -> f64 {
        let mut s = 0.5 * self.r1.abs() + self.r2.abs() / 6.0;
        let mut wk = 1.0; // w^k
        let mut wk1 = 0.0; // w^{k−1}
        for k in 0..=MAX_DEGREE {
            let kf = k as f64;
            s += self.p[k].abs() * kf * wk1;
            s += self.q[k].abs() * (kf * wk1 + wk);
            wk1 = wk;
            wk *= w;
        }
        s
    }

    /// A radius R ≥ 1 such that D has no zero with Re λ ≥ 0 and |λ| ≥ R: there
    /// |p_n λ^n| > |rest| (Rouché). `None` when the leading coefficient vanishes.
    pub fn dominance_radius(&self) -> Option<f64> {
        let n = self.degree();
        let lead = self.p[n].abs();
        if n == 0 || lead == 0.0 || !lead.is_finite() {
            return None;
        }
        let ok = |r: f64| lead * r.powi(n as i32) > ROUCHE_MARGIN * self.tail_bound(r);
        let mut hi = 1.0;
        let mut guard = 0;
        while !ok(hi) {
            hi *= 2.0;
            guard += 1;
            if guard > 200 {
                return None;
            }
        }
        // The tail grows slower than r^n, so `ok` stays true beyond the first true radius
        // (each ratio tail_k r^k / r^n decreases): bisect for a tight radius.
        let mut lo = hi / 2.0;
        if lo < 1.0 {
            return Some(hi);
        }
        for _ in 0..4 {
            let mid = 0.5 * (lo + hi);
            if ok(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Some(hi)
    }

    /// True when every coefficient is finite.
    pub fn is_finite(&self) -> bool {
        self.p.iter().chain(self.q.iter()).all(|c| c.is_finite())
            && self.r1.is_finite()
            && self.r2.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_forms_agree_at_the_switch_radius() {
        for &(re, im) in &[(0.49, 0.0), (0.3, 0.38), (-0.2, 0.45), (0.0, 0.499)] {
            let l = C64::new(re, im);
            let (e1, e2, d1, d2) = e12(l);
            let e = (-l).exp();
            let e1c = (C64::new(1.0, 0.0) - e) / l;
            let e2c = (e - 1.0 + l) / (l * l);
            assert!((e1 - e1c).norm() < 1e-13, "{e1} {e1c}");
            assert!((e2 - e2c).norm() < 1e-12, "{e2} {e2c}");
            // derivative by central difference of the closed form
            let h = 1e-5;
            let f1 = |z: C64| (C64::new(1.0, 0.0) - (-z).exp()) / z;
            let fd = (f1(l + h) - f1(l - h)) / (2.0 * h);
            assert!((d1 - fd).norm() < 1e-8);
            let f2 = |z: C64| ((-z).exp() - 1.0 + z) / (z * z);
            let fd2 = (f2(l + h) - f2(l - h)) / (2.0 * h);
            assert!((d2 - fd2).norm() < 1e-8);
        }
    }

    #[test]
    fn axis_evaluation_equals_the_complex_one() {
        let d = QuasiPoly {
            p: [2.0, 1.5, 0.7, 0.3],
            q: [-0.4, 0.2, 0.1, 0.0],
            r1: 0.9,
            r2: -1.1,
        };
        for w in [0.0, 1e-4, 0.05, 0.0999, 0.1001, 0.7, 3.0, 41.0] {
            let a = d.eval_axis(w);
            let b = if w == 0.0 {
                C64::new(d.at_zero(), 0.0)
            } else {
                d.eval(C64::new(0.0, w))
            };
            assert!(
                (a - b).norm() < 1e-13 * (1.0 + b.norm()),
                "ω = {w}: {a} vs {b}"
            );
        }
    }

    #[test]
    fn derivative_matches_difference_quotient() {
        let d = QuasiPoly {
            p: [2.0, 1.5, 0.7, 0.3],
            q: [-0.4, 0.2, 0.0, 0.0],
            r1: 0.9,
            r2: -1.1,
        };
        let l = C64::new(0.7, 3.1);
        let (_, dd) = d.eval_with_derivative(l);
        let h = 1e-6;
        let fd = (d.eval(l + h) - d.eval(l - h)) / (2.0 * h);
        assert!((dd - fd).norm() < 1e-6 * dd.norm());
    }

    #[test]
    fn dominance_radius_excludes_all_right_half_plane_zeros() {
        let d = QuasiPoly {
            p: [2.0, 1.5, 0.7, 0.3],
            q: [-0.4, 5.0, 0.0, 0.0],
            r1: 3.0,
            r2: -1.1,
        };
        let r = d.dominance_radius().expect("radius");
        for k in 0..400 {
            let t = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / 399.0;
            let l = C64::from_polar(r * 1.01, t);
            let lead = d.p[3] * l.powi(3);
            assert!((d.eval(l) - lead).norm() < lead.norm());
        }
    }
}
