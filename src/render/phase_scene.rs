//! The (ψ, ψ̇, q) phase space as coloured line segments, projected on the CPU by a simple orbit
//! camera (no GPU types here, so it is tested natively). Each axis is scaled to [−1, 1] by the
//! largest |value| shown, so orbits of 1 rad, 25 rad/s and 5 cm fill the same cube.

use super::scene::Vertex;

/// One polyline of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseCurve {
    /// Points (ψ [rad], ψ̇ [rad/s], q [m]).
    pub points: Vec<[f64; 3]>,
    /// Linear RGBA.
    pub color: [f32; 4],
    /// Drawn with gaps (unstable orbits).
    pub dashed: bool,
}

/// The orbit camera: yaw about the vertical (q) axis and pitch above the (ψ, ψ̇) plane [rad].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Yaw [rad].
    pub yaw_rad: f64,
    /// Pitch [rad].
    pub pitch_rad: f64,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        OrbitCamera {
            yaw_rad: 0.6,
            pitch_rad: 0.45,
        }
    }
}

impl OrbitCamera {
    /// Turns the camera by a drag of (dx, dy) points.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.yaw_rad += f64::from(dx) * 0.01;
        self.pitch_rad = (self.pitch_rad + f64::from(dy) * 0.01).clamp(-1.5, 1.5);
    }

    /// Screen (x right, y up) of a point of the unit cube, before the aspect correction.
    pub fn project(&self, p: [f64; 3]) -> [f64; 2] {
        let (sy, cy) = self.yaw_rad.sin_cos();
        let (sp, cp) = self.pitch_rad.sin_cos();
        // world: x = ψ, y = ψ̇ (horizontal plane), z = q (up)
        let x = cy * p[0] - sy * p[1];
        let depth = sy * p[0] + cy * p[1];
        let y = cp * p[2] + sp * depth;
        [x, y]
    }
}

const AXIS: [f32; 4] = [0.55, 0.57, 0.62, 1.0];
const FRAME: [f32; 4] = [0.3, 0.32, 0.36, 1.0];

/// Half-widths of the axes (ψ [rad], ψ̇ [rad/s], q [m]) that hold every curve.
pub fn extent(curves: &[PhaseCurve]) -> [f64; 3] {
    let mut e: [f64; 3] = [0.2, 2.0, 0.005];
    for c in curves {
        for p in &c.points {
            for i in 0..3 {
                if p[i].is_finite() {
                    e[i] = e[i].max(p[i].abs() * 1.05);
                }
            }
        }
    }
    e
}

/// Line-list vertices (pairs) of the curves, the axes and the cube's edges, for a view rect of
/// `aspect` = width/height.
pub fn phase_lines(curves: &[PhaseCurve], cam: &OrbitCamera, aspect: f64) -> Vec<Vertex> {
    let e = extent(curves);
    let zoom = 0.55;
    let ndc = |p: [f64; 3]| {
        let s = cam.project([p[0] / e[0], p[1] / e[1], p[2] / e[2]]);
        let a = aspect.max(1e-3);
        let (fx, fy) = if a >= 1.0 { (1.0 / a, 1.0) } else { (1.0, a) };
        [(s[0] * zoom * fx) as f32, (s[1] * zoom * fy) as f32]
    };
    let mut out = Vec::new();
    let seg = |a: [f64; 3], b: [f64; 3], color: [f32; 4], out: &mut Vec<Vertex>| {
        out.push(Vertex { pos: ndc(a), color });
        out.push(Vertex { pos: ndc(b), color });
    };
    // the cube's edges and the three axes through the origin
    for i in 0..3 {
        for (s1, s2) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)] {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let mut a = [0.0; 3];
            let mut b = [0.0; 3];
            a[i] = -e[i];
            b[i] = e[i];
            a[j] = s1 * e[j];
            b[j] = s1 * e[j];
            a[k] = s2 * e[k];
            b[k] = s2 * e[k];
            seg(a, b, FRAME, &mut out);
        }
        let mut a = [0.0; 3];
        let mut b = [0.0; 3];
        a[i] = -e[i];
        b[i] = e[i];
        seg(a, b, AXIS, &mut out);
    }
    for c in curves {
        for (n, w) in c.points.windows(2).enumerate() {
            if c.dashed && (n / 3) % 2 == 1 {
                continue;
            }
            if w[0].iter().chain(&w[1]).all(|x| x.is_finite()) {
                seg(w[0], w[1], c.color, &mut out);
            }
        }
    }
    out
}

/// Where the ends of the axes show on screen, in the view rect's unit square (0..1, y down), for
/// their labels: ψ, ψ̇, q.
pub fn axis_label_positions(
    curves: &[PhaseCurve],
    cam: &OrbitCamera,
    aspect: f64,
) -> [[f32; 2]; 3] {
    let e = extent(curves);
    let v = phase_lines(
        &[PhaseCurve {
            points: vec![[e[0], 0.0, 0.0], [0.0, e[1], 0.0], [0.0, 0.0, e[2]]],
            color: [0.0; 4],
            dashed: false,
        }],
        cam,
        aspect,
    );
    let n = v.len();
    // the last two segments are (ψ end → ψ̇ end) and (ψ̇ end → q end)
    let ends = [v[n - 4].pos, v[n - 2].pos, v[n - 1].pos];
    ends.map(|p| [0.5 + 0.5 * p[0], 0.5 - 0.5 * p[1]])
}
