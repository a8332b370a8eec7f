//! A [`Task`] being worked on, one bounded step at a time, wherever it runs: a page worker steps
//! it between the messages it listens to (so a cancel gets in within one step) and posts its
//! [`TaskRun::report`] as the task's partial result; a native thread does the same; the UI
//! thread, where there is no pool, steps it under its frame budget. Whatever runs it, the same
//! code computes the same numbers.

use super::analyses::{
    RigidBranchesRun, SweepLegPiece, SweepPartTask, TyreBranchesRun, start_fold_part,
};
use super::boundary_tasks::{CrossingRowsRun, trace_boundaries, validate_boundaries};
use super::sense_tasks::{BautinRun, MarksRun, ZoneBranchRun};
use super::{
    ChartBandJob, Job, JobError, Progress, SensePointTask, SenseResult, SweepPlan, SweepPlanTask,
    Task, TaskOutput,
};
use crate::orbit::fold_chart::FoldPartJob;
use crate::orbit::rigid::RigidFamily;
use crate::sim::sweep::{SLICE_S, SweepBranch, SweepPartRun};
use crate::stability::boundary::{Boundaries, BoundarySpec};
use crate::stability::locus::RootLocus;

/// Steps a task may take before it is stopped ([`JobError::WorkBound`]); each step is itself
/// bounded (a chart row, one shooting residual, a second of simulated time).
pub const MAX_TASK_STEPS: usize = 1_000_000;

enum Run {
    ChartBand(ChartBandJob),
    Boundaries(Box<BoundarySpec>, Option<Option<Boundaries>>),
    CrossingRows(Box<CrossingRowsRun>),
    LocusBand(Box<RootLocus>),
    SenseMarks(Box<MarksRun>),
    Sense(Box<SensePointTask>, Option<SenseResult>),
    Bautin(Box<BautinRun>),
    ZoneBranch(Box<ZoneBranchRun>),
    SweepPart(Box<SweepPartRun>),
    SweepLeg(Box<SweepBranch>),
    SweepPlan(Box<SweepPlanTask>, Option<SweepPlan>),
    TyreBranches(Box<TyreBranchesRun>),
    FoldPart(Box<FoldPartJob<RigidFamily>>),
    RigidBranches(Box<RigidBranchesRun>),
    SlidingBranch(Box<super::SlidingBranchRun>),
    Surface(Box<super::SurfaceRun>),
}

/// A task under way.
pub struct TaskRun {
    run: Run,
    steps: usize,
    progress: Progress,
}

impl TaskRun {
    /// The run of a task, once its inputs check out.
    pub fn new(task: Task) -> Result<Self, JobError> {
        let run = match task {
            Task::ChartBand(band) => Run::ChartBand(ChartBandJob::new(band)?),
            Task::Boundaries(spec) => {
                validate_boundaries(&spec)?;
                Run::Boundaries(Box::new(spec), None)
            }
            Task::CrossingRows(t) => Run::CrossingRows(Box::new(CrossingRowsRun::start(t)?)),
            Task::LocusBand(t) => Run::LocusBand(Box::new(t.start()?)),
            Task::SenseMarks(t) => Run::SenseMarks(Box::new(MarksRun::start(t)?)),
            Task::Sense(t) => {
                t.validate()?;
                Run::Sense(Box::new(t), None)
            }
            Task::Bautin(t) => Run::Bautin(Box::new(BautinRun::start(t)?)),
            Task::ZoneBranch(t) => Run::ZoneBranch(Box::new(ZoneBranchRun::start(t)?)),
            Task::SweepPart(t) => Run::SweepPart(Box::new(SweepPartTask::start(&t)?)),
            Task::SweepLeg(t) => Run::SweepLeg(Box::new(t.start()?)),
            Task::SweepPlan(t) => {
                t.validate()?;
                Run::SweepPlan(Box::new(t), None)
            }
            Task::TyreBranches(t) => Run::TyreBranches(Box::new(t.start()?)),
            Task::FoldPart(t) => Run::FoldPart(Box::new(start_fold_part(t)?)),
            Task::RigidBranches(t) => Run::RigidBranches(Box::new(t.start()?)),
            Task::SlidingBranch(spec) => {
                Run::SlidingBranch(Box::new(super::SlidingBranchRun::start(spec)?))
            }
            Task::Surface(spec) => Run::Surface(Box::new(super::SurfaceRun::start(*spec)?)),
        };
        Ok(TaskRun {
            run,
            steps: 0,
            progress: Progress { done: 0, total: 1 },
        })
    }

