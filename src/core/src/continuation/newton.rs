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
/// evaluated there. Runs a [`NewtonRun`] to its end.
pub fn newton<F>(mut f: F, x0: DVector<f64>, s: &NewtonSettings) -> Result<Solved, SolveError>
where
    F: FnMut(&DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError>,
{
    let mut run = NewtonRun::new(x0, s)?;
    loop {
        if let Some(solved) = run.advance(&mut f)? {
            return Ok(solved);
        }
    }
}

/// A Newton solve in progress, advanced one evaluation of F at a time ([`NewtonRun::advance`]):
/// a caller can spread a solve whose every evaluation is expensive (a shooting residual with its
/// monodromy matrix) over frames. The iteration is [`newton`]'s, evaluation for evaluation.
#[derive(Clone, Debug)]
pub struct NewtonRun {
    s: NewtonSettings,
    x: DVector<f64>,
    /// F and its Jacobian at `x`, once evaluated.
    at_x: Option<(DVector<f64>, DMatrix<f64>)>,
    /// The current iteration's correction while it is being tried.
    trial: Option<Trial>,
    /// Iterations begun.
    iterations: usize,
    /// Length of the last accepted correction.
    last_step: f64,
    ended: bool,
}

/// One Newton iteration's correction and its backtracking.
#[derive(Clone, Debug)]
struct Trial {
    dx: DVector<f64>,
    r_norm: f64,
    /// The correction is below the tolerance: one last full step is taken, whatever it does.
    last: bool,
    lam: f64,
    /// Step lengths tried and refused (at most 11: λ = 1 … 1/1024).
    refused: usize,
    last_err: Option<EvalError>,
}

impl NewtonRun {
    /// A solve from `x0` (refused if it has non-finite entries); nothing is evaluated yet.
    pub fn new(x0: DVector<f64>, s: &NewtonSettings) -> Result<Self, SolveError> {
        if x0.iter().any(|v| !v.is_finite()) {
            return Err(SolveError::BadStart(format!(
                "start point has non-finite entries: {:?}",
                x0.as_slice()
            )));
        }
        Ok(NewtonRun {
            s: *s,
            x: x0,
            at_x: None,
            trial: None,
            iterations: 0,
            last_step: f64::INFINITY,
            ended: false,
        })
    }

    /// Evaluates `f` once and moves the iteration on: `Some` when it has converged, `None` while
    /// it goes on, an error when it fails (then, and after `Some`, the run has ended).
    pub fn advance<F>(&mut self, f: &mut F) -> Result<Option<Solved>, SolveError>
    where
        F: FnMut(&DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError>,
    {
        if self.ended {
            return Err(SolveError::BadStart("the Newton solve has ended".into()));
        }
        let out = self.advance_once(f);
        if !matches!(out, Ok(None)) {
            self.ended = true;
        }
        out
    }

    fn advance_once<F>(&mut self, f: &mut F) -> Result<Option<Solved>, SolveError>
    where
        F: FnMut(&DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError>,
    {
        let Some((r, j)) = &self.at_x else {
            let (r, j) = f(&self.x)?;
            if j.nrows() != r.len() || j.ncols() != self.x.len() || r.len() != self.x.len() {
                return Err(SolveError::BadStart(format!(
                    "{} equations, {}×{} Jacobian, {} unknowns",
                    r.len(),
                    j.nrows(),
                    j.ncols(),
                    self.x.len()
                )));
            }
            self.at_x = Some((r, j));
            return Ok(None);
        };
        let trial = match &mut self.trial {
            Some(t) => t,
            None => {
                if self.iterations >= self.s.max_iterations {
                    return Err(SolveError::NoConvergence {
                        iterations: self.s.max_iterations,
                        step_norm: self.last_step,
                        residual_norm: r.norm(),
                    });
                }
                self.iterations += 1;
                let dx = j.clone().lu().solve(r).ok_or(SolveError::Singular)?;
                if dx.iter().any(|v| !v.is_finite()) {
                    return Err(SolveError::Singular);
                }
                let last = dx.norm() < self.s.tol;
                self.trial.insert(Trial {
                    dx,
                    r_norm: r.norm(),
                    last,
                    lam: 1.0,
                    refused: 0,
                    last_err: None,
                })
            }
        };
        if trial.last {
            // converged: one last full step, whatever the residual does at rounding level
            let xt = &self.x - &trial.dx;
            let (rt, jt) = f(&xt)?;
            return Ok(Some(Solved {
                x: xt,
                residual: rt,
                jacobian: jt,
                iterations: self.iterations,
            }));
        }
        let xt = &self.x - &trial.dx * trial.lam;
        match f(&xt) {
            Ok((rt, jt)) => {
                let ok = rt.iter().all(|v| v.is_finite())
                    && (!self.s.damped
                        || trial.lam < 1.0 / 512.0
                        || rt.norm() < trial.r_norm
                        || trial.r_norm < 1e-14);
                if ok {
                    let lam = trial.lam;
                    self.last_step = lam * trial.dx.norm();
                    self.trial = None;
                    self.x = xt;
                    if lam == 1.0 && self.last_step < self.s.tol {
                        return Ok(Some(Solved {
                            x: self.x.clone(),
                            residual: rt,
                            jacobian: jt,
                            iterations: self.iterations,
                        }));
                    }
                    self.at_x = Some((rt, jt));
                    return Ok(None);
                }
            }
            Err(e) => trial.last_err = Some(e),
        }
        trial.lam *= 0.5;
        trial.refused += 1;
        if trial.refused > 10 {
            return Err(match trial.last_err.take() {
                Some(e) => SolveError::Eval(e),
                None => SolveError::NoConvergence {
                    iterations: self.iterations,
                    step_norm: trial.dx.norm(),
                    residual_norm: trial.r_norm,
                },
            });
        }
        Ok(None)
    }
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
