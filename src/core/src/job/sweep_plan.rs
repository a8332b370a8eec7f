//! A speed sweep's plan as a task (issue 20), the first of the page's sweep job, so that none of
//! its linear algebra runs on the UI thread: the linear stability of straight rolling at every
//! speed (exact unstable-root counts, ch. 4–5: [`SweepJob::new`]), the independent parts that
//! follow from it (the two directions, a basin-edge bisection at each linearly stable speed),
//! and the row's linearly unstable speed intervals between its exact crossings (Fig 5.23b,
//! [`DimensionalPlane::unstable_intervals`]).

use super::JobError;
use crate::sim::sweep::{SweepJob, SweepPart, SweepSpec};
use crate::stability::plane::DimensionalPlane;
use serde::{Deserialize, Serialize};

/// The plan of a sweep along the rig's row.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepPlanTask {
    /// The sweep.
    pub spec: SweepSpec,
    /// The rig's extra inertia J_A+ [kg m²] (the row's plane).
    pub extra_inertia_kgm2: f64,
    /// The row's caster length l [m].
    pub caster_m: f64,
    /// The speeds whose unstable intervals are wanted [m/s].
    pub range_m_per_s: (f64, f64),
}

/// What a sweep will do.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SweepPlan {
    /// Linear stability of straight rolling per speed (ascending): `Some(true)` stable.
    pub linear: Vec<(f64, Option<bool>)>,
    /// The independent parts, in the order [`crate::sim::sweep::SweepResult::assemble`] takes
    /// their pieces.
    pub parts: Vec<SweepPart>,
    /// The row's linearly unstable speed intervals [m/s], ascending.
    pub unstable_intervals: Vec<(f64, f64)>,
}

impl SweepPlanTask {
    /// Checks what a message may carry (the rest is the sweep's and the plane's to check).
    pub fn validate(&self) -> Result<(), JobError> {
        self.spec
            .validate()
            .map_err(|e| JobError::BadInput(e.to_string()))?;
        let (a, b) = self.range_m_per_s;
        let ok = [self.extra_inertia_kgm2, self.caster_m, a, b]
            .iter()
            .all(|x| x.is_finite());
        if !(ok && 0.0 < a && a < b) {
            return Err(JobError::BadInput(format!(
                "a sweep plan over {a} .. {b} m/s at l = {} m, J_A+ = {} kg m²",
                self.caster_m, self.extra_inertia_kgm2
            )));
        }
        Ok(())
    }

    /// The plan (one bounded step: counts at the sweep's speeds, one row's crossings).
    pub fn plan(&self) -> Result<SweepPlan, JobError> {
        let job = SweepJob::new(&self.spec).map_err(|e| JobError::BadInput(e.to_string()))?;
        let unstable_intervals = DimensionalPlane::rig(self.extra_inertia_kgm2)
            .unstable_intervals(self.caster_m, self.range_m_per_s)
            .map_err(JobError::BadInput)?;
        Ok(SweepPlan {
            linear: job.linear().to_vec(),
            parts: job.parts().to_vec(),
            unstable_intervals,
        })
    }
}
