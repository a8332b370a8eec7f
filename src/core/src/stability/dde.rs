//! The linearised equations of motion as a retarded functional differential equation
//! `x'(T) = A0 x(T) + ∫_{−1}^{0} (Aa + ϑ Ab) x(T+ϑ) dϑ + A1 x(T−1)` (docs/physics/linear.md notation):
//! (3.23) for the rigid wheel (no delay), (4.42) brush, (4.66) string, (4.79) string with steering.
//!
//! These matrices are an independent route to the spectrum: their characteristic matrix
//! `M(λ) = λI − A0 − ∫A(ϑ)e^{λϑ}dϑ − A1 e^{−λ}` must vanish where the closed-form D(λ) of
//! [`crate::stability::charfn`] does (`D = scale · det M`), and the pseudospectral discretisation of
//! [`crate::stability::spectrum`] is built from them.

use super::quasi::{C64, e12};
use crate::model::{ModelKind, ModelParams, ParamError};
use nalgebra::{DMatrix, Matrix3};

/// The matrices of the DDE.
#[derive(Clone, Debug, PartialEq)]
pub struct DdeSystem {
    /// Instantaneous term.
    pub a0: DMatrix<f64>,
    /// Constant part of the distributed-delay kernel.
    pub aa: DMatrix<f64>,
    /// ϑ-proportional part of the kernel.
    pub ab: DMatrix<f64>,
    /// Discrete delay at ϑ = −1.
    pub a1: DMatrix<f64>,
    /// `D(λ) = scale · det M(λ)`: 1 (rigid), V² (brush), ΣV² (strings).
    pub scale: f64,
}

fn m3(rows: [[f64; 3]; 3]) -> DMatrix<f64> {
    let m = Matrix3::from_row_slice(&rows.concat());
    DMatrix::from_column_slice(3, 3, m.as_slice())
}

impl DdeSystem {
    /// The matrices at a validated parameter point.
    pub fn new(p: &ModelParams) -> Result<DdeSystem, ParamError> {
        p.validate()?;
        let (v, l, z) = (p.v, p.l, p.zeta);
        Ok(match p.kind {
            ModelKind::Rigid => {
                let a = 2.0 * z + p.kappa * v;
                let zero = DMatrix::zeros(3, 3);
                DdeSystem {
                    a0: m3([
                        [0.0, 1.0, 0.0],
                        [-2.0 * z * v / l, -a, -1.0 / l],
                        [v, l, 0.0],
                    ]),
                    aa: zero.clone(),
                    ab: zero.clone(),
                    a1: zero,
                    scale: 1.0,
                }
            }
            ModelKind::Brush => {
                let sb = l * l + 1.0 / 3.0;
                let g = (l - 1.0) / (v * v * sb);
                let mut aa = DMatrix::zeros(2, 2);
                let mut ab = DMatrix::zeros(2, 2);
                aa[(1, 0)] = g * (l - 1.0);
                ab[(1, 0)] = -2.0 * g;
                DdeSystem {
                    a0: DMatrix::from_row_slice(
                        2,
                        2,
                        &[
                            0.0,
                            1.0,
                            -1.0 / (v * v) - 4.0 * z * l / (v * sb),
                            -2.0 * z / v,
                        ],
                    ),
                    aa,
                    ab,
                    a1: DMatrix::zeros(2, 2),
                    scale: v * v,
                }
            }
            ModelKind::String | ModelKind::Steer => {
                let sg = p.sigma;
                let s = p.s();
                let (kk, bb) = p.steering();
                let c2 = 1.0 / (v * v * (s + kk));
                let c3 = 2.0 * z / (v * (s + bb));
                let m = l - 1.0 - sg;
                let c1 = c2 * (sg / 2.0) * m * (l - 1.0) + c3 * (l * l + (1.0 + sg).powi(2));
                let a0 = m3([
                    [0.0, 1.0, 0.0],
                    [-1.0 / (v * v) + c1, -2.0 * z / v, -c2 * (sg / 2.0) * m],
                    [2.0, l - 1.0, -2.0 / sg],
                ]);
                let g = m3([[0.0; 3], [l - 1.0, 0.0, -1.0], [0.0; 3]]);
                let h = 0.5 * (l + 1.0 + sg);
                let a1 = m3([
                    [0.0; 3],
                    [
                        h * ((l - 1.0) * (c2 * sg - 2.0 * c3) - 2.0 * c3 * sg),
                        0.0,
                        h * (4.0 * c3 - c2 * sg),
                    ],
                    [0.0; 3],
                ]);
                DdeSystem {
                    aa: &g * (c2 * (l - 1.0)),
                    ab: &g * (-2.0 * c2),
                    a0,
                    a1,
                    scale: sg * v * v,
                }
            }
        })
    }

    /// Dimension of the state.
    pub fn dim(&self) -> usize {
        self.a0.nrows()
    }

    /// The characteristic matrix M(λ). Uses ∫_{−1}^0 e^{λϑ}dϑ = e1(λ) and ∫_{−1}^0 ϑe^{λϑ}dϑ = e2(λ) − e1(λ).
    pub fn char_matrix(&self, lambda: C64) -> DMatrix<C64> {
        let n = self.dim();
        let (e1, e2, _, _) = e12(lambda);
        let e = (-lambda).exp();
        let c = |m: &DMatrix<f64>| m.map(|x| C64::new(x, 0.0));
        let mut mat = DMatrix::<C64>::identity(n, n) * lambda;
        mat -= c(&self.a0);
        mat -= c(&self.aa) * e1;
        mat -= c(&self.ab) * (e2 - e1);
        mat -= c(&self.a1) * e;
        mat
    }

    /// `scale · det M(λ)`, to compare with D(λ).
    pub fn scaled_det(&self, lambda: C64) -> C64 {
        self.char_matrix(lambda).determinant() * self.scale
    }
}
