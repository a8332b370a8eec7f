//! The bifurcation diagram A_ψ against one parameter along a line through the operating point: a
//! task of the worker pool (issue 20; the core's
//! [`BranchesJob`](crate::orbit::branches_job::BranchesJob) stepped), stepped here under the
//! frame budget where the page has no workers; its branches stream in, and when finished the
//! orbits at the operating point come with the last report (for the phase-space view);
//! restarted when anything it depends on changes.

use crate::app::state::nonlinear_state::NonlinearSettings;
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{RigidBranchesTask, Task, TaskOutput};
use crate::orbit::branch_curve::{BranchCurve, BranchCurves};
use crate::orbit::shooting::Orbit;
use crate::orbit::trolley::CycleReport;

/// Most points per branch.
pub const MAX_POINTS: usize = 300;

/// Progressive computation of the diagram for one key.
#[derive(Default)]
pub struct DiagramJob {
    key: Option<NonlinearSettings>,
    /// Its tasks, their figures (busy time, longest step, wall time) and its error.
    pub tasks: JobTasks,
    curves: BranchCurves,
    /// The orbits at the operating point, once the branches are done.
    pub cycles: Vec<(Orbit, CycleReport)>,
    /// Whether `cycles` is final for the key.
    pub cycles_ready: bool,
    /// Bumped on every restart.
    pub restarts: u64,
    /// Bumped whenever `cycles` changes.
    pub cycles_generation: u64,
}

/// What the diagram depends on (ψ0 does not restart it).
fn key_of(s: &NonlinearSettings) -> NonlinearSettings {
    NonlinearSettings {
        psi0_rad: 0.0,
        ..*s
    }
}

impl DiagramJob {
    /// Restarts the job if the settings' point, b_l or parameter changed.
    pub fn sync(&mut self, s: &NonlinearSettings) {
        let key = key_of(s);
        if self.key == Some(key) {
            return;
        }
        *self = DiagramJob {
            key: Some(key),
            restarts: self.restarts + 1,
            cycles_generation: self.cycles_generation + 1,
            ..DiagramJob::default()
        };
        let made = s.check().and_then(|()| {
            let task = RigidBranchesTask {
                trolley: s.trolley(),
                param: s.diagram.index(),
                range: s.diagram.range(),
                max_points: MAX_POINTS,
            };
            // checked here too, so that a bad point says why at once
            task.start().map_err(|e| e.to_string())?;
            Ok(task)
        });
        match made {
            Ok(task) => {
                self.tasks = JobTasks::start("Bifurcation diagram", vec![Task::RigidBranches(task)])
            }
            Err(e) => self.tasks = JobTasks::failed("Bifurcation diagram", e),
        }
    }

    /// The branches so far.
    pub fn branches(&self) -> &[BranchCurve] {
        &self.curves.curves
    }

    /// What failed on the way (the rest was kept).
    pub fn notes(&self) -> &[String] {
        &self.curves.notes
    }

    /// (done units, units left) for a progress bar; `None` when finished or failed.
    pub fn progress(&self) -> Option<(usize, usize)> {
        let (done, total) = self.tasks.progress;
        self.pending().then_some((done, total.saturating_sub(done)))
    }
}

impl PoolJob for DiagramJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        for (_, o) in out {
            if let TaskOutput::RigidBranches(u) = o {
                self.curves.apply(u.branches);
                if let Some(cycles) = u.cycles {
                    self.cycles = cycles;
                    self.cycles_ready = true;
                    self.cycles_generation += 1;
                }
            }
        }
        // a job that ended without its orbits (it failed) has none at the point
        if self.tasks.group().is_some() && !self.tasks.pending() && !self.cycles_ready {
            self.cycles_ready = true;
            self.cycles_generation += 1;
        }
    }
}
