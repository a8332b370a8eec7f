//! A band of rows of a stability chart ([`super::chart`]): what the rows are counted from and
//! its grid, to be counted anywhere (the pool's workers and threads, issue 20: the `job` layer
//! above sends it) and put back with
//! [`StabilityChart::put_band`](super::chart::StabilityChart::put_band).

use super::count::row_counts;
use super::plane::DimensionalPlane;
use crate::model::ModelParams;
use serde::{Deserialize, Serialize};

/// What a row of the chart is counted from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum RowSource {
    /// (V, L) with the other dimensionless parameters fixed.
    Dimensionless(ModelParams),
    /// (v [m/s], l [m]) of a dimensional parameter set.
    Plane(DimensionalPlane),
}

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
    /// Counts every row of the band here.
    pub fn compute(&self) -> ChartBandOutput {
        ChartBandOutput {
            first_row: self.first_row,
            rows: self.l.iter().map(|&l| self.row(l)).collect(),
        }
    }

    /// The counts of the row at L (l).
    pub fn row(&self, l: f64) -> Vec<Option<u16>> {
        match &self.source {
            RowSource::Dimensionless(base) => row_counts(base, l, &self.v_axis),
            RowSource::Plane(plane) => plane.row_counts(l, &self.v_axis),
        }
    }
}