    /// One bounded step; its progress (finished once every unit is done).
    pub fn step(&mut self) -> Result<Progress, JobError> {
        if self.progress.finished() {
            return Ok(self.progress);
        }
        if self.steps >= MAX_TASK_STEPS {
            return Err(JobError::WorkBound { steps: self.steps });
        }
        self.steps += 1;
        let (going, (done, total)) = match &mut self.run {
            Run::ChartBand(job) => {
                let p = job.step()?;
                (!p.finished(), (p.done, p.total))
            }
            Run::Boundaries(spec, out) => {
                *out = Some(trace_boundaries(spec));
                (false, (1, 1))
            }
            Run::CrossingRows(r) => (r.step(), r.progress()),
            Run::LocusBand(l) => {
                // one point (one eigenvalue problem)
                let _ = l.step();
                {
                    let done = l.points.len() + l.failed.len();
                    (!l.is_complete(), (done, done + l.remaining()))
                }
            }
            Run::SenseMarks(r) => {
                r.step()?;
                (false, (1, 1))
            }
            Run::Sense(t, out) => {
                // one point: a single bounded step (its Newton solves and branch are bounded)
                *out = Some(SenseResult::compute(&t.target, &t.mark));
                (false, (1, 1))
            }
            Run::Bautin(r) => (r.step(), r.progress()),
            Run::ZoneBranch(r) => (r.step(), r.progress()),
            Run::SweepPart(r) => (r.step(), r.progress()),
            Run::SweepLeg(b) => (b.step(SLICE_S), b.progress()),
            Run::SweepPlan(t, out) => {
                *out = Some(t.plan()?);
                (false, (1, 1))
            }
            Run::TyreBranches(r) => {
                let going = r.job.step();
                let (done, left) = r.job.progress();
                (going, (done, done + left))
            }
            Run::FoldPart(job) => {
                let going = job.step();
                let (done, left) = job.progress();
                (going, (done, done + left))
            }
            Run::RigidBranches(r) => {
                let going = r.job.step();
                let (done, left) = r.job.progress();
                (going, (done, done + left))
            }
            Run::SlidingBranch(r) => (r.step(), r.progress()),
            Run::Surface(r) => (r.step(), r.progress()),
        };
        self.progress = if going {
            Progress {
                done: done.min(total.saturating_sub(1)),
                total: total.max(1),
            }
        } else {
            Progress {
                done: total.max(1),
                total: total.max(1),
            }
        };
        Ok(self.progress)
    }

    /// How far it is.
    pub fn progress(&self) -> Progress {
        self.progress
    }

    /// Steps taken.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Its result so far (the whole result once finished). The branches report what is new
    /// since their last report ([`crate::orbit::branch_curve::BranchesUpdate`]), and so do the
    /// surfaces ([`crate::stability::surface::SurfaceUpdate`]); the others
    /// all they have.
    pub fn report(&mut self) -> TaskOutput {
        match &mut self.run {
            Run::ChartBand(job) => TaskOutput::ChartBand(job.output().clone()),
            Run::Boundaries(_, out) => TaskOutput::Boundaries(out.clone().flatten()),
            Run::CrossingRows(r) => TaskOutput::CrossingRows(r.report()),
            Run::LocusBand(l) => TaskOutput::LocusBand(super::locus_band::band_of(l)),
            Run::SenseMarks(r) => TaskOutput::SenseMarks(r.report()),
            Run::Sense(_, out) => TaskOutput::Sense(out.clone().unwrap_or_default()),
            Run::Bautin(r) => TaskOutput::Bautin(r.report()),
            Run::ZoneBranch(r) => TaskOutput::ZoneBranch(r.report()),
            Run::SweepPart(r) => TaskOutput::SweepPiece(r.piece()),
            Run::SweepPlan(_, out) => TaskOutput::SweepPlan(out.clone().unwrap_or_default()),
            Run::SweepLeg(b) => {
                let done = self.progress.finished();
                TaskOutput::SweepLeg(SweepLegPiece {
                    points: b.points().to_vec(),
                    done,
                    carry: if done { b.carry().cloned() } else { None },
                })
            }
            Run::TyreBranches(r) => TaskOutput::TyreBranches(r.update()),
            Run::FoldPart(job) => TaskOutput::FoldPart(job.report()),
            Run::RigidBranches(r) => TaskOutput::RigidBranches(Box::new(r.update())),
            Run::SlidingBranch(r) => TaskOutput::SlidingBranch(r.report()),
            Run::Surface(r) => TaskOutput::Surface(Box::new(r.report())),
        }
    }

    /// Works the task to its end (bounded) and gives its whole result.
    pub fn run_to_end(mut self) -> Result<TaskOutput, JobError> {
        while !self.step()?.finished() {}
        Ok(self.report())
    }
}
