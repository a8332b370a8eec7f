//! Exact count of characteristic roots with Re λ > 0 by the argument principle.
//!
//! For a retarded quasi-polynomial of degree n, Rouché's theorem on the right half-disc of the
//! [`QuasiPoly::dominance_radius`] R gives `N = round((nπ − 2Δ)/(2π))`, where Δ is the change of
//! arg D(iω) for ω from 0 to R (the semicircle contributes nπ up to less than π; conjugate symmetry
//! doubles the half-axis). Δ is accumulated over steps h chosen so that
//! `h · max|dD/dω| < ½|D(iω_k)|` (bound from [`QuasiPoly::axis_slope_bound`]): D then stays inside a
//! disc that excludes 0, so no root on or near the axis can be stepped over and each step's arg change
//! is the principal value. The count is exact up to floating-point rounding of D itself.

use super::charfn::char_fn;
use super::quasi::{C64, QuasiPoly, ROUCHE_MARGIN};
use crate::model::ModelParams;
use std::fmt;

/// Why a count could not be given.
#[derive(Clone, Debug, PartialEq)]
pub enum CountError {
    /// D vanishes (to rounding) at λ = iω: the point lies on a stability boundary.
    OnBoundary {
        /// Where on the imaginary axis.
        omega: f64,
    },
    /// The leading coefficient vanishes: not a retarded equation of full degree.
    NoDominance,
    /// The winding number is not within rounding of a non-negative integer.
    Inconsistent {
        /// (nπ − 2Δ)/(2π), which should be an integer.
        winding: f64,
    },
    /// The stepping did not finish within the step limit.
    TooManySteps {
        /// Reached ω.
        omega: f64,
        /// Target radius.
        radius: f64,
    },
}

impl fmt::Display for CountError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CountError::OnBoundary { omega } => write!(
                f,
                "a characteristic root lies on the imaginary axis at ω = {omega:.6} (stability boundary)"
            ),
            CountError::NoDominance => write!(
                f,
                "the characteristic function has no dominant leading term"
            ),
            CountError::Inconsistent { winding } => write!(
                f,
                "the argument principle gives a winding of {winding:.3}, not an integer count"
            ),
            CountError::TooManySteps { omega, radius } => write!(
                f,
                "argument-principle stepping stalled at ω = {omega:.6} of {radius:.3}"
            ),
        }
    }
}

impl std::error::Error for CountError {}

/// Work bound of one count: evaluations of D(iω) (≈ 50 ns each natively).
pub const MAX_STEPS: usize = 2_000_000;

/// Each step keeps |D(iω) − D(iω_k)| below this fraction of |D(iω_k)| (< 1: no zero inside, and a
/// turn of less than π/2).
const STEP_FRACTION: f64 = 0.9;

/// Quadrant 0..4 of z (counter-clockwise from the positive real axis, boundaries included below).
fn quadrant(z: C64) -> i64 {
    match (z.re > 0.0 || (z.re == 0.0 && z.im < 0.0), z.im >= 0.0) {
        (true, true) => 0,
        (false, true) => 1,
        (false, false) => 2,
        (true, false) => 3,
    }
}

/// arg z minus the angle where its quadrant starts, in [0, π/2).
fn offset_in_quadrant(z: C64, q: i64) -> f64 {
    let a = z.im.atan2(z.re); // (−π, π]
    let start = q as f64 * std::f64::consts::FRAC_PI_2;
    (a - start).rem_euclid(2.0 * std::f64::consts::PI)
}

/// The number of roots of D with Re λ > 0, conjugates counted separately (a pair counts 2).
pub fn unstable_count(d: &QuasiPoly) -> Result<usize, CountError> {
    winding(d).map(|w| w.count)
}

/// Result of the winding computation, with its cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Winding {
    /// Unstable roots.
    pub count: usize,
    /// Arg change of D(iω) on [0, R].
    pub arg_change: f64,
    /// R.
    pub radius: f64,
    /// Evaluations of D used.
    pub steps: usize,
}

