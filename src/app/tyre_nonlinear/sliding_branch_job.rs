//! The sliding tyre's orbit branch of the sweep's row (issue 21, Fig 5.23c's micro-shimmy as a
//! computed curve): the core's [`SlidingBranch`] (shooting through the simulation, Newton–Picard
//! on the dominant subspace) as a task of the worker pool, stepped here under the frame budget
//! where the page has no workers; restarted when the row changes. Drawn over the sliding sweep's
//! points and the basin-edge bisection's, which it should meet.
//!
//! Measured natively at l = 0.300 m, J_A+ = 3.17 kg m², 0.2–0.9 m/s (the Fig 5.23 preset, mesh
//! 100): ≈ 50 points in ≈ 11 s on one thread, a point per step (≈ 0.2 s; the first, with its
//! 40 s settling run, ≈ 0.5 s).
//!
//! [`SlidingBranch`]: crate::orbit::sliding_branch::SlidingBranch

use crate::app::pool::WorkerPool;
use crate::app::state::tyre_sweep_state::{TyreBranchSettings, TyreSweepSettings};
use crate::app::tasks::TaskGroup;
use crate::app::tasks::task_group::JobGroup;
use crate::job::{Report, Task, TaskOutput};
use crate::orbit::sliding_branch::{SlidingBranchResult, SlidingEnd, rig_row_spec};
use web_time::Duration;

/// What the branch depends on: the sweep's row (l, J_A+, speed range).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key {
    caster_m: f64,
    extra_inertia_kgm2: f64,
    range_m_per_s: (f64, f64),
}

/// Most points per side of the page's branch.
const MAX_POINTS: usize = 200;

/// The progressive sliding branch of one row.
#[derive(Default)]
pub struct SlidingBranchJob {
    key: Option<Key>,
    group: Option<TaskGroup>,
    /// The branch so far.
    pub result: SlidingBranchResult,
    /// Why there is no branch, for a notice.
    pub error: Option<String>,
    /// Bumped on every restart.
    pub restarts: u64,
    /// Time spent in the steps, by a worker or here [s].
    pub busy_s: f64,
    /// Longest step [s].
    pub max_step_s: f64,
    /// Wall time from the restart to the end [s].
    pub finished_after_s: Option<f64>,
}

impl SlidingBranchJob {
    /// Restarts for the sweep's row unless it already computes it; stops when the sweep is not
    /// sliding or the branches are off.
    pub fn sync(&mut self, s: &TyreSweepSettings, b: &TyreBranchSettings) {
        if !(b.on && s.sliding) {
            if self.key.is_some() {
                *self = SlidingBranchJob {
                    restarts: self.restarts,
                    ..SlidingBranchJob::default()
                };
            }
            return;
        }
        let key = Key {
            caster_m: s.caster_m,
            extra_inertia_kgm2: s.extra_inertia_kgm2,
            range_m_per_s: (s.from_m_per_s, s.to_m_per_s),
        };
        if self.key == Some(key) {
            return;
        }
        *self = SlidingBranchJob {
            key: Some(key),
            restarts: self.restarts + 1,
            ..SlidingBranchJob::default()
        };
        let made = s.check().and_then(|()| {
            rig_row_spec(
                s.caster_m,
                s.extra_inertia_kgm2,
                (s.from_m_per_s, s.to_m_per_s),
                TyreSweepSettings::MESH,
                MAX_POINTS,
            )
            .map_err(|e| e.0)
        });
        match made {
            Ok(spec) => self.group = Some(TaskGroup::new(vec![Task::SlidingBranch(spec)])),
            Err(e) => self.error = Some(format!("Sliding orbits: {e}")),
        }
    }

    /// Whether it was asked for (the sweep slides and the branches are on).
    pub fn active(&self) -> bool {
        self.key.is_some()
    }

    /// Whether work remains.
    pub fn pending(&self) -> bool {
        self.group.tasks_pending()
    }

    /// Whether the pool's task `id` is this job's.
    pub fn owns(&self, id: u64) -> bool {
        self.group.owns_task(id)
    }

    /// Why a side ended early, if one did.
    pub fn failures(&self) -> Vec<String> {
        self.result
            .ends
            .iter()
            .filter_map(|e| match e {
                SlidingEnd::Failed { reason } => Some(reason.clone()),
                _ => None,
            })
            .collect()
    }

    /// Hands the task to the pool where it has workers, else steps it here while `budget` is not
    /// spent (a step, one orbit of the branch, once begun runs to its end); true while it needs
    /// frames here.
    pub fn advance(&mut self, budget: Duration, pool: &mut WorkerPool) -> bool {
        let (going, out) = self.group.advance_tasks(budget, pool);
        self.take(out);
        going
    }

    /// Takes the task's reports among the pool's.
    pub fn receive(&mut self, reports: &[Report], pool: &mut WorkerPool) {
        let out = self.group.receive_tasks(reports, pool);
        self.take(out);
    }

    fn take(&mut self, out: Vec<(usize, TaskOutput)>) {
        let Some(g) = self.group.as_ref() else {
            return;
        };
        self.busy_s = g.busy_s();
        self.max_step_s = g.max_step_s();
        self.finished_after_s = g.finished_after_s;
        if let Some(e) = g.errors().next() {
            self.error = Some(format!("Sliding orbits: {e}"));
        }
        for (_, o) in out {
            if let TaskOutput::SlidingBranch(r) = o {
                self.result = r;
            }
        }
    }
}
