//! The rig's parameter surfaces in (V, L, ζ) (sec. 5.3, Fig 5.8) and their intersections with
//! the boundary surfaces (the thick curves of Fig 5.8, the boundaries of the Fig 5.9 charts).
//!
//! Every caster length l and belt speed v of the Table 5.4 rig is a point of the steer model's
//! space through (4.76)–(4.78) with J_A(l) = 0.1561 + 2.539 (0.036 + l)² + J_A+ (5.1): L = l/a,
//! ζ(l) = (2ba³S + b_t)/(2ω_n J_A), V = v/(2aω_n(l)), and Σ, K, B fixed. ζ depends on l alone, so
//! the surface is ζ = ζ_rig(L) over the strip 0 ≤ V ≤ v_max/(2aω_n(L)). Its intersection with a
//! boundary surface is the zero set of g = ζ − ζ_rig(L) on the boundary mesh (a contour of the
//! triangles), each of whose points is then put on the exact boundary along its rig row (L fixed,
//! ζ = ζ_rig(L), Newton in (V, ω), [`correct_on_row`]): the row crossings of the Fig 5.9 chart,
//! found from the meshes.

use super::error::SurfaceError;
use super::mesh::SurfaceMesh;
use super::third::ThirdParam;
use crate::model::presets::{Presets, Rig};
use crate::model::{ModelKind, ModelParams};
use crate::stability::boundary::{BoundaryKind, BoundaryPoint, BoundarySpec, correct_on_row};
use crate::stability::plane::DimensionalPlane;
use serde::{Deserialize, Serialize};

/// Most parameter surfaces in one computation.
pub const MAX_RIG_SURFACES: usize = 16;

/// Most mesh cells of a parameter surface per side.
pub const MAX_RIG_CELLS: usize = 400;

/// The rig's parameter surfaces to build and intersect.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigSurfaceSpec {
    /// Table 5.4 and (5.1).
    pub rig: Rig,
    /// The added inertias J_A+ [kg m²], one surface each.
    pub extra_inertia_kgm2: Vec<f64>,
    /// The belt speeds covered, v [m/s] (Fig 5.9: 0–4).
    pub speed_range_m_per_s: (f64, f64),
    /// The caster lengths covered, l [m] (Fig 5.9: 0–0.3).
    pub caster_range_m: (f64, f64),
    /// Mesh cells of each parameter surface (along v, along l).
    pub cells: (usize, usize),
}

/// One point of an intersection curve: on the exact boundary, on the rig's row.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct RigCrossing {
    /// V.
    #[serde(rename = "V")]
    pub v: f64,
    /// L = l/a.
    #[serde(rename = "L")]
    pub l: f64,
    /// ζ = ζ_rig(L).
    pub zeta: f64,
    /// The boundary's frequency ω (0 on a saddle-node surface).
    pub omega: f64,
    /// Hopf or saddle-node.
    pub kind: BoundaryKind,
    /// The belt speed v [m/s].
    pub speed_m_per_s: f64,
    /// The caster length l [m].
    pub caster_m: f64,
}

/// One parameter surface, its mesh and its intersections with the boundary surfaces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParameterSurface {
    /// J_A+ [kg m²].
    pub extra_inertia_kgm2: f64,
    /// Vertices (V, L, ζ) on a (v, l) grid, v fastest.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles (two per grid cell).
    pub triangles: Vec<[u32; 3]>,
    /// The intersection curves with the boundary surfaces, each point on the exact boundary.
    pub intersections: Vec<Vec<RigCrossing>>,
}

impl RigSurfaceSpec {
    /// Fig 5.9's window (v 0–4 m/s, l 0–0.3 m) for the given J_A+, 40 × 30 cells.
    pub fn fig_5_9(extra_inertia_kgm2: &[f64]) -> Self {
        RigSurfaceSpec {
            rig: Presets::get().rig,
            extra_inertia_kgm2: extra_inertia_kgm2.to_vec(),
            speed_range_m_per_s: (0.0, 4.0),
            caster_range_m: (0.0, 0.3),
            cells: (40, 30),
        }
    }

