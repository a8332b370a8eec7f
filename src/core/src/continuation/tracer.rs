//! A branch followed both ways from one start ([`Tracer`]): the first way, then — unless the
//! first closed on itself — the other, joined into one ordered curve, one point per
//! [`Tracer::step`] so a caller can spread it over frames.

use super::{End, Leg, LegSettings, TwoWay};
use std::fmt;

/// How far one direction of a [`Tracer`] has got.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum LegState<S> {
    /// Not started yet.
    Pending,
    /// Under way.
    Running,
    /// Ended, for this reason.
    Ended(End<S>),
}

impl<S: fmt::Display> fmt::Display for LegState<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LegState::Pending => Ok(()),
            LegState::Running => f.write_str("running"),
            LegState::Ended(e) => write!(f, "{e}"),
        }
    }
}

/// How the two directions of a [`Tracer`] stand.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Ends<S> {
    /// The first way (sense 1).
    pub first: LegState<S>,
    /// The other way (sense −1).
    pub other: LegState<S>,
}

impl<S: fmt::Display> fmt::Display for Ends<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "one way: {}; the other: {}", self.first, self.other)
    }
}

/// A curve traced both ways: the other way's points reversed, the start, the first way's points
/// (a direction that closed ends with the start again).
#[derive(Clone, Debug, PartialEq)]
pub struct Traced<T, S> {
    /// The points in order.
    pub points: Vec<T>,
    /// How each direction ended.
    pub ends: Ends<S>,
}

/// A direction that has ended: its points (from the start outwards) and why.
#[derive(Clone, Debug, PartialEq)]
struct Half<T, S> {
    points: Vec<T>,
    end: End<S>,
}

/// A branch followed both ways from `start`.
pub struct Tracer<P: TwoWay> {
    problem: P,
    start: P::Point,
    settings: LegSettings,
    halves: Vec<Half<P::Point, P::Stop>>,
    current: Option<(Leg<P>, Vec<P::Point>)>,
    marks: Vec<P::Mark>,
}

impl<P: TwoWay> fmt::Debug for Tracer<P>
where
    P: fmt::Debug,
    P::Point: fmt::Debug,
    P::Mark: fmt::Debug,
    P::Stop: fmt::Debug,
    Leg<P>: fmt::Debug,
{
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Tracer")
            .field("problem", &self.problem)
            .field("start", &self.start)
            .field("settings", &self.settings)
            .field("halves", &self.halves)
            .field("current", &self.current)
            .field("marks", &self.marks)
            .finish()
    }
}

impl<P: TwoWay> Tracer<P> {
    /// Prepares the branch of `problem` through `start` (the point its steppers start from).
    pub fn new(problem: P, start: P::Point, settings: LegSettings) -> Self {
        Tracer {
            problem,
            start,
            settings,
            halves: Vec::new(),
            current: None,
            marks: Vec::new(),
        }
    }

    /// One more point, or the start of a direction; `false` once both directions have ended
    /// (or the first closed on itself).
    pub fn step(&mut self) -> bool {
        let Some((leg, pts)) = self.current.as_mut() else {
            let closed = self.halves.iter().any(|h| matches!(h.end, End::Closed));
            if self.halves.len() >= 2 || closed {
                return false;
            }
            let sense = if self.halves.is_empty() { 1.0 } else { -1.0 };
            match self.problem.start(sense) {
                Ok(st) => self.current = Some((Leg::new(st, self.settings), Vec::new())),
                Err(e) => self.halves.push(Half {
                    points: Vec::new(),
                    end: End::StartFailed(e),
                }),
            }
            return true;
        };
        if !leg.step(&mut self.problem, pts, &mut self.marks)
            && let Some((mut leg, mut pts)) = self.current.take()
        {
            let end = leg.take_end().unwrap_or(End::MaxPoints {
                points: self.settings.max_points,
            });
            if matches!(end, End::Closed) {
                pts.push(self.start.clone());
            }
            self.halves.push(Half { points: pts, end });
        }
        true
    }

    /// Steps to the end.
    pub fn run(mut self) -> Self {
        while self.step() {}
        self
    }

    /// The curve so far (both directions joined, the start between them).
    pub fn curve(&self) -> Traced<P::Point, P::Stop>
    where
        P::Stop: Clone,
    {
        let mut ends = [LegState::Pending, LegState::Pending];
        let mut parts: [&[P::Point]; 2] = [&[], &[]];
        for (k, h) in self.halves.iter().enumerate().take(2) {
            parts[k] = &h.points;
            ends[k] = LegState::Ended(h.end.clone());
        }
        if let Some((_, pts)) = &self.current {
            let k = self.halves.len().min(1);
            parts[k] = pts;
            ends[k] = LegState::Running;
        }
        let mut points: Vec<P::Point> = parts[1].iter().rev().cloned().collect();
        points.push(self.start.clone());
        points.extend(parts[0].iter().cloned());
        let [first, other] = ends;
        Traced {
            points,
            ends: Ends { first, other },
        }
    }

    /// The special points the event hook marked, both ways.
    pub fn marks(&self) -> &[P::Mark] {
        &self.marks
    }

    /// The problem.
    pub fn problem(&self) -> &P {
        &self.problem
    }
}
