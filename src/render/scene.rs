//! The tyre seen from above as coloured triangles, built on the CPU (no GPU types here, so it is
//! tested natively). World frame: metres, X along the towing direction, Y to the left; the king
//! pin A is at the origin and the wheel trails behind it (caster length l > 0) at caster angle ψ.

use bytemuck::{Pod, Zeroable};

/// One vertex: position in normalised device coordinates of the view rect, and a colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// x, y in [−1, 1].
    pub pos: [f32; 2],
    /// Linear RGBA.
    pub color: [f32; 4],
}

/// What the tyre view shows.
#[derive(Clone, Debug, PartialEq)]
pub struct TyreScene {
    /// Caster length l [m] (king pin to contact centre).
    pub caster_m: f64,
    /// Half contact length a [m].
    pub half_contact_m: f64,
    /// Relaxation length σ [m] (tails of the contact line, 0 for the brush tyre).
    pub relaxation_m: f64,
    /// Wheel radius [m] (drawing only).
    pub wheel_radius_m: f64,
    /// Caster angle ψ [rad].
    pub psi_rad: f64,
    /// Lateral deformation of the contact line at x ∈ [−a, a]: samples (x [m], q [m]).
    pub contact_line_m: Vec<[f64; 2]>,
    /// Per sample: sliding (true) or sticking.
    pub sliding: Vec<bool>,
    /// Drawing exaggeration of q.
    pub exaggeration: f64,
    /// The track the contact line left on the ground, in world coordinates [m].
    pub track_m: Vec<[f64; 2]>,
    /// Lateral displacement of the king pin from the towing line [m] (the rigid wheel's q).
    pub pin_offset_m: f64,
    /// Tilt of the camera from straight above [rad]: 0 is the top view; above 0 the wheel shows as
    /// a vertical disc (an oblique 3-D view: screen y = Y cos tilt + Z sin tilt).
    pub tilt_rad: f64,
    /// The largest |ψ| the camera keeps in view [rad] (the motion's recent amplitude): the view
    /// is fitted to what is drawn at ψ = ±this and at ψ, so it stays still while the wheel swings.
    pub psi_span_rad: f64,
    /// Widths of the contact line, its tails and the track relative to the default (projector: 1.6).
    pub line_scale: f64,
}

impl Default for TyreScene {
    /// Table 4.1 tyre (a = 0.0395 m, σ = 0.079 m) on a caster of l = 0.1975 m (point A), at rest.
    fn default() -> Self {
        TyreScene {
            caster_m: 0.1975,
            half_contact_m: crate::model::presets::TABLE_4_1.half_contact_m,
            relaxation_m: 0.079,
            wheel_radius_m: 0.15,
            psi_rad: 0.0,
            contact_line_m: Vec::new(),
            sliding: Vec::new(),
            exaggeration: 1.0,
            track_m: Vec::new(),
            tilt_rad: 0.0,
            pin_offset_m: 0.0,
            psi_span_rad: 0.0,
            line_scale: 1.0,
        }
    }
}

const TYRE: [f32; 4] = [0.33, 0.34, 0.37, 1.0];
const RIM: [f32; 4] = [0.55, 0.57, 0.62, 1.0];
const CASTER: [f32; 4] = [0.85, 0.55, 0.12, 1.0];
const KING_PIN: [f32; 4] = [0.9, 0.15, 0.15, 1.0];
const CONTACT: [f32; 4] = [0.1, 0.75, 0.95, 1.0];
const SLIDING: [f32; 4] = [1.0, 0.35, 0.1, 1.0];
const TAIL: [f32; 4] = [0.1, 0.55, 0.7, 0.8];
const GROUND: [f32; 4] = [0.35, 0.37, 0.33, 1.0];
const TRACK: [f32; 4] = [0.75, 0.7, 0.45, 0.9];

