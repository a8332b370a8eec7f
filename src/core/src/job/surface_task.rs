//! The boundary surfaces of Figs 4.5 and 5.8 as a task: the page runs a
//! [`SurfaceBuilder`] in a worker, one slice per step, and draws each report's new slices and
//! strips as they come ([`Surfaces::apply`](crate::stability::surface::Surfaces::apply) puts
//! the reports together).

use super::JobError;
use crate::stability::surface::{SurfaceBuilder, SurfaceSpec, SurfaceUpdate};

/// The stack stepped a slice at a time.
pub struct SurfaceRun {
    builder: SurfaceBuilder,
}

impl SurfaceRun {
    /// The run of `spec`, once it checks out (a typed [`SurfaceError`] as bad input).
    ///
    /// [`SurfaceError`]: crate::stability::surface::SurfaceError
    pub fn start(spec: SurfaceSpec) -> Result<Self, JobError> {
        let builder = SurfaceBuilder::new(spec).map_err(|e| JobError::BadInput(e.to_string()))?;
        Ok(SurfaceRun { builder })
    }

    /// One slice (or the last step); false once done.
    pub fn step(&mut self) -> bool {
        self.builder.step()
    }

    /// (steps done, steps in all).
    pub fn progress(&self) -> (usize, usize) {
        self.builder.progress()
    }

    /// What is new since the last report (the first: everything so far).
    pub fn report(&mut self) -> SurfaceUpdate {
        self.builder.update()
    }
}
