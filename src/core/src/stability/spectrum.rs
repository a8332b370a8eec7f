//! Characteristic roots in a right region of the complex plane.
//!
//! Candidates come from a pseudospectral (Chebyshev collocation) discretisation of the DDE's
//! infinitesimal generator (Breda, Maset & Vermiglio 2005) built from [`DdeSystem`]; each is then
//! refined by Newton's method on the closed-form D(λ) of [`crate::stability::charfn`] to |Δλ| < 1e-12.
//! The two routes are independent: a root that D and the matrices disagree on does not converge.

use super::charfn::char_fn;
use super::count::{CountError, unstable_count};
use super::dde::DdeSystem;
use super::quasi::{C64, QuasiPoly};
use crate::model::{ModelParams, ParamError};
use nalgebra::{DMatrix, Schur};
use serde::Serialize;
use std::fmt;

/// A characteristic root with Im λ ≥ 0 (its conjugate is implied when Im λ > 0).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct Root {
    /// Re λ.
    pub re: f64,
    /// Im λ ≥ 0.
    pub im: f64,
    /// |D(λ)| / scale after refinement.
    #[serde(skip)]
    pub residual: f64,
}

impl Root {
    /// As a complex number.
    pub fn lambda(&self) -> C64 {
        C64::new(self.re, self.im)
    }
    /// 2 for a complex pair, 1 for a real root.
    pub fn multiplicity_with_conjugate(&self) -> usize {
        if self.im > 0.0 { 2 } else { 1 }
    }
}

/// The part of the complex plane searched for roots.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Region {
    /// Roots with Re λ > re_min are listed.
    pub re_min: f64,
    /// ... and |Im λ| < im_max.
    pub im_max: f64,
}

impl Default for Region {
    /// The region: Re λ > −1, |Im λ| < 60.
    fn default() -> Self {
        Region {
            re_min: -1.0,
            im_max: 60.0,
        }
    }
}

/// The spectrum of one parameter point.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Roots in the region, Im ≥ 0, rightmost first.
    pub roots: Vec<Root>,
    /// Roots with Re λ > 0 counted by the argument principle ([`unstable_count`]).
    pub unstable: usize,
    /// Roots with Re λ > 0 in `roots` (conjugates counted): equals `unstable` unless a root was missed.
    pub unstable_from_roots: usize,
}

/// Failure of a spectrum computation.
#[derive(Clone, Debug, PartialEq)]
pub enum SpectrumError {
    /// Rejected parameters.
    Params(ParamError),
    /// The count is not defined (a root on the axis).
    Count(CountError),
    /// The DDE matrices have a non-finite entry (over- or underflow of 1/V², 2/Σ).
    NotFinite {
        /// Size of the generator matrix.
        size: usize,
    },
    /// The Schur decomposition of the generator did not converge within its iteration limit.
    NoConvergence {
        /// Size of the generator matrix.
        size: usize,
        /// The limit of QR iterations.
        max_iterations: usize,
    },
}

impl fmt::Display for SpectrumError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpectrumError::Params(e) => write!(f, "{e}"),
            SpectrumError::Count(e) => write!(f, "{e}"),
            SpectrumError::NotFinite { size } => write!(
                f,
                "the {size}×{size} pseudospectral matrix has a non-finite entry (parameters beyond what double precision can take)"
            ),
            SpectrumError::NoConvergence {
                size,
                max_iterations,
            } => write!(
                f,
                "the eigenvalues of the {size}×{size} pseudospectral matrix did not converge in {max_iterations} QR iterations"
            ),
        }
    }
}

impl std::error::Error for SpectrumError {}

impl From<ParamError> for SpectrumError {
    fn from(e: ParamError) -> Self {
        SpectrumError::Params(e)
    }
}

