//! A chart band ([`crate::stability::chart_band`]) as a job: checked (a message from elsewhere
//! may carry anything), then counted one row per step.

use super::{Job, JobError, Progress};
use crate::stability::chart::MAX_CELLS_PER_SIDE as MAX_GRID;
pub use crate::stability::chart_band::{ChartBand, ChartBandOutput};

/// Checks a band: at most [`MAX_GRID`] cells a side, finite coordinates.
pub fn validate(band: &ChartBand) -> Result<(), JobError> {
    let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
    if band.v_axis.is_empty() || band.v_axis.len() > MAX_GRID || band.l.len() > MAX_GRID {
        return Err(JobError::BadInput(format!(
            "a chart band of {} × {} cells (1–{MAX_GRID} a side)",
            band.v_axis.len(),
            band.l.len()
        )));
    }
    if !finite(&band.v_axis) || !finite(&band.l) {
        return Err(JobError::BadInput(
            "a chart band with a non-finite coordinate".into(),
        ));
    }
    Ok(())
}

/// A [`ChartBand`] counted one row per step.
pub struct ChartBandJob {
    band: ChartBand,
    out: ChartBandOutput,
}

impl ChartBandJob {
    /// The job of a checked band.
    pub fn new(band: ChartBand) -> Result<Self, JobError> {
        validate(&band)?;
        Ok(ChartBandJob {
            out: ChartBandOutput {
                first_row: band.first_row,
                rows: Vec::with_capacity(band.l.len()),
            },
            band,
        })
    }

    /// The counts, once finished (or so far).
    pub fn into_output(self) -> ChartBandOutput {
        self.out
    }
}

impl Job for ChartBandJob {
    type Output = ChartBandOutput;

    fn step(&mut self) -> Result<Progress, JobError> {
        let k = self.out.rows.len();
        if let Some(&l) = self.band.l.get(k) {
            self.out.rows.push(self.band.row(l));
        }
        Ok(Progress {
            done: self.out.rows.len(),
            total: self.band.l.len(),
        })
    }

    fn output(&self) -> &ChartBandOutput {
        &self.out
    }
}
