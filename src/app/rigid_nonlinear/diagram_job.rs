//! The bifurcation diagram A_ψ against one parameter along a line through the operating point,
//! advanced a slice at a time under the frame budget and restarted when anything it depends on
//! changes; when finished, the orbits at the operating point (for the phase-space view).

use crate::app::state::nonlinear_state::NonlinearSettings;
use crate::orbit::branches_job::BranchesJob;
use crate::orbit::rigid::RigidFamily;
use crate::orbit::shooting::Orbit;
use crate::orbit::trolley::CycleReport;
use web_time::{Duration, Instant};

/// Most points per branch.
pub const MAX_POINTS: usize = 300;

/// Progressive computation of the diagram for one key.
#[derive(Default)]
pub struct DiagramJob {
    key: Option<NonlinearSettings>,
    job: Option<BranchesJob>,
    /// The orbits at the operating point, once the branches are done.
    pub cycles: Vec<(Orbit, CycleReport)>,
    /// Whether `cycles` is final for the key.
    pub cycles_ready: bool,
    /// Why the diagram cannot be computed, for a notice.
    pub error: Option<String>,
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
        self.key = Some(key);
        self.restarts += 1;
        self.cycles.clear();
        self.cycles_ready = false;
        self.cycles_generation += 1;
        let (from, to) = s.diagram.range();
        let made = s.check().and_then(|()| {
            BranchesJob::new(s.trolley(), s.diagram.index(), from, to, MAX_POINTS)
                .map_err(|e| e.to_string())
        });
        match made {
            Ok(j) => {
                self.job = Some(j);
                self.error = None;
            }
            Err(e) => {
                self.job = None;
                self.error = Some(format!("Bifurcation diagram: {e}"));
            }
        }
    }

    /// The parameter index and line of the diagram, and its branches so far.
    pub fn branches(&self) -> &[crate::orbit::branch::Branch<RigidFamily>] {
        self.job.as_ref().map_or(&[], |j| j.branches())
    }

    /// What failed on the way (the rest was kept).
    pub fn notes(&self) -> &[String] {
        self.job.as_ref().map_or(&[], |j| j.notes())
    }

    /// Whether work remains.
    pub fn pending(&self) -> bool {
        self.job.as_ref().is_some_and(|j| !j.done()) || (self.job.is_some() && !self.cycles_ready)
    }

    /// Steps the job until `budget` is spent; when the branches are complete, finds the orbits at
    /// the operating point (once). True while work remains.
    pub fn advance(&mut self, budget: Duration) -> bool {
        let Some(job) = self.job.as_mut() else {
            return false;
        };
        let start = Instant::now();
        while !job.done() && start.elapsed() < budget {
            job.step();
        }
        if job.done() && !self.cycles_ready && start.elapsed() < budget {
            self.cycles = job.cycles_here();
            self.cycles_ready = true;
            self.cycles_generation += 1;
        }
        self.pending()
    }

    /// (done units, units left) for a progress bar; `None` when finished or failed.
    pub fn progress(&self) -> Option<(usize, usize)> {
        self.job
            .as_ref()
            .filter(|j| !j.done())
            .map(BranchesJob::progress)
    }
}
