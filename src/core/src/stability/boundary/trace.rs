//! Tracing the D-subdivision curves on the branch driver (`continuation::Tracer`): the Hopf
//! curves (ω > 0) and the saddle-node lines (ω = 0) as `BranchProblem`s, their step settings,
//! closure test and the window-edge points.

use super::*;

const H_MAX: f64 = 0.015;
const H_MIN: f64 = 1e-6;
const MAX_POINTS: usize = 6000;

/// D(iω; V, L) = 0 as a curve in u = (V, L, ω) for the shared pseudo-arclength stepper.
struct HopfCurve<'a, 'b> {
    pb: &'a Problem<'b>,
}

impl Curve for HopfCurve<'_, '_> {
    fn eval(&mut self, u: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        let (d, dv, dl, dw, s) = self.pb.d(u[0], u[1], u[2]);
        if !(d.re.is_finite() && d.im.is_finite()) {
            return Err(EvalError(format!(
                "D(iω) is not finite at (V, L, ω) = ({}, {}, {})",
                u[0], u[1], u[2]
            )));
        }
        let f = DVector::from_vec(vec![d.re / s, d.im / s]);
        let j = DMatrix::from_row_slice(
            2,
            3,
            &[
                dv.re / s,
                dl.re / s,
                dw.re / s,
                dv.im / s,
                dl.im / s,
                dw.im / s,
            ],
        );
        Ok((f, j))
    }
}

/// D(0; V, L) = 0 as a curve in u = (V, L).
struct SaddleNodeCurve<'a, 'b> {
    pb: &'a Problem<'b>,
}

impl Curve for SaddleNodeCurve<'_, '_> {
    fn eval(&mut self, u: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        let (d, dv, dl, _, s) = self.pb.d(u[0], u[1], 0.0);
        if !d.re.is_finite() {
            return Err(EvalError(format!(
                "D(0) is not finite at (V, L) = ({}, {})",
                u[0], u[1]
            )));
        }
        Ok((
            DVector::from_vec(vec![d.re / s]),
            DMatrix::from_row_slice(1, 2, &[dv.re / s, dl.re / s]),
        ))
    }
}

/// Step control of the boundary tracer: scaled steps 1e-6–0.015, growth ×1.4 after a corrector
/// of at most 3 iterations (`fast`), Newton to 1e-11 (scaled).
fn boundary_settings(scale: Vec<f64>, grow: f64, fast: usize, tol: f64) -> ArclengthSettings {
    ArclengthSettings {
        h_start: H_MAX * 0.5,
        h_min: H_MIN,
        h_max: H_MAX,
        grow,
        fast_iterations: fast,
        newton: NewtonSettings {
            max_iterations: 8,
            tol,
            damped: false,
        },
        scale,
        max_correction: f64::INFINITY,
        min_tangent_cos: -1.0,
    }
}

/// The driver's settings of a boundary: 6000 points per direction, and for the Hopf curves the
/// closure test (back at the seed, scaled, after a journey of ten longest steps).
fn boundary_leg(closure: bool) -> LegSettings {
    LegSettings {
        max_points: MAX_POINTS,
        closure: closure.then_some(ClosureTest {
            after_travel: Some(10.0 * H_MAX),
            min_points: 0,
            min_marks: 0,
            factor: 1.5,
            floor: H_MAX * 0.25,
        }),
    }
}

/// A Hopf curve for the branch driver: D(iω; V, L) = 0 in unknowns scaled by (ΔV, ΔL, ω_max),
/// clipped to the window and to 0 < ω ≤ ω_max, closed when back at the seed (an unstable
/// island).
struct HopfTrace<'a, 'b> {
    pb: &'a Problem<'b>,
    scale: Vector3<f64>,
    u0: DVector<f64>,
    z0: Vector3<f64>,
    /// The last point kept (scaled).
    z: Vector3<f64>,
    /// The direction the current leg started in (scaled).
    dir0: Vector3<f64>,
}

impl<'a, 'b> HopfTrace<'a, 'b> {
    fn new(pb: &'a Problem<'b>, seed: &BoundaryPoint) -> Self {
        let scale = Vector3::new(pb.dv, pb.dl, pb.spec.omega_max);
        let u0 = DVector::from_vec(vec![seed.v, seed.l, seed.omega]);
        let z0 = Vector3::new(u0[0] / scale[0], u0[1] / scale[1], u0[2] / scale[2]);
        HopfTrace {
            pb,
            scale,
            u0,
            z0,
            z: z0,
            dir0: Vector3::zeros(),
        }
    }

    fn to_pt(&self, u: &Vector3<f64>) -> BoundaryPoint {
        BoundaryPoint {
            v: u[0] * self.scale[0],
            l: u[1] * self.scale[1],
            omega: u[2] * self.scale[2],
        }
    }

