//! The stack computed one slice per step: each step traces a slice ([`SurfaceSlice::trace`]),
//! adds its curves' points to the meshes, stitches them to the previous slice's
//! ([`super::stitch`]) and counts its cells ([`SurfaceCounts`]); a last step finds the regions and
//! the rig's parameter surfaces with their intersections. What is new since the last report
//! comes out as a [`SurfaceUpdate`], so a page draws the first slices at once and adds the rest
//! as they come; [`Surfaces::apply`] puts the updates together again.

use super::counts::{SurfaceCounts, SurfaceRegion};
use super::error::SurfaceError;
use super::mesh::SurfaceMesh;
use super::rig::ParameterSurface;
use super::slice::SurfaceSlice;
use super::spec::SurfaceSpec;
use super::stitch::{SliceCurve, stitch};
use super::third::ThirdParam;
use crate::stability::boundary::BoundaryKind;
use serde::{Deserialize, Serialize};

/// Smallest region of equal count reported [cells].
const MIN_REGION_CELLS: usize = 2;

/// New vertices and triangles of one mesh.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeshPiece {
    /// Which mesh.
    pub kind: BoundaryKind,
    /// Index of the first new vertex (the mesh's vertex count before).
    pub first_vertex: usize,
    /// The new vertices (V, L, p).
    pub vertices: Vec<[f64; 3]>,
    /// Their ω.
    pub omega: Vec<f64>,
    /// Index of the first new triangle.
    pub first_triangle: usize,
    /// The new triangles (indices into the whole mesh).
    pub triangles: Vec<[u32; 3]>,
}

/// What is new since the last report (the first report: everything so far).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurfaceUpdate {
    /// The third axis.
    pub third: ThirdParam,
    /// Every slice's value of it.
    pub values: Vec<f64>,
    /// Slices traced so far.
    pub slices_done: usize,
    /// The slices traced since the last report.
    pub new_slices: Vec<SurfaceSlice>,
    /// The meshes' new parts.
    pub pieces: Vec<MeshPiece>,
    /// The count grid's axes and the slices counted since the last report.
    pub counts: SurfaceCounts,
    /// The regions between the surfaces with their counts (in the last report).
    pub regions: Vec<SurfaceRegion>,
    /// The rig's parameter surfaces with their intersections (in the last report).
    pub parameter_surfaces: Vec<ParameterSurface>,
    /// Every note so far (a slice that could not be traced).
    pub notes: Vec<String>,
    /// Whether this is the whole (the last report).
    pub done: bool,
}

/// The surfaces as they stand, from updates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Surfaces {
    /// The third axis.
    pub third: ThirdParam,
    /// Every slice's value of it.
    pub values: Vec<f64>,
    /// The slices traced so far, in order.
    pub slices: Vec<SurfaceSlice>,
    /// The Hopf mesh and the saddle-node mesh.
    pub meshes: Vec<SurfaceMesh>,
    /// The counts of the slices' cells.
    pub counts: SurfaceCounts,
    /// The regions between the surfaces with their counts (once done).
    pub regions: Vec<SurfaceRegion>,
    /// The rig's parameter surfaces with their intersections (once done).
    pub parameter_surfaces: Vec<ParameterSurface>,
    /// What failed on the way.
    pub notes: Vec<String>,
    /// Whether every slice and the last step are done.
    pub done: bool,
}

impl Surfaces {
    /// Nothing yet, for the axis `third`.
    pub fn empty(third: ThirdParam) -> Self {
        Surfaces {
            third,
            values: Vec::new(),
            slices: Vec::new(),
            meshes: vec![
                SurfaceMesh::new(BoundaryKind::Hopf),
                SurfaceMesh::new(BoundaryKind::SaddleNode),
            ],
            counts: SurfaceCounts::default(),
            regions: Vec::new(),
            parameter_surfaces: Vec::new(),
            notes: Vec::new(),
            done: false,
        }
    }

