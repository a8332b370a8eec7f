//! The speed sweep of Fig 5.23c–d for the page: its plan (the speeds' linear stability, the parts
//! that follow from it, the row's linearly unstable speeds: [`SweepPlanTask`]) and then its
//! independent parts (up sweep, down sweep, the basin-edge bisections: [`SweepPart`]) are tasks
//! of the worker pool (issue 20), stepped here under the frame budget where the page has no
//! workers; nothing of it is computed on the UI thread. Each direction runs as a chain of
//! chunks of [`LEG_CHUNK_SPEEDS`] speeds ([`SweepLegTask`]), each started from the one before's
//! end state when it is done, so that the pool's queue can give a shorter job (the orbit branches)
//! a worker between two chunks instead of after the whole direction. The result is put together
//! from the pieces as they report ([`SweepResult::assemble`], the same as the single-thread sweep's),
//! restarted when the settings change, and cancellable. The linear Hopf speeds of the row (the
//! linearly unstable interval of Fig 5.23b) come from the exact crossings of the rig's row at l
//! ([`crate::stability::plane::DimensionalPlane::unstable_intervals`]).

use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{SweepLegTask, SweepPartTask, SweepPlan, SweepPlanTask, Task, TaskOutput};
use crate::sim::sweep::{
    Direction, LegCarry, SweepPart, SweepPiece, SweepPoint, SweepResult, SweepSpec,
};

/// Progressive sweep for one setting.
#[derive(Default)]
pub struct TyreSweepJob {
    settings: Option<TyreSweepSettings>,
    /// Its tasks, their figures (busy time, longest step, wall time) and its error.
    pub tasks: JobTasks,
    linear: Vec<(f64, Option<bool>)>,
    /// The spec swept (the chunks' tasks carry it).
    spec: Option<SweepSpec>,
    /// Each part's piece so far, in the parts' order ([`SweepJob::parts`]).
    pieces: Vec<SweepPiece>,
    /// What each task (by index) is.
    task_of: Vec<PartTask>,
    /// Each part's chunks' points (a direction's; one empty list for a bisection).
    chunk_points: Vec<Vec<Vec<SweepPoint>>>,
    /// What has been found so far.
    pub result: SweepResult,
    /// The speed intervals where straight rolling is linearly unstable [m/s] (between the row's
    /// Hopf crossings), ascending.
    pub unstable_intervals: Vec<(f64, f64)>,
    /// The user cancelled it.
    pub cancelled: bool,
    /// Bumped on every (re)start.
    pub restarts: u64,
}

/// Speeds per chunk of a sweep direction: a chunk is about half a second of work at mesh 100 in
/// the page, short enough for the orbit branches to get the worker soon after the sweep starts.
pub const LEG_CHUNK_SPEEDS: usize = 2;

/// What one of the sweep's tasks is.
#[derive(Clone, Copy)]
enum PartTask {
    /// Chunk `chunk` of part `part`, a direction, ending before speed `to`; `chained` once its
    /// successor has been started.
    Leg {
        part: usize,
        direction: Direction,
        chunk: usize,
        to: usize,
        chained: bool,
    },
    /// Part `part`, a bisection.
    Edge { part: usize },
    /// The plan (the first task).
    Plan,
}

impl TyreSweepJob {
    /// Restarts the sweep for `s` unless it already runs (or ran, or was cancelled) for it.
    pub fn sync(&mut self, s: &TyreSweepSettings) {
        if self.settings.as_ref() != Some(s) {
            self.restart(s);
        }
    }

    /// Starts the sweep for `s` afresh (also after a cancel): its plan first, in the pool; the
    /// old parts' pool tasks are cancelled by the shell (they are no longer this job's).
    pub fn restart(&mut self, s: &TyreSweepSettings) {
        *self = TyreSweepJob {
            settings: Some(*s),
            restarts: self.restarts + 1,
            ..TyreSweepJob::default()
        };
        match s.spec() {
            Ok(spec) => {
                let margin = 0.05 * (s.to_m_per_s - s.from_m_per_s);
                let plan = Task::SweepPlan(SweepPlanTask {
                    spec: spec.clone(),
                    extra_inertia_kgm2: s.extra_inertia_kgm2,
                    caster_m: s.caster_m,
                    range_m_per_s: ((s.from_m_per_s - margin).max(0.01), s.to_m_per_s + margin),
                });
                self.spec = Some(spec);
                self.task_of.push(PartTask::Plan);
                self.tasks = JobTasks::start("Sweep", vec![plan]);
            }
            Err(e) => self.tasks = JobTasks::failed("Sweep", e),
        }
    }

