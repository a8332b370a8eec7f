//! Newton's method with a damped (backtracking) step, bounded in iterations and halvings.

use super::{EvalError, SolveError};
use nalgebra::{DMatrix, DVector};

/// How hard Newton tries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonSettings {
    /// Iteration bound.
    pub max_iterations: usize,
    /// Converged when a full correction's Euclidean norm is below this.
    pub tol: f64,
    /// Backtrack (halve the step, at most 10 times) while the residual norm does not decrease.
    /// Points where the equations cannot be evaluated are always backtracked from.
    pub damped: bool,
}

impl Default for NewtonSettings {
    fn default() -> Self {
        NewtonSettings {
            max_iterations: 12,
            tol: 1e-10,
            damped: true,
        }
    }
}

/// A converged solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Solved {
    /// The solution.
    pub x: DVector<f64>,
    /// The residual there.
    pub residual: DVector<f64>,
    /// The Jacobian there (rows: equations).
    pub jacobian: DMatrix<f64>,
    /// Newton iterations used.
    pub iterations: usize,
}

/// Solves F(x) = 0 for square F from `x0`. `f` returns F and its Jacobian, or why it cannot be
/// evaluated there.
pub fn newton<F>(mut f: F, x0: DVector<f64>, s: &NewtonSettings) -> Result<Solved, SolveError>
where
    F: FnMut(&DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError>,
{
    if x0.iter().any(|v| !v.is_finite()) {
        return Err(SolveError::BadStart(format!(
            "start point has non-finite entries: {:?}",
            x0.as_slice()
        )));
    }
    let mut x = x0;
    let (mut r, mut j) = f(&x)?;
    if j.nrows() != r.len() || j.ncols() != x.len() || r.len() != x.len() {
        return Err(SolveError::BadStart(format!(
            "{} equations, {}×{} Jacobian, {} unknowns",
            r.len(),
            j.nrows(),
            j.ncols(),
            x.len()
        )));
    }
    let mut last_step = f64::INFINITY;
    for it in 1..=s.max_iterations {
        let dx = j.clone().lu().solve(&r).ok_or(SolveError::Singular)?;
        if dx.iter().any(|v| !v.is_finite()) {
            return Err(SolveError::Singular);
        }
        let r_norm = r.norm();
        if dx.norm() < s.tol {
            // converged: one last full step, whatever the residual does at rounding level
            let xt = &x - &dx;
            let (rt, jt) = f(&xt)?;
            return Ok(Solved {
                x: xt,
                residual: rt,
                jacobian: jt,
                iterations: it,
            });
        }
        let mut lam = 1.0;
        let mut last_err: Option<EvalError> = None;
        let mut accepted = false;
        for _ in 0..=10 {
            let xt = &x - &dx * lam;
            match f(&xt) {
                Ok((rt, jt)) => {
                    let ok = rt.iter().all(|v| v.is_finite())
                        && (!s.damped || lam < 1.0 / 512.0 || rt.norm() < r_norm || r_norm < 1e-14);
                    if ok {
                        x = xt;
                        r = rt;
                        j = jt;
                        accepted = true;
                        break;
                    }
                }
                Err(e) => last_err = Some(e),
            }
            lam *= 0.5;
        }
        if !accepted {
            return Err(match last_err {
                Some(e) => SolveError::Eval(e),
                None => SolveError::NoConvergence {
                    iterations: it,
                    step_norm: dx.norm(),
                    residual_norm: r_norm,
                },
            });
        }
        last_step = lam * dx.norm();
        if lam == 1.0 && last_step < s.tol {
            return Ok(Solved {
                x,
                residual: r,
                jacobian: j,
                iterations: it,
            });
        }
    }
    Err(SolveError::NoConvergence {
        iterations: s.max_iterations,
        step_norm: last_step,
        residual_norm: r.norm(),
    })
}

/// The unit null vector τ of an m × (m+1) matrix `j`, oriented so that τ·`guess` > 0: the
/// solution of the bordered system [J; guessᵀ] τ = [0; 1]. `None` if that system is singular.
pub fn null_vector(j: &DMatrix<f64>, guess: &DVector<f64>) -> Option<DVector<f64>> {
    let m = j.nrows();
    if j.ncols() != m + 1 || guess.len() != m + 1 {
        return None;
    }
    let mut a = DMatrix::zeros(m + 1, m + 1);
    a.view_mut((0, 0), (m, m + 1)).copy_from(j);
    a.row_mut(m).copy_from(&guess.transpose());
    let mut rhs = DVector::zeros(m + 1);
    rhs[m] = 1.0;
    let t = a.lu().solve(&rhs)?;
    let n = t.norm();
    (n.is_finite() && n > 0.0).then(|| t / n)
}
