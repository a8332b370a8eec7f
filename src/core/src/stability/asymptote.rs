//! Large-caster asymptotes of the Hopf boundaries: the limit L → ∞ of D(λ).
//!
//! * Brush tyre (4.52): `D∞ = V²λ² + 2ζVλ + 1 − e1(λ)`; for ζ = 0 its imaginary roots are at
//!   ω = 2jπ, V_cr = 1/(2jπ) (4.53).
//! * Stretched string: with S ≈ (1+Σ)L² and L−1−Σ ≈ L+1+Σ ≈ L,
//!   `D∞ = ΣV²λ³ + 2V(V+Σζ)λ² + (Σ+4ζV)λ + 2 − [2e1 + (2ΣζVλ + Σ + 4ζV) + (2ΣζVλ + Σ − 4ζV)e^{−λ}]/(1+Σ)`.
//!   Its crossing V_cr(Σ) is the asymptote of Fig 4.9, which tends to 1/π as Σ → ∞.

use super::charfn::CharFnInV;
use super::crossings::{Shape, v_roots};
use super::quasi::{C64, QuasiPoly};
use crate::model::ModelKind;

/// D∞(λ) for the brush (`sigma` ignored) or a string model at speed V.
pub fn d_infinity(kind: ModelKind, v: f64, zeta: f64, sigma: f64) -> Option<QuasiPoly> {
    match kind {
        ModelKind::Rigid => None,
        ModelKind::Brush => Some(QuasiPoly {
            p: [1.0, 2.0 * zeta * v, v * v, 0.0],
            r1: -1.0,
            ..Default::default()
        }),
        ModelKind::String | ModelKind::Steer => {
            let g = 1.0 / (1.0 + sigma);
            let zv = zeta * v;
            Some(QuasiPoly {
                p: [
                    2.0 - (sigma + 4.0 * zv) * g,
                    sigma + 4.0 * zv - 2.0 * sigma * zv * g,
                    2.0 * v * v + 2.0 * v * sigma * zeta,
                    sigma * v * v,
                ],
                q: [-(sigma - 4.0 * zv) * g, -2.0 * sigma * zv * g, 0.0, 0.0],
                r1: -2.0 * g,
                r2: 0.0,
            })
        }
    }
}

/// The asymptote V_cr in (v_lo, v_hi) with its frequency ω ∈ (w_lo, w_hi).
///
/// As L → ∞ the two boundaries of an unstable island merge, so D∞(iω; V) = 0 is met
/// *tangentially*: a root V(ω) of the quadratic-in-V equation D∞(iω; V) = 0 touches the real axis
/// without crossing it. V_cr is found as the minimum of |Im V(ω)| (golden-section search after a
/// scan); the returned residual |Im V| at the minimum measures how close the touch is.
pub fn v_cr(
    kind: ModelKind,
    zeta: f64,
    sigma: f64,
    (v_lo, v_hi): (f64, f64),
    (w_lo, w_hi): (f64, f64),
) -> Option<Asymptote> {
    d_infinity(kind, 1.0, zeta, sigma)?;
    let cv = CharFnInV::from_fn(|v| d_infinity(kind, v, zeta, sigma).unwrap_or_default());
    let shape = Shape::of(&cv);
    let as_v = |x: C64| match shape {
        Shape::EvenOnly => x.sqrt(),
        _ => x,
    };
    // |Im V| of the branch whose Re V lies in the window, at frequency w
    let im_at = |w: f64| {
        v_roots(&cv, w, shape)
            .into_iter()
            .map(as_v)
            .filter(|v| v.re > v_lo && v.re < v_hi)
            .map(|v| (v.im.abs(), v.re))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    };
    let n = 2000;
    let h = (w_hi - w_lo) / n as f64;
    let mut best: Option<(f64, f64)> = None; // (|Im V|, ω)
    for k in 0..=n {
        let w = w_lo + k as f64 * h;
        if let Some((im, _)) = im_at(w)
            && best.is_none_or(|b| im < b.0)
        {
            best = Some((im, w));
        }
    }
    let (_, w0) = best?;
    // golden-section refinement on [w0 − h, w0 + h]
    let g = |w: f64| im_at(w).map_or(f64::INFINITY, |x| x.0);
    let (mut a, mut b) = (w0 - h, w0 + h);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let c = b - phi * (b - a);
        let d = a + phi * (b - a);
        if g(c) < g(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let w = 0.5 * (a + b);
    let (residual, v) = im_at(w)?;
    Some(Asymptote {
        v_cr: v,
        omega: w,
        residual,
    })
}

/// A large-caster asymptote of a Hopf boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Asymptote {
    /// V_cr.
    pub v_cr: f64,
    /// Dimensionless frequency there.
    pub omega: f64,
    /// |Im V| at the touch (0 for an exact tangency).
    pub residual: f64,
}