    /// Applies an update: new slices and count slices appended (a slice reported again
    /// replaces its old self), each mesh piece put at its first vertex and first triangle (what
    /// stood there or after is replaced), regions, parameter surfaces and notes taken whole.
    pub fn apply(&mut self, u: SurfaceUpdate) {
        self.third = u.third;
        self.values = u.values;
        for s in u.new_slices {
            self.slices.retain(|x| x.index != s.index);
            self.slices.push(s);
        }
        self.slices.sort_by_key(|s| s.index);
        for piece in u.pieces {
            let mesh = match self.meshes.iter_mut().find(|m| m.kind == piece.kind) {
                Some(m) => m,
                None => {
                    self.meshes.push(SurfaceMesh::new(piece.kind));
                    let last = self.meshes.len() - 1;
                    &mut self.meshes[last]
                }
            };
            if piece.first_vertex <= mesh.vertices.len() {
                mesh.vertices.truncate(piece.first_vertex);
                mesh.omega.truncate(piece.first_vertex);
                mesh.vertices.extend(piece.vertices);
                mesh.omega.extend(piece.omega);
            }
            if piece.first_triangle <= mesh.triangles.len() {
                mesh.triangles.truncate(piece.first_triangle);
                mesh.triangles.extend(piece.triangles);
            }
        }
        if !u.counts.v.is_empty() {
            self.counts.v = u.counts.v;
            self.counts.l = u.counts.l;
        }
        for c in u.counts.slices {
            self.counts.slices.retain(|x| x.index != c.index);
            self.counts.slices.push(c);
        }
        if u.done {
            self.regions = u.regions;
            self.parameter_surfaces = u.parameter_surfaces;
        }
        self.notes = u.notes;
        self.done = u.done;
    }

    /// The mesh of `kind`.
    pub fn mesh(&self, kind: BoundaryKind) -> Option<&SurfaceMesh> {
        self.meshes.iter().find(|m| m.kind == kind)
    }
}

/// How far each part has been reported.
#[derive(Clone, Copy, Debug, Default)]
struct Reported {
    slices: usize,
    vertices: [usize; 2],
    triangles: [usize; 2],
    counts: usize,
}

/// The stack being computed (see the module docs).
pub struct SurfaceBuilder {
    spec: SurfaceSpec,
    whole: Surfaces,
    /// The last slice's curves as the stitcher sees them.
    previous: Vec<SliceCurve>,
    reported: Reported,
}

fn mesh_index(kind: BoundaryKind) -> usize {
    match kind {
        BoundaryKind::Hopf => 0,
        BoundaryKind::SaddleNode => 1,
    }
}

impl SurfaceBuilder {
    /// The computation of a checked spec.
    pub fn new(spec: SurfaceSpec) -> Result<Self, SurfaceError> {
        spec.validate()?;
        let mut whole = Surfaces::empty(spec.third);
        whole.values = spec.values();
        whole.counts = SurfaceCounts::new(spec.v_range, spec.l_range, spec.count_cells);
        Ok(SurfaceBuilder {
            spec,
            whole,
            previous: Vec::new(),
            reported: Reported::default(),
        })
    }

    /// The spec.
    pub fn spec(&self) -> &SurfaceSpec {
        &self.spec
    }

    /// Whether every step is done.
    pub fn done(&self) -> bool {
        self.whole.done
    }

    /// (steps done, steps in all): one per slice and the last.
    pub fn progress(&self) -> (usize, usize) {
        let total = self.spec.slices + 1;
        if self.whole.done {
            (total, total)
        } else {
            (self.whole.slices.len(), total)
        }
    }

    /// One bounded step: the next slice, or the last step; false once done.
    pub fn step(&mut self) -> bool {
        if self.whole.done {
            return false;
        }
        let k = self.whole.slices.len();
        if k < self.spec.slices {
            self.slice(k);
        } else {
            self.finish();
        }
        !self.whole.done
    }

    /// Steps to the end (bounded: one step per slice and the last) and gives the whole.
    pub fn run(mut self) -> Surfaces {
        for _ in 0..=self.spec.slices {
            if !self.step() {
                break;
            }
        }
        self.whole
    }