/// See the module docs.
pub fn winding(d: &QuasiPoly) -> Result<Winding, CountError> {
    let n = d.degree();
    let radius = d.dominance_radius().ok_or(CountError::NoDominance)?;
    let d0 = d.at_zero();
    let scale =
        d.p.iter()
            .chain(d.q.iter())
            .fold(d.r1.abs() + d.r2.abs(), |s, c| s + c.abs());
    if d0.abs() <= 1e-14 * scale {
        return Err(CountError::OnBoundary { omega: 0.0 });
    }
    let mut omega = 0.0;
    let mut val = C64::new(d0, 0.0);
    let start_quadrant = quadrant(val);
    let mut q = start_quadrant;
    let mut quarter_turns: i64 = 0;
    let mut h_try = radius.min(0.25);
    let mut steps = 0;
    let h_floor = 1e-12 * radius.max(1.0);
    while omega < radius {
        steps += 1;
        if steps > MAX_STEPS {
            return Err(CountError::TooManySteps { omega, radius });
        }
        let h_cand = h_try.min(radius - omega);
        let slope = d.axis_slope_bound(omega + h_cand);
        let h = if slope > 0.0 {
            h_cand.min(STEP_FRACTION * val.norm() / slope)
        } else {
            h_cand
        };
        if h < h_floor && h < radius - omega {
            return Err(CountError::OnBoundary { omega });
        }
        let next_omega = if h >= radius - omega {
            radius
        } else {
            omega + h
        };
        let next = d.eval_axis(next_omega);
        // |next − val| < |val|: the step turns by less than π/2, so it crosses at most one axis.
        let nq = quadrant(next);
        match (nq + 4 - q) % 4 {
            1 => quarter_turns += 1,
            3 => quarter_turns -= 1,
            _ => {}
        }
        q = nq;
        val = next;
        omega = next_omega;
        h_try = 2.0 * h.max(h_floor);
    }
    let arg = quarter_turns as f64 * std::f64::consts::FRAC_PI_2
        + (offset_in_quadrant(val, q) - offset_in_quadrant(C64::new(d0, 0.0), start_quadrant));
    let x = (n as f64 * std::f64::consts::PI - 2.0 * arg) / (2.0 * std::f64::consts::PI);
    // On the semicircle |D − p_nλ^n| < |p_nλ^n|/m (m = ROUCHE_MARGIN), so arg D differs from
    // n·arg λ by less than asin(1/m) at both ends and x = N ± less than asin(1/m)/π ≈ 0.4955 for the
    // true count N ≥ 0. A distance from the nearest integer beyond that band, or a negative or
    // non-finite x, means the arg change was mis-accumulated: no count is given.
    let band = (1.0 / ROUCHE_MARGIN).asin() / std::f64::consts::PI;
    let count = x.round();
    if !x.is_finite() || count < 0.0 || (x - count).abs() >= band {
        return Err(CountError::Inconsistent { winding: x });
    }
    Ok(Winding {
        count: count as usize,
        arg_change: arg,
        radius,
        steps,
    })
}

/// Exact count at one point, nudging V by a relative 1e-9 if the point lies on a boundary.
pub fn count_at(base: &ModelParams, v: f64, l: f64) -> Option<u16> {
    for nudge in [0.0, 1e-9, -1e-9] {
        let p = base.at(v * (1.0 + nudge), l);
        let Ok(d) = char_fn(&p) else { return None };
        if let Ok(n) = unstable_count(&d) {
            return u16::try_from(n).ok();
        }
    }
    None
}

/// Exact counts along one row of fixed L.
pub fn row_counts(base: &ModelParams, l: f64, v_axis: &[f64]) -> Vec<Option<u16>> {
    v_axis.iter().map(|&v| count_at(base, v, l)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(roots: &[C64]) -> QuasiPoly {
        // real cubic with the given roots (a real one and a conjugate pair)
        let mut c = vec![C64::new(1.0, 0.0)];
        for &r in roots {
            let mut next = vec![C64::default(); c.len() + 1];
            for (k, &ck) in c.iter().enumerate() {
                next[k + 1] += ck;
                next[k] -= ck * r;
            }
            c = next;
        }
        let mut p = [0.0; 4];
        for (k, ck) in c.iter().enumerate() {
            p[k] = ck.re;
        }
        QuasiPoly {
            p,
            ..Default::default()
        }
    }

    #[test]
    fn counts_polynomial_roots_exactly() {
        let cases: [(&[C64], usize); 4] = [
            (
                &[
                    C64::new(-1.0, 0.0),
                    C64::new(-0.1, 3.0),
                    C64::new(-0.1, -3.0),
                ],
                0,
            ),
            (
                &[
                    C64::new(-1.0, 0.0),
                    C64::new(0.01, 3.0),
                    C64::new(0.01, -3.0),
                ],
                2,
            ),
            (
                &[C64::new(2.0, 0.0), C64::new(0.5, 0.2), C64::new(0.5, -0.2)],
                3,
            ),
            (
                &[
                    C64::new(1e-3, 0.0),
                    C64::new(-5.0, 40.0),
                    C64::new(-5.0, -40.0),
                ],
                1,
            ),
        ];
        for (roots, n) in cases {
            assert_eq!(unstable_count(&from_roots(roots)).unwrap(), n, "{roots:?}");
        }
    }

    #[test]
    fn a_root_on_the_axis_is_reported_not_miscounted() {
        let d = from_roots(&[C64::new(-1.0, 0.0), C64::new(0.0, 2.0), C64::new(0.0, -2.0)]);
        assert!(matches!(
            unstable_count(&d),
            Err(CountError::OnBoundary { .. })
        ));
    }
}
