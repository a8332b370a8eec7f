//! `shimmy surface`.

use super::common::PointParams;
use crate::stability::surface::{SurfaceRegion, ThirdParam};
use schemars::JsonSchema;
use serde::Serialize;

/// The boundary surfaces in (V, L, p) (Figs 4.5, 5.8) and, with `--preset rig --JA-plus`, the
/// rig's parameter surfaces and their intersections (Fig 5.8's thick curves, Fig 5.9's charts).
#[derive(Debug, Serialize, JsonSchema)]
pub struct SurfaceOutput {
    /// The model.
    pub model: &'static str,
    /// The point whose V, L and third parameter the stack varies.
    pub params: PointParams,
    /// The third axis (zeta, Sigma, K, B or kappa).
    pub third: ThirdParam,
    /// The number of slices n.
    pub slices: usize,
    /// The third parameter's value at each slice.
    pub values: Vec<f64>,
    /// The (V, L) window: [V-min, V-max, L-min, L-max].
    pub window: [f64; 4],
    /// The largest traced dimensionless frequency ω.
    pub omega_max: f64,
    /// One mesh per kind of boundary that the window holds.
    pub surfaces: Vec<SurfaceMeshOut>,
    /// The regions between the surfaces with their unstable-root counts (from the slices' cells).
    pub regions: Vec<SurfaceRegion>,
    /// The rig's parameter surfaces, one per --JA-plus.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parameter_surfaces: Option<Vec<ParameterSurfaceOut>>,
    /// Every parameter surface's intersection curves, [V, L, zeta] per point, in --JA-plus order.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub intersections: Option<Vec<Vec<[f64; 3]>>>,
    /// What could not be computed on the way (a slice that failed).
    pub notes: Vec<String>,
}

/// The kind of a surface.
#[derive(Clone, Copy, Debug, Serialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum SurfaceKind {
    /// A pair ±iω crosses the imaginary axis.
    Hopf,
    /// A real root crosses at λ = 0.
    SaddleNode,
}

/// One boundary surface as a triangle mesh.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SurfaceMeshOut {
    /// hopf or saddle-node.
    pub kind: SurfaceKind,
    /// Vertices [V, L, p], each on the exact boundary of its slice.
    pub vertices: Vec<[f64; 3]>,
    /// The dimensionless frequency ω at each vertex (0 on a saddle-node surface).
    pub omega: Vec<f64>,
    /// Triangles [i, j, k] by vertex index.
    pub triangles: Vec<[u32; 3]>,
}

/// One of the rig's parameter surfaces.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ParameterSurfaceOut {
    /// The added inertia J_A+ [kg m²] of (5.1).
    #[serde(rename = "JA_plus")]
    pub ja_plus: f64,
    /// Vertices [V, L, zeta] of the rig's (v, l) grid (v fastest).
    pub vertices: Vec<[f64; 3]>,
    /// Triangles [i, j, k].
    pub triangles: Vec<[u32; 3]>,
    /// Its intersection curves with the boundary surfaces, [V, L, zeta] per point, each on the
    /// exact boundary along its rig row.
    pub intersections: Vec<Vec<[f64; 3]>>,
    /// The same curves in the rig's plane, [v m/s, l m] per point (the boundaries of Fig 5.9).
    pub intersections_m: Vec<Vec<[f64; 2]>>,
}
