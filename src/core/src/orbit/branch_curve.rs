//! Orbit branches as data ([`BranchCurve`]: a [`Branch`]'s points, events and end without its
//! continuation state), and what is new on them since the last look ([`BranchesUpdate`]), so a
//! page worker can stream a branch's points as they come (issue 20) without sending the whole
//! branch again each time: a mesh-100 tyre orbit point carries a few hundred numbers.

use super::branch::{Branch, BranchEnd, BranchEvent, BranchPoint};
use super::field::Family;
use super::hopf_branches::HopfBranches;
use serde::{Deserialize, Serialize};

/// A branch of periodic orbits as data.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BranchCurve {
    /// The points, in continuation order.
    pub points: Vec<BranchPoint>,
    /// Folds, period doublings and tori between them.
    pub events: Vec<BranchEvent>,
    /// Why it ended (`None` while it runs).
    pub end: Option<BranchEnd>,
}

/// What changed on one branch: its points from `from` on, its events and end as they now are.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurveUpdate {
    /// Which branch.
    pub index: usize,
    /// The index of the first point sent.
    pub from: usize,
    /// The points from `from` on.
    pub points: Vec<BranchPoint>,
    /// All its events.
    pub events: Vec<BranchEvent>,
    /// Its end.
    pub end: Option<BranchEnd>,
}

/// What changed on the branches of a [`HopfBranches`] job since the last update.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BranchesUpdate {
    /// The Hopf points' parameter values found.
    pub hopf_values: Vec<f64>,
    /// The branches that changed.
    pub curves: Vec<CurveUpdate>,
    /// Every note so far (what failed on the way).
    pub notes: Vec<String>,
}

/// The branches as they stand, built from updates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BranchCurves {
    /// The branches.
    pub curves: Vec<BranchCurve>,
    /// The Hopf points' parameter values.
    pub hopf_values: Vec<f64>,
    /// What failed on the way.
    pub notes: Vec<String>,
}

impl BranchCurves {
    /// Applies an update (a branch's points from its `from` on are replaced).
    pub fn apply(&mut self, u: BranchesUpdate) {
        self.hopf_values = u.hopf_values;
        self.notes = u.notes;
        for c in u.curves {
            if self.curves.len() <= c.index {
                self.curves.resize_with(c.index + 1, BranchCurve::default);
            }
            let curve = &mut self.curves[c.index];
            curve.points.truncate(c.from);
            curve.points.extend(c.points);
            curve.events = c.events;
            curve.end = c.end;
        }
    }

    /// Continuation points over all branches.
    pub fn points(&self) -> usize {
        self.curves.iter().map(|c| c.points.len()).sum()
    }
}

impl<F: Family> From<&Branch<F>> for BranchCurve {
    fn from(b: &Branch<F>) -> Self {
        BranchCurve {
            points: b.points.clone(),
            events: b.events.clone(),
            end: b.end.clone(),
        }
    }
}

/// How much of each branch has been sent: its points and events, its end, and its first point's
/// period (a branch list whose branch at an index was replaced is sent again from its start).
#[derive(Clone, Debug, Default)]
pub struct UpdateCursor {
    sent: Vec<Sent>,
}

#[derive(Clone, Debug, Default, PartialEq)]
struct Sent {
    points: usize,
    events: usize,
    end: Option<BranchEnd>,
    first_period_s: Option<f64>,
}

impl UpdateCursor {
    /// What is new on `job`'s branches since the last call (everything the first time).
    pub fn update<F: Family>(&mut self, job: &HopfBranches<F>) -> BranchesUpdate {
        let hopf = job.hopf_points().iter().map(|h| h.value).collect();
        self.update_from(job.branches(), hopf, job.notes())
    }

    /// What is new on `branches` since the last call, with the Hopf values and notes as they
    /// now are.
    pub fn update_from<F: Family>(
        &mut self,
        branches: &[Branch<F>],
        hopf_values: Vec<f64>,
        notes: &[String],
    ) -> BranchesUpdate {
        self.sent.resize(branches.len(), Sent::default());
        let mut curves = Vec::new();
        for (index, (b, sent)) in branches.iter().zip(self.sent.iter_mut()).enumerate() {
            let now = Sent {
                points: b.points.len(),
                events: b.events.len(),
                end: b.end.clone(),
                first_period_s: b.points.first().map(|p| p.period_s),
            };
            if now == *sent {
                continue;
            }
            let same_start = sent.first_period_s.is_none_or(|t| {
                now.first_period_s
                    .is_some_and(|u| u.to_bits() == t.to_bits())
            });
            let from = if same_start {
                sent.points.min(b.points.len())
            } else {
                0
            };
            *sent = now;
            curves.push(CurveUpdate {
                index,
                from,
                points: b.points[from..].to_vec(),
                events: b.events.clone(),
                end: b.end.clone(),
            });
        }
        BranchesUpdate {
            hopf_values,
            curves,
            notes: notes.to_vec(),
        }
    }
}
