//! The Hopf normal form of an n-dimensional field at a Hopf point: ż = λ z + c₁ z|z|² on the
//! centre manifold x = x_eq + z q + z̄ q̄ + …, with the first Lyapunov coefficient
//! l₁ = Re c₁ / ω (Kuznetsov, *Elements of applied bifurcation theory*, 3rd ed., eq. (3.20) and
//! sec. 5.4's n-dimensional projection):
//!
//! c₁ = ½ ⟨p, C(q, q, q̄) + B(q̄, h₂₀) + 2 B(q, h₁₁)⟩, h₁₁ = −A⁻¹ B(q, q̄),
//! h₂₀ = (2iω I − A)⁻¹ B(q, q),
//!
//! where A q = iω q, Aᵀ p = −iω p, ⟨p, q⟩ = p̄ᵀ q = 1 and B, C are the field's second and third
//! derivatives at the equilibrium. For the odd fields here (the rigid wheel (3.19), the contact
//! line (4.5), (4.20)) B = 0 and c₁ = ½⟨p, C(q, q, q̄)⟩. B and C come exactly from Taylor jets
//! ([`crate::num::Jet3`], [`VectorField::directional_derivatives`]): no difference step, so the
//! sense is not decided by rounding noise. l₁ > 0: subcritical (unstable cycles on the stable
//! side, seed sec. 3.3's Δ > 0); l₁ < 0: supercritical. It is the n-dimensional counterpart of
//! the seed's Poincaré–Lyapunov parameter Δ (3.34), with another normalisation of q.
//!
//! q is normalised so that one chosen component (ψ for both wheels) is 1: then l₁ does not
//! depend on the mesh's number of nodes and converges as the mesh is refined, and the predicted
//! amplitude of that component is A = 2|z| = 2√(−Re λ(p) / Re c₁) (the square-root law (3.38)).

use super::field::{Family, VectorField};
use super::hopf::{HopfPoint, critical_eigenvalue, jacobian_matrix};
use crate::continuation::{EvalError, SolveError};
use crate::stability::C64;
use nalgebra::{DMatrix, DVector};

/// The normal form at one Hopf point.
#[derive(Clone, Debug, PartialEq)]
pub struct HopfNormalForm {
    /// The critical frequency ω [rad/s] (the eigenvalue's imaginary part at the point).
    pub omega_rad_per_s: f64,
    /// The critical eigenvalue's real part at the point (≈ 0: how well the point is located).
    pub re_lambda: f64,
    /// The cubic coefficient c₁ [1/s per unit² of the normalised component].
    pub c1: C64,
    /// l₁ = Re c₁ / ω.
    pub l1: f64,
    /// dλ/dp at the point (⟨p, ∂A/∂p q⟩).
    pub dlambda_dp: C64,
    /// The size of the quadratic terms relative to the cubic ones, |B(q, q̄)| / |C(q, q, q̄)|
    /// (0 for an odd field at its symmetric equilibrium).
    pub quadratic_ratio: f64,
    /// The rounding floor of l₁: 1e-12 times the largest term that enters it.
    pub l1_rounding: f64,
    /// The component normalised to 1 in q.
    pub component: usize,
}

impl HopfNormalForm {
    /// The amplitude of the normalised component on the cycle at parameter offset `dp` from the
    /// Hopf point, 2√(−Re λ′ dp / Re c₁), where the cycle exists on this side; else `None`.
    pub fn amplitude_at(&self, dp: f64) -> Option<f64> {
        let r2 = -self.dlambda_dp.re * dp / self.c1.re;
        (r2.is_finite() && r2 > 0.0).then(|| 2.0 * r2.sqrt())
    }

    /// The parameter offset at which the cycle's normalised component has amplitude `a`
    /// (the inverse of [`Self::amplitude_at`]).
    pub fn offset_for_amplitude(&self, a: f64) -> f64 {
        -(0.25 * a * a) * self.c1.re / self.dlambda_dp.re
    }
}

