//! [`SweepJob`]: the up sweep, the down sweep and the bisections of one speed range. They are
//! independent of each other ([`SweepPart`]): [`SweepJob::step`] does a slice of simulated time
//! of one of them (the page runs it across frames), [`SweepJob::run`] runs them on threads
//! natively and one at a time in wasm, and the page's worker pool runs each part as a task of its
//! own ([`SweepPartRun`], whose [`SweepPiece`]s [`SweepResult::assemble`] puts together in the
//! same order, so the pooled sweep equals the single-thread one).

use super::branch::SweepBranch;
use super::edge::BasinEdge;
use super::{Direction, EdgePoint, SweepError, SweepPoint, SweepResult, SweepSpec};
use crate::stability::chart::count_at;
use serde::{Deserialize, Serialize};

/// Simulated time per slice of a sweep direction [s].
pub const SLICE_S: f64 = 1.0;

/// One independent piece of a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SweepPart {
    /// The sweep up the speeds.
    Up,
    /// The sweep down the speeds.
    Down,
    /// The basin-edge bisection at one linearly stable value of the swept parameter.
    Edge(f64),
}

/// What a part found (so far, while it runs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum SweepPiece {
    /// A sweep direction's points, in sweep order.
    Leg(Vec<SweepPoint>),
    /// The bisection's edge point, or why there is none (`None` while it runs).
    Edge(Option<Result<EdgePoint, String>>),
}

/// One part of a sweep, stepped in slices of simulated time.
#[derive(Clone, Debug)]
pub enum SweepPartRun {
    /// A sweep direction.
    Leg(Box<SweepBranch>),
    /// A bisection.
    Edge(Box<BasinEdge>),
}

impl SweepPartRun {
    /// Part `part` of the validated `spec`.
    pub fn new(spec: &SweepSpec, part: SweepPart) -> Self {
        match part {
            SweepPart::Up => SweepPartRun::Leg(Box::new(SweepBranch::new(spec, Direction::Up))),
            SweepPart::Down => SweepPartRun::Leg(Box::new(SweepBranch::new(spec, Direction::Down))),
            SweepPart::Edge(v) => SweepPartRun::Edge(Box::new(BasinEdge::new(
                spec.at(v),
                spec.settle,
                spec.small_kick_rad_per_s,
                spec.bisect_rel_tol,
            ))),
        }
    }

    /// One slice; true while work is left.
    pub fn step(&mut self) -> bool {
        match self {
            SweepPartRun::Leg(b) => b.step(SLICE_S),
            SweepPartRun::Edge(e) => e.step(),
        }
    }

    /// (units done, units in all): a direction's speeds, or the bisection as one unit.
    pub fn progress(&self) -> (usize, usize) {
        match self {
            SweepPartRun::Leg(b) => b.progress(),
            SweepPartRun::Edge(e) => (usize::from(e.result().is_some()), 1),
        }
    }

    /// What it found so far.
    pub fn piece(&self) -> SweepPiece {
        match self {
            SweepPartRun::Leg(b) => SweepPiece::Leg(b.points().to_vec()),
            SweepPartRun::Edge(e) => SweepPiece::Edge(e.result().cloned()),
        }
    }
}

/// A whole sweep, stepped in slices.
#[derive(Clone, Debug)]
pub struct SweepJob {
    linear: Vec<(f64, Option<bool>)>,
    parts: Vec<SweepPart>,
    runs: Vec<SweepPartRun>,
    current: usize,
}

impl SweepJob {
    /// Validates the spec and decides linear stability at every speed (exact unstable-root count of
    /// the linearised model, ch. 4–5); a bisection is queued at each linearly stable speed.
    pub fn new(spec: &SweepSpec) -> Result<Self, SweepError> {
        spec.validate()?;
        let speeds = spec.values();
        let linear: Vec<(f64, Option<bool>)> = speeds
            .iter()
            .map(|&v| {
                let stable = spec
                    .at(v)
                    .tyre
                    .to_params(spec.linear_kind)
                    .ok()
                    .and_then(|p| count_at(&p, p.v, p.l))
                    .map(|n| n == 0);
                (v, stable)
            })
            .collect();
        let mut parts = vec![SweepPart::Up, SweepPart::Down];
        if spec.bisect {
            parts.extend(
                linear
                    .iter()
                    .filter(|(_, s)| *s == Some(true))
                    .map(|&(v, _)| SweepPart::Edge(v)),
            );
        }
        let runs = parts.iter().map(|&p| SweepPartRun::new(spec, p)).collect();
        Ok(SweepJob {
            linear,
            parts,
            runs,
            current: 0,
        })
    }

    /// The independent parts, in the order [`SweepResult::assemble`] takes their pieces (the
    /// two sweeps, the longest, first).
    pub fn parts(&self) -> &[SweepPart] {
        &self.parts
    }

    /// Linear stability of straight rolling per speed (ascending): `Some(true)` stable.
    pub fn linear(&self) -> &[(f64, Option<bool>)] {
        &self.linear
    }

    /// One slice of the current part; true while work is left.
    pub fn step(&mut self) -> bool {
        while let Some(t) = self.runs.get_mut(self.current) {
            if t.step() {
                return true;
            }
            self.current += 1;
        }
        false
    }

    /// Parts finished out of all (the two sweep directions and the bisections).
    pub fn progress(&self) -> (usize, usize) {
        (self.current.min(self.runs.len()), self.runs.len())
    }

    /// Runs everything to the end: natively the parts on `std::thread::scope` workers (one per
    /// core), in wasm one after the other.
    pub fn run(mut self) -> SweepResult {
        crate::parallel::for_each_mut(&mut self.runs, |t| while t.step() {});
        self.current = self.runs.len();
        self.result()
    }

    /// What has been found so far (the points of finished speeds, finished bisections).
    pub fn result(&self) -> SweepResult {
        let pieces: Vec<SweepPiece> = self.runs.iter().map(SweepPartRun::piece).collect();
        SweepResult::assemble(self.linear.clone(), &pieces)
    }
}

impl SweepResult {
    /// The result of a sweep's pieces, in its parts' order ([`SweepJob::parts`]): the legs'
    /// points one after the other, the edges' points and notes.
    pub fn assemble(linear: Vec<(f64, Option<bool>)>, pieces: &[SweepPiece]) -> SweepResult {
        let mut r = SweepResult {
            linear,
            ..SweepResult::default()
        };
        for p in pieces {
            match p {
                SweepPiece::Leg(points) => r.points.extend_from_slice(points),
                SweepPiece::Edge(Some(Ok(e))) => r.unstable.push(e.clone()),
                SweepPiece::Edge(Some(Err(why))) => r.notes.push(why.clone()),
                SweepPiece::Edge(None) => {}
            }
        }
        r
    }
}