/// Chebyshev nodes x_j = cos(jπ/N), differentiation matrix (Trefethen, *Spectral Methods in MATLAB*, cheb)
/// and Clenshaw–Curtis weights, all on [−1, 1].
fn chebyshev(n: usize) -> (Vec<f64>, DMatrix<f64>, Vec<f64>) {
    use std::f64::consts::PI;
    let x: Vec<f64> = (0..=n).map(|j| (PI * j as f64 / n as f64).cos()).collect();
    let c = |j: usize| if j == 0 || j == n { 2.0 } else { 1.0 };
    let mut d = DMatrix::zeros(n + 1, n + 1);
    for i in 0..=n {
        for j in 0..=n {
            if i != j {
                let sign = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
                d[(i, j)] = c(i) / c(j) * sign / (x[i] - x[j]);
            }
        }
        let s: f64 = (0..=n).filter(|&j| j != i).map(|j| d[(i, j)]).sum();
        d[(i, i)] = -s;
    }
    // Clenshaw–Curtis weights (clencurt)
    let mut w = vec![0.0; n + 1];
    let theta: Vec<f64> = (0..=n).map(|j| PI * j as f64 / n as f64).collect();
    let nf = n as f64;
    if n.is_multiple_of(2) {
        w[0] = 1.0 / (nf * nf - 1.0);
        w[n] = w[0];
        for i in 1..n {
            let mut v = 1.0;
            for k in 1..n / 2 {
                v -= 2.0 * (2.0 * k as f64 * theta[i]).cos() / (4.0 * (k * k) as f64 - 1.0);
            }
            v -= (nf * theta[i]).cos() / (nf * nf - 1.0);
            w[i] = 2.0 * v / nf;
        }
    } else {
        w[0] = 1.0 / (nf * nf);
        w[n] = w[0];
        for i in 1..n {
            let mut v = 1.0;
            for k in 1..=(n - 1) / 2 {
                v -= 2.0 * (2.0 * k as f64 * theta[i]).cos() / (4.0 * (k * k) as f64 - 1.0);
            }
            w[i] = 2.0 * v / nf;
        }
    }
    (x, d, w)
}

/// QR iterations allowed per row of the matrix (LAPACK's dhseqr allows 30 per eigenvalue).
pub const QR_ITERATIONS_PER_ROW: usize = 30;

/// Eigenvalues of a real matrix by nalgebra's Schur decomposition, bounded: entries are checked
/// finite first (an overflowed matrix never converges) and the QR iterations are limited to
/// [`QR_ITERATIONS_PER_ROW`] × size.
pub fn bounded_eigenvalues(a: DMatrix<f64>) -> Result<Vec<C64>, SpectrumError> {
    let size = a.nrows();
    if a.iter().any(|x| !x.is_finite()) {
        return Err(SpectrumError::NotFinite { size });
    }
    let max_iterations = QR_ITERATIONS_PER_ROW * size.max(1);
    let schur =
        Schur::try_new(a, f64::EPSILON, max_iterations).ok_or(SpectrumError::NoConvergence {
            size,
            max_iterations,
        })?;
    let ev: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
    if ev.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        return Err(SpectrumError::NotFinite { size });
    }
    Ok(ev)
}

/// Eigenvalues of the pseudospectral generator with `nodes` + 1 collocation points on [−1, 0].
pub fn pseudospectral_eigenvalues(
    sys: &DdeSystem,
    nodes: usize,
) -> Result<Vec<C64>, SpectrumError> {
    let n = sys.dim();
    let delayed = sys
        .aa
        .iter()
        .chain(sys.ab.iter())
        .chain(sys.a1.iter())
        .any(|&x| x != 0.0);
    if !delayed || nodes == 0 {
        return bounded_eigenvalues(sys.a0.clone());
    }
    let (x, dm, w) = chebyshev(nodes);
    let size = n * (nodes + 1);
    let mut a = DMatrix::<f64>::zeros(size, size);
    // Block row 0: x'(0) = A0 u_0 + Σ w_k/2 (Aa + θ_k Ab) u_k + A1 u_N, θ_k = (x_k − 1)/2.
    for k in 0..=nodes {
        let theta = 0.5 * (x[k] - 1.0);
        let wk = 0.5 * w[k];
        let mut blk = (&sys.aa + &sys.ab * theta) * wk;
        if k == 0 {
            blk += &sys.a0;
        }
        if k == nodes {
            blk += &sys.a1;
        }
        a.view_mut((0, k * n), (n, n)).copy_from(&blk);
    }
    // Block rows i ≥ 1: u_i' = Σ_k 2 D_ik u_k (d/dθ = 2 d/dx).
    for i in 1..=nodes {
        for k in 0..=nodes {
            let v = 2.0 * dm[(i, k)];
            for r in 0..n {
                a[(i * n + r, k * n + r)] = v;
            }
        }
    }
    bounded_eigenvalues(a)
}

