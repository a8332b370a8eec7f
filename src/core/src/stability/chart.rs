//! Stability charts: the number of unstable characteristic roots on a (V, L) grid.
//!
//! Every cell gets an exact argument-principle count ([`unstable_count`](super::count::unstable_count), ~1.5 µs native). A chart
//! is computed row by row (one row = fixed L), so a caller can spread the work over several frames
//! ([`StabilityChart::compute_rows`]) and drop it when a parameter changes. Tests check the counts
//! against the D-subdivision crossings of [`crate::stability::crossings`].

use super::charfn::char_fn;
pub use super::chart_band::RowSource;
use super::chart_band::{ChartBand, ChartBandOutput};
pub use super::count::{count_at, row_counts};
use super::plane::DimensionalPlane;
use crate::model::{ModelParams, ParamError};
use serde::Serialize;

/// Grid and parameters of a chart. Grid points are cell centres:
/// `V_j = V_min + (j + ½)(V_max − V_min)/n_V`, likewise for L.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChartSpec {
    /// Parameters other than V, L.
    pub base: ModelParams,
    /// V range.
    pub v_range: (f64, f64),
    /// L range.
    pub l_range: (f64, f64),
    /// Cells along V.
    pub n_v: usize,
    /// Cells along L.
    pub n_l: usize,
}

/// Largest grid side accepted.
pub const MAX_CELLS_PER_SIDE: usize = 4000;

impl ChartSpec {
    /// Checks ranges and sizes, and the base parameters at a grid point.
    pub fn validate(&self) -> Result<(), ParamError> {
        let bad = |name, value, reason: &str| {
            Err(ParamError {
                name,
                value,
                reason: reason.into(),
            })
        };
        if !(self.v_range.0.is_finite()
            && self.v_range.1.is_finite()
            && self.v_range.1 > self.v_range.0)
        {
            return bad(
                "V-max",
                self.v_range.1,
                "V range must be finite with V-max > V-min",
            );
        }
        if self.v_range.0 < 0.0 {
            return bad("V-min", self.v_range.0, "towing speed must be ≥ 0");
        }
        if !(self.l_range.0.is_finite()
            && self.l_range.1.is_finite()
            && self.l_range.1 > self.l_range.0)
        {
            return bad(
                "L-max",
                self.l_range.1,
                "L range must be finite with L-max > L-min",
            );
        }
        for (name, n) in [("nV", self.n_v), ("nL", self.n_l)] {
            if n == 0 || n > MAX_CELLS_PER_SIDE {
                return bad(name, n as f64, "grid size must be between 1 and 4000");
            }
        }
        self.base.at(self.v_axis()[0], self.l_axis()[0]).validate()
    }

    /// An estimate of the chart's work in argument-principle steps: the number of cells times the
    /// most steps a count takes at the window's corners and centre (the step count grows with the
    /// Rouché radius, largest at small V and large |L|). A corner whose count fails counts as
    /// [`crate::stability::count::MAX_STEPS`].
    pub fn estimated_steps(&self) -> f64 {
        let (va, la) = (self.v_axis(), self.l_axis());
        let (vn, ln) = (va.len() - 1, la.len() - 1);
        let probes = [
            (va[0], la[0]),
            (va[0], la[ln]),
            (va[vn], la[0]),
            (va[vn], la[ln]),
            (va[vn / 2], la[ln / 2]),
        ];
        let worst = probes
            .iter()
            .map(|&(v, l)| {
                char_fn(&self.base.at(v, l))
                    .ok()
                    .and_then(|d| super::count::winding(&d).ok())
                    .map_or(super::count::MAX_STEPS, |w| w.steps)
            })
            .max()
            .unwrap_or(0);
        worst as f64 * (self.n_v * self.n_l) as f64
    }

    /// V of each column.
    pub fn v_axis(&self) -> Vec<f64> {
        axis(self.v_range, self.n_v)
    }

    /// L of each row.
    pub fn l_axis(&self) -> Vec<f64> {
        axis(self.l_range, self.n_l)
    }
}

