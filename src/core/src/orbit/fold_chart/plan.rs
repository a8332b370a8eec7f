//! [`FoldChartPlan`]: the fold chart of Fig 3.8 as three stages of independent parts (issue 20),
//! each stage's parts joined in their order once all are in, wherever they ran:
//!
//! 1. **seeds**: the Hopf boundary's columns and each seed column's cycles with their refined
//!    folds (the seed columns handed out from the fastest speed down: the slowest first);
//! 2. **trace**: a fold curve from each of those folds, side by side, joined seed column by seed
//!    column: a curve whose fold lies on a curve joined before it is dropped (and on one thread
//!    not traced at all: [`FoldChartPlan::needless`]);
//! 3. **region**: the bistable region's columns, a few per part, each cut at the Hopf boundary and
//!    the fold curves.

use super::chart::{FoldChart, FoldChartSpec};
use super::part::{FoldPart, FoldPartOutput, column_v, on_curves};
use crate::orbit::bistable::{column_crossings, stack_columns};
use crate::orbit::fold::FoldCurve;
use crate::orbit::fold::FoldPoint;

/// Columns of the bistable region per part (Fig 3.8's 40 columns: 8 parts).
pub const REGION_PART_COLUMNS: usize = 5;

/// Where a fold chart is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FoldStage {
    /// The Hopf boundary and the seed columns' folds.
    Seeds,
    /// The fold curves.
    Trace,
    /// The bistable region.
    Region,
    /// Finished.
    Done,
}

/// A fold chart's stages, with what the finished ones found.
#[derive(Clone, Debug)]
pub struct FoldChartPlan {
    spec: FoldChartSpec,
    /// The chart's parameters: (the columns' v, the rows' l).
    plane: (usize, usize),
    stage: FoldStage,
    chart: FoldChart,
    hopf_by_column: Vec<Vec<f64>>,
    fold_points: Vec<FoldPoint>,
    columns: Vec<Vec<(f64, f64)>>,
}

impl FoldChartPlan {
    /// The plan of `spec`'s chart in the family's parameters `plane` = (v, l).
    pub fn new(spec: FoldChartSpec, plane: (usize, usize)) -> Self {
        FoldChartPlan {
            spec,
            plane,
            stage: FoldStage::Seeds,
            chart: FoldChart::default(),
            hopf_by_column: vec![Vec::new(); spec.columns],
            fold_points: Vec::new(),
            columns: vec![Vec::new(); spec.columns],
        }
    }

    /// The chart's window.
    pub fn spec(&self) -> &FoldChartSpec {
        &self.spec
    }

    /// The current stage.
    pub fn stage(&self) -> FoldStage {
        self.stage
    }

    /// The current stage's parts, in the order their outputs are joined.
    pub fn parts(&self) -> Vec<FoldPart> {
        let n = self.spec.columns;
        match self.stage {
            FoldStage::Seeds => std::iter::once(FoldPart::Hopf { from: 0, to: n })
                .chain(
                    (0..self.spec.seed_columns)
                        .rev()
                        .map(|column| FoldPart::Seed { column }),
                )
                .collect(),
            FoldStage::Trace => self
                .fold_points
                .iter()
                .map(|p| FoldPart::Trace {
                    points: vec![p.clone()],
                })
                .collect(),
            FoldStage::Region => (0..n)
                .step_by(REGION_PART_COLUMNS)
                .map(|from| {
                    let to = (from + REGION_PART_COLUMNS).min(n);
                    FoldPart::Region {
                        from,
                        to,
                        cuts: (from..to).map(|j| self.cuts(j)).collect(),
                    }
                })
                .collect(),
            FoldStage::Done => Vec::new(),
        }
    }

