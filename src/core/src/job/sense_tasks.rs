//! What follows a tyre chart's senses, as tasks for the pool (issue 20), so that none of it runs
//! on the page's UI thread: the points along the chart's Hopf boundaries ([`SenseTarget::marks`],
//! a restart's first task), the search for its Bautin points (l₁ = 0 between two points of
//! opposite senses, [`BautinSearch`], one l₁ per step) and each sensed point's branch followed to
//! its folds for the bistable zones ([`BranchScan`], one continuation point per step; the points'
//! branches are independent, so the workers take one each). A sensed point crosses the worker
//! boundary as its mark and its sense ([`SensedMark`]), and is put together again the same way
//! wherever the task runs.

use super::{JobError, SenseMark, SenseResult, SenseTarget};
use crate::orbit::bautin::{BautinPoint, BautinSearch};
use crate::orbit::chart_sense::{BranchMark, BranchScan, SensePoint};
use serde::{Deserialize, Serialize};

/// A sensed point as a message carries it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensedMark {
    /// Its place on the linear boundary.
    pub mark: SenseMark,
    /// Its sense.
    pub result: SenseResult,
}

impl SensedMark {
    /// The point with its sense (an error in words, [`SenseResult::apply`]).
    pub fn point(&self) -> SensePoint {
        let mut pt = self.mark.point();
        self.result.clone().apply(&mut pt);
        pt
    }
}

/// The Bautin points of a chart's sensed points, as a task.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BautinTask {
    /// The chart.
    pub target: SenseTarget,
    /// Its sensed points, in order along their curves.
    pub points: Vec<SensedMark>,
}

/// One sensed point's branch, followed to its folds (for the bistable zones), as a task.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ZoneBranchTask {
    /// The chart.
    pub target: SenseTarget,
    /// The point.
    pub point: SensedMark,
}

/// What a [`ZoneBranchTask`] found: the branch, or why it could not be started.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ZoneBranch {
    /// The branch (its end in words, [`crate::orbit::chart_sense::MarkEnd::reported`]; its
    /// orbits without their states, which a message does not carry).
    pub branch: Option<BranchMark>,
    /// Why there is none.
    pub error: Option<String>,
}

fn validate(target: &SenseTarget, points: &[&SensedMark]) -> Result<(), JobError> {
    target.validate()?;
    points.iter().try_for_each(|p| p.mark.validate())
}

/// The marks of a chart, being computed (one step).
pub(super) struct MarksRun {
    target: SenseTarget,
    marks: Vec<SenseMark>,
}

impl MarksRun {
    pub(super) fn start(target: SenseTarget) -> Result<Self, JobError> {
        target.validate()?;
        Ok(MarksRun {
            target,
            marks: Vec::new(),
        })
    }

    /// Computes the marks (bounded: the linear boundaries only); an error names the spec.
    pub(super) fn step(&mut self) -> Result<(), JobError> {
        let pts = self
            .target
            .marks()
            .map_err(|e| JobError::BadInput(e.to_string()))?;
        self.marks = pts.iter().map(SenseMark::of).collect();
        Ok(())
    }

    pub(super) fn report(&self) -> Vec<SenseMark> {
        self.marks.clone()
    }
}

/// A Bautin search under way: its start (the brackets), then one l₁ per step.
pub(super) struct BautinRun {
    task: BautinTask,
    search: Option<BautinSearch>,
    /// Whether it has ended (nothing to bracket, or every bracket bisected).
    pub(super) ended: bool,
}

impl BautinRun {
    pub(super) fn start(task: BautinTask) -> Result<Self, JobError> {
        validate(&task.target, &task.points.iter().collect::<Vec<_>>())?;
        Ok(BautinRun {
            task,
            search: None,
            ended: false,
        })
    }

    /// One step; false once it has ended. A chart whose boundaries cannot be drawn has no
    /// Bautin points to find.
    pub(super) fn step(&mut self) -> bool {
        match self.search.as_mut() {
            None => {
                let pts: Vec<SensePoint> = self.task.points.iter().map(SensedMark::point).collect();
                let search = match &self.task.target {
                    SenseTarget::Chart(spec) => BautinSearch::new(spec, &pts).ok(),
                    SenseTarget::Plane(spec) => Some(BautinSearch::for_plane(spec, &pts)),
                };
                self.ended = search.as_ref().is_none_or(|s| s.remaining() == 0);
                self.search = search;
            }
            Some(s) => self.ended = !s.step(),
        }
        !self.ended
    }

    /// (brackets' steps done, done + left).
    pub(super) fn progress(&self) -> (usize, usize) {
        let left = self.search.as_ref().map_or(1, BautinSearch::remaining);
        let found = self.search.as_ref().map_or(0, |s| s.found.len());
        (found, found + left)
    }

    /// The points found so far.
    pub(super) fn report(&self) -> Vec<BautinPoint> {
        self.search
            .as_ref()
            .map(|s| s.found.clone())
            .unwrap_or_default()
    }
}

/// A zone branch under way: its start (about one sense point's work), then one continuation
/// point per step.
pub(super) struct ZoneBranchRun {
    task: ZoneBranchTask,
    scan: Option<BranchScan>,
    out: Option<ZoneBranch>,
}

impl ZoneBranchRun {
    pub(super) fn start(task: ZoneBranchTask) -> Result<Self, JobError> {
        validate(&task.target, &[&task.point])?;
        Ok(ZoneBranchRun {
            task,
            scan: None,
            out: None,
        })
    }

    /// One step; false once the branch has ended (or could not start).
    pub(super) fn step(&mut self) -> bool {
        if self.out.is_some() {
            return false;
        }
        match self.scan.as_mut() {
            None => match self.task.target.branch_at(&self.task.point.point()) {
                Ok(b) => self.scan = Some(b),
                Err(e) => {
                    self.out = Some(ZoneBranch {
                        branch: None,
                        error: Some(e.to_string()),
                    })
                }
            },
            Some(b) => {
                if !b.step()
                    && let Some(b) = self.scan.take()
                {
                    let mut mark = b.finish();
                    mark.end = mark.end.reported();
                    for o in &mut mark.orbits {
                        o.x0.clear();
                    }
                    self.out = Some(ZoneBranch {
                        branch: Some(mark),
                        error: None,
                    });
                }
            }
        }
        self.out.is_none()
    }

    /// (points so far, one more) while it runs.
    pub(super) fn progress(&self) -> (usize, usize) {
        let n = self.scan.as_ref().map_or(0, BranchScan::points);
        (n, n + 1)
    }

    /// The branch once it has ended, `None` before.
    pub(super) fn report(&self) -> Option<ZoneBranch> {
        self.out.clone()
    }
}