    /// (Re D, Im D) / scale and their Jacobian in the scaled unknowns.
    fn jac(&self, u: &Vector3<f64>) -> (Vector2<f64>, nalgebra::Matrix2x3<f64>) {
        let scale = self.scale;
        let pt = self.to_pt(u);
        let (d, dv, dl, dw, s) = self.pb.d(pt.v, pt.l, pt.omega);
        let f = Vector2::new(d.re / s, d.im / s);
        let j = nalgebra::Matrix2x3::new(
            dv.re * scale[0] / s,
            dl.re * scale[1] / s,
            dw.re * scale[2] / s,
            dv.im * scale[0] / s,
            dl.im * scale[1] / s,
            dw.im * scale[2] / s,
        );
        (f, j)
    }
}

impl<'a, 'b> BranchProblem for HopfTrace<'a, 'b> {
    type Curve = HopfCurve<'a, 'b>;
    type Point = BoundaryPoint;
    type Mark = ();
    type Stop = Infallible;

    fn locate(
        &mut self,
        st: &mut Arclength<HopfCurve<'a, 'b>>,
        _points: &[BoundaryPoint],
    ) -> Result<Located<BoundaryPoint, Infallible>, SolveError> {
        let u = st.point();
        let scale = self.scale;
        let x = Vector3::new(u[0] / scale[0], u[1] / scale[1], u[2] / scale[2]);
        let pt = self.to_pt(&x);
        let wm = self.pb.spec.omega_max;
        if !self.pb.inside(pt.v, pt.l) || pt.omega <= 0.0 || pt.omega > wm {
            // end the curve on the window's edge (a corrected point), or drop the step
            return Ok(Located::Outside {
                crossing: edge_point(self.pb, &self.z, &x, &scale, |y| self.jac(y)),
                at: vec![pt.v, pt.l, pt.omega],
            });
        }
        let moved = (x - self.z).norm();
        // back near the seed but going the other way: the other side of a narrow island
        // passing by, not the curve closing on itself
        let against = (x - self.z).dot(&self.dir0) < 0.0;
        self.z = x;
        Ok(Located::Inside {
            point: pt,
            progress: Some(Progress {
                moved,
                to_start: if against {
                    f64::INFINITY
                } else {
                    (self.z - self.z0).norm()
                },
            }),
        })
    }
}

impl TwoWay for HopfTrace<'_, '_> {
    fn start(&mut self, sense: f64) -> Result<Arclength<Self::Curve>, SolveError> {
        let scale = self.scale;
        let settings = boundary_settings(vec![self.pb.dv, self.pb.dl, scale[2]], 1.4, 3, 1e-11);
        // the direction: ±(∇Re D × ∇Im D), the tangent's sense as the tracer always took it
        let (_, j0) = self.jac(&self.z0);
        let r0 = Vector3::new(j0[(0, 0)], j0[(0, 1)], j0[(0, 2)]);
        let r1 = Vector3::new(j0[(1, 0)], j0[(1, 1)], j0[(1, 2)]);
        let t0 = r0.cross(&r1) * sense;
        self.dir0 = t0;
        let direction =
            DVector::from_vec(vec![t0[0] * scale[0], t0[1] * scale[1], t0[2] * scale[2]]);
        self.z = self.z0;
        Arclength::new(
            HopfCurve { pb: self.pb },
            self.u0.clone(),
            &direction,
            settings,
        )
    }
}

/// Pseudo-arclength continuation of D(iω; V, L) = 0 (the shared stepper and branch driver of
/// [`crate::continuation`]) in unknowns scaled by (ΔV, ΔL, ω_max).
pub(super) fn trace_hopf(pb: &Problem<'_>, seed: BoundaryPoint) -> BoundaryCurve {
    let tracer = Tracer::new(HopfTrace::new(pb, &seed), seed, boundary_leg(true)).run();
    BoundaryCurve {
        kind: BoundaryKind::Hopf,
        points: tracer.curve().points,
    }
}

/// A saddle-node line for the branch driver: D(0; V, L) = 0 in (V, L) scaled by (ΔV, ΔL),
/// clipped to the window.
struct SnTrace<'a, 'b> {
    pb: &'a Problem<'b>,
    scale: Vector2<f64>,
    u0: DVector<f64>,
}

impl SnTrace<'_, '_> {
    /// D(0) / scale and its gradient in the scaled unknowns.
    fn g(&self, u: &Vector2<f64>) -> (f64, Vector2<f64>) {
        let scale = self.scale;
        let (v, l) = (u[0] * scale[0], u[1] * scale[1]);
        let (d, dv, dl, _, s) = self.pb.d(v, l, 0.0);
        (
            d.re / s,
            Vector2::new(dv.re * scale[0] / s, dl.re * scale[1] / s),
        )
    }
}

impl<'a, 'b> BranchProblem for SnTrace<'a, 'b> {
    type Curve = SaddleNodeCurve<'a, 'b>;
    type Point = BoundaryPoint;
    type Mark = ();
    type Stop = Infallible;