/// The normal form of family `f` at Hopf point `h` of equilibrium `eq`, q normalised so that its
/// component `component` is 1. An error where the field gives no exact directional derivatives,
/// the critical eigenvector cannot be found, or the equilibrium's Jacobian is singular.
pub fn normal_form<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    component: usize,
) -> Result<HopfNormalForm, SolveError> {
    let n = f.dim();
    if component >= n || eq.len() != n {
        return Err(SolveError::BadStart(format!(
            "component {component} of a field of dimension {n} (equilibrium of {})",
            eq.len()
        )));
    }
    let g = f.with_param(h.param, h.value)?;
    let a = jacobian_matrix(&g, eq)?;
    let lam0 = critical_eigenvalue(&a).ok_or(SolveError::Singular)?;
    let ac = a.map(|v| C64::new(v, 0.0));
    let mut q = null_vector(&ac, lam0).ok_or(SolveError::Singular)?;
    let mut p = null_vector(&ac.transpose(), lam0.conj()).ok_or(SolveError::Singular)?;
    let qk = q[component];
    if qk.norm() < 1e-12 * q.norm() {
        return Err(SolveError::Eval(EvalError(format!(
            "the critical eigenvector has no component {component}"
        ))));
    }
    q /= qk;
    let s = p.dotc(&q);
    if s.norm() == 0.0 {
        return Err(SolveError::Singular);
    }
    p /= s.conj();
    // the two-sided Rayleigh quotient: λ to the eigen-solver's accuracy squared
    let lam = p.dotc(&(&ac * &q));
    let omega = lam.im;
    let dir = |v: &DVector<C64>, im: bool| -> Vec<f64> {
        v.iter().map(|c| if im { c.im } else { c.re }).collect()
    };
    let (qa, qb) = (dir(&q, false), dir(&q, true));
    let forms = Forms { f: &g, eq };
    // B(q, q̄) (real) and B(q, q)
    let b_qqbar = forms.b_complex(&qa, &qb, &qa, &qb.iter().map(|v| -v).collect::<Vec<_>>())?;
    let b_qq = forms.b_complex(&qa, &qb, &qa, &qb)?;
    let c_qqqbar = forms.c_qqqbar(&qa, &qb)?;
    let cvec = DVector::from_vec(c_qqqbar);
    let mut total = cvec.clone();
    let b_size = b_qqbar
        .iter()
        .chain(&b_qq)
        .map(|c| c.norm())
        .fold(0.0, f64::max);
    let c_size = cvec.iter().map(|c| c.norm()).fold(0.0, f64::max);
    if b_size > 0.0 {
        let rhs11 = DVector::from_vec(b_qqbar.clone());
        let h11 = -ac.clone().lu().solve(&rhs11).ok_or(SolveError::Singular)?;
        let shifted = DMatrix::<C64>::from_fn(n, n, |r, c| {
            (if r == c {
                C64::new(0.0, 2.0 * omega)
            } else {
                C64::new(0.0, 0.0)
            }) - ac[(r, c)]
        });
        let h20 = shifted
            .lu()
            .solve(&DVector::from_vec(b_qq))
            .ok_or(SolveError::Singular)?;
        let (h20a, h20b) = (dir(&h20, false), dir(&h20, true));
        let (h11a, h11b) = (dir(&h11, false), dir(&h11, true));
        let qbar_b: Vec<f64> = qb.iter().map(|v| -v).collect();
        let t1 = forms.b_complex(&qa, &qbar_b, &h20a, &h20b)?;
        let t2 = forms.b_complex(&qa, &qb, &h11a, &h11b)?;
        for i in 0..n {
            total[i] += t1[i] + 2.0 * t2[i];
        }
    }
    let c1 = 0.5 * p.dotc(&total);
    // dλ/dp = ⟨p, ∂A/∂p q⟩ by a central difference of the Jacobian–vector products
    let dp = 1e-6 * f.param_scale(h.param);
    let gp = f.with_param(h.param, h.value + dp)?;
    let gm = f.with_param(h.param, h.value - dp)?;
    let mut dq = DVector::<C64>::zeros(n);
    let (mut jp, mut jm) = (vec![0.0; n], vec![0.0; n]);
    for (part, im) in [(&qa, false), (&qb, true)] {
        gp.jvp(eq, part, &mut jp)?;
        gm.jvp(eq, part, &mut jm)?;
        for i in 0..n {
            let d = (jp[i] - jm[i]) / (2.0 * dp);
            dq[i] += if im {
                C64::new(0.0, d)
            } else {
                C64::new(d, 0.0)
            };
        }
    }
    let dlambda_dp = p.dotc(&dq);
    let pn = p.iter().map(|c| c.norm()).sum::<f64>();
    Ok(HopfNormalForm {
        omega_rad_per_s: omega,
        re_lambda: lam.re,
        c1,
        l1: c1.re / omega,
        dlambda_dp,
        quadratic_ratio: if c_size > 0.0 { b_size / c_size } else { 0.0 },
        l1_rounding: 1e-12 * pn * c_size.max(b_size) / omega.abs(),
        component,
    })
}