/// Builds the triangles for a view rect of `aspect` = width/height.
pub struct SceneBuilder {
    /// Output triangle list.
    pub vertices: Vec<Vertex>,
    scale: f64,
    aspect: f64,
    centre: [f64; 2],
    /// (cos, sin) of the camera tilt.
    tilt: (f64, f64),
}

impl SceneBuilder {
    /// Screen position of a point raised `z` [m] above the ground point `p`.
    fn ndc3(&self, p: [f64; 2], z: f64) -> [f32; 2] {
        self.ndc_flat([p[0], p[1] * self.tilt.0 + z * self.tilt.1])
    }

    fn ndc(&self, p: [f64; 2]) -> [f32; 2] {
        self.ndc_flat([p[0], p[1] * self.tilt.0])
    }

    /// NDC of a point of the camera's plane (x along the towing line, y up the screen): one
    /// metre is `scale` NDC units vertically and `scale / aspect` horizontally (square pixels).
    fn ndc_flat(&self, p: [f64; 2]) -> [f32; 2] {
        let x = (p[0] - self.centre[0]) * self.scale / self.aspect.max(1e-3);
        let y = (p[1] - self.centre[1]) * self.scale;
        [x as f32, y as f32]
    }

    fn tri(&mut self, a: [f64; 2], b: [f64; 2], c: [f64; 2], color: [f32; 4]) {
        for p in [a, b, c] {
            let pos = self.ndc(p);
            self.vertices.push(Vertex { pos, color });
        }
    }

    fn quad(&mut self, a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2], color: [f32; 4]) {
        self.tri(a, b, c, color);
        self.tri(a, c, d, color);
    }

    /// A segment of width `w` [m].
    fn segment(&mut self, a: [f64; 2], b: [f64; 2], w: f64, color: [f32; 4]) {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if len == 0.0 {
            return;
        }
        let (nx, ny) = (-dy / len * w / 2.0, dx / len * w / 2.0);
        self.quad(
            [a[0] + nx, a[1] + ny],
            [b[0] + nx, b[1] + ny],
            [b[0] - nx, b[1] - ny],
            [a[0] - nx, a[1] - ny],
            color,
        );
    }

    fn disc(&mut self, c: [f64; 2], r: f64, color: [f32; 4]) {
        let n = 20;
        for k in 0..n {
            let t0 = std::f64::consts::TAU * k as f64 / n as f64;
            let t1 = std::f64::consts::TAU * (k + 1) as f64 / n as f64;
            self.tri(
                c,
                [c[0] + r * t0.cos(), c[1] + r * t0.sin()],
                [c[0] + r * t1.cos(), c[1] + r * t1.sin()],
                color,
            );
        }
    }
}

impl TyreScene {
    /// world_from_caster: a point (x along the wheel plane from the contact centre, q lateral) in
    /// world coordinates. The wheel trails the king pin: contact centre at −l(cos ψ, sin ψ).
    pub fn world_from_caster(&self, x: f64, q: f64) -> [f64; 2] {
        let (s, c) = self.psi_rad.sin_cos();
        let along = x - self.caster_m; // from the king pin, negative behind it
        [along * c - q * s, along * s + q * c + self.pin_offset_m]
    }

