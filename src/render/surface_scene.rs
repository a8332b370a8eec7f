//! Stability boundary surfaces in (V, L, p) (Figs 4.5, 5.8) as lit, translucent triangles, projected
//! on the CPU by an orbit camera and sorted back to front (painter's algorithm: the GPU then only
//! blends them in order). No GPU types here, so it is tested natively.
//!
//! World frame: the window's (V, L, p) box scaled to the cube [−1, 1]³, V along x, L along y (the
//! horizontal plane), p up. Surfaces are lit from the viewer's side, both faces alike (a boundary
//! surface has no outside), so their folds read as shading; their colour is their kind's or a map
//! of ω. The current slice p = const is a translucent plane sorted among the triangles; curves
//! (the rig's intersections, drawn thick) and the operating point are drawn over everything.

use super::scene::Vertex;

/// The camera: yaw about the vertical (p) axis, pitch above the (V, L) plane [rad], and a zoom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceCamera {
    /// Yaw [rad].
    pub yaw_rad: f64,
    /// Pitch [rad].
    pub pitch_rad: f64,
    /// Scale of the cube on screen (1: the default fit).
    pub zoom: f64,
}

impl Default for SurfaceCamera {
    /// Looking from the V, L corner's front, a little above, as Fig 4.5.
    fn default() -> Self {
        SurfaceCamera {
            yaw_rad: -0.65,
            pitch_rad: 0.5,
            zoom: 1.0,
        }
    }
}

impl SurfaceCamera {
    /// Turns the camera by a drag of (dx, dy) points.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.yaw_rad = (self.yaw_rad + f64::from(dx) * 0.01) % std::f64::consts::TAU;
        self.pitch_rad = (self.pitch_rad + f64::from(dy) * 0.01).clamp(-1.5, 1.5);
    }

    /// Zooms by `factor` (a pinch's or the wheel's), kept within 0.3–5.
    pub fn zoom_by(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.zoom = (self.zoom * factor).clamp(0.3, 5.0);
        }
    }

    /// View coordinates of a point of the unit cube: screen x (right), screen y (up), and its
    /// distance from the viewer along the view direction (larger: farther).
    pub fn view(&self, p: [f64; 3]) -> [f64; 3] {
        let (sy, cy) = self.yaw_rad.sin_cos();
        let (sp, cp) = self.pitch_rad.sin_cos();
        let x = cy * p[0] - sy * p[1];
        let d = sy * p[0] + cy * p[1];
        [x, cp * p[2] + sp * d, cp * d - sp * p[2]]
    }
}

/// One surface: a triangle mesh in (V, L, p).
#[derive(Clone, Debug, PartialEq)]
pub struct SceneSurface {
    /// Vertices (V, L, p).
    pub vertices: Vec<[f64; 3]>,
    /// Triangles, by vertex index.
    pub triangles: Vec<[u32; 3]>,
    /// A value per vertex in [0, 1] that picks its colour from the map (ω), or empty: `color`.
    pub shade: Vec<f64>,
    /// Its colour where it has no shade (linear RGBA; alpha is its translucency).
    pub color: [f32; 4],
}

/// A polyline drawn over the surfaces.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneCurve {
    /// Points (V, L, p).
    pub points: Vec<[f64; 3]>,
    /// Linear RGBA.
    pub color: [f32; 4],
    /// Width [screen points].
    pub width: f32,
}

/// What the 3-D view shows.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceScene {
    /// The surfaces.
    pub surfaces: Vec<SceneSurface>,
    /// Curves over them (the rig's intersections).
    pub curves: Vec<SceneCurve>,
    /// The window: V, L and p ranges (the box).
    pub window: [(f64, f64); 3],
    /// The slice plane's p, if shown.
    pub slice: Option<f64>,
    /// The operating point (V, L, p), if inside.
    pub point: Option<[f64; 3]>,
}

/// The colour map of a shade in [0, 1] (dark blue → teal → yellow, as viridis), linear RGB.
pub fn shade_color(t: f64) -> [f32; 3] {
    const STOPS: [[f32; 3]; 5] = [
        [0.08, 0.02, 0.30],
        [0.10, 0.25, 0.55],
        [0.05, 0.55, 0.50],
        [0.40, 0.80, 0.20],
        [0.98, 0.90, 0.10],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = (x - i as f64) as f32;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [
        a[0] + f * (b[0] - a[0]),
        a[1] + f * (b[1] - a[1]),
        a[2] + f * (b[2] - a[2]),
    ]
}

const BOX: [f32; 4] = [0.55, 0.57, 0.62, 1.0];
const PLANE: [f32; 4] = [0.85, 0.85, 0.95, 0.22];
const PLANE_EDGE: [f32; 4] = [0.95, 0.95, 1.0, 0.9];
const POINT: [f32; 4] = [1.0, 1.0, 1.0, 1.0];

/// A triangle on its way to the screen: its corners in NDC, their colours, its depth.
struct Tri {
    pos: [[f32; 2]; 3],
    color: [[f32; 4]; 3],
    depth: f64,
}

/// The projection of one scene for a view rect `size` points large.
pub struct Projection<'a> {
    scene: &'a SurfaceScene,
    cam: SurfaceCamera,
    /// NDC per unit of view coordinates, x and y.
    scale: [f64; 2],
    /// NDC per screen point, x and y.
    per_point: [f32; 2],
}