    /// The plan is known: the parts' tasks (each direction's first chunk, the bisections).
    fn planned(&mut self, plan: SweepPlan) {
        let Some(spec) = self.spec.clone() else {
            return;
        };
        if !self.pieces.is_empty() {
            return;
        }
        self.linear = plan.linear;
        self.unstable_intervals = plan.unstable_intervals;
        for (k, &part) in plan.parts.iter().enumerate() {
            let direction = match part {
                SweepPart::Up => Direction::Up,
                SweepPart::Down => Direction::Down,
                SweepPart::Edge(_) => {
                    self.pieces.push(SweepPiece::Edge(None));
                    self.chunk_points.push(Vec::new());
                    let task = Task::SweepPart(SweepPartTask {
                        spec: spec.clone(),
                        part,
                    });
                    if self.tasks.push(task).is_some() {
                        self.task_of.push(PartTask::Edge { part: k });
                    }
                    continue;
                }
            };
            self.pieces.push(SweepPiece::Leg(Vec::new()));
            self.chunk_points.push(vec![Vec::new()]);
            let to = LEG_CHUNK_SPEEDS.min(spec.n);
            let task = Task::SweepLeg(SweepLegTask {
                spec: spec.clone(),
                direction,
                from: 0,
                to,
                carry: None,
            });
            if self.tasks.push(task).is_some() {
                self.task_of.push(PartTask::Leg {
                    part: k,
                    direction,
                    chunk: 0,
                    to,
                    chained: false,
                });
            }
        }
    }

    /// Starts the chunk after task `k`'s (once), from its end state, unless it was the last.
    fn chain(&mut self, k: usize, carry: Option<LegCarry>) {
        let (
            Some(spec),
            Some(PartTask::Leg {
                part,
                direction,
                chunk,
                to,
                chained: false,
            }),
        ) = (self.spec.as_ref(), self.task_of.get(k).copied())
        else {
            return;
        };
        if let Some(PartTask::Leg { chained, .. }) = self.task_of.get_mut(k) {
            *chained = true;
        }
        if to >= spec.n {
            return;
        }
        let next_to = (to + LEG_CHUNK_SPEEDS).min(spec.n);
        let task = Task::SweepLeg(SweepLegTask {
            spec: spec.clone(),
            direction,
            from: to,
            to: next_to,
            carry,
        });
        if self.tasks.push(task).is_some() {
            self.task_of.push(PartTask::Leg {
                part,
                direction,
                chunk: chunk + 1,
                to: next_to,
                chained: false,
            });
            if let Some(chunks) = self.chunk_points.get_mut(part) {
                chunks.push(Vec::new());
            }
        }
    }

    fn assemble(&mut self) {
        self.result = SweepResult::assemble(self.linear.clone(), &self.pieces);
    }

    /// Stops the sweep where it is (what was found is kept).
    pub fn cancel(&mut self) {
        if self.pending() {
            self.tasks.stop();
            self.cancelled = true;
        }
    }

    /// The settings swept.
    pub fn settings(&self) -> Option<&TyreSweepSettings> {
        self.settings.as_ref()
    }

    /// (units done, units in all): the speeds of both sweep directions and the bisections.
    pub fn progress(&self) -> (usize, usize) {
        let Some(s) = self.settings else {
            return (0, 0);
        };
        let edges = if s.unstable_branch {
            self.result
                .linear
                .iter()
                .filter(|(_, st)| *st == Some(true))
                .count()
        } else {
            0
        };
        let done = self.result.points.len() + self.result.unstable.len() + self.result.notes.len();
        (done, 2 * s.speeds + edges)
    }
}

impl PoolJob for TyreSweepJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        if out.is_empty() {
            return;
        }
        for (k, o) in out {
            match (o, self.task_of.get(k).copied()) {
                (TaskOutput::SweepPlan(p), Some(PartTask::Plan)) => self.planned(p),
                (TaskOutput::SweepPiece(p), Some(PartTask::Edge { part })) => {
                    if let Some(slot) = self.pieces.get_mut(part) {
                        *slot = p;
                    }
                }
                (TaskOutput::SweepLeg(p), Some(PartTask::Leg { part, chunk, .. })) => {
                    if let Some(c) = self
                        .chunk_points
                        .get_mut(part)
                        .and_then(|chunks| chunks.get_mut(chunk))
                    {
                        *c = p.points;
                    }
                    if let Some(slot) = self.pieces.get_mut(part) {
                        *slot = SweepPiece::Leg(self.chunk_points[part].concat());
                    }
                    if p.done {
                        self.chain(k, p.carry);
                    }
                }
                _ => {}
            }
        }
        self.assemble();
    }
}
