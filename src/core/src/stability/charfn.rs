//! The characteristic functions D(λ) of the four models as [`QuasiPoly`]s.
//!
//! Rebuilt from the seed and checked in `docs/physics/linear.md`; here each is rewritten with
//! e1, e2 (see [`crate::stability::quasi`]) so that λ = 0 is not a removable singularity:
//! `(L+1)(1−E)/λ ... ` brackets become `(L+1)e1 − 2e2` (brush) and `2(L+1)e1 − 4e2` (strings).
//! Every D is a polynomial of degree ≤ 2 in V, which [`CharFnInV`] exploits.

use super::quasi::QuasiPoly;
use crate::model::{ModelKind, ModelParams, ParamError};

/// D(λ) of the model at this parameter point (validated first).
///
/// * Rigid wheel (3.24) with ω_n = 1: `λ³ + (2ζ+κV)λ² + (1 + 2ζV/L)λ + V/L`.
/// * Brush tyre (4.45), × V²: `V²λ² + 2ζVλ + 1 + 4ζVL/S_b − ((L−1)/S_b)[(L+1)e1 − 2e2]`.
/// * Stretched string (4.70), × ΣV².
/// * String with steering spring and damper (4.81), × ΣV².
pub fn char_fn(p: &ModelParams) -> Result<QuasiPoly, ParamError> {
    p.validate()?;
    Ok(char_fn_unchecked(p))
}

/// [`char_fn`] without validation: also defined for V ≤ 0, used to split D into powers of V.
pub fn char_fn_unchecked(p: &ModelParams) -> QuasiPoly {
    let (v, l, z) = (p.v, p.l, p.zeta);
    match p.kind {
        ModelKind::Rigid => {
            let a = 2.0 * z + p.kappa * v;
            QuasiPoly {
                p: [v / l, 1.0 + 2.0 * z * v / l, a, 1.0],
                ..Default::default()
            }
        }
        ModelKind::Brush => {
            let sb = l * l + 1.0 / 3.0;
            QuasiPoly {
                p: [1.0 + 4.0 * z * v * l / sb, 2.0 * z * v, v * v, 0.0],
                r1: -(l - 1.0) * (l + 1.0) / sb,
                r2: 2.0 * (l - 1.0) / sb,
                ..Default::default()
            }
        }
        ModelKind::String | ModelKind::Steer => {
            let sg = p.sigma;
            let s = p.s();
            let (kk, bb) = p.steering();
            let sk = s + kk;
            let sbd = s + bb;
            let m = l - 1.0 - sg;
            let n = l + 1.0 + sg;
            let zv = z * v;
            QuasiPoly {
                p: [
                    2.0 - m * m * sg / sk
                        - 8.0 * zv * l * (sg + 1.0) / sbd
                        - 4.0 * zv * m * m / sbd,
                    sg + 4.0 * zv
                        - 4.0 * zv * l * (sg + 1.0) * sg / sbd
                        - 2.0 * zv * m * m * sg / sbd,
                    2.0 * v * v + 2.0 * zv * sg,
                    sg * v * v,
                ],
                q: [
                    -m * n * sg / sk + 4.0 * zv * m * n / sbd,
                    -2.0 * zv * m * n * sg / sbd,
                    0.0,
                    0.0,
                ],
                r1: -2.0 * m * (l + 1.0) / sk,
                r2: 4.0 * m / sk,
            }
        }
    }
}

/// D(λ) along a row of fixed L (and other parameters): `D = V²·d2 + V·d1 + d0`.
#[derive(Clone, Copy, Debug)]
pub struct CharFnInV {
    /// Coefficient of V².
    pub d2: QuasiPoly,
    /// Coefficient of V.
    pub d1: QuasiPoly,
    /// V-free part.
    pub d0: QuasiPoly,
}

impl CharFnInV {
    /// Splits D by exact interpolation at V = −1, 0, 1 (D is quadratic in V for every model).
    pub fn new(p: &ModelParams) -> Self {
        Self::from_fn(|v| char_fn_unchecked(&p.at(v, p.l)))
    }

    /// Splits any D(V) that is quadratic in V.
    pub fn from_fn(f: impl Fn(f64) -> QuasiPoly) -> Self {
        let (f0, fp, fm) = (f(0.0), f(1.0), f(-1.0));
        let half_sum = fp.combine(0.5, &fm, 0.5);
        CharFnInV {
            d2: half_sum.combine(1.0, &f0, -1.0),
            d1: fp.combine(0.5, &fm, -0.5),
            d0: f0,
        }
    }

    /// D at speed V.
    pub fn at(&self, v: f64) -> QuasiPoly {
        self.d2
            .combine(v * v, &self.d1, v)
            .combine(1.0, &self.d0, 1.0)
    }
}
