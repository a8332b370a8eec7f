//! Where, along a line of fixed L, characteristic roots cross the imaginary axis: the points of the
//! D-subdivision boundaries (4.51) met by that line, each with the sense of its crossing.
//!
//! D is quadratic in V for every model ([`CharFnInV`]): `D(iω) = A(ω)V² + B(ω)V + C(ω)`. A real V
//! solves the complex equation iff the real and imaginary parts, two real quadratics in V, share a
//! root, i.e. iff their resultant
//! `R(ω) = (A_r C_i − A_i C_r)² − (A_r B_i − A_i B_r)(B_r C_i − B_i C_r)` vanishes; then
//! `V = (A_r C_i − A_i C_r)/(A_i B_r − A_r B_i)`. The scan over ω ∈ (0, R_row] covers every
//! possible crossing: beyond R_row the leading term dominates D for all V of the row (Rouché bound,
//! [`QuasiPoly::dominance_radius`]). ω = 0 (saddle-node, D(0) = 0) is a real quadratic in V.

use super::charfn::CharFnInV;
use super::quasi::{Basis, C64, MAX_DEGREE, QuasiPoly};
use crate::model::{ModelParams, ParamError};
use serde::Serialize;

/// One crossing of the imaginary axis along the row.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Crossing {
    /// Where (dimensionless V).
    #[serde(rename = "V")]
    pub v: f64,
    /// The root's frequency ω ≥ 0 there (0: saddle-node).
    pub omega: f64,
    /// Change of the unstable count as V increases through `v`: ±2 (pair), ±1 (real root), 0 (tangency).
    pub delta_unstable: i32,
}

/// Frequency step of the resultant scan (the e^{−iω} terms have period 2π).
const SCAN_STEP: f64 = 0.03;

/// Work bound of one row: frequency steps of the scan summed over its V sub-intervals (about
/// 0.1 µs each natively, so at most ≈ 0.5 s). A row that needs more, because its Rouché radius is
/// huge (V → 0: the crossing frequencies grow like 1/V, (4.53)), is refused with the numbers.
pub const MAX_SCAN_STEPS: usize = 4_000_000;

/// Every crossing with V in (v_min, v_max] along the row through `p` (its V is ignored), ascending.
pub fn row_crossings(p: &ModelParams, v_min: f64, v_max: f64) -> Result<Vec<Crossing>, ParamError> {
    row_crossings_below(p, v_min, v_max, f64::INFINITY)
}

/// [`row_crossings`] restricted to frequencies ω ≤ `omega_max`.
pub fn row_crossings_below(
    p: &ModelParams,
    v_min: f64,
    v_max: f64,
    omega_max: f64,
) -> Result<Vec<Crossing>, ParamError> {
    p.at(v_max, p.l).validate()?;
    let cv = CharFnInV::new(p);
    let mut out = Vec::new();
    let in_range = |v: f64| v > v_min && v <= v_max;

    // ω = 0: D(0; V) = a V² + b V + c.
    let (a, b, c) = (cv.d2.at_zero(), cv.d1.at_zero(), cv.d0.at_zero());
    for v in real_quadratic_roots(a, b, c) {
        if in_range(v) {
            out.push(Crossing {
                v,
                omega: 0.0,
                delta_unstable: direction(&cv, v, C64::new(0.0, 0.0), 1),
            });
        }
    }

    // ω > 0, on geometric sub-intervals of V (the crossing frequencies scale like 1/V, so each
    // sub-interval gets its own, much smaller, Rouché radius).
    // With a finite ω_max one scan of (0, ω_max] covers every V of the row.
    let shape = Shape::of(&cv);
    let mut lo = v_min.max(1e-12 * v_max.abs().max(1e-300));
    let mut steps = 0usize;
    while lo < v_max {
        let hi = if omega_max.is_finite() || lo * 2.0 >= v_max || lo <= 0.0 {
            v_max
        } else {
            lo * 2.0
        };
        let radius = match row_radius(&cv, lo, hi) {
            Some(r) => r.min(omega_max),
            None if omega_max.is_finite() => omega_max,
            None => {
                return Err(ParamError {
                    name: "V-min",
                    value: v_min,
                    reason: "the row's leading coefficient vanishes in the range".into(),
                });
            }
        };
        let planned = radius / SCAN_STEP;
        if !radius.is_finite() || steps as f64 + planned > MAX_SCAN_STEPS as f64 {
            return Err(ParamError {
                name: "V-min",
                value: v_min,
                reason: format!(
                    "the row L = {} needs a frequency scan to ω = {radius:.3e} for V in [{lo:.3e}, {hi:.3e}] \
                     (over {MAX_SCAN_STEPS} steps with those before): raise V-min or narrow the row",
                    p.l
                ),
            });
        }
        steps += planned.ceil() as usize;
        let in_sub = |v: f64| v > lo.max(v_min) && v <= hi;
        let start = 1e-4 * radius.min(1.0);
        let mut w0 = start;
        let mut r0 = v_roots(&cv, w0, shape);
        while w0 < radius {
            let w1 = (w0 + SCAN_STEP).min(radius);
            let r1 = matched(&v_roots(&cv, w1, shape), &r0);
            for k in 0..r0.len().min(r1.len()) {
                if r0[k].im == 0.0 || r0[k].im.signum() != r1[k].im.signum() {
                    let (w, v) = refine(&cv, shape, w0, w1, r0[k]);
                    if in_range(v) && in_sub(v) && is_root(&cv, w, v) {
                        out.push(Crossing {
                            v,
                            omega: w,
                            delta_unstable: direction(&cv, v, C64::new(0.0, w), 2),
                        });
                    }
                }
            }
            w0 = w1;
            r0 = r1;
        }
        lo = hi;
    }
    out.sort_by(|x, y| x.v.total_cmp(&y.v));
    Ok(out)
}