    /// The rig's (v, l) plane at J_A+ (the steer model).
    pub fn plane(&self, extra_inertia_kgm2: f64) -> DimensionalPlane {
        DimensionalPlane::Rig {
            rig: self.rig,
            extra_inertia_kgm2,
            kind: ModelKind::Steer,
        }
    }

    /// The steer model at the rig's Σ, K, B (the same for every l and J_A+, Table 5.4); its V,
    /// L and ζ are those of v = 1 m/s at the middle caster length with J_A+ = 0.
    pub fn base(&self) -> ModelParams {
        let l = 0.5 * (self.caster_range_m.0 + self.caster_range_m.1);
        let a = self.rig.half_contact_m;
        self.plane(0.0)
            .params_at(1.0, if l.abs() > 1e-9 { l } else { a })
            .unwrap_or_else(|_| ModelParams::new(ModelKind::Steer))
    }

    /// Checks the spec, and that the surfaces it meets are the rig's: the steer model with ζ as
    /// the third axis and the rig's Σ, K, B.
    pub fn check_against(&self, base: &ModelParams, third: ThirdParam) -> Result<(), SurfaceError> {
        let n = self.extra_inertia_kgm2.len();
        if n == 0 || n > MAX_RIG_SURFACES {
            return Err(SurfaceError::Rig(format!(
                "{n} added inertias J_A+: the rig's parameter surfaces take 1 to {MAX_RIG_SURFACES}"
            )));
        }
        for &j in &self.extra_inertia_kgm2 {
            if !(j.is_finite() && (0.0..=1e3).contains(&j)) {
                return Err(SurfaceError::Rig(format!(
                    "J_A+ = {j} kg m²: the added inertia must be in [0, 1000]"
                )));
            }
        }
        let (v0, v1) = self.speed_range_m_per_s;
        let (l0, l1) = self.caster_range_m;
        if !(v0.is_finite() && v1.is_finite() && v0 >= 0.0 && v1 > v0 && v1 <= 100.0) {
            return Err(SurfaceError::Rig(format!(
                "the rig's speeds [{v0}, {v1}] m/s: need 0 ≤ v-min < v-max ≤ 100"
            )));
        }
        if !(l0.is_finite() && l1.is_finite() && l1 > l0 && l0 >= -1.0 && l1 <= 1.0) {
            return Err(SurfaceError::Rig(format!(
                "the rig's caster lengths [{l0}, {l1}] m: need −1 ≤ l-min < l-max ≤ 1"
            )));
        }
        let (cv, cl) = self.cells;
        if !((1..=MAX_RIG_CELLS).contains(&cv) && (1..=MAX_RIG_CELLS).contains(&cl)) {
            return Err(SurfaceError::Rig(format!(
                "{cv} × {cl} parameter-surface cells: 1 to {MAX_RIG_CELLS} a side"
            )));
        }
        let rig = self.base();
        let same = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + x.abs().max(y.abs()));
        if base.kind != ModelKind::Steer
            || third != ThirdParam::Zeta
            || !same(base.sigma, rig.sigma)
            || !same(base.k, rig.k)
            || !same(base.b, rig.b)
        {
            return Err(SurfaceError::Rig(format!(
                "the rig's parameter surfaces live in the steer model's (V, L, zeta) space at the rig's \
                 Sigma = {:.4}, K = {}, B = {:.2} (Table 5.4), not the {} model's with {third} as third axis",
                rig.sigma,
                rig.k,
                rig.b,
                base.kind.name()
            )));
        }
        for &j in &self.extra_inertia_kgm2 {
            for l in [l0, l1] {
                self.plane(j).params_at(1.0, l)?;
            }
        }
        Ok(())
    }

    /// The parameter surface of J_A+ on the (v, l) grid, without intersections.
    pub fn surface(&self, extra_inertia_kgm2: f64) -> ParameterSurface {
        let plane = self.plane(extra_inertia_kgm2);
        let (cv, cl) = self.cells;
        let (v0, v1) = self.speed_range_m_per_s;
        let (l0, l1) = self.caster_range_m;
        let mut vertices = Vec::with_capacity((cv + 1) * (cl + 1));
        for j in 0..=cl {
            let l = l0 + (l1 - l0) * j as f64 / cl as f64;
            // V ∝ v along a row (4.78): the unit-speed point gives V per m/s, L and ζ
            let unit = plane.params_at(1.0, l).ok();
            for i in 0..=cv {
                let v = v0 + (v1 - v0) * i as f64 / cv as f64;
                vertices.push(unit.map_or([f64::NAN; 3], |u| [v * u.v, u.l, u.zeta]));
            }
        }
        let mut triangles = Vec::with_capacity(2 * cv * cl);
        let w = (cv + 1) as u32;
        for j in 0..cl as u32 {
            for i in 0..cv as u32 {
                let (a, b, c, d) = (
                    j * w + i,
                    j * w + i + 1,
                    (j + 1) * w + i,
                    (j + 1) * w + i + 1,
                );
                triangles.push([a, b, d]);
                triangles.push([a, d, c]);
            }
        }
        ParameterSurface {
            extra_inertia_kgm2,
            vertices,
            triangles,
            intersections: Vec::new(),
        }
    }

    /// The intersections of J_A+'s parameter surface with the boundary meshes: the contour
    /// ζ = ζ_rig(L) of each mesh, kept within the rig's (v, l) window, each point corrected onto
    /// the exact boundary along its row (`window`: the boundary surfaces' (V, L) window and
    /// ω_max). A point whose correction fails, or that lies outside the rig's window or below the
    /// accepted V ≥ 1e-4, splits its curve.
    pub fn intersections(
        &self,
        extra_inertia_kgm2: f64,
        meshes: &[SurfaceMesh],
        window: ((f64, f64), (f64, f64), f64),
    ) -> Vec<Vec<RigCrossing>> {
        let plane = self.plane(extra_inertia_kgm2);
        let a = self.rig.half_contact_m;
        let (v0, v1) = self.speed_range_m_per_s;
        let (l0, l1) = self.caster_range_m;
        let (v_range, l_range, omega_max) = window;
        let unit = |big_l: f64| plane.params_at(1.0, big_l * a).ok();
        let v_floor = crate::model::params::range("V").map_or(0.0, |r| r.min);
        let mut out = Vec::new();
        for mesh in meshes {
            let g = |x: &[f64; 3]| unit(x[1]).map_or(f64::NAN, |u| x[2] - u.zeta);
            for curve in mesh.contour(g) {
                let mut run: Vec<RigCrossing> = Vec::new();
                for q in curve {
                    let c = unit(q.l).and_then(|u| {
                        let spec = BoundarySpec {
                            omega_max,
                            ..BoundarySpec::new(u, v_range, l_range)
                        };
                        let approx = BoundaryPoint {
                            v: q.v,
                            l: q.l,
                            omega: if mesh.kind == BoundaryKind::SaddleNode {
                                0.0
                            } else {
                                q.omega
                            },
                        };
                        let exact = correct_on_row(&spec, &approx)?;
                        let speed = exact.v / u.v;
                        let caster = q.l * a;
                        // within the rig's window and the model's accepted V (≥ 1e-4: the
                        // crossings' frequencies grow like 1/V below it, (4.53))
                        let inside = speed >= v0
                            && speed <= v1
                            && caster >= l0
                            && caster <= l1
                            && exact.v >= v_floor;
                        inside.then_some(RigCrossing {
                            v: exact.v,
                            l: exact.l,
                            zeta: u.zeta,
                            omega: exact.omega,
                            kind: mesh.kind,
                            speed_m_per_s: speed,
                            caster_m: caster,
                        })
                    });
                    match c {
                        Some(c) => run.push(c),
                        None if run.len() >= 2 => out.push(std::mem::take(&mut run)),
                        None => run.clear(),
                    }
                }
                if run.len() >= 2 {
                    out.push(run);
                }
            }
        }
        out
    }
}
