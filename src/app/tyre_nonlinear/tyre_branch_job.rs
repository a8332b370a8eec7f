//! The pure-rolling orbit branches of the sweep's row (issue 10, seed sec. 5.3.5, Fig 5.23c): the
//! periodic orbits of the rig's semi-discretised contact line (Table 5.4 tyre at the sweep's l and
//! J_A+ (5.1), no sliding) born at each Hopf point in v over the sweep's speed range, continued
//! with their Floquet stability and folds (the core's [`TyreBranchesTask`]: [`HopfBranches`]
//! stepped, one shooting residual per step). A task of the worker pool (issue 20), stepped here
//! under the frame budget where the page has no workers; its points stream in as they are found
//! ([`BranchCurves`]); restarted when the row changes.
//!
//! Measured natively at l = 0.300 m, J_A+ = 3.17 kg m², 0.2–0.9 m/s (the Fig 5.23 preset): one
//! branch joins the two Hopf points (0.437 and 0.756 m/s) through five folds; mesh 20: 188 points
//! in 611 steps, 4.3 s, longest step 15 ms (the Hopf search; before a continuation point was split
//! into its corrector's residuals, 0.23 s); mesh 40: 253 points in 808 steps, 17 s, longest step
//! 53 ms (0.85 s before). One branch through both Hopf points is one task: a second worker
//! cannot share it.
//!
//! [`HopfBranches`]: crate::orbit::hopf_branches::HopfBranches

use crate::app::state::tyre_sweep_state::{TyreBranchSettings, TyreSweepSettings};
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{Task, TaskOutput, TyreBranchesTask};
use crate::orbit::branch_curve::{BranchCurve, BranchCurves};
use crate::orbit::tyre_cycles::rig_pure_rolling;
use crate::sim::tyre::TyreSimConfig;

/// Above this mesh the branches' one task runs as a background job (after every other job's
/// waiting tasks): the page's preview meshes 20 and 40 are at or below it, 100 above.
pub const BACKGROUND_ABOVE_MESH: usize = 40;

/// What the branches depend on: the sweep's row (l, J_A+, speed range) and the mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key {
    caster_m: f64,
    extra_inertia_kgm2: f64,
    range_m_per_s: (f64, f64),
    mesh: usize,
}

/// The rig's pure-rolling configuration at the row's first speed.
pub fn row_config(s: &TyreSweepSettings, mesh: usize) -> TyreSimConfig {
    rig_pure_rolling(s.from_m_per_s, s.caster_m, s.extra_inertia_kgm2, mesh)
}

/// The branches' task for the row at `mesh`.
pub fn row_task(s: &TyreSweepSettings, mesh: usize) -> TyreBranchesTask {
    TyreBranchesTask {
        config: row_config(s, mesh),
        range_m_per_s: (s.from_m_per_s, s.to_m_per_s),
        max_points: TyreBranchSettings::MAX_POINTS,
    }
}

/// Progressive branches for one row.
#[derive(Default)]
pub struct TyreBranchJob {
    key: Option<Key>,
    /// Its tasks, their figures (busy time, longest step, wall time) and its error.
    pub tasks: JobTasks,
    curves: BranchCurves,
    /// Bumped on every restart.
    pub restarts: u64,
    /// The user stopped it (what it found stays).
    pub stopped: bool,
}

impl TyreBranchJob {
    /// Restarts for the sweep's row and the mesh unless it already computes them; stops when the
    /// branches are off.
    pub fn sync(&mut self, s: &TyreSweepSettings, b: &TyreBranchSettings) {
        if !b.on {
            *self = TyreBranchJob {
                restarts: self.restarts,
                ..TyreBranchJob::default()
            };
            return;
        }
        let key = Key {
            caster_m: s.caster_m,
            extra_inertia_kgm2: s.extra_inertia_kgm2,
            range_m_per_s: (s.from_m_per_s, s.to_m_per_s),
            mesh: b.mesh,
        };
        if self.key == Some(key) {
            return;
        }
        *self = TyreBranchJob {
            key: Some(key),
            restarts: self.restarts + 1,
            ..TyreBranchJob::default()
        };
        let made = s.check().and_then(|()| b.check()).and_then(|()| {
            let task = row_task(s, b.mesh);
            // checked here too (cheaply: the start's solves are the worker's), so that a bad
            // row says why at once
            task.validate().map_err(|e| e.to_string())?;
            Ok(task)
        });
        match made {
            Ok(task) => {
                let tasks = vec![Task::TyreBranches(task)];
                // one task that cannot be split: at the fine mesh it is the page's longest (13–23 s
                // of work in wasm at mesh 100 against 1.6–2 s at 20: shooting's cost grows with
                // the mesh squared), so it waits in the pool's queue as a background job, as the
                // shortest-first order would have it; at the preview meshes it takes its turn
                self.tasks = if b.mesh > BACKGROUND_ABOVE_MESH {
                    JobTasks::start_background("Orbit branches", tasks)
                } else {
                    JobTasks::start("Orbit branches", tasks)
                };
            }
            Err(e) => self.tasks = JobTasks::failed("Orbit branches", e),
        }
    }

    /// The mesh computed, if any.
    pub fn mesh(&self) -> Option<usize> {
        self.key.map(|k| k.mesh)
    }

    /// The branches so far.
    pub fn branches(&self) -> &[BranchCurve] {
        &self.curves.curves
    }

    /// The Hopf speeds found [m/s].
    pub fn hopf_speeds(&self) -> &[f64] {
        &self.curves.hopf_values
    }

    /// What failed on the way (the rest was kept).
    pub fn notes(&self) -> &[String] {
        &self.curves.notes
    }

    /// Stops where it is; the branches so far stay drawn (a change of the row starts again).
    pub fn stop(&mut self) {
        self.stopped = true;
        self.tasks.stop();
    }

    /// Continuation points computed so far, over all branches.
    pub fn points(&self) -> usize {
        self.curves.points()
    }
}

impl PoolJob for TyreBranchJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        for (_, o) in out {
            if let TaskOutput::TyreBranches(u) = o {
                self.curves.apply(u);
            }
        }
    }

    fn pending(&self) -> bool {
        !self.stopped && self.tasks.pending()
    }
}