fn coefficients(cv: &CharFnInV, w: f64) -> (C64, C64, C64) {
    let basis = Basis::new(C64::new(0.0, w));
    (
        cv.d2.eval_basis(&basis),
        cv.d1.eval_basis(&basis),
        cv.d0.eval_basis(&basis),
    )
}

/// Which powers of V the row's D contains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Shape {
    /// `A V² + B V + C`.
    Quadratic,
    /// `A V² + C` (no odd power: the undamped tyre models).
    EvenOnly,
    /// `B V + C` (the rigid wheel).
    Linear,
}

impl Shape {
    pub(crate) fn of(cv: &CharFnInV) -> Shape {
        let zero = QuasiPoly::default();
        if cv.d2 == zero {
            Shape::Linear
        } else if cv.d1 == zero {
            Shape::EvenOnly
        } else {
            Shape::Quadratic
        }
    }
}

/// The roots V(ω) of `A V² + B V + C = 0` (complex in general); real-V crossings are the zeros of
/// their imaginary parts. For the even shape the unknown is X = V² (V = √X is real iff X > 0).
pub(crate) fn v_roots(cv: &CharFnInV, w: f64, shape: Shape) -> Vec<C64> {
    let (a, b, c) = coefficients(cv, w);
    match shape {
        Shape::Linear => vec![-c / b],
        Shape::EvenOnly => vec![-c / a],
        Shape::Quadratic => {
            let disc = (b * b - a * c * 4.0).sqrt();
            // stable form: q = −(B + sgn·√disc)/2, roots q/A and C/q
            let q = if (b.conj() * disc).re >= 0.0 {
                -(b + disc) * 0.5
            } else {
                -(b - disc) * 0.5
            };
            vec![q / a, c / q]
        }
    }
}

/// Reorders `new` to follow `old` (nearest match), so each index is one continuous branch.
fn matched(new: &[C64], old: &[C64]) -> Vec<C64> {
    if new.len() == 2
        && old.len() == 2
        && (new[0] - old[0]).norm() + (new[1] - old[1]).norm()
            > (new[1] - old[0]).norm() + (new[0] - old[1]).norm()
    {
        vec![new[1], new[0]]
    } else {
        new.to_vec()
    }
}

