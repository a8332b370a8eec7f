//! The unstable-root count of each region between the surfaces: every slice's cells counted
//! exactly by the argument principle ([`StabilityChart`], sec. 4.5's criterion), and the
//! regions as the connected sets of equal count across the stack (cells of one slice joined to
//! their four neighbours and to the same cell of the neighbouring slices).

use crate::model::{ModelParams, ParamError};
use crate::stability::chart::{ChartSpec, StabilityChart};
use serde::{Deserialize, Serialize};

/// The counts of one slice's cells: `unstable[row of L][column of V]`, `None` on a boundary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CountSlice {
    /// The slice's index in the stack.
    pub index: usize,
    /// Unstable roots per cell.
    pub unstable: Vec<Vec<Option<u16>>>,
}

/// A connected region of equal unstable-root count in (V, L, p).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct SurfaceRegion {
    /// Unstable roots in the region (0: stable).
    pub unstable: u16,
    /// Cells in it, over all slices.
    pub cells: usize,
    /// A cell of the region nearest its centroid (V, L, p): where a label can go.
    pub label_at: [f64; 3],
    /// The first and the last slice it reaches.
    pub slices: (usize, usize),
}

/// The count grid of a stack: cell centres (as [`ChartSpec`]'s) and the slices counted so far.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SurfaceCounts {
    /// V of each column.
    #[serde(rename = "V")]
    pub v: Vec<f64>,
    /// L of each row.
    #[serde(rename = "L")]
    pub l: Vec<f64>,
    /// The slices' counts, in the order counted.
    pub slices: Vec<CountSlice>,
}

/// The chart of one slice's cells.
fn chart_spec(
    base: ModelParams,
    v_range: (f64, f64),
    l_range: (f64, f64),
    cells: (usize, usize),
) -> ChartSpec {
    ChartSpec {
        base,
        v_range,
        l_range,
        n_v: cells.0,
        n_l: cells.1,
    }
}

impl SurfaceCounts {
    /// An empty grid of `cells` (n_V, n_L) over the window.
    pub fn new(v_range: (f64, f64), l_range: (f64, f64), cells: (usize, usize)) -> Self {
        if cells.0 == 0 || cells.1 == 0 {
            return SurfaceCounts::default();
        }
        let spec = chart_spec(
            ModelParams::new(crate::model::ModelKind::Brush),
            v_range,
            l_range,
            cells,
        );
        SurfaceCounts {
            v: spec.v_axis(),
            l: spec.l_axis(),
            slices: Vec::new(),
        }
    }

    /// The exact counts of one slice (parameters `base`, V and L from the grid).
    pub fn count_slice(
        index: usize,
        base: ModelParams,
        v_range: (f64, f64),
        l_range: (f64, f64),
        cells: (usize, usize),
    ) -> Result<CountSlice, ParamError> {
        let chart = StabilityChart::new(&chart_spec(base, v_range, l_range, cells))?.compute_all();
        Ok(CountSlice {
            index,
            unstable: chart.unstable,
        })
    }

    /// The connected regions of equal count with at least `min_cells` cells; `p` gives each
    /// slice index's parameter value.
    pub fn regions(&self, p: &[f64], min_cells: usize) -> Vec<SurfaceRegion> {
        let (nv, nl) = (self.v.len(), self.l.len());
        let mut slices: Vec<&CountSlice> = self
            .slices
            .iter()
            .filter(|s| s.unstable.len() == nl && s.unstable.iter().all(|r| r.len() == nv))
            .collect();
        slices.sort_by_key(|s| s.index);
        let ns = slices.len();
        let per = nv * nl;
        let at = |c: usize| slices[c / per].unstable[(c % per) / nv][c % nv];
        let mut seen = vec![false; ns * per];
        let mut out = Vec::new();
        for start in 0..ns * per {
            let Some(n) = at(start) else { continue };
            if seen[start] {
                continue;
            }
            seen[start] = true;
            let mut stack = vec![start];
            let mut members = Vec::new();
            // bounded: each cell enters the stack once
            while let Some(c) = stack.pop() {
                members.push(c);
                let (k, i, j) = (c / per, (c % per) / nv, c % nv);
                let mut nb = Vec::with_capacity(6);
                if j > 0 {
                    nb.push(c - 1);
                }
                if j + 1 < nv {
                    nb.push(c + 1);
                }
                if i > 0 {
                    nb.push(c - nv);
                }
                if i + 1 < nl {
                    nb.push(c + nv);
                }
                // the same cell of the neighbouring slices counted (adjacent indices)
                if k > 0 && slices[k - 1].index + 1 == slices[k].index {
                    nb.push(c - per);
                }
                if k + 1 < ns && slices[k].index + 1 == slices[k + 1].index {
                    nb.push(c + per);
                }
                for d in nb {
                    if !seen[d] && at(d) == Some(n) {
                        seen[d] = true;
                        stack.push(d);
                    }
                }
            }
            if members.len() < min_cells {
                continue;
            }
            let m = members.len() as f64;
            let centre = members.iter().fold([0.0; 3], |s, &c| {
                [
                    s[0] + (c % nv) as f64 / m,
                    s[1] + ((c % per) / nv) as f64 / m,
                    s[2] + (c / per) as f64 / m,
                ]
            });
            let d2 = |c: usize| {
                ((c % nv) as f64 - centre[0]).powi(2)
                    + (((c % per) / nv) as f64 - centre[1]).powi(2)
                    + ((c / per) as f64 - centre[2]).powi(2)
            };
            let best = members
                .iter()
                .copied()
                .min_by(|&x, &y| d2(x).total_cmp(&d2(y)))
                .unwrap_or(start);
            let (first, last) = members.iter().fold((usize::MAX, 0), |(f, l), &c| {
                let s = slices[c / per].index;
                (f.min(s), l.max(s))
            });
            let index = slices[best / per].index;
            out.push(SurfaceRegion {
                unstable: n,
                cells: members.len(),
                label_at: [
                    self.v[best % nv],
                    self.l[(best % per) / nv],
                    p.get(index).copied().unwrap_or(f64::NAN),
                ],
                slices: (first, last),
            });
        }
        out
    }
}
