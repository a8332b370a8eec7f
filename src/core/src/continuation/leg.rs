//! One direction of a branch ([`Leg`]): the loop of the branch driver. Each accepted step of the
//! stepper is read by the problem ([`BranchProblem::locate`]), clipped to its window (stop on
//! leaving it, keeping the crossing point), passed to the event hook ([`BranchProblem::event`]),
//! tested for closure and for the point bound; the direction ends with a typed [`End`].

use super::{Arclength, BranchProblem, End, Located};

/// When a direction counts as closed: back near its start after a real journey.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosureTest {
    /// Only once the distance travelled (the sum of [`super::Progress::moved`]) exceeds this;
    /// none: from the first point.
    pub after_travel: Option<f64>,
    /// Only with at least this many points kept before the new one.
    pub min_points: usize,
    /// Only with at least this many marks (e.g. two folds round an isola).
    pub min_marks: usize,
    /// Closed when the distance to the start is below `factor` × max(step length, `floor`).
    pub factor: f64,
    /// See `factor`.
    pub floor: f64,
}

impl ClosureTest {
    fn closes(
        &self,
        travelled: f64,
        points: usize,
        marks: usize,
        to_start: f64,
        step: f64,
    ) -> bool {
        self.after_travel.is_none_or(|t| travelled > t)
            && points >= self.min_points
            && marks >= self.min_marks
            && to_start < self.factor * step.max(self.floor)
    }
}

/// The driver's settings of one direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegSettings {
    /// Points per direction (of the caller's point list: a branch that keeps its start there
    /// counts it).
    pub max_points: usize,
    /// The closure test, or none.
    pub closure: Option<ClosureTest>,
}

/// What one [`Leg::advance`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Advance {
    /// Part of a step (a corrector evaluation); no new point yet.
    Working,
    /// A new point was added; the branch goes on.
    Point,
    /// The branch has ended (see [`Leg::end`]); a last point may have been added.
    Ended,
}

/// One direction of a branch in progress: the stepper, the distance travelled and, once it has
/// ended, why. The points and marks are the caller's (passed to each step), so a branch may keep
/// its start among them.
#[derive(Debug)]
pub struct Leg<P: BranchProblem> {
    stepper: Arclength<P::Curve>,
    settings: LegSettings,
    travelled: f64,
    end: Option<End<P::Stop>>,
}

impl<P: BranchProblem> Leg<P> {
    /// A direction that continues from the stepper's start.
    pub fn new(stepper: Arclength<P::Curve>, settings: LegSettings) -> Self {
        Leg {
            stepper,
            settings,
            travelled: 0.0,
            end: None,
        }
    }

    /// The stepper.
    pub fn stepper(&self) -> &Arclength<P::Curve> {
        &self.stepper
    }

    /// The stepper, mutably.
    pub fn stepper_mut(&mut self) -> &mut Arclength<P::Curve> {
        &mut self.stepper
    }

    /// Why the direction ended, once it has.
    pub fn end(&self) -> Option<&End<P::Stop>> {
        self.end.as_ref()
    }

    /// The end reason, taken out (the direction counts as running again).
    pub fn take_end(&mut self) -> Option<End<P::Stop>> {
        self.end.take()
    }

    /// One accepted point (the steps of [`Self::advance`] until a point or the end); `false`
    /// once the direction has ended.
    pub fn step(
        &mut self,
        problem: &mut P,
        points: &mut Vec<P::Point>,
        marks: &mut Vec<P::Mark>,
    ) -> bool {
        loop {
            match self.advance(problem, points, marks) {
                Advance::Working => {}
                Advance::Point => return true,
                Advance::Ended => return false,
            }
        }
    }

    /// A slice of a step: one evaluation of the stepper ([`Arclength::step_slice`]), and when
    /// that accepts a point, the problem's reading of it, the window, the event hook and the
    /// closure test.
    pub fn advance(
        &mut self,
        problem: &mut P,
        points: &mut Vec<P::Point>,
        marks: &mut Vec<P::Mark>,
    ) -> Advance {
        if self.end.is_some() {
            return Advance::Ended;
        }
        if points.len() >= self.settings.max_points {
            return self.finish(End::MaxPoints {
                points: self.settings.max_points,
            });
        }
        match self.stepper.step_slice() {
            Ok(Some(_)) => {}
            Ok(None) => return Advance::Working,
            Err(e) => return self.finish(End::of_step(e)),
        }
        let (point, progress) = match problem.locate(&mut self.stepper, points) {
            Err(e) => return self.finish(End::Failed(e)),
            Ok(Located::Stopped(s)) => return self.finish(End::Stopped(s)),
            Ok(Located::Outside { crossing, at }) => {
                points.extend(crossing);
                return self.finish(End::LeftWindow { at });
            }
            Ok(Located::Inside { point, progress }) => (point, progress),
        };
        let hook = problem.event(&self.stepper, points, &point);
        marks.extend(hook.mark);
        let mut closed = false;
        if let Some(pr) = progress {
            self.travelled += pr.moved;
            closed = self.settings.closure.is_some_and(|c| {
                c.closes(
                    self.travelled,
                    points.len(),
                    marks.len(),
                    pr.to_start,
                    self.stepper.step_length(),
                )
            });
        }
        points.push(point);
        if closed {
            self.finish(End::Closed)
        } else if let Some(s) = hook.stop {
            self.finish(End::Stopped(s))
        } else {
            Advance::Point
        }
    }

    fn finish(&mut self, end: End<P::Stop>) -> Advance {
        self.end = Some(end);
        Advance::Ended
    }
}