fn axis((lo, hi): (f64, f64), n: usize) -> Vec<f64> {
    let h = (hi - lo) / n as f64;
    (0..n).map(|j| lo + (j as f64 + 0.5) * h).collect()
}

/// A (partially) computed chart.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StabilityChart {
    /// V of each column.
    #[serde(rename = "V")]
    pub v_axis: Vec<f64>,
    /// L of each row.
    #[serde(rename = "L")]
    pub l_axis: Vec<f64>,
    /// Unstable roots per cell, one row per L; `None` for a cell on a boundary or not yet computed.
    pub unstable: Vec<Vec<Option<u16>>>,
    #[serde(skip)]
    source: Option<RowSource>,
    #[serde(skip)]
    rows_done: usize,
    /// Rows handed out as bands ([`Self::next_band`]), from the first.
    #[serde(skip)]
    rows_claimed: usize,
    /// Which rows hold their counts.
    #[serde(skip)]
    filled: Vec<bool>,
}

impl StabilityChart {
    /// An empty chart for a validated spec.
    pub fn new(spec: &ChartSpec) -> Result<Self, ParamError> {
        spec.validate()?;
        let v_axis = spec.v_axis();
        let l_axis = spec.l_axis();
        Ok(StabilityChart {
            unstable: vec![vec![None; v_axis.len()]; l_axis.len()],
            filled: vec![false; l_axis.len()],
            v_axis,
            l_axis,
            source: Some(RowSource::Dimensionless(spec.base)),
            rows_done: 0,
            rows_claimed: 0,
        })
    }

    /// An empty chart over the dimensional (v [m/s], l [m]) window of `plane`, cell-centred like
    /// [`ChartSpec`]'s grid; rows are computed by [`Self::compute_rows`] as for (V, L) charts.
    pub fn new_dimensional(
        plane: DimensionalPlane,
        v_range: (f64, f64),
        l_range: (f64, f64),
        n_v: usize,
        n_l: usize,
    ) -> Result<Self, ParamError> {
        let spec = ChartSpec {
            base: plane.params_at(0.5 * (v_range.0 + v_range.1), 0.5 * (l_range.0 + l_range.1))?,
            v_range,
            l_range,
            n_v,
            n_l,
        };
        let mut chart = StabilityChart::new(&spec)?;
        chart.source = Some(RowSource::Plane(plane));
        Ok(chart)
    }

    /// True for a chart over dimensional (v [m/s], l [m]).
    pub fn is_dimensional(&self) -> bool {
        matches!(self.source, Some(RowSource::Plane(_)))
    }

    /// Computes up to `max_rows` further rows here; returns how many were done.
    pub fn compute_rows(&mut self, max_rows: usize) -> usize {
        let Some(band) = self.next_band(max_rows) else {
            return 0;
        };
        let out = band.compute();
        let n = out.rows.len();
        self.put_band(out);
        n
    }

    /// The next `max_rows` rows not yet handed out, as a band to be computed anywhere
    /// ([`ChartBand::compute`]) and put back with [`Self::put_band`]; `None` once every row has
    /// been handed out (or the chart has no source).
    pub fn next_band(&mut self, max_rows: usize) -> Option<ChartBand> {
        let source = self.source?;
        let first = self.rows_claimed;
        let end = (first + max_rows.max(1)).min(self.l_axis.len());
        if first >= end {
            return None;
        }
        self.rows_claimed = end;
        Some(ChartBand {
            source,
            v_axis: self.v_axis.clone(),
            first_row: first,
            l: self.l_axis[first..end].to_vec(),
        })
    }

    /// Puts a band's counts in (rows outside the chart, or of the wrong width, are ignored; a
    /// row put twice counts once).
    pub fn put_band(&mut self, out: ChartBandOutput) {
        for (k, row) in out.rows.into_iter().enumerate() {
            let i = out.first_row + k;
            if i >= self.l_axis.len() || row.len() != self.v_axis.len() {
                continue;
            }
            self.unstable[i] = row;
            if !self.filled[i] {
                self.filled[i] = true;
                self.rows_done += 1;
            }
        }
    }

