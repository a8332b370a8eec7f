//! [`SweepJob`]: the up sweep, the down sweep and the bisections of one speed range. They are
//! independent of each other: [`SweepJob::step`] does a slice of simulated time of one of them
//! (the page runs it across frames), [`SweepJob::run`] runs them on threads natively and one at
//! a time in wasm.

use super::branch::SweepBranch;
use super::edge::BasinEdge;
use super::{Direction, SweepError, SweepResult, SweepSpec};
use crate::stability::chart::count_at;

/// Simulated time per slice of a sweep direction [s].
const SLICE_S: f64 = 1.0;

#[derive(Clone, Debug)]
enum Task {
    Branch(Box<SweepBranch>),
    Edge(Box<BasinEdge>),
}

impl Task {
    fn step(&mut self) -> bool {
        match self {
            Task::Branch(b) => b.step(SLICE_S),
            Task::Edge(e) => e.step(),
        }
    }
}

/// A whole sweep, stepped in slices.
#[derive(Clone, Debug)]
pub struct SweepJob {
    linear: Vec<(f64, Option<bool>)>,
    tasks: Vec<Task>,
    current: usize,
}

impl SweepJob {
    /// Validates the spec and decides linear stability at every speed (exact unstable-root count of
    /// the linearised model, ch. 4–5); a bisection is queued at each linearly stable speed.
    pub fn new(spec: &SweepSpec) -> Result<Self, SweepError> {
        spec.validate()?;
        let speeds = spec.speeds();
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
        let mut tasks = vec![
            Task::Branch(Box::new(SweepBranch::new(spec, Direction::Up))),
            Task::Branch(Box::new(SweepBranch::new(spec, Direction::Down))),
        ];
        if spec.bisect {
            tasks.extend(
                linear
                    .iter()
                    .filter(|(_, s)| *s == Some(true))
                    .map(|&(v, _)| {
                        Task::Edge(Box::new(BasinEdge::new(
                            spec.at(v),
                            spec.settle,
                            spec.small_kick_rad_per_s,
                            spec.bisect_rel_tol,
                        )))
                    }),
            );
        }
        Ok(SweepJob {
            linear,
            tasks,
            current: 0,
        })
    }

    /// One slice of the current task; true while work is left.
    pub fn step(&mut self) -> bool {
        while let Some(t) = self.tasks.get_mut(self.current) {
            if t.step() {
                return true;
            }
            self.current += 1;
        }
        false
    }

    /// Tasks finished out of all (the two sweep directions and the bisections).
    pub fn progress(&self) -> (usize, usize) {
        (self.current.min(self.tasks.len()), self.tasks.len())
    }

    /// Runs everything to the end: natively the tasks on `std::thread::scope` workers (one per
    /// core), in wasm one after the other.
    pub fn run(mut self) -> SweepResult {
        run_tasks(&mut self.tasks);
        self.current = self.tasks.len();
        self.result()
    }

    /// What has been found so far (the points of finished speeds, finished bisections).
    pub fn result(&self) -> SweepResult {
        let mut r = SweepResult {
            linear: self.linear.clone(),
            ..SweepResult::default()
        };
        for t in &self.tasks {
            match t {
                Task::Branch(b) => r.points.extend_from_slice(b.points()),
                Task::Edge(e) => match e.result() {
                    Some(Ok(p)) => r.unstable.push(p.clone()),
                    Some(Err(why)) => r.notes.push(why.clone()),
                    None => {}
                },
            }
        }
        r
    }
}

/// The tasks on all cores natively, in order in wasm ([`crate::parallel`]); the longest (the two
/// sweeps) are first in the queue.
fn run_tasks(tasks: &mut [Task]) {
    crate::parallel::for_each_mut(tasks, |t| while t.step() {});
}
