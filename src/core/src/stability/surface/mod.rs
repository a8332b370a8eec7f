//! Stability boundary surfaces in a three-parameter space (V, L, p) (seed Figs 4.5, 5.8): the
//! D-subdivision curves (4.50)–(4.51) of the (V, L) plane traced at n values of a third parameter
//! p (ζ, Σ, K, B or κ) and stitched into triangle meshes, one for the Hopf surfaces (a pair ±iω on
//! the imaginary axis) and one for the saddle-node surfaces (λ = 0), every vertex a point of a
//! traced curve (on the exact boundary of its slice) with its frequency ω; the unstable-root count
//! of each region between them from the slices' cells; and the rig's parameter surfaces of
//! sec. 5.3 ((4.76)–(4.78), (5.1)) with their intersections, the boundaries of the Fig 5.9 charts.
//!
//! - [`spec`]: what is computed ([`SurfaceSpec`]), checked into a [`SurfaceError`];
//! - [`slice`]: one slice's curves, scanned or continued from the previous slice;
//! - [`stitch`]: two neighbouring slices' curves joined into strips;
//! - [`mesh`]: the meshes and their contours (sections, intersections);
//! - [`counts`]: the regions' counts;
//! - [`rig`]: the rig's parameter surfaces;
//! - [`builder`]: the whole, one slice per step, reported as updates.

pub mod builder;
pub mod counts;
pub mod error;
pub mod mesh;
pub mod rig;
pub mod slice;
pub mod spec;
pub mod stitch;
pub mod third;

pub use builder::{MeshPiece, SurfaceBuilder, SurfaceUpdate, Surfaces, surfaces};
pub use counts::{CountSlice, SurfaceCounts, SurfaceRegion};
pub use error::SurfaceError;
pub use mesh::{MeshPoint, SurfaceMesh};
pub use rig::{ParameterSurface, RigCrossing, RigSurfaceSpec};
pub use slice::SurfaceSlice;
pub use spec::{MAX_SLICES, SurfaceSpec};
pub use third::ThirdParam;
