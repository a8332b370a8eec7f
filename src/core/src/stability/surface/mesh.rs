//! A boundary surface as a triangle mesh in (V, L, p): its vertices are the points of the slices'
//! D-subdivision curves (4.50), each on the exact boundary of its slice, with the vibration
//! frequency ω of each; its triangles join neighbouring slices' curves ([`super::stitch`]).
//! Contours of a function over the mesh give its sections (a plane p = const between two slices)
//! and its intersections with other surfaces (the rig's, [`super::rig`]).

use crate::stability::boundary::BoundaryKind;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The Hopf (or the saddle-node) surfaces of a stack of slices, as one mesh.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurfaceMesh {
    /// Hopf (a pair ±iω on the axis) or saddle-node (λ = 0).
    pub kind: BoundaryKind,
    /// Vertices (V, L, p).
    pub vertices: Vec<[f64; 3]>,
    /// The dimensionless frequency ω at each vertex (0 on a saddle-node surface).
    pub omega: Vec<f64>,
    /// Triangles, by vertex index.
    pub triangles: Vec<[u32; 3]>,
}

/// A point of a contour on the mesh, linearly interpolated on a triangle's edge.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeshPoint {
    /// V.
    #[serde(rename = "V")]
    pub v: f64,
    /// L.
    #[serde(rename = "L")]
    pub l: f64,
    /// p.
    pub p: f64,
    /// ω, interpolated.
    pub omega: f64,
}

/// An edge by its vertices, the smaller first.
type Edge = (u32, u32);

fn edge(i: u32, j: u32) -> Edge {
    (i.min(j), i.max(j))
}

impl SurfaceMesh {
    /// An empty mesh.
    pub fn new(kind: BoundaryKind) -> Self {
        SurfaceMesh {
            kind,
            vertices: Vec::new(),
            omega: Vec::new(),
            triangles: Vec::new(),
        }
    }

    /// The zero set of `g` (a function of a vertex's (V, L, p)) on the mesh, as polylines: on
    /// each triangle whose vertices' signs of g differ (0 counted positive), the segment between
    /// its two sign-changing edges' linear zeros; segments chained through shared edges. A
    /// vertex where g is not finite leaves its triangles out.
    pub fn contour(&self, g: impl Fn(&[f64; 3]) -> f64) -> Vec<Vec<MeshPoint>> {
        let gv: Vec<f64> = self.vertices.iter().map(&g).collect();
        let mut points: BTreeMap<Edge, MeshPoint> = BTreeMap::new();
        let mut segments: Vec<(Edge, Edge)> = Vec::new();
        let mut at_edge: BTreeMap<Edge, Vec<usize>> = BTreeMap::new();
        let n = self.vertices.len();
        for t in &self.triangles {
            if t.iter()
                .any(|&i| i as usize >= n || !gv[i as usize].is_finite())
            {
                continue;
            }
            let mut crossing: Vec<Edge> = Vec::with_capacity(2);
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                let (ga, gb) = (gv[a as usize], gv[b as usize]);
                if (ga >= 0.0) != (gb >= 0.0) {
                    let e = edge(a, b);
                    points.entry(e).or_insert_with(|| {
                        let s = ga / (ga - gb);
                        let (xa, xb) = (self.vertices[a as usize], self.vertices[b as usize]);
                        let (wa, wb) = (self.omega[a as usize], self.omega[b as usize]);
                        MeshPoint {
                            v: xa[0] + s * (xb[0] - xa[0]),
                            l: xa[1] + s * (xb[1] - xa[1]),
                            p: xa[2] + s * (xb[2] - xa[2]),
                            omega: wa + s * (wb - wa),
                        }
                    });
                    crossing.push(e);
                }
            }
            if let [e1, e2] = crossing[..] {
                at_edge.entry(e1).or_default().push(segments.len());
                at_edge.entry(e2).or_default().push(segments.len());
                segments.push((e1, e2));
            }
        }
        // chain: from each unused segment, walk both ways through shared edges
        let mut used = vec![false; segments.len()];
        let mut out = Vec::new();
        for s0 in 0..segments.len() {
            if used[s0] {
                continue;
            }
            used[s0] = true;
            let (a, b) = segments[s0];
            let mut forward = vec![a, b];
            let mut backward: Vec<Edge> = Vec::new();
            for (end, chain) in [(b, &mut forward), (a, &mut backward)] {
                let mut at = end;
                // bounded: every step uses a segment
                for _ in 0..segments.len() {
                    let next = at_edge
                        .get(&at)
                        .and_then(|ss| ss.iter().copied().find(|&s| !used[s]));
                    let Some(s) = next else { break };
                    used[s] = true;
                    let (p, q) = segments[s];
                    at = if p == at { q } else { p };
                    chain.push(at);
                }
            }
            backward.reverse();
            backward.extend(forward);
            out.push(
                backward
                    .iter()
                    .filter_map(|e| points.get(e).copied())
                    .collect(),
            );
        }
        out
    }

    /// The mesh's section by the plane p = `p`: its interpolated boundary curves there.
    pub fn section(&self, p: f64) -> Vec<Vec<MeshPoint>> {
        self.contour(|x| x[2] - p)
    }
}
