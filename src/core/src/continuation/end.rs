//! Why one direction of a branch ended: the driver's typed end reason ([`End`]).

use super::SolveError;
use std::fmt;

/// Why one direction of a branch ([`super::Leg`]) ended. `S` is the problem's own reason for an
/// event that stops the branch ([`super::Hook::stop`], [`super::Located::Stopped`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum End<S> {
    /// The curve left the window; `at` holds the window coordinates of the first point outside
    /// (the crossing point, where the problem found one, is the direction's last point).
    LeftWindow {
        /// The window coordinates outside.
        at: Vec<f64>,
    },
    /// The curve came back to its start (an isola, a closed boundary).
    Closed,
    /// The stepper's step fell below its minimum without a converged point.
    StepTooSmall {
        /// The step that failed [scaled arclength].
        h: f64,
        /// What the last corrector ran into.
        last: SolveError,
    },
    /// The point bound of the direction was reached.
    MaxPoints {
        /// The bound.
        points: usize,
    },
    /// The problem could not make a point of an accepted step (its evaluation failed).
    Failed(SolveError),
    /// The direction could not be started (no tangent at the start, a bad start vector).
    StartFailed(SolveError),
    /// An event of the problem stopped the branch.
    Stopped(S),
}

impl<S> End<S> {
    /// The end a failed step of [`super::Arclength`] gives: [`End::StepTooSmall`] for its
    /// [`SolveError::StepTooSmall`], [`End::Failed`] for anything else.
    pub fn of_step(e: SolveError) -> Self {
        match e {
            SolveError::StepTooSmall { h, last } => End::StepTooSmall { h, last: *last },
            e => End::Failed(e),
        }
    }

    /// The error an [`End::StepTooSmall`], [`End::Failed`] or [`End::StartFailed`] carries (the
    /// step's error as [`super::Arclength::step`] gave it), none for the other ends.
    pub fn error(&self) -> Option<SolveError> {
        match self {
            End::StepTooSmall { h, last } => Some(SolveError::StepTooSmall {
                h: *h,
                last: Box::new(last.clone()),
            }),
            End::Failed(e) | End::StartFailed(e) => Some(e.clone()),
            _ => None,
        }
    }
}

impl<S: fmt::Display> fmt::Display for End<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            End::LeftWindow { at } => {
                f.write_str("left the window at (")?;
                for (i, x) in at.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{x:.5}")?;
                }
                f.write_str(")")
            }
            End::Closed => f.write_str("closed on itself"),
            End::StepTooSmall { .. } | End::Failed(_) => match self.error() {
                Some(e) => write!(f, "{e}"),
                None => Ok(()),
            },
            End::MaxPoints { points } => write!(f, "reached {points} points"),
            End::StartFailed(e) => write!(f, "could not start: {e}"),
            End::Stopped(s) => write!(f, "{s}"),
        }
    }
}
