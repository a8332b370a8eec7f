//! [`FoldChartJob`]: the fold chart of Fig 3.8 on one thread, a slice at a time: the plan's
//! parts ([`FoldChartPlan`]) stepped one after the other, joined as a pool joins them.

use super::chart::{FoldChart, FoldChartSpec};
use super::part::{FoldPart, FoldPartJob, FoldPartOutput};
use super::plan::{FoldChartPlan, FoldStage};
use crate::continuation::EvalError;
use crate::orbit::rigid::{RigidFamily, param};
use crate::orbit::study::StudyFamily;
use std::collections::VecDeque;

/// The Fig 3.8 chart, computed a slice at a time: columns of the first chart parameter (v),
/// each searched along the second (l).
pub struct FoldChartJob<F: StudyFamily = RigidFamily> {
    base: F,
    plane: (usize, usize),
    plan: FoldChartPlan,
    /// The current stage's parts not yet started.
    parts: VecDeque<FoldPart>,
    running: Option<FoldPartJob<F>>,
    /// The current stage's finished parts' outputs.
    outputs: Vec<FoldPartOutput>,
    done_units: usize,
}

impl FoldChartJob<RigidFamily> {
    /// A job for `spec` on the rigid wheel (rejected with the accepted ranges if out of range).
    pub fn new(spec: FoldChartSpec) -> Result<Self, EvalError> {
        let base = spec.validate()?;
        Ok(Self::with_family(base, (param::V, param::L), spec))
    }
}

impl<F: StudyFamily> FoldChartJob<F> {
    /// A job for the window of `spec` in the parameters `plane` = (v, l) of `base`.
    pub fn with_family(base: F, plane: (usize, usize), spec: FoldChartSpec) -> Self {
        let plan = FoldChartPlan::new(spec, plane);
        FoldChartJob {
            base,
            plane,
            parts: plan.parts().into(),
            plan,
            running: None,
            outputs: Vec::new(),
            done_units: 0,
        }
    }

    /// Whether everything is computed.
    pub fn done(&self) -> bool {
        self.plan.stage() == FoldStage::Done
    }

    /// Whether the Hopf boundary and the fold curves are complete (only the bistable region's
    /// columns may be left).
    pub fn folds_done(&self) -> bool {
        matches!(self.plan.stage(), FoldStage::Region | FoldStage::Done)
    }

    /// Work units done so far and a rough count of those left (for a progress bar).
    pub fn progress(&self) -> (usize, usize) {
        let running = self.running.as_ref().map_or(0, |r| r.progress().1);
        let left = running + 4 * self.parts.len() + self.plan.steps_after();
        (self.done_units, if self.done() { 0 } else { left.max(1) })
    }

    /// The chart of the finished stages.
    pub fn chart(&self) -> &FoldChart {
        self.plan.chart()
    }

    /// The chart, with the current stage's Hopf points and fold curves so far.
    pub fn chart_with_running(&self) -> FoldChart {
        let report = self.running.as_ref().map(FoldPartJob::report);
        self.plan
            .chart_with(self.outputs.iter().chain(report.as_ref()))
    }

    /// Runs to the end.
    pub fn run(mut self) -> FoldChart {
        while self.step() {}
        self.plan.chart().clone()
    }

    /// One slice of work (one Hopf column, one branch point, one simulation, one fold-curve point
    /// or one region column: a few milliseconds natively); `false` when done.
    pub fn step(&mut self) -> bool {
        if self.done() {
            return false;
        }
        let Some(run) = self.running.as_mut() else {
            match self.parts.pop_front() {
                Some(_) if self.plan.needless(self.outputs.len(), &self.outputs) => {
                    self.outputs.push(FoldPartOutput::default());
                }
                Some(part) => {
                    let spec = *self.plan.spec();
                    self.running =
                        Some(FoldPartJob::new(self.base.clone(), self.plane, spec, part));
                }
                None => {
                    self.plan.finish_stage(std::mem::take(&mut self.outputs));
                    self.parts = self.plan.parts().into();
                }
            }
            return true;
        };
        self.done_units += 1;
        if !run.step() {
            self.outputs.push(run.output().clone());
            self.running = None;
        }
        true
    }
}
