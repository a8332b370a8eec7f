//! A band of a root locus's points as a task for the pool (issue 20): the points of a
//! [`RootLocus`] (Figs 5.15–5.17) are independent pseudospectral eigenvalue problems, so the
//! page's workers take a band each; joined in order, the bands' points are the locus's, bit for
//! bit ([`RootLocus::band`] computes each point as the whole locus does).

use super::JobError;
use crate::stability::Region;
use crate::stability::locus::{LocusLine, LocusPoint, RootLocus};
use serde::{Deserialize, Serialize};

/// Points of a locus at most.
pub const MAX_LOCUS_POINTS: usize = 10_000;

/// Points `first .. end` of a locus.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocusBandTask {
    /// The line followed.
    pub line: LocusLine,
    /// First value of the line's parameter.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Points of the whole locus.
    pub n: usize,
    /// Roots kept per point.
    pub keep: usize,
    /// The region searched.
    pub region: Region,
    /// The highest ω/ω_n searched (a tyre's), if limited.
    pub f_over_fn_max: Option<f64>,
    /// The band's first point.
    pub first: usize,
    /// The point after its last.
    pub end: usize,
}

/// A band's points, and the ones that failed (value, why).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LocusBand {
    /// The points computed, in order.
    pub points: Vec<LocusPoint>,
    /// The points that failed: value and why, in words.
    pub failed: Vec<(f64, String)>,
}

impl LocusBandTask {
    /// Points `first .. end` of `locus` (its spec; what it has computed is not carried).
    pub fn of(locus: &RootLocus, first: usize, end: usize) -> Self {
        LocusBandTask {
            line: locus.line,
            from: locus.from,
            to: locus.to,
            n: locus.n,
            keep: locus.keep,
            region: locus.region,
            f_over_fn_max: locus.f_over_fn_max,
            first,
            end,
        }
    }

    /// The band's locus, once the task checks out.
    pub(super) fn start(&self) -> Result<RootLocus, JobError> {
        let finite = [self.from, self.to, self.region.re_min, self.region.im_max]
            .iter()
            .all(|x| x.is_finite());
        if !(finite && self.f_over_fn_max.is_none_or(f64::is_finite)) {
            return Err(JobError::BadInput(
                "a locus with a non-finite range or region".into(),
            ));
        }
        if !((2..=MAX_LOCUS_POINTS).contains(&self.n)
            && self.keep <= 64
            && self.first < self.end
            && self.end <= self.n)
        {
            return Err(JobError::BadInput(format!(
                "locus points {} .. {} of {} (2–{MAX_LOCUS_POINTS}), {} roots each (≤ 64)",
                self.first, self.end, self.n, self.keep
            )));
        }
        let mut locus = RootLocus::new(
            self.line,
            self.from,
            self.to,
            self.n,
            self.keep,
            self.region,
        );
        locus.f_over_fn_max = self.f_over_fn_max;
        Ok(locus.band(self.first, self.end))
    }
}

/// What a band's locus has found so far.
pub(super) fn band_of(locus: &RootLocus) -> LocusBand {
    LocusBand {
        points: locus.points.clone(),
        failed: locus
            .failed
            .iter()
            .map(|(x, e)| (*x, e.to_string()))
            .collect(),
    }
}
