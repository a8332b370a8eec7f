//! The boundary surfaces of the current model over (V, L, p) (issue 22, Figs 4.5 and 5.8): the
//! core's [`SurfaceBuilder`] (one slice per step, its D-subdivision curves continued from the
//! previous slice and stitched into the meshes) as one task of the worker pool, its updates applied
//! as they stream in, so the first slices show at once; stepped here under the frame budget where
//! the page has no workers; restarted when the model, the window or the settings change.
//!
//! [`SurfaceBuilder`]: crate::stability::surface::SurfaceBuilder

use crate::app::pool::WorkerPool;
use crate::app::state::explorer_state::ExplorerState;
use crate::app::state::surface_state::SurfaceSettings;
use crate::app::tasks::TaskGroup;
use crate::app::tasks::task_group::JobGroup;
use crate::job::{Report, Task, TaskOutput};
use crate::stability::surface::{RigSurfaceSpec, SurfaceSpec, Surfaces};
use web_time::Duration;

/// What the surfaces depend on: the settings and the model's parameters other than V, L and p.
#[derive(Clone, Debug, PartialEq)]
struct Key {
    settings: SurfaceSettings,
    base: crate::model::ModelParams,
    v_range: (f64, f64),
    l_range: (f64, f64),
}

/// The progressive surfaces of one key.
#[derive(Default)]
pub struct SurfaceJob {
    key: Option<Key>,
    group: Option<TaskGroup>,
    /// The surfaces so far.
    pub surfaces: Option<Surfaces>,
    /// Bumped whenever `surfaces` changes (the view rebuilds its scene then, not every frame).
    pub generation: u64,
    /// Why there are none, for a notice.
    pub error: Option<String>,
    /// Time spent in the steps, by a worker or here [s].
    pub busy_s: f64,
    /// Wall time from the restart to the end [s].
    pub finished_after_s: Option<f64>,
    /// Bumped on every restart.
    pub restarts: u64,
}

/// The core's spec of the page's surfaces: the model at the operating point's other parameters,
/// the chart's (V, L) window, the settings' third axis and slices; Fig 5.8's rig surfaces if asked.
pub fn page_spec(s: &SurfaceSettings, state: &ExplorerState) -> Result<SurfaceSpec, String> {
    s.check(state.params.kind)?;
    let mut spec = SurfaceSpec::new(
        state.params,
        s.third,
        s.range(),
        s.slices,
        state.window.v,
        state.window.l,
    );
    if s.rig {
        spec.rig = Some(RigSurfaceSpec::fig_5_9(
            &SurfaceSettings::RIG_EXTRA_INERTIAS_KGM2,
        ));
    }
    spec.validate().map_err(|e| e.to_string())?;
    Ok(spec)
}

impl SurfaceJob {
    /// Restarts for the state unless it already computes it; stops when the view is off.
    pub fn sync(&mut self, state: &ExplorerState) {
        let s = &state.surface;
        if !s.on {
            if self.key.is_some() {
                *self = SurfaceJob {
                    restarts: self.restarts,
                    generation: self.generation + 1,
                    ..SurfaceJob::default()
                };
            }
            return;
        }
        // V, L and the third parameter itself are the operating point's: they move the slice
        // plane and the point in the view, not the surfaces
        let base = s.third.with(&state.params.at(0.0, 0.0), 0.0);
        let key = Key {
            settings: s.clone(),
            base,
            v_range: state.window.v,
            l_range: state.window.l,
        };
        if self.key.as_ref() == Some(&key) {
            return;
        }
        *self = SurfaceJob {
            key: Some(key),
            restarts: self.restarts + 1,
            generation: self.generation + 1,
            ..SurfaceJob::default()
        };
        match page_spec(s, state) {
            Ok(spec) => {
                self.surfaces = Some(Surfaces::empty(spec.third));
                self.group = Some(TaskGroup::new(vec![Task::Surface(Box::new(spec))]));
            }
            Err(e) => self.error = Some(format!("Boundary surfaces: {e}")),
        }
    }

    /// Whether work remains.
    pub fn pending(&self) -> bool {
        self.group.tasks_pending()
    }

    /// Whether the pool's task `id` is this job's.
    pub fn owns(&self, id: u64) -> bool {
        self.group.owns_task(id)
    }

    /// Slices traced so far, of all.
    pub fn progress(&self) -> (usize, usize) {
        self.surfaces
            .as_ref()
            .map_or((0, 0), |s| (s.slices.len(), s.values.len()))
    }

    /// Hands the task to the pool where it has workers, else steps it here while `budget` is not
    /// spent; true while it needs frames here.
    pub fn advance(&mut self, budget: Duration, pool: &mut WorkerPool) -> bool {
        let (going, out) = self.group.advance_tasks(budget, pool);
        self.take(out);
        going
    }

    /// Takes the task's reports among the pool's.
    pub fn receive(&mut self, reports: &[Report], pool: &mut WorkerPool) {
        let out = self.group.receive_tasks(reports, pool);
        self.take(out);
    }

    fn take(&mut self, out: Vec<(usize, TaskOutput)>) {
        let Some(g) = self.group.as_ref() else {
            return;
        };
        self.busy_s = g.busy_s();
        self.finished_after_s = g.finished_after_s;
        if let Some(e) = g.errors().next() {
            self.error = Some(format!("Boundary surfaces: {e}"));
        }
        for (_, o) in out {
            if let (TaskOutput::Surface(u), Some(s)) = (o, self.surfaces.as_mut()) {
                s.apply(*u);
                self.generation += 1;
            }
        }
    }
}