/// Bisection for the zero of Im V_k(ω) on [w0, w1] following the branch that starts at `r0`;
/// returns (ω, V).
fn refine(cv: &CharFnInV, shape: Shape, mut w0: f64, mut w1: f64, mut r0: C64) -> (f64, f64) {
    let pick = |w: f64, near: C64| {
        v_roots(cv, w, shape)
            .into_iter()
            .min_by(|x, y| (*x - near).norm().total_cmp(&(*y - near).norm()))
            .unwrap_or(near)
    };
    let mut rm = r0;
    for _ in 0..60 {
        if r0.im == 0.0 {
            rm = r0;
            w1 = w0;
            break;
        }
        let wm = 0.5 * (w0 + w1);
        rm = pick(wm, r0);
        if rm.im.signum() == r0.im.signum() {
            w0 = wm;
            r0 = rm;
        } else {
            w1 = wm;
        }
    }
    let w = 0.5 * (w0 + w1);
    let v = match shape {
        Shape::EvenOnly => {
            if rm.re > 0.0 {
                rm.re.sqrt()
            } else {
                f64::NAN
            }
        }
        _ => rm.re,
    };
    (w, v)
}

/// |D(iω; V)| is at rounding level relative to the size of its terms.
fn is_root(cv: &CharFnInV, w: f64, v: f64) -> bool {
    let (a, b, c) = coefficients(cv, w);
    let scale = a.norm() * v * v + b.norm() * v.abs() + c.norm();
    v.is_finite() && (a * v * v + b * v + c).norm() <= 1e-7 * scale
}

/// Sense of the crossing: sign of Re dλ/dV = −Re(D_V/D_λ), times `weight`.
fn direction(cv: &CharFnInV, v: f64, lambda: C64, weight: i32) -> i32 {
    let d = cv.at(v);
    let (_, d_lambda) = d.eval_with_derivative(lambda);
    let d_v = cv.d2.eval(lambda) * (2.0 * v) + cv.d1.eval(lambda);
    let s = -(d_v / d_lambda).re;
    if !s.is_finite() || s.abs() < 1e-12 * (d_v / d_lambda).norm().max(1e-300) {
        0
    } else if s > 0.0 {
        weight
    } else {
        -weight
    }
}

/// Real roots of a v² + b v + c (any of a, b may vanish).
pub fn real_quadratic_roots(a: f64, b: f64, c: f64) -> Vec<f64> {
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        return Vec::new();
    }
    if a.abs() <= 1e-15 * scale {
        return if b != 0.0 { vec![-c / b] } else { Vec::new() };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return Vec::new();
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let mut r = vec![q / a];
    if q != 0.0 {
        r.push(c / q);
    }
    r.sort_by(f64::total_cmp);
    r.dedup();
    r
}

/// A radius beyond which D(iω; V) ≠ 0 for every V in [v_lo, v_hi].
fn row_radius(cv: &CharFnInV, v_lo: f64, v_hi: f64) -> Option<f64> {
    let parts = [&cv.d2, &cv.d1, &cv.d0];
    let n = parts.iter().map(|q| q.degree()).max().unwrap_or(0);
    let vb = v_lo.abs().max(v_hi.abs());
    let bound = |f: &dyn Fn(&QuasiPoly) -> f64| {
        f(&cv.d2).abs() * vb * vb + f(&cv.d1).abs() * vb + f(&cv.d0).abs()
    };
    let mut env = QuasiPoly {
        r1: bound(&|q| q.r1),
        r2: bound(&|q| q.r2),
        ..Default::default()
    };
    for k in 0..=MAX_DEGREE {
        env.p[k] = bound(&|q| q.p[k]);
        env.q[k] = bound(&|q| q.q[k]);
    }
    // smallest |p_n(V)| on the interval (a quadratic in V)
    let (a, b, c) = (cv.d2.p[n], cv.d1.p[n], cv.d0.p[n]);
    let f = |v: f64| a * v * v + b * v + c;
    let mut cands = vec![v_lo, v_hi];
    if a != 0.0 {
        let vx = -b / (2.0 * a);
        if vx > v_lo && vx < v_hi {
            cands.push(vx);
        }
    }
    let vals: Vec<f64> = cands.iter().map(|&v| f(v)).collect();
    if vals.iter().any(|x| x.signum() != vals[0].signum())
        || real_quadratic_roots(a, b, c)
            .iter()
            .any(|&r| r >= v_lo && r <= v_hi)
    {
        return None;
    }
    env.p[n] = vals.iter().fold(f64::INFINITY, |m, x| m.min(x.abs()));
    env.dominance_radius()
}