    /// Slice k: traced, its points added to the meshes, stitched to the previous slice, counted.
    fn slice(&mut self, k: usize) {
        let prev = self.whole.slices.last();
        let slice = match SurfaceSlice::trace(&self.spec, k, prev) {
            Ok(s) => s,
            Err(e) => {
                self.whole.notes.push(format!(
                    "slice {k} ({} = {}): {e}",
                    self.spec.third,
                    self.spec.value(k)
                ));
                SurfaceSlice {
                    index: k,
                    p: self.spec.value(k),
                    scanned: false,
                    curves: Vec::new(),
                    double_hopf: Vec::new(),
                }
            }
        };
        let (v0, v1) = self.spec.v_range;
        let (l0, l1) = self.spec.l_range;
        let wm = self.spec.omega_max;
        let mut curves = Vec::with_capacity(slice.curves.len());
        for c in &slice.curves {
            let mut pts = c.points.as_slice();
            let closed = pts.len() > 2 && pts.first() == pts.last();
            if closed {
                pts = &pts[..pts.len() - 1];
            }
            let mesh = &mut self.whole.meshes[mesh_index(c.kind)];
            let first = mesh.vertices.len() as u32;
            let mut at = Vec::with_capacity(pts.len());
            for q in pts {
                mesh.vertices.push([q.v, q.l, slice.p]);
                mesh.omega.push(q.omega);
                at.push([(q.v - v0) / (v1 - v0), (q.l - l0) / (l1 - l0), q.omega / wm]);
            }
            curves.push(SliceCurve {
                kind: c.kind,
                closed,
                at,
                vertex: (first..first + pts.len() as u32).collect(),
            });
        }
        for (kind, t) in stitch(&self.previous, &curves) {
            self.whole.meshes[mesh_index(kind)].triangles.push(t);
        }
        self.previous = curves;
        if self.spec.count_cells.0 > 0 {
            match SurfaceCounts::count_slice(
                k,
                self.spec.params_at(slice.p),
                self.spec.v_range,
                self.spec.l_range,
                self.spec.count_cells,
            ) {
                Ok(c) => self.whole.counts.slices.push(c),
                Err(e) => self.whole.notes.push(format!("slice {k}'s counts: {e}")),
            }
        }
        self.whole.slices.push(slice);
    }

    /// The last step: the regions and the rig's surfaces.
    fn finish(&mut self) {
        self.whole.regions = self
            .whole
            .counts
            .regions(&self.whole.values, MIN_REGION_CELLS);
        if let Some(rig) = &self.spec.rig {
            let window = (self.spec.v_range, self.spec.l_range, self.spec.omega_max);
            self.whole.parameter_surfaces = rig
                .extra_inertia_kgm2
                .iter()
                .map(|&j| {
                    let mut s = rig.surface(j);
                    s.intersections = rig.intersections(j, &self.whole.meshes, window);
                    s
                })
                .collect();
        }
        self.whole.done = true;
    }

    /// Everything so far (the report marks unchanged).
    pub fn surfaces(&self) -> &Surfaces {
        &self.whole
    }

    /// What is new since the last report (the first: everything so far).
    pub fn update(&mut self) -> SurfaceUpdate {
        let r = self.reported;
        let w = &self.whole;
        let pieces = w
            .meshes
            .iter()
            .enumerate()
            .filter(|(i, m)| {
                m.vertices.len() > r.vertices[*i] || m.triangles.len() > r.triangles[*i]
            })
            .map(|(i, m)| MeshPiece {
                kind: m.kind,
                first_vertex: r.vertices[i],
                vertices: m.vertices[r.vertices[i]..].to_vec(),
                omega: m.omega[r.vertices[i]..].to_vec(),
                first_triangle: r.triangles[i],
                triangles: m.triangles[r.triangles[i]..].to_vec(),
            })
            .collect();
        let counts = SurfaceCounts {
            v: w.counts.v.clone(),
            l: w.counts.l.clone(),
            slices: w.counts.slices[r.counts..].to_vec(),
        };
        let u = SurfaceUpdate {
            third: w.third,
            values: w.values.clone(),
            slices_done: w.slices.len(),
            new_slices: w.slices[r.slices..].to_vec(),
            pieces,
            counts,
            regions: if w.done {
                w.regions.clone()
            } else {
                Vec::new()
            },
            parameter_surfaces: if w.done {
                w.parameter_surfaces.clone()
            } else {
                Vec::new()
            },
            notes: w.notes.clone(),
            done: w.done,
        };
        self.reported = Reported {
            slices: w.slices.len(),
            vertices: [w.meshes[0].vertices.len(), w.meshes[1].vertices.len()],
            triangles: [w.meshes[0].triangles.len(), w.meshes[1].triangles.len()],
            counts: w.counts.slices.len(),
        };
        u
    }
}

/// Builds the whole stack of `spec` at once.
pub fn surfaces(spec: SurfaceSpec) -> Result<Surfaces, SurfaceError> {
    Ok(SurfaceBuilder::new(spec)?.run())
}