impl<'a> Projection<'a> {
    /// The projection of `scene` through `cam` into a view of `size` = (width, height) points.
    pub fn new(scene: &'a SurfaceScene, cam: SurfaceCamera, size: [f32; 2]) -> Self {
        let (w, h) = (f64::from(size[0].max(1.0)), f64::from(size[1].max(1.0)));
        let a = w / h;
        // the cube's diagonal (√3) fits the shorter side at zoom 1
        let fit = 0.95 / 3f64.sqrt() * cam.zoom;
        let (fx, fy) = if a >= 1.0 {
            (fit / a, fit)
        } else {
            (fit, fit * a)
        };
        Projection {
            scene,
            cam,
            scale: [fx, fy],
            per_point: [2.0 / size[0].max(1.0), 2.0 / size[1].max(1.0)],
        }
    }

    /// A (V, L, p) point in the unit cube.
    pub fn unit(&self, p: [f64; 3]) -> [f64; 3] {
        let mut u = [0.0; 3];
        for (k, (lo, hi)) in self.scene.window.iter().enumerate() {
            let span = hi - lo;
            u[k] = if span > 0.0 {
                2.0 * (p[k] - lo) / span - 1.0
            } else {
                0.0
            };
        }
        u
    }

    /// NDC of a (V, L, p) point and its depth.
    pub fn ndc(&self, p: [f64; 3]) -> ([f32; 2], f64) {
        let v = self.cam.view(self.unit(p));
        (
            [(v[0] * self.scale[0]) as f32, (v[1] * self.scale[1]) as f32],
            v[2],
        )
    }

    /// Where a (V, L, p) point shows in the view rect's unit square (0..1, y down), for labels.
    pub fn screen_unit(&self, p: [f64; 3]) -> [f32; 2] {
        let (n, _) = self.ndc(p);
        [0.5 + 0.5 * n[0], 0.5 - 0.5 * n[1]]
    }

    /// Triangle-list vertices of the whole scene, back to front, the overlays last.
    pub fn triangles(&self) -> Vec<Vertex> {
        let mut tris: Vec<Tri> = Vec::new();
        for s in &self.scene.surfaces {
            self.surface_tris(s, &mut tris);
        }
        if let Some(p) = self.scene.slice {
            let [(v0, v1), (l0, l1), _] = self.scene.window;
            let c = [[v0, l0, p], [v1, l0, p], [v1, l1, p], [v0, l1, p]];
            for t in [[0, 1, 2], [0, 2, 3]] {
                let pts = t.map(|i| self.ndc(c[i]));
                tris.push(Tri {
                    pos: pts.map(|x| x.0),
                    color: [PLANE; 3],
                    depth: (pts[0].1 + pts[1].1 + pts[2].1) / 3.0,
                });
            }
        }
        // back to front, ties in the input's order (a frame is reproducible); the small keys are
        // sorted, not the triangles (a 22 000-triangle scene sorts in ≈ 2 ms natively)
        let mut order: Vec<(f64, u32)> = tris
            .iter()
            .enumerate()
            .map(|(i, t)| (t.depth, i as u32))
            .collect();
        order.sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        let mut out = Vec::with_capacity(3 * tris.len() + 1024);
        for t in order.iter().map(|&(_, i)| &tris[i as usize]) {
            for k in 0..3 {
                out.push(Vertex {
                    pos: t.pos[k],
                    color: t.color[k],
                });
            }
        }
        self.box_edges(&mut out);
        if let Some(p) = self.scene.slice {
            let [(v0, v1), (l0, l1), _] = self.scene.window;
            let c = [
                [v0, l0, p],
                [v1, l0, p],
                [v1, l1, p],
                [v0, l1, p],
                [v0, l0, p],
            ];
            self.polyline(&c, PLANE_EDGE, 1.5, &mut out);
        }
        for c in &self.scene.curves {
            self.polyline(&c.points, c.color, c.width, &mut out);
        }
        if let Some(p) = self.scene.point {
            let (n, _) = self.ndc(p);
            let (dx, dy) = (5.0 * self.per_point[0], 5.0 * self.per_point[1]);
            let d = [
                [n[0], n[1] + dy],
                [n[0] + dx, n[1]],
                [n[0], n[1] - dy],
                [n[0] - dx, n[1]],
            ];
            for t in [[0, 1, 2], [0, 2, 3]] {
                for i in t {
                    out.push(Vertex {
                        pos: d[i],
                        color: POINT,
                    });
                }
            }
        }
        out
    }

