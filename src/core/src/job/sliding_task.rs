//! The sliding tyre's orbit branch as a task (issue 21, Fig 5.23c's micro-shimmy): the page runs
//! [`SlidingBranch`] in a worker, a point per step, and draws what it reports so far.

use super::JobError;
use crate::orbit::sliding_branch::{
    SlidingBranch, SlidingBranchResult, SlidingBranchSpec, SlidingEnd,
};

/// The branch stepped; a start that fails (no settled cycle) ends it with the reason among its
/// ends rather than as an error, so that the page says why there is no curve.
pub struct SlidingBranchRun {
    branch: SlidingBranch,
    failed: Option<String>,
}

impl SlidingBranchRun {
    /// The run of `spec`, once it checks out.
    pub fn start(spec: SlidingBranchSpec) -> Result<Self, JobError> {
        let branch = SlidingBranch::new(spec).map_err(|e| JobError::BadInput(e.0))?;
        Ok(SlidingBranchRun {
            branch,
            failed: None,
        })
    }

    /// One point; false once done or failed.
    pub fn step(&mut self) -> bool {
        if self.failed.is_some() {
            return false;
        }
        match self.branch.step() {
            Ok(going) => going,
            Err(e) => {
                self.failed = Some(e.0);
                false
            }
        }
    }

    /// (points so far, points + 1 while it runs).
    pub fn progress(&self) -> (usize, usize) {
        let n = self.branch.len();
        if self.failed.is_some() || self.branch.done() {
            (n.max(1), n.max(1))
        } else {
            (n, n + 1)
        }
    }

    /// The branch so far.
    pub fn report(&self) -> SlidingBranchResult {
        let mut r = self.branch.result();
        if let Some(reason) = &self.failed {
            r.ends.push(SlidingEnd::Failed {
                reason: reason.clone(),
            });
        }
        r
    }
}
