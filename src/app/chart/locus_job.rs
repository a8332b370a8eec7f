//! The root locus of the operating point's caster length (Figs 5.15–5.17): the core's
//! [`RootLocus`] in bands of [`LOCUS_BAND_POINTS`] points, tasks of the worker pool (issue 20;
//! stepped here a point at a time under the frame budget where the page has no workers), joined
//! in order as they come; restarted only when what it depends on changes (the chart's parameters
//! or window, the caster length), not when the operating point's speed moves (that only moves the
//! view's marker).

use crate::app::state::explorer_state::{ChartKey, ExplorerState};
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{LocusBand, LocusBandTask, Task, TaskOutput};
use crate::stability::Region;
use crate::stability::locus::{LocusLine, RootLocus};

/// Points along the speed axis.
pub const LOCUS_POINTS: usize = 80;
/// Roots kept per point (the seed's figures follow two or three).
pub const LOCUS_ROOTS: usize = 4;

/// Points per band (a task of the pool).
pub const LOCUS_BAND_POINTS: usize = 10;

/// Highest ω/ω_n searched (the seed's modal figures show f/f_n ≤ 1).
pub const LOCUS_F_OVER_FN_MAX: f64 = 2.0;

/// Largest |Im λ| searched: the CLI's 60 costs one point ≈ 20–100 ms in the page at the smallest
/// speeds (a 300-row generator); 20 keeps a point to a few ms and still holds f/f_n < 2 for
/// V > 0.1 (f/f_n = V Im λ), f/f_n < 1 for V > 0.05.
pub const LOCUS_IM_MAX: f64 = 20.0;

/// What a locus depends on: its line and its speed range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocusKey {
    /// The line (the rig's belt speed at l, or V at L).
    pub line: LocusLine,
    /// Speed range (m/s on the rig, V otherwise).
    pub range: (f64, f64),
}

impl LocusKey {
    /// The key of the state's chart at its operating point's caster length.
    pub fn of(state: &ExplorerState) -> LocusKey {
        let (line, w) = match state.chart_key() {
            ChartKey::Rig(r) => (
                LocusLine::PlaneSpeed {
                    plane: r.plane(),
                    caster_m: state.point_m().1,
                },
                r.v_m_per_s,
            ),
            ChartKey::Dimensionless(_, w) => (
                LocusLine::Speed {
                    // V runs: the key does not depend on it
                    base: state.params.at(1.0, state.params.l),
                },
                w.v,
            ),
        };
        // V = 0 is no point of the models: start a step in
        let step = (w.1 - w.0) / LOCUS_POINTS as f64;
        LocusKey {
            line,
            range: (w.0.max(0.0) + step, w.1),
        }
    }
}

/// The locus and the time it took.
pub struct LocusJob {
    key: LocusKey,
    /// The locus: its spec, and the bands' points so far joined in order.
    pub locus: RootLocus,
    /// Its bands' tasks, their figures (busy time, longest step) and error.
    pub tasks: JobTasks,
    bands: Vec<LocusBand>,
    /// Bumped when a point is added.
    pub generation: u64,
}

impl LocusJob {
    /// A job for the key (no point computed yet).
    pub fn new(key: LocusKey) -> Self {
        let locus = RootLocus::new(
            key.line,
            key.range.0,
            key.range.1,
            LOCUS_POINTS,
            LOCUS_ROOTS,
            Region {
                im_max: LOCUS_IM_MAX,
                ..Region::default()
            },
        )
        .up_to_frequency_ratio(LOCUS_F_OVER_FN_MAX);
        let tasks: Vec<Task> = (0..locus.n)
            .step_by(LOCUS_BAND_POINTS)
            .map(|first| {
                let end = (first + LOCUS_BAND_POINTS).min(locus.n);
                Task::LocusBand(LocusBandTask::of(&locus, first, end))
            })
            .collect();
        LocusJob {
            key,
            bands: vec![LocusBand::default(); tasks.len()],
            tasks: JobTasks::start("Root locus", tasks),
            locus,
            generation: 0,
        }
    }

    /// The key it computes.
    pub fn key(&self) -> &LocusKey {
        &self.key
    }

    /// Restarts the job if the state's key differs from its own; true if it did (the old
    /// bands' pool tasks are cancelled by the shell: they are no longer this job's).
    pub fn sync(&mut self, state: &ExplorerState) -> bool {
        let key = LocusKey::of(state);
        if key != self.key {
            *self = LocusJob::new(key);
            true
        } else {
            false
        }
    }

    /// Points computed or failed.
    pub fn done(&self) -> usize {
        self.bands
            .iter()
            .map(|b| b.points.len() + b.failed.len())
            .sum()
    }

    /// Whether every band has ended.
    pub fn is_complete(&self) -> bool {
        !self.tasks.pending()
    }

    /// Share of the points done (0..1).
    pub fn progress(&self) -> f32 {
        self.done() as f32 / self.locus.n.max(1) as f32
    }
}

impl PoolJob for LocusJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        let mut changed = false;
        for (k, o) in out {
            if let (TaskOutput::LocusBand(b), Some(band)) = (o, self.bands.get_mut(k)) {
                *band = b;
                changed = true;
            }
        }
        if changed {
            self.locus.points = self.bands.iter().flat_map(|b| b.points.clone()).collect();
            self.generation += 1;
        }
    }
}