    /// Hands out again the rows of a band that was lost (its worker died): the next
    /// [`Self::next_band`] starts at its first row if that row is still empty.
    pub fn release_band(&mut self, first_row: usize) {
        if first_row < self.rows_claimed && !self.filled.get(first_row).copied().unwrap_or(true) {
            self.rows_claimed = first_row;
        }
    }

    /// Whether every row has been handed out as a band (some may still be computing).
    pub fn all_handed_out(&self) -> bool {
        self.rows_claimed >= self.l_axis.len()
    }

    /// Computes all remaining rows.
    pub fn compute_all(mut self) -> Self {
        let n = self.l_axis.len();
        self.compute_rows(n);
        self
    }

    /// Fraction of rows done, 0..=1.
    pub fn progress(&self) -> f32 {
        self.rows_done as f32 / self.l_axis.len().max(1) as f32
    }

    /// True when every row is computed.
    pub fn is_complete(&self) -> bool {
        self.rows_done == self.l_axis.len()
    }

    /// Rows computed so far.
    pub fn rows_done(&self) -> usize {
        self.rows_done
    }

    /// `V,L,unstable` lines (`v_m_per_s,l_m,unstable` for a dimensional chart), one per cell (an
    /// empty count: on a boundary or not computed).
    pub fn to_csv(&self) -> String {
        let mut s = String::from(if self.is_dimensional() {
            "v_m_per_s,l_m,unstable\n"
        } else {
            "V,L,unstable\n"
        });
        for (i, &l) in self.l_axis.iter().enumerate() {
            for (j, &v) in self.v_axis.iter().enumerate() {
                let n = self.unstable[i][j].map_or(String::new(), |n| n.to_string());
                s.push_str(&format!("{v},{l},{n}\n"));
            }
        }
        s
    }
}

/// A connected domain of equal unstable-root count (4-neighbour connectivity).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CountRegion {
    /// Unstable roots in the domain.
    pub unstable: u16,
    /// Cells in it.
    pub cells: usize,
    /// A cell of the domain nearest its centroid: (V, L), where a label can go.
    pub label_at: (f64, f64),
}

impl StabilityChart {
    /// The connected domains of the computed chart with at least `min_cells` cells.
    pub fn regions(&self, min_cells: usize) -> Vec<CountRegion> {
        let (nl, nv) = (self.l_axis.len(), self.v_axis.len());
        let mut seen = vec![false; nl * nv];
        let mut out = Vec::new();
        for start in 0..nl * nv {
            let Some(n) = self.unstable[start / nv][start % nv] else {
                continue;
            };
            if seen[start] {
                continue;
            }
            let mut stack = vec![start];
            seen[start] = true;
            let mut members = Vec::new();
            while let Some(c) = stack.pop() {
                members.push(c);
                let (i, j) = (c / nv, c % nv);
                let mut nb = Vec::with_capacity(4);
                if i > 0 {
                    nb.push(c - nv);
                }
                if i + 1 < nl {
                    nb.push(c + nv);
                }
                if j > 0 {
                    nb.push(c - 1);
                }
                if j + 1 < nv {
                    nb.push(c + 1);
                }
                for d in nb {
                    if !seen[d] && self.unstable[d / nv][d % nv] == Some(n) {
                        seen[d] = true;
                        stack.push(d);
                    }
                }
            }
            if members.len() < min_cells {
                continue;
            }
            let (si, sj) = members.iter().fold((0.0, 0.0), |(a, b), &c| {
                (a + (c / nv) as f64, b + (c % nv) as f64)
            });
            let (ci, cj) = (si / members.len() as f64, sj / members.len() as f64);
            let best = members
                .iter()
                .copied()
                .min_by(|&x, &y| {
                    let dx = ((x / nv) as f64 - ci).powi(2) + ((x % nv) as f64 - cj).powi(2);
                    let dy = ((y / nv) as f64 - ci).powi(2) + ((y % nv) as f64 - cj).powi(2);
                    dx.total_cmp(&dy)
                })
                .unwrap_or(start);
            out.push(CountRegion {
                unstable: n,
                cells: members.len(),
                label_at: (self.v_axis[best % nv], self.l_axis[best / nv]),
            });
        }
        out
    }
}
