//! One sense point of a tyre chart's Hopf boundaries ([`crate::orbit::chart_sense`],
//! [`crate::orbit::plane_sense`]) as a task for the pool (issue 20): the points are independent,
//! so the page's workers take one each. The task carries the chart's spec and the point's place on
//! the linear boundary; its result is what the sense study fills in.

use super::JobError;
use crate::orbit::chart_sense::{
    BranchScan, ChartSenseSpec, Scanned, SensePoint, sense_at, sense_marks,
};
use crate::orbit::criticality::{Sense, SenseSummary};
use crate::orbit::plane_sense::{PlaneSenseSpec, plane_sense_at, plane_sense_marks};
use crate::orbit::sense_error::SenseError;
use serde::{Deserialize, Serialize};

/// What the senses are computed for.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SenseTarget {
    /// A dimensionless (V, L) chart.
    Chart(ChartSenseSpec),
    /// A dimensional (v, l) chart (the rig's).
    Plane(PlaneSenseSpec),
}

impl SenseTarget {
    /// The points along the chart's linear Hopf boundaries.
    pub fn marks(&self) -> Result<Vec<SensePoint>, SenseError> {
        match self {
            SenseTarget::Chart(s) => sense_marks(s),
            SenseTarget::Plane(s) => plane_sense_marks(s),
        }
    }

    /// Fills in the sense of one of [`Self::marks`].
    pub fn sense(&self, pt: &mut SensePoint) -> Result<(), SenseError> {
        match self {
            SenseTarget::Chart(s) => sense_at(s, pt),
            SenseTarget::Plane(s) => plane_sense_at(s, pt),
        }
    }

    /// The branch of a point with its sense, to be stepped.
    pub fn branch_at(&self, pt: &SensePoint) -> Result<BranchScan, SenseError> {
        match self {
            SenseTarget::Chart(s) => BranchScan::at_chart_point(s, pt),
            SenseTarget::Plane(s) => BranchScan::at_plane_point(s, pt),
        }
    }
}

/// A point's place on the linear boundary (what [`SenseTarget::marks`] gives).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SenseMark {
    /// V (v).
    pub v: f64,
    /// L (l).
    pub l: f64,
    /// The boundary's frequency there.
    pub omega: f64,
    /// Its curve.
    pub curve: usize,
    /// The coordinate scanned across the curve.
    pub scanned: Scanned,
}

impl SenseMark {
    /// The mark of a point.
    pub fn of(p: &SensePoint) -> Self {
        SenseMark {
            v: p.v,
            l: p.l,
            omega: p.omega,
            curve: p.curve,
            scanned: p.scanned,
        }
    }

    /// The point, without its sense yet.
    pub fn point(&self) -> SensePoint {
        SensePoint::unsensed(self.v, self.l, self.omega, self.curve, self.scanned)
    }
}

/// What [`SenseTarget::sense`] filled in at a point (its error in words); all `None` before.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SenseResult {
    /// The meshed field's Hopf point.
    pub hopf_value: Option<f64>,
    /// The sense.
    pub sense: Option<Sense>,
    /// A_ψ of the branch's first orbit [rad].
    pub amplitude_psi_rad: Option<f64>,
    /// Whether that orbit is stable.
    pub stable: Option<bool>,
    /// l₁ and the rest.
    pub summary: Option<SenseSummary>,
    /// Why there is no sense.
    pub error: Option<String>,
}

impl SenseResult {
    /// The sense at `mark` of `target`, computed here.
    pub fn compute(target: &SenseTarget, mark: &SenseMark) -> Self {
        let mut pt = mark.point();
        let error = target.sense(&mut pt).err().map(|e| e.to_string());
        SenseResult {
            hopf_value: pt.hopf_value,
            sense: pt.sense,
            amplitude_psi_rad: pt.amplitude_psi_rad,
            stable: pt.stable,
            summary: pt.summary,
            error,
        }
    }

    /// Puts the result into its point (an error as [`SenseError::Elsewhere`]).
    pub fn apply(self, pt: &mut SensePoint) {
        pt.hopf_value = self.hopf_value;
        pt.sense = self.sense;
        pt.amplitude_psi_rad = self.amplitude_psi_rad;
        pt.stable = self.stable;
        pt.summary = self.summary;
        pt.error = self.error.map(SenseError::Elsewhere);
    }
}

/// The sense of one point as a task.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensePointTask {
    /// The chart.
    pub target: SenseTarget,
    /// The point.
    pub mark: SenseMark,
}

impl SensePointTask {
    /// Checks what a message may carry: a tyre chart, a finite point.
    pub fn validate(&self) -> Result<(), JobError> {
        self.target.validate()?;
        self.mark.validate()
    }
}

impl SenseTarget {
    /// Checks what a message may carry: a mesh in range (the rest is the study's to check).
    pub fn validate(&self) -> Result<(), JobError> {
        let mesh = match self {
            SenseTarget::Chart(s) => s.mesh,
            SenseTarget::Plane(s) => s.mesh,
        };
        if !(20..=400).contains(&mesh) {
            return Err(JobError::BadInput(format!(
                "a sense point at mesh {mesh} (20–400)"
            )));
        }
        Ok(())
    }
}

impl SenseMark {
    /// Checks what a message may carry: a finite point.
    pub fn validate(&self) -> Result<(), JobError> {
        if ![self.v, self.l, self.omega].iter().all(|x| x.is_finite()) {
            return Err(JobError::BadInput(
                "a sense point with a non-finite coordinate".into(),
            ));
        }
        Ok(())
    }
}