    /// The points of the camera's plane (x, Y cos tilt + Z sin tilt) that bound what is drawn at
    /// caster angle `psi`: the king pin, the wheel (its footprint, or the standing disc), the
    /// contact line with its exaggerated deformation and its tails.
    fn outline_at(&self, psi: f64) -> Vec<[f64; 2]> {
        let s = TyreScene {
            psi_rad: psi,
            ..self.clone_geometry()
        };
        let (c, sn) = (self.tilt_rad.cos(), self.tilt_rad.sin());
        let flat = |p: [f64; 2], z: f64| [p[0], p[1] * c + z * sn];
        let r = self.drawn_radius_m();
        let w = r * 0.35;
        let mut out = vec![flat([0.0, self.pin_offset_m], 0.0)];
        for (x, q) in [(-r, -w), (r, -w), (r, w), (-r, w)] {
            out.push(flat(s.world_from_caster(x, q), 0.0));
        }
        if self.tilt_rad > 1e-3 {
            for k in 0..16 {
                let phi = std::f64::consts::TAU * k as f64 / 16.0;
                out.push(flat(
                    s.world_from_caster(r * phi.cos(), 0.0),
                    r + r * phi.sin(),
                ));
            }
        }
        let ex = self.exaggeration;
        let a = self.half_contact_m;
        let (q_rear, q_front) = match (self.contact_line_m.first(), self.contact_line_m.last()) {
            (Some(f), Some(l)) => (f[1], l[1]),
            _ => (0.0, 0.0),
        };
        let reach = a + 2.0 * self.relaxation_m;
        out.push(flat(
            s.world_from_caster(reach, ex * q_front * (-2.0f64).exp()),
            0.0,
        ));
        out.push(flat(
            s.world_from_caster(-reach, ex * q_rear * (-2.0f64).exp()),
            0.0,
        ));
        for p in &self.contact_line_m {
            out.push(flat(s.world_from_caster(p[0], ex * p[1]), 0.0));
        }
        out
    }

    /// The scene without its per-frame samples (for [`Self::outline_at`] at another ψ).
    fn clone_geometry(&self) -> TyreScene {
        TyreScene {
            contact_line_m: Vec::new(),
            sliding: Vec::new(),
            track_m: Vec::new(),
            ..self.clone()
        }
    }

    fn drawn_radius_m(&self) -> f64 {
        self.wheel_radius_m.max(self.half_contact_m * 1.5)
    }

    /// The camera's window: the bounds (x_min, y_min, x_max, y_max) of what is drawn at ψ, at
    /// ±[`Self::psi_span_rad`] and at 0, in the camera's plane.
    pub fn view_bounds(&self) -> [f64; 4] {
        let span = self.psi_span_rad.abs().min(std::f64::consts::FRAC_PI_2);
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for psi in [self.psi_rad, span, -span, 0.0] {
            for p in self.outline_at(psi) {
                if p[0].is_finite() && p[1].is_finite() {
                    b = [
                        b[0].min(p[0]),
                        b[1].min(p[1]),
                        b[2].max(p[0]),
                        b[3].max(p[1]),
                    ];
                }
            }
        }
        if !(b[2] > b[0] && b[3] > b[1]) {
            return [-0.3, -0.1, 0.05, 0.1];
        }
        b
    }

