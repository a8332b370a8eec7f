//! The problem-specific half of a branch, as the driver ([`super::Leg`], [`super::Tracer`]) sees
//! it: what an accepted point of the stepper is (inside the window or not, the point to keep),
//! and the event hook on each point. The curve, its predictor and corrector are the
//! [`Arclength`] stepper's; the driver owns the loop, the point bound, the closure test and the
//! end reasons. (BifurcationKit.jl keeps the same parts apart: problem, corrector, predictor,
//! branch and events.)

use super::{Arclength, Curve, SolveError};

/// What an accepted point of the stepper is, as the problem reads it.
#[derive(Clone, Debug, PartialEq)]
pub enum Located<T, S> {
    /// Inside the window: the point to keep, and how far it is along and from the start (for
    /// the closure test; none: the problem does not test closure).
    Inside {
        /// The point.
        point: T,
        /// Its distances for the closure test.
        progress: Option<Progress>,
    },
    /// Outside the window: where the curve crosses the window's edge (kept as the direction's
    /// last point) if the problem found it, and the window coordinates of the point outside.
    Outside {
        /// The crossing point.
        crossing: Option<T>,
        /// The window coordinates of the accepted point outside.
        at: Vec<f64>,
    },
    /// A bound the problem checks before it makes a point (a period or amplitude bound): the
    /// branch stops there and keeps nothing more.
    Stopped(S),
}

/// Distances of a point for the closure test ([`super::ClosureTest`]), in the stepper's scaled
/// unknowns or any measure the problem compares with the step length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Distance from the previous point (summed into the distance travelled).
    pub moved: f64,
    /// Distance from the start.
    pub to_start: f64,
}

/// What the event hook says about a point.
#[derive(Clone, Debug, PartialEq)]
pub struct Hook<M, S> {
    /// A special point met at (or just before) this point: a fold, a period doubling, a Bautin
    /// point; the driver keeps it in the branch's marks.
    pub mark: Option<M>,
    /// The branch stops after this point (kept), for this reason.
    pub stop: Option<S>,
}

impl<M, S> Default for Hook<M, S> {
    fn default() -> Self {
        Hook {
            mark: None,
            stop: None,
        }
    }
}

/// The problem-specific parts of a branch: the curve the stepper corrects on, the points the
/// caller keeps and the window they live in, and the events.
pub trait BranchProblem {
    /// The curve F(u) = 0 of the stepper.
    type Curve: Curve;
    /// A point as the caller keeps it.
    type Point: Clone;
    /// A special point the event hook marks.
    type Mark;
    /// Why an event stopped the branch.
    type Stop;

    /// Reads the point the stepper has just accepted; `points` are the direction's points so
    /// far. An error ends the direction with [`super::End::Failed`].
    fn locate(
        &mut self,
        stepper: &mut Arclength<Self::Curve>,
        points: &[Self::Point],
    ) -> Result<Located<Self::Point, Self::Stop>, SolveError>;

    /// The event hook: called on each accepted point inside the window before it is kept (with
    /// the direction's points so far); it may mark a special point or stop the branch there.
    fn event(
        &mut self,
        _stepper: &Arclength<Self::Curve>,
        _points: &[Self::Point],
        _point: &Self::Point,
    ) -> Hook<Self::Mark, Self::Stop> {
        Hook::default()
    }
}

/// A problem the [`super::Tracer`] follows both ways from one start.
pub trait TwoWay: BranchProblem {
    /// The stepper at the start, heading the first way (`sense` = 1) or the other (−1).
    fn start(&mut self, sense: f64) -> Result<Arclength<Self::Curve>, SolveError>;
}
