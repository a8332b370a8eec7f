//! The speed sweep of Fig 5.23c–d for the page: its independent parts (up sweep, down sweep, the
//! basin-edge bisections: [`SweepPart`]) are tasks of the worker pool (issue 20), stepped here
//! under the frame budget where the page has no workers. Each direction runs as a chain of
//! chunks of [`LEG_CHUNK_SPEEDS`] speeds ([`SweepLegTask`]), each started from the one before's
//! end state when it is done, so that the pool's queue can give a shorter job (the orbit branches)
//! a worker between two chunks instead of after the whole direction. The result is put together
//! from the pieces as they report ([`SweepResult::assemble`], the same as the single-thread sweep's),
//! restarted when the settings change, and cancellable. The linear Hopf speeds of the row (the
//! linearly unstable interval of Fig 5.23b) come from the exact crossings of the rig's row at l
//! ([`DimensionalPlane::row_crossings`]).

use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{SweepLegTask, SweepPartTask, Task, TaskOutput};
use crate::sim::sweep::{
    Direction, LegCarry, SweepJob, SweepPart, SweepPiece, SweepPoint, SweepResult, SweepSpec,
};
use crate::stability::boundary::BoundaryKind;
use crate::stability::plane::DimensionalPlane;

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
}

/// The intervals of v in `range` where the rig's straight rolling at (l, J_A+) is linearly
/// unstable: the exact crossings of the row, each changing the unstable count.
pub fn unstable_intervals(
    s: &TyreSweepSettings,
    range: (f64, f64),
) -> Result<Vec<(f64, f64)>, String> {
    let plane = DimensionalPlane::rig(s.extra_inertia_kgm2);
    let crossings = plane
        .row_crossings(s.caster_m, range)
        .map_err(|e| e.to_string())?;
    // the count at the range's start, then its changes
    let p = plane
        .params_at(range.0, s.caster_m)
        .map_err(|e| e.to_string())?;
    let mut count = crate::stability::chart::count_at(&p, p.v, p.l)
        .map(|n| n as i32)
        .ok_or("no exact count at the sweep's first speed")?;
    let mut out = Vec::new();
    let mut open = (count > 0).then_some(range.0);
    for c in crossings
        .iter()
        .filter(|c| matches!(c.kind, BoundaryKind::Hopf | BoundaryKind::SaddleNode))
    {
        count += c.delta_unstable;
        match (open, count > 0) {
            (None, true) => open = Some(c.speed_m_per_s),
            (Some(a), false) => {
                out.push((a, c.speed_m_per_s));
                open = None;
            }
            _ => {}
        }
    }
    if let Some(a) = open {
        out.push((a, range.1));
    }
    Ok(out)
}

impl TyreSweepJob {
    /// Restarts the sweep for `s` unless it already runs (or ran, or was cancelled) for it.
    pub fn sync(&mut self, s: &TyreSweepSettings) {
        if self.settings.as_ref() != Some(s) {
            self.restart(s);
        }
    }

    /// Starts the sweep for `s` afresh (also after a cancel); the old parts' pool tasks are
    /// cancelled by the shell (they are no longer this job's).
    pub fn restart(&mut self, s: &TyreSweepSettings) {
        *self = TyreSweepJob {
            settings: Some(*s),
            restarts: self.restarts + 1,
            ..TyreSweepJob::default()
        };
        let started = s.spec().and_then(|spec| {
            let job = SweepJob::new(&spec).map_err(|e| e.to_string())?;
            let margin = 0.05 * (s.to_m_per_s - s.from_m_per_s);
            let intervals = unstable_intervals(
                s,
                ((s.from_m_per_s - margin).max(0.01), s.to_m_per_s + margin),
            )?;
            Ok((spec, job, intervals))
        });
        match started {
            Ok((spec, job, intervals)) => {
                self.linear = job.linear().to_vec();
                let mut tasks = Vec::new();
                for (k, &part) in job.parts().iter().enumerate() {
                    let direction = match part {
                        SweepPart::Up => Direction::Up,
                        SweepPart::Down => Direction::Down,
                        SweepPart::Edge(_) => {
                            self.pieces.push(SweepPiece::Edge(None));
                            self.chunk_points.push(Vec::new());
                            self.task_of.push(PartTask::Edge { part: k });
                            tasks.push(Task::SweepPart(SweepPartTask {
                                spec: spec.clone(),
                                part,
                            }));
                            continue;
                        }
                    };
                    self.pieces.push(SweepPiece::Leg(Vec::new()));
                    self.chunk_points.push(vec![Vec::new()]);
                    let to = LEG_CHUNK_SPEEDS.min(spec.n);
                    self.task_of.push(PartTask::Leg {
                        part: k,
                        direction,
                        chunk: 0,
                        to,
                        chained: false,
                    });
                    tasks.push(Task::SweepLeg(SweepLegTask {
                        spec: spec.clone(),
                        direction,
                        from: 0,
                        to,
                        carry: None,
                    }));
                }
                self.spec = Some(spec);
                self.tasks = JobTasks::start("Sweep", tasks);
                self.unstable_intervals = intervals;
                self.assemble();
            }
            Err(e) => self.tasks = JobTasks::failed("Sweep", e),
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
