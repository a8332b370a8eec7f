//! A band of rows of a stability chart ([`crate::stability::chart`]): the chart's cells split over
//! the page's workers or the native threads. A band carries what its rows are counted from and its
//! grid; its counts go back into the chart with
//! [`StabilityChart::put_band`](crate::stability::chart::StabilityChart::put_band).

use super::{Job, JobError, Progress};
use crate::stability::chart::{MAX_CELLS_PER_SIDE as MAX_GRID, RowSource, row_counts};
use serde::{Deserialize, Serialize};

/// Rows of a chart to count: their index in the chart and their L (l), over the chart's V (v) axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChartBand {
    /// What the rows are counted from.
    pub source: RowSource,
    /// The chart's V (or v [m/s]) axis.
    pub v_axis: Vec<f64>,
    /// Index of the band's first row in the chart.
    pub first_row: usize,
    /// L (or l [m]) of each of the band's rows.
    pub l: Vec<f64>,
}

/// A band's counts: one row per L of the band, one count per V (`None` on a boundary).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ChartBandOutput {
    /// Index of the first row in the chart.
    pub first_row: usize,
    /// The rows computed so far.
    pub rows: Vec<Vec<Option<u16>>>,
}

impl ChartBand {
    /// Checks the band (a message from elsewhere may carry anything): at most [`MAX_GRID`]
    /// cells a side, finite coordinates.
    pub fn validate(&self) -> Result<(), JobError> {
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        if self.v_axis.is_empty() || self.v_axis.len() > MAX_GRID || self.l.len() > MAX_GRID {
            return Err(JobError::BadInput(format!(
                "a chart band of {} × {} cells (1–{MAX_GRID} a side)",
                self.v_axis.len(),
                self.l.len()
            )));
        }
        if !finite(&self.v_axis) || !finite(&self.l) {
            return Err(JobError::BadInput(
                "a chart band with a non-finite coordinate".into(),
            ));
        }
        Ok(())
    }

    /// Counts every row of the band here.
    pub fn compute(&self) -> ChartBandOutput {
        ChartBandOutput {
            first_row: self.first_row,
            rows: self.l.iter().map(|&l| self.row(l)).collect(),
        }
    }

    fn row(&self, l: f64) -> Vec<Option<u16>> {
        match &self.source {
            RowSource::Dimensionless(base) => row_counts(base, l, &self.v_axis),
            RowSource::Plane(plane) => plane.row_counts(l, &self.v_axis),
        }
    }
}

/// A [`ChartBand`] counted one row per step.
pub struct ChartBandJob {
    band: ChartBand,
    out: ChartBandOutput,
}

impl ChartBandJob {
    /// The job of a checked band.
    pub fn new(band: ChartBand) -> Result<Self, JobError> {
        band.validate()?;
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