    /// Column j's cuts in l: its Hopf points, then where the fold curves cross it.
    fn cuts(&self, j: usize) -> Vec<f64> {
        let (pv, pl) = self.plane;
        let v = column_v(&self.spec, j);
        let mut cuts = self.hopf_by_column[j].clone();
        for c in &self.chart.folds {
            let pts: Vec<[f64; 2]> = c
                .points
                .iter()
                .map(|p| [p.params[pv], p.params[pl]])
                .collect();
            cuts.extend(column_crossings(&pts, v));
        }
        cuts
    }

    /// Joins the current stage's outputs (one per part of [`Self::parts`], in order) and moves to
    /// the next stage.
    pub fn finish_stage(&mut self, outputs: Vec<FoldPartOutput>) {
        for o in &outputs {
            self.chart.notes.extend(o.notes.iter().cloned());
        }
        self.stage = match self.stage {
            FoldStage::Seeds => {
                // the Hopf part, then the seed columns from the fastest down: joined from the slowest
                let mut outputs = outputs.into_iter();
                if let Some(o) = outputs.next() {
                    for (j, m) in o.hopf {
                        if let Some(col) = self.hopf_by_column.get_mut(j) {
                            col.push(m.l_m);
                        }
                        self.chart.hopf.push(m);
                    }
                }
                for o in outputs.rev() {
                    self.fold_points.extend(o.fold_points);
                }
                if self.fold_points.is_empty() {
                    FoldStage::Region
                } else {
                    FoldStage::Trace
                }
            }
            FoldStage::Trace => {
                self.chart.folds = self.joined_curves(&outputs);
                FoldStage::Region
            }
            FoldStage::Region => {
                for (j, c) in outputs.into_iter().flat_map(|o| o.columns) {
                    if let Some(col) = self.columns.get_mut(j) {
                        *col = c;
                    }
                }
                let xs: Vec<f64> = (0..self.spec.columns)
                    .map(|j| column_v(&self.spec, j))
                    .collect();
                self.chart.bistable = stack_columns(&xs, &self.columns)
                    .into_iter()
                    .filter(|p| p.0.len() >= 4 && p.area() > 0.0)
                    .collect();
                FoldStage::Done
            }
            FoldStage::Done => FoldStage::Done,
        };
    }

    /// The trace stage's curves joined in order: each part's unless its fold lies on a curve
    /// joined before.
    fn joined_curves(&self, outputs: &[FoldPartOutput]) -> Vec<FoldCurve> {
        let mut curves = Vec::new();
        for (fp, o) in self.fold_points.iter().zip(outputs) {
            if !on_curves(&curves, fp, &self.spec, self.plane) {
                curves.extend(o.folds.iter().cloned());
            }
        }
        curves
    }

    /// Whether the current stage's part `k` can be left out, given the outputs of the parts before
    /// it (`before`, in order): in the trace stage, a fold on a curve joined before (its output is
    /// dropped in the join, so a single thread need not trace it).
    pub fn needless(&self, k: usize, before: &[FoldPartOutput]) -> bool {
        self.stage == FoldStage::Trace
            && self.fold_points.get(k).is_some_and(|fp| {
                on_curves(&self.joined_curves(before), fp, &self.spec, self.plane)
            })
    }

    /// The chart of the finished stages.
    pub fn chart(&self) -> &FoldChart {
        &self.chart
    }

    /// The chart with the current stage's outputs so far (the Hopf points and the fold curves
    /// being traced).
    pub fn chart_with<'a>(
        &self,
        running: impl IntoIterator<Item = &'a FoldPartOutput>,
    ) -> FoldChart {
        let mut c = self.chart.clone();
        for o in running {
            c.hopf.extend(o.hopf.iter().map(|(_, m)| *m));
            c.folds.extend(o.folds.iter().cloned());
        }
        c
    }

    /// A rough count of the steps of the stages after the current one (for a progress bar).
    pub fn steps_after(&self) -> usize {
        match self.stage {
            FoldStage::Seeds => 2 * self.spec.columns,
            FoldStage::Trace => self.spec.columns,
            FoldStage::Region | FoldStage::Done => 0,
        }
    }
}