    fn locate(
        &mut self,
        st: &mut Arclength<SaddleNodeCurve<'a, 'b>>,
        points: &[BoundaryPoint],
    ) -> Result<Located<BoundaryPoint, Infallible>, SolveError> {
        let u = st.point();
        let pt = BoundaryPoint {
            v: u[0],
            l: u[1],
            omega: 0.0,
        };
        if !self.pb.inside(pt.v, pt.l) {
            return Ok(Located::Outside {
                crossing: sn_edge_point(self.pb, points, pt, &|y| self.g(y), &self.scale),
                at: vec![pt.v, pt.l],
            });
        }
        Ok(Located::Inside {
            point: pt,
            progress: None,
        })
    }
}

impl TwoWay for SnTrace<'_, '_> {
    fn start(&mut self, sense: f64) -> Result<Arclength<Self::Curve>, SolveError> {
        let scale = self.scale;
        let grad = self
            .g(&Vector2::new(self.u0[0] / scale[0], self.u0[1] / scale[1]))
            .1;
        let t0 = Vector2::new(-grad[1], grad[0]) * sense;
        let direction = DVector::from_vec(vec![t0[0] * scale[0], t0[1] * scale[1]]);
        // grows ×1.3 after every accepted step, as the tracer always did
        let settings = boundary_settings(vec![self.pb.dv, self.pb.dl], 1.3, usize::MAX, 1e-12);
        Arclength::new(
            SaddleNodeCurve { pb: self.pb },
            self.u0.clone(),
            &direction,
            settings,
        )
    }
}

/// Continuation of D(0; V, L) = 0 in (V, L) scaled by (ΔV, ΔL), with the same stepper and driver.
pub(super) fn trace_sn(pb: &Problem<'_>, seed: BoundaryPoint) -> BoundaryCurve {
    let problem = SnTrace {
        pb,
        scale: Vector2::new(pb.dv, pb.dl),
        u0: DVector::from_vec(vec![seed.v, seed.l]),
    };
    let tracer = Tracer::new(problem, seed, boundary_leg(false)).run();
    BoundaryCurve {
        kind: BoundaryKind::SaddleNode,
        points: tracer.curve().points,
    }
}

/// Where the segment from the last inside point `a` to `b` (scaled Hopf unknowns) leaves the
/// window: the edge coordinate is fixed there and the other two are corrected by Newton.
fn edge_point(
    pb: &Problem<'_>,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    scale: &Vector3<f64>,
    jac: impl Fn(&Vector3<f64>) -> (Vector2<f64>, nalgebra::Matrix2x3<f64>),
) -> Option<BoundaryPoint> {
    let (t, k, e) = pb.first_edge((a[0], a[1]), (b[0], b[1]), (scale[0], scale[1]))?;
    let mut x = a + (b - a) * t;
    for _ in 0..20 {
        let (f, j) = jac(&x);
        let mut m = Matrix3::zeros();
        for c in 0..3 {
            m[(0, c)] = j[(0, c)];
            m[(1, c)] = j[(1, c)];
        }
        m[(2, k)] = 1.0;
        let dx = m.lu().solve(&Vector3::new(f[0], f[1], x[k] - e))?;
        x -= dx;
        if dx.norm() < 1e-12 {
            let pt = BoundaryPoint {
                v: x[0] * scale[0],
                l: x[1] * scale[1],
                omega: x[2] * scale[2],
            };
            return (pt.v > 0.0 && pt.omega > 0.0 && pt.omega <= pb.spec.omega_max).then_some(pt);
        }
    }
    None
}

/// The saddle-node analogue of [`edge_point`].
fn sn_edge_point(
    pb: &Problem<'_>,
    pts: &[BoundaryPoint],
    out: BoundaryPoint,
    g: &impl Fn(&Vector2<f64>) -> (f64, Vector2<f64>),
    scale: &Vector2<f64>,
) -> Option<BoundaryPoint> {
    let a = pts.last()?;
    let (ua, ub) = (
        Vector2::new(a.v / scale[0], a.l / scale[1]),
        Vector2::new(out.v / scale[0], out.l / scale[1]),
    );
    let (t, k, e) = pb.first_edge((ua[0], ua[1]), (ub[0], ub[1]), (scale[0], scale[1]))?;
    let mut x = ua + (ub - ua) * t;
    x[k] = e;
    let free = 1 - k;
    for _ in 0..30 {
        let (f, gr) = g(&x);
        if gr[free] == 0.0 {
            return None;
        }
        let dx = f / gr[free];
        x[free] -= dx;
        if dx.abs() < 1e-13 {
            let pt = BoundaryPoint {
                v: x[0] * scale[0],
                l: x[1] * scale[1],
                omega: 0.0,
            };
            return (pt.v > 0.0).then_some(pt);
        }
    }
    None
}