/// The null vector of M − λI by inverse iteration (two solves of a slightly shifted system),
/// normalised to unit length; `None` if the LU fails or the iteration does not settle.
fn null_vector(m: &DMatrix<C64>, lam: C64) -> Option<DVector<C64>> {
    let n = m.nrows();
    let shift = lam + C64::new(1.0, 1.0) * (1e-10 * (1.0 + lam.norm()));
    let shifted = DMatrix::<C64>::from_fn(n, n, |r, c| {
        m[(r, c)] - if r == c { shift } else { C64::new(0.0, 0.0) }
    });
    let lu = shifted.lu();
    let mut x = DVector::<C64>::from_fn(n, |i, _| C64::new(1.0, 0.1 * (i as f64 + 1.0).sqrt()));
    for _ in 0..3 {
        let y = lu.solve(&x)?;
        let nrm = y.norm();
        if !(nrm.is_finite() && nrm > 0.0) {
            return None;
        }
        x = y / C64::new(nrm, 0.0);
    }
    // the residual of the eigen-equation tells whether it settled
    let r = (m * &x - &x * lam).norm();
    (r <= 1e-6 * (1.0 + m.norm())).then_some(x)
}

/// The field's multilinear forms at the equilibrium, from its exact directional derivatives.
struct Forms<'a, F: VectorField> {
    f: &'a F,
    eq: &'a [f64],
}

impl<F: VectorField> Forms<'_, F> {
    /// D²f[u, u] and D³f[u, u, u].
    fn d23(&self, u: &[f64]) -> Result<(Vec<f64>, Vec<f64>), EvalError> {
        let n = self.f.dim();
        let (mut d2, mut d3) = (vec![0.0; n], vec![0.0; n]);
        if !self
            .f
            .directional_derivatives(self.eq, u, &mut d2, &mut d3)?
        {
            return Err(EvalError(
                "the field gives no exact directional derivatives for its normal form".into(),
            ));
        }
        Ok((d2, d3))
    }

    /// B(u, v) for real u, v by polarisation: (D²f[u + v] − D²f[u − v]) / 4.
    fn b_real(&self, u: &[f64], v: &[f64]) -> Result<Vec<f64>, EvalError> {
        let plus: Vec<f64> = u.iter().zip(v).map(|(a, b)| a + b).collect();
        let minus: Vec<f64> = u.iter().zip(v).map(|(a, b)| a - b).collect();
        let (p, _) = self.d23(&plus)?;
        let (m, _) = self.d23(&minus)?;
        Ok(p.iter().zip(&m).map(|(a, b)| 0.25 * (a - b)).collect())
    }

    /// B(x, y) for complex x = xa + i xb, y = ya + i yb (bilinear, not sesquilinear).
    fn b_complex(
        &self,
        xa: &[f64],
        xb: &[f64],
        ya: &[f64],
        yb: &[f64],
    ) -> Result<Vec<C64>, EvalError> {
        let aa = self.b_real(xa, ya)?;
        let bb = self.b_real(xb, yb)?;
        let ab = self.b_real(xa, yb)?;
        let ba = self.b_real(xb, ya)?;
        Ok((0..aa.len())
            .map(|i| C64::new(aa[i] - bb[i], ab[i] + ba[i]))
            .collect())
    }

    /// C(q, q, q̄) for q = a + i b: C(a,a,a) + C(a,b,b) + i (C(a,a,b) + C(b,b,b)), the mixed
    /// terms by polarisation of D³f at a, b, a + b and a − b.
    fn c_qqqbar(&self, a: &[f64], b: &[f64]) -> Result<Vec<C64>, EvalError> {
        let plus: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + y).collect();
        let minus: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
        let (_, caaa) = self.d23(a)?;
        let (_, cbbb) = self.d23(b)?;
        let (_, cp) = self.d23(&plus)?;
        let (_, cm) = self.d23(&minus)?;
        Ok((0..caaa.len())
            .map(|i| {
                let aab = (cp[i] - cm[i] - 2.0 * cbbb[i]) / 6.0;
                let abb = (cp[i] + cm[i] - 2.0 * caaa[i]) / 6.0;
                C64::new(caaa[i] + abb, aab + cbbb[i])
            })
            .collect())
    }
}