    fn surface_tris(&self, s: &SceneSurface, out: &mut Vec<Tri>) {
        let n = s.vertices.len();
        let units: Vec<[f64; 3]> = s.vertices.iter().map(|p| self.unit(*p)).collect();
        let views: Vec<[f64; 3]> = units.iter().map(|u| self.cam.view(*u)).collect();
        // each vertex's colour before the light: its shade's, or the surface's
        let base: Vec<[f32; 3]> = (0..n)
            .map(|v| match s.shade.get(v) {
                Some(t) => shade_color(*t),
                None => [s.color[0], s.color[1], s.color[2]],
            })
            .collect();
        for t in &s.triangles {
            let [i, j, k] = t.map(|x| x as usize);
            if i >= n || j >= n || k >= n {
                continue;
            }
            let (a, b, c) = (views[i], views[j], views[k]);
            if !a.iter().chain(&b).chain(&c).all(|x| x.is_finite()) {
                continue;
            }
            // the normal in view coordinates; lit from the viewer (both faces alike)
            let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let nrm = [
                e1[1] * e2[2] - e1[2] * e2[1],
                e1[2] * e2[0] - e1[0] * e2[2],
                e1[0] * e2[1] - e1[1] * e2[0],
            ];
            let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt();
            let facing = if len > 0.0 {
                // light from the viewer, a little from above
                ((0.3 * nrm[1] - 0.95 * nrm[2]) / len).abs()
            } else {
                0.0
            };
            let light = (0.35 + 0.65 * facing) as f32;
            let colour = |v: usize| -> [f32; 4] {
                let rgb = base[v];
                [rgb[0] * light, rgb[1] * light, rgb[2] * light, s.color[3]]
            };
            let to_ndc =
                |v: [f64; 3]| [(v[0] * self.scale[0]) as f32, (v[1] * self.scale[1]) as f32];
            out.push(Tri {
                pos: [to_ndc(a), to_ndc(b), to_ndc(c)],
                color: [colour(i), colour(j), colour(k)],
                depth: (a[2] + b[2] + c[2]) / 3.0,
            });
        }
    }

    /// The box's twelve edges, one point wide.
    fn box_edges(&self, out: &mut Vec<Vertex>) {
        let w = self.scene.window;
        let corner = |i: usize| {
            [
                if i & 1 == 0 { w[0].0 } else { w[0].1 },
                if i & 2 == 0 { w[1].0 } else { w[1].1 },
                if i & 4 == 0 { w[2].0 } else { w[2].1 },
            ]
        };
        for i in 0..8usize {
            for bit in [1usize, 2, 4] {
                if i & bit == 0 {
                    self.polyline(&[corner(i), corner(i | bit)], BOX, 1.0, out);
                }
            }
        }
    }

    /// A polyline as screen-space quads `width` points wide.
    fn polyline(&self, pts: &[[f64; 3]], color: [f32; 4], width: f32, out: &mut Vec<Vertex>) {
        let (hx, hy) = (
            0.5 * width * self.per_point[0],
            0.5 * width * self.per_point[1],
        );
        for w in pts.windows(2) {
            if !w[0].iter().chain(&w[1]).all(|x| x.is_finite()) {
                continue;
            }
            let (a, _) = self.ndc(w[0]);
            let (b, _) = self.ndc(w[1]);
            // the segment's normal in points, back to NDC
            let (dx, dy) = (
                (b[0] - a[0]) / self.per_point[0],
                (b[1] - a[1]) / self.per_point[1],
            );
            let len = (dx * dx + dy * dy).sqrt();
            if len <= 0.0 {
                continue;
            }
            let (nx, ny) = (-dy / len * hx, dx / len * hy);
            let q = [
                [a[0] + nx, a[1] + ny],
                [b[0] + nx, b[1] + ny],
                [b[0] - nx, b[1] - ny],
                [a[0] - nx, a[1] - ny],
            ];
            for t in [[0, 1, 2], [0, 2, 3]] {
                for i in t {
                    out.push(Vertex { pos: q[i], color });
                }
            }
        }
    }
}
