//! The pure-rolling orbit branches of the sweep's row (issue 10, seed sec. 5.3.5, Fig 5.23c): the
//! periodic orbits of the rig's semi-discretised contact line (Table 5.4 tyre at the sweep's l and
//! J_A+ (5.1), no sliding) born at each Hopf point in v over the sweep's speed range, continued
//! with their Floquet stability and folds ([`HopfBranches`], the core's one stepped job), one
//! shooting residual per step under the frame budget; restarted when the row changes.
//!
//! Measured natively at l = 0.300 m, J_A+ = 3.17 kg m², 0.2–0.9 m/s (the Fig 5.23 preset): one
//! branch joins the two Hopf points (0.437 and 0.756 m/s) through five folds; mesh 20: 188 points
//! in 611 steps, 4.3 s, longest step 15 ms (the Hopf search; before a continuation point was split
//! into its corrector's residuals, 0.23 s); mesh 40: 253 points in 808 steps, 17 s, longest step
//! 53 ms (0.85 s before).

use crate::app::state::tyre_sweep_state::{TyreBranchSettings, TyreSweepSettings};
use crate::orbit::Branch;
use crate::orbit::hopf_branches::HopfBranches;
use crate::orbit::tyre::{TyreFamily, long_branch_settings, param};
use crate::orbit::tyre_cycles::{hopf_branches, rig_pure_rolling};
use crate::sim::tyre::TyreSimConfig;
use web_time::{Duration, Instant};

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

/// Progressive branches for one row.
#[derive(Default)]
pub struct TyreBranchJob {
    key: Option<Key>,
    job: Option<HopfBranches<TyreFamily>>,
    /// Why there are no branches, for a notice.
    pub error: Option<String>,
    /// Bumped on every restart.
    pub restarts: u64,
    /// Time spent in the steps [s].
    pub busy_s: f64,
    /// Longest step [s].
    pub max_step_s: f64,
    started: Option<Instant>,
    /// Wall time from the restart to the end [s].
    pub finished_after_s: Option<f64>,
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
        self.key = Some(key);
        self.restarts += 1;
        self.busy_s = 0.0;
        self.max_step_s = 0.0;
        self.started = Some(Instant::now());
        self.finished_after_s = None;
        self.stopped = false;
        let made = s.check().and_then(|()| b.check()).and_then(|()| {
            let bs = long_branch_settings(
                param::V,
                (s.from_m_per_s, s.to_m_per_s),
                TyreBranchSettings::MAX_POINTS,
            );
            hopf_branches(&row_config(s, b.mesh), bs).map_err(|e| e.to_string())
        });
        match made {
            Ok(j) => {
                self.job = Some(j);
                self.error = None;
            }
            Err(e) => {
                self.job = None;
                self.error = Some(format!("Orbit branches: {e}"));
            }
        }
    }

    /// The mesh computed, if any.
    pub fn mesh(&self) -> Option<usize> {
        self.key.map(|k| k.mesh)
    }

    /// The branches so far.
    pub fn branches(&self) -> &[Branch<TyreFamily>] {
        self.job.as_ref().map_or(&[], |j| j.branches())
    }

    /// The Hopf speeds found [m/s].
    pub fn hopf_speeds(&self) -> Vec<f64> {
        self.job.as_ref().map_or(Vec::new(), |j| {
            j.hopf_points().iter().map(|h| h.value).collect()
        })
    }

    /// What failed on the way (the rest was kept).
    pub fn notes(&self) -> &[String] {
        self.job.as_ref().map_or(&[], |j| j.notes())
    }

    /// Whether work remains (and the user has not stopped it).
    pub fn pending(&self) -> bool {
        !self.stopped && self.job.as_ref().is_some_and(|j| !j.done())
    }

    /// Stops where it is; the branches so far stay drawn (a change of the row starts again).
    pub fn stop(&mut self) {
        self.stopped = true;
    }

    /// Continuation points computed so far, over all branches.
    pub fn points(&self) -> usize {
        self.branches().iter().map(|b| b.points.len()).sum()
    }

    /// Steps while `budget` is not spent (a step, one shooting residual, once begun runs to its
    /// end); true while work remains.
    pub fn advance(&mut self, budget: Duration) -> bool {
        if self.stopped {
            return false;
        }
        let Some(job) = self.job.as_mut() else {
            return false;
        };
        let start = Instant::now();
        let mut stepped = false;
        while !job.done() && start.elapsed() < budget {
            let s = Instant::now();
            job.step();
            self.max_step_s = self.max_step_s.max(s.elapsed().as_secs_f64());
            stepped = true;
        }
        if stepped {
            self.busy_s += start.elapsed().as_secs_f64();
            if job.done() {
                self.finished_after_s = self.started.map(|s| s.elapsed().as_secs_f64());
            }
        }
        !job.done()
    }
}