    /// Triangles for a rect of the given aspect ratio (width / height); the camera fits
    /// [`Self::view_bounds`] with a margin.
    pub fn triangles(&self, aspect: f64) -> Vec<Vertex> {
        let r = self.drawn_radius_m();
        let aspect = if aspect.is_finite() && aspect > 1e-3 {
            aspect
        } else {
            1.0
        };
        let bounds = self.view_bounds();
        let (bw, bh) = (bounds[2] - bounds[0], bounds[3] - bounds[1]);
        // 1.84 of the 2 NDC units across: a margin of 4 % on each side
        let scale = (1.84 * aspect / bw).min(1.84 / bh);
        // widths in metres of the camera's plane: a fixed share of the view's height
        let extent = 0.92 / scale;
        let mut b = SceneBuilder {
            vertices: Vec::with_capacity(2048),
            scale,
            aspect,
            centre: [0.5 * (bounds[0] + bounds[2]), 0.5 * (bounds[1] + bounds[3])],
            tilt: (self.tilt_rad.cos(), self.tilt_rad.sin()),
        };
        let bold = self.line_scale.clamp(0.5, 4.0);
        let tilted = self.tilt_rad > 1e-3;
        // ground track line along the towing direction through the king pin
        b.segment(
            [bounds[0] - 3.0 * extent, 0.0],
            [bounds[2] + 3.0 * extent, 0.0],
            extent * 0.004 * bold,
            GROUND,
        );
        // the track left on the ground
        for k in 1..self.track_m.len() {
            b.segment(
                self.track_m[k - 1],
                self.track_m[k],
                extent * 0.008 * bold,
                TRACK,
            );
        }
        if tilted {
            // the wheel as a vertical disc in its plane, axle at height r
            let n = 40;
            let at = |phi: f64, rr: f64| {
                let p = self.world_from_caster(rr * phi.cos(), 0.0);
                (p, r + rr * phi.sin())
            };
            for (rr, color) in [(r, TYRE), (0.6 * r, RIM)] {
                let (c, zc) = (self.world_from_caster(0.0, 0.0), r);
                for k in 0..n {
                    let (p0, z0) = at(std::f64::consts::TAU * k as f64 / n as f64, rr);
                    let (p1, z1) = at(std::f64::consts::TAU * (k + 1) as f64 / n as f64, rr);
                    let v = [b.ndc3(c, zc), b.ndc3(p0, z0), b.ndc3(p1, z1)];
                    for pos in v {
                        b.vertices.push(Vertex { pos, color });
                    }
                }
            }
        }
        // tyre body and rim (seen from above; in the tilted view its footprint)
        let w = r * 0.35;
        let corners = [
            self.world_from_caster(-r, -w),
            self.world_from_caster(r, -w),
            self.world_from_caster(r, w),
            self.world_from_caster(-r, w),
        ];
        if !tilted {
            b.quad(corners[0], corners[1], corners[2], corners[3], TYRE);
        }
        let rim = [
            self.world_from_caster(-r * 0.6, -w * 0.4),
            self.world_from_caster(r * 0.6, -w * 0.4),
            self.world_from_caster(r * 0.6, w * 0.4),
            self.world_from_caster(-r * 0.6, w * 0.4),
        ];
        if !tilted {
            b.quad(rim[0], rim[1], rim[2], rim[3], RIM);
        }
        // caster arm from the king pin to the wheel centre, offset above the wheel
        let arm = extent * 0.045;
        let pin = [0.0, self.pin_offset_m];
        b.segment(pin, self.world_from_caster(0.0, 0.0), arm, CASTER);
        // contact line: tails (exponential, σ) and the patch
        let ex = self.exaggeration;
        let a = self.half_contact_m;
        let line: Vec<[f64; 2]> = if self.contact_line_m.is_empty() {
            vec![[-a, 0.0], [a, 0.0]]
        } else {
            self.contact_line_m.clone()
        };
        let lw = extent * 0.025 * bold;
        if self.relaxation_m > 0.0 {
            let (q_rear, q_front) = (line[0][1], line[line.len() - 1][1]);
            let n = 24;
            for k in 0..n {
                let s0 = 2.0 * self.relaxation_m * k as f64 / n as f64;
                let s1 = 2.0 * self.relaxation_m * (k + 1) as f64 / n as f64;
                let f = |s: f64| (-s / self.relaxation_m).exp();
                b.segment(
                    self.world_from_caster(a + s0, ex * q_front * f(s0)),
                    self.world_from_caster(a + s1, ex * q_front * f(s1)),
                    lw * 0.7,
                    TAIL,
                );
                b.segment(
                    self.world_from_caster(-a - s0, ex * q_rear * f(s0)),
                    self.world_from_caster(-a - s1, ex * q_rear * f(s1)),
                    lw * 0.7,
                    TAIL,
                );
            }
        }
        for k in 1..line.len() {
            let sliding = self.sliding.get(k).copied().unwrap_or(false)
                || self.sliding.get(k - 1).copied().unwrap_or(false);
            b.segment(
                self.world_from_caster(line[k - 1][0], ex * line[k - 1][1]),
                self.world_from_caster(line[k][0], ex * line[k][1]),
                lw,
                if sliding { SLIDING } else { CONTACT },
            );
        }
        // king pin
        b.disc(pin, extent * 0.06, KING_PIN);
        b.vertices
    }
}