/// Newton's method on D from `start`; `None` if it does not converge.
pub fn newton(d: &QuasiPoly, start: C64) -> Option<C64> {
    let mut z = start;
    for _ in 0..60 {
        let (v, dv) = d.eval_with_derivative(z);
        if dv.norm() == 0.0 || !dv.norm().is_finite() {
            return None;
        }
        let step = v / dv;
        z -= step;
        if !z.re.is_finite() || !z.im.is_finite() {
            return None;
        }
        if step.norm() <= 1e-13 * (1.0 + z.norm()) {
            return Some(z);
        }
    }
    None
}

/// Collocation nodes that resolve e^{λϑ} on [−1, 0] up to |Im λ| = im_max.
fn nodes_for(region: &Region) -> usize {
    // in floating point first: a huge (or NaN) im_max must not overflow the node count
    let extra = (0.75 * region.im_max).ceil();
    if extra.is_nan() {
        return 16;
    }
    (extra.clamp(0.0, 104.0) as usize + 16).clamp(16, 120)
}

/// Fewest roots listed: when the region holds fewer, the rightmost ones outside it are added.
pub const MIN_ROOTS: usize = 6;

/// All roots of D in the region (at least the [`MIN_ROOTS`] rightmost), refined, deduplicated,
/// Im ≥ 0, rightmost first.
pub fn roots_in_region(p: &ModelParams, region: Region) -> Result<Vec<Root>, SpectrumError> {
    let d = char_fn(p)?;
    let sys = DdeSystem::new(p)?;
    let scale = d.p.iter().fold(1.0f64, |s, c| s.max(c.abs()));
    let mut out: Vec<Root> = Vec::new();
    for mu in pseudospectral_eigenvalues(&sys, nodes_for(&region))? {
        if mu.im < -1e-9 || mu.im.abs() > region.im_max + 2.0 {
            continue;
        }
        let Some(z) = newton(&d, mu) else { continue };
        let z = if z.im.abs() < 1e-9 * (1.0 + z.re.abs()) {
            C64::new(z.re, 0.0)
        } else {
            C64::new(z.re, z.im.abs())
        };
        if z.im >= region.im_max {
            continue;
        }
        if out
            .iter()
            .any(|r| (r.lambda() - z).norm() < 1e-7 * (1.0 + z.norm()))
        {
            continue;
        }
        out.push(Root {
            re: z.re,
            im: z.im,
            residual: d.eval(z).norm() / scale,
        });
    }
    out.sort_by(|a, b| b.re.total_cmp(&a.re).then(a.im.total_cmp(&b.im)));
    let in_region = out.iter().filter(|r| r.re > region.re_min).count();
    out.truncate(in_region.max(MIN_ROOTS));
    Ok(out)
}

/// Roots in the region and both unstable counts.
pub fn spectrum(p: &ModelParams, region: Region) -> Result<Spectrum, SpectrumError> {
    let roots = roots_in_region(p, region)?;
    let d = char_fn(p)?;
    let unstable = unstable_count(&d).map_err(SpectrumError::Count)?;
    let unstable_from_roots = roots
        .iter()
        .filter(|r| r.re > 0.0)
        .map(Root::multiplicity_with_conjugate)
        .sum();
    Ok(Spectrum {
        roots,
        unstable,
        unstable_from_roots,
    })
}
