//! A chart's boundary lines as tasks for the pool (issue 20), so that the page's UI thread only
//! draws them: the D-subdivision curves of a (V, L) window ([`boundaries`], ch. 4's Hopf and
//! saddle-node curves, one task), and the exact crossings of a band of the rig chart's rows
//! ([`DimensionalPlane::row_crossings`], one row per step; the bands are independent, so the
//! workers take one each, and joined in row order they are the rows scanned one after the other).

use super::JobError;
use crate::stability::boundary::{Boundaries, BoundarySpec, boundaries};
use crate::stability::plane::{DimensionalPlane, PlaneCrossing};
use serde::{Deserialize, Serialize};

/// Rows of a chart scanned for crossings at most (in all, and so per band).
pub const MAX_CROSSING_ROWS: usize = 10_000;

/// Rows `from .. to` of `rows` cell-centred rows of a (v, l) window, scanned for crossings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CrossingRowsTask {
    /// The plane.
    pub plane: DimensionalPlane,
    /// The window's speeds [m/s].
    pub v_range_m_per_s: (f64, f64),
    /// The window's caster lengths [m].
    pub l_range_m: (f64, f64),
    /// Rows in the window.
    pub rows: usize,
    /// The band's first row.
    pub from: usize,
    /// The row after its last.
    pub to: usize,
}

impl CrossingRowsTask {
    /// Checks what a message may carry.
    pub fn validate(&self) -> Result<(), JobError> {
        let (v, l) = (self.v_range_m_per_s, self.l_range_m);
        let finite = [v.0, v.1, l.0, l.1].iter().all(|x| x.is_finite());
        if !(finite && v.0 < v.1 && l.0 < l.1) {
            return Err(JobError::BadInput(format!(
                "crossings of a window v {} .. {} m/s, l {} .. {} m",
                v.0, v.1, l.0, l.1
            )));
        }
        if !(self.rows <= MAX_CROSSING_ROWS && self.from < self.to && self.to <= self.rows) {
            return Err(JobError::BadInput(format!(
                "crossing rows {} .. {} of {} (at most {MAX_CROSSING_ROWS})",
                self.from, self.to, self.rows
            )));
        }
        Ok(())
    }

    /// Row `i`'s caster length [m] (cell-centred, as [`DimensionalPlane::crossings`] has them).
    pub fn caster_m(&self, i: usize) -> f64 {
        let (a, b) = self.l_range_m;
        let h = (b - a) / self.rows as f64;
        a + (i as f64 + 0.5) * h
    }
}

/// A band of rows being scanned.
pub(super) struct CrossingRowsRun {
    task: CrossingRowsTask,
    next: usize,
    found: Vec<PlaneCrossing>,
}

impl CrossingRowsRun {
    pub(super) fn start(task: CrossingRowsTask) -> Result<Self, JobError> {
        task.validate()?;
        Ok(CrossingRowsRun {
            next: task.from,
            task,
            found: Vec::new(),
        })
    }

    /// One row (a row the model rejects is skipped); false once the band is done.
    pub(super) fn step(&mut self) -> bool {
        if self.next < self.task.to {
            let l = self.task.caster_m(self.next);
            if let Ok(xs) = self.task.plane.row_crossings(l, self.task.v_range_m_per_s) {
                self.found.extend(xs);
            }
            self.next += 1;
        }
        self.next < self.task.to
    }

    pub(super) fn progress(&self) -> (usize, usize) {
        (self.next - self.task.from, self.task.to - self.task.from)
    }

    /// The band's crossings so far, in row order.
    pub(super) fn report(&self) -> Vec<PlaneCrossing> {
        self.found.clone()
    }
}

/// Checks a boundary spec a message carries (the tracing bounds its own work).
pub(super) fn validate_boundaries(spec: &BoundarySpec) -> Result<(), JobError> {
    let (v, l) = (spec.v_range, spec.l_range);
    let finite = [v.0, v.1, l.0, l.1, spec.omega_max]
        .iter()
        .all(|x| x.is_finite());
    if !(finite && spec.seed_rows <= MAX_CROSSING_ROWS && spec.sn_columns <= MAX_CROSSING_ROWS) {
        return Err(JobError::BadInput(format!(
            "boundaries of a window V {} .. {}, L {} .. {} (ω ≤ {}, {} seed rows, {} columns)",
            v.0, v.1, l.0, l.1, spec.omega_max, spec.seed_rows, spec.sn_columns
        )));
    }
    Ok(())
}

/// The curves, or `None` where the window's model has none to trace.
pub(super) fn trace_boundaries(spec: &BoundarySpec) -> Option<Boundaries> {
    boundaries(spec).ok()
}
