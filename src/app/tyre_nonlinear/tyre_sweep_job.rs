//! The speed sweep of Fig 5.23c–d for the page: its independent parts (up sweep, down sweep, the
//! basin-edge bisections: [`SweepPart`]) are tasks of the worker pool (issue 20), stepped here
//! under the frame budget where the page has no workers; the result is put together from their
//! pieces as they report ([`SweepResult::assemble`], the same as the single-thread sweep's),
//! restarted when the settings change, and cancellable. The linear Hopf speeds of the row (the
//! linearly unstable interval of Fig 5.23b) come from the exact crossings of the rig's row at l
//! ([`DimensionalPlane::row_crossings`]).

use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{SweepPartTask, Task, TaskOutput};
use crate::sim::sweep::{SweepJob, SweepPart, SweepPiece, SweepResult};
use crate::stability::boundary::BoundaryKind;
use crate::stability::plane::DimensionalPlane;

/// Progressive sweep for one setting.
#[derive(Default)]
pub struct TyreSweepJob {
    settings: Option<TyreSweepSettings>,
    /// Its tasks, their figures (busy time, longest step, wall time) and its error.
    pub tasks: JobTasks,
    linear: Vec<(f64, Option<bool>)>,
    pieces: Vec<SweepPiece>,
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
                self.pieces = job
                    .parts()
                    .iter()
                    .map(|p| match p {
                        SweepPart::Up | SweepPart::Down => SweepPiece::Leg(Vec::new()),
                        SweepPart::Edge(_) => SweepPiece::Edge(None),
                    })
                    .collect();
                let tasks = job
                    .parts()
                    .iter()
                    .map(|&part| {
                        Task::SweepPart(SweepPartTask {
                            spec: spec.clone(),
                            part,
                        })
                    })
                    .collect();
                self.tasks = JobTasks::start("Sweep", tasks);
                self.unstable_intervals = intervals;
                self.assemble();
            }
            Err(e) => self.tasks = JobTasks::failed("Sweep", e),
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
            if let (TaskOutput::SweepPiece(p), Some(slot)) = (o, self.pieces.get_mut(k)) {
                *slot = p;
            }
        }
        self.assemble();
    }
}
