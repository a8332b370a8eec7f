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

use crate::app::state::tyre_sweep_state::{TyreBranchSettings, TyreSweepSettings};
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{Task, TaskOutput};
use crate::orbit::sliding_branch::{SlidingBranchResult, SlidingEnd, rig_row_spec};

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
    /// Its tasks, their figures (busy time, longest step, wall time) and its error.
    pub tasks: JobTasks,
    /// The branch so far.
    pub result: SlidingBranchResult,
    /// Bumped on every restart.
    pub restarts: u64,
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
            Ok(spec) => {
                self.tasks =
                    JobTasks::start_background("Sliding orbits", vec![Task::SlidingBranch(spec)])
            }
            Err(e) => self.tasks = JobTasks::failed("Sliding orbits", e),
        }
    }

    /// Whether it was asked for (the sweep slides and the branches are on).
    pub fn active(&self) -> bool {
        self.key.is_some()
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
}

impl PoolJob for SlidingBranchJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        for (_, o) in out {
            if let TaskOutput::SlidingBranch(r) = o {
                self.result = r;
            }
        }
    }
}
