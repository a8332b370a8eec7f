//! The boundary surfaces of the current model over (V, L, p) (issue 22, Figs 4.5 and 5.8): the
//! core's [`SurfaceBuilder`] (one slice per step, its D-subdivision curves continued from the
//! previous slice and stitched into the meshes) as one task of the worker pool, its updates applied
//! as they stream in, so the first slices show at once; stepped here under the frame budget where
//! the page has no workers; restarted when the model, the window or the settings change.
//!
//! [`SurfaceBuilder`]: crate::stability::surface::SurfaceBuilder

use crate::app::state::explorer_state::ExplorerState;
use crate::app::state::surface_state::SurfaceSettings;
use crate::app::tasks::{JobTasks, PoolJob};
use crate::job::{Task, TaskOutput};
use crate::stability::surface::{RigSurfaceSpec, SurfaceSpec, Surfaces};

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
    /// Its tasks, their figures (busy time, longest step, wall time) and its error.
    pub tasks: JobTasks,
    /// The surfaces so far.
    pub surfaces: Option<Surfaces>,
    /// Bumped whenever `surfaces` changes (the view rebuilds its scene then, not every frame).
    pub generation: u64,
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
                self.tasks =
                    JobTasks::start("Boundary surfaces", vec![Task::Surface(Box::new(spec))]);
            }
            Err(e) => self.tasks = JobTasks::failed("Boundary surfaces", e),
        }
    }

    /// Slices traced so far, of all.
    pub fn progress(&self) -> (usize, usize) {
        self.surfaces
            .as_ref()
            .map_or((0, 0), |s| (s.slices.len(), s.values.len()))
    }
}

impl PoolJob for SurfaceJob {
    fn tasks(&self) -> &JobTasks {
        &self.tasks
    }

    fn tasks_mut(&mut self) -> &mut JobTasks {
        &mut self.tasks
    }

    fn apply(&mut self, out: Vec<(usize, TaskOutput)>) {
        for (_, o) in out {
            if let (TaskOutput::Surface(u), Some(s)) = (o, self.surfaces.as_mut()) {
                s.apply(*u);
                self.generation += 1;
            }
        }
    }
}
