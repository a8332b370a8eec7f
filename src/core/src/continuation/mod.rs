//! Numerical continuation shared by the whole core: a damped Newton solver ([`newton`]), one
//! pseudo-arclength predictor–corrector ([`Arclength`]) for curves F(u) = 0, F: ℝ^{m+1} → ℝ^m,
//! and one branch driver on top of it: a direction ([`Leg`]) or both ways from a start
//! ([`Tracer`]), clipped to a window, tested for closure, with an event hook and a typed [`End`];
//! the problem-specific parts come in through [`BranchProblem`].
//!
//! Its users: the D-subdivision boundaries of the linear theory (`stability::boundary`, D(iω; V, L)
//! = 0 and D(0; V, L) = 0, seed eqs 4.50–4.51), and the nonlinear theory of `orbit` (branches of
//! periodic orbits and their folds, as AUTO97 computed them in seed sec. 3.4). Every loop here has
//! a work bound and ends with a typed [`SolveError`] that carries the numbers.

mod arclength;
mod end;
mod leg;
mod newton;
mod problem;
mod tracer;

pub use arclength::{Arclength, ArclengthSettings, Curve, StepInfo};
pub use end::End;
pub use leg::{Advance, ClosureTest, Leg, LegSettings};
pub use newton::{NewtonRun, NewtonSettings, Solved, newton, null_vector};
pub use problem::{BranchProblem, Hook, Located, Progress, TwoWay};
pub use tracer::{Ends, LegState, Traced, Tracer};

use std::fmt;

/// A point where the equations cannot be evaluated (outside the model's domain, non-finite
/// numbers, an integrator that gave up), with the reason in words and numbers.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EvalError(pub String);

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for EvalError {}

/// Why a Newton solve or a continuation step failed.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum SolveError {
    /// Newton used its `iterations` without meeting the tolerance.
    NoConvergence {
        /// Iterations done.
        iterations: usize,
        /// Norm of the last correction.
        step_norm: f64,
        /// Norm of the last residual.
        residual_norm: f64,
    },
    /// The Jacobian (or the bordered system) was singular at this point.
    Singular,
    /// The equations could not be evaluated.
    Eval(EvalError),
    /// The continuation step fell below its minimum without a converged point.
    StepTooSmall {
        /// The step that failed [scaled arclength].
        h: f64,
        /// What the last attempt ran into.
        last: Box<SolveError>,
    },
    /// A start vector of the wrong length or with non-finite entries.
    BadStart(String),
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::NoConvergence {
                iterations,
                step_norm,
                residual_norm,
            } => write!(
                f,
                "Newton did not converge in {iterations} iterations (last correction {step_norm:.3e}, residual {residual_norm:.3e})"
            ),
            SolveError::Singular => f.write_str("singular Jacobian"),
            SolveError::Eval(e) => write!(f, "{e}"),
            SolveError::StepTooSmall { h, last } => {
                write!(f, "continuation step fell to {h:.2e} ({last})")
            }
            SolveError::BadStart(s) => write!(f, "bad start: {s}"),
        }
    }
}

impl std::error::Error for SolveError {}

impl From<EvalError> for SolveError {
    fn from(e: EvalError) -> Self {
        SolveError::Eval(e)
    }
}
