//! Folds (limit points) of periodic orbits and their curves in two parameters (the Fold 1–3
//! curves of seed Fig 3.8). A fold is where the shooting system's Jacobian in (x0, T),
//! A = [[M − I, f(Φ)], [f_refᵀ, 0]], is singular. Minimally augmented: the bordered system
//! [[A, b], [cᵀ, 0]] [v; g] = [0; 1] defines a scalar g that vanishes exactly at folds; its
//! derivatives are −wᵀ(∂A/∂z)v with w from the transposed system, where (∂A/∂z)v needs only one
//! extra tangent integration per unknown. Newton refines a fold at fixed second parameter; the
//! shared pseudo-arclength stepper continues it in two.

use super::branch::{Branch, BranchEvent};
use super::dominant::Variational;
use super::field::Family;
use super::flow::{FlowSettings, integrate};
use super::shooting::{Closure, Shooter, align_to_section, shooting_system};
use crate::continuation::{
    Arclength, ArclengthSettings, BranchProblem, Curve, Ends, EvalError, Hook, LegSettings,
    Located, NewtonSettings, SolveError, Traced, Tracer, TwoWay, newton,
};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// A fold of cycles.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct FoldPoint {
    /// All the family's parameters there.
    pub params: Vec<f64>,
    /// The period [s].
    pub period_s: f64,
    /// A point on the orbit.
    pub x0: Vec<f64>,
}

/// The fold system in z = (x0, T, p_free...).
#[derive(Clone, Debug)]
pub struct FoldSystem<F: Family> {
    f: F,
    free: Vec<usize>,
    x_ref: Vec<f64>,
    f_ref: Vec<f64>,
    b: DVector<f64>,
    c: DVector<f64>,
    closure: Closure,
    flow: FlowSettings,
    last: Option<(DVector<f64>, DVector<f64>, DVector<f64>)>,
}

fn bordered(a: &DMatrix<f64>, b: &DVector<f64>, c: &DVector<f64>) -> DMatrix<f64> {
    let m = a.nrows();
    let mut k = DMatrix::zeros(m + 1, m + 1);
    k.view_mut((0, 0), (m, m)).copy_from(a);
    k.view_mut((0, m), (m, 1)).copy_from(b);
    k.view_mut((m, 0), (1, m)).copy_from(&c.transpose());
    k
}

impl<F: Family> FoldSystem<F> {
    /// The fold system of `f` near the orbit (x0, T) at f's parameters, with `free` parameters
    /// (one to refine a fold, two to continue it). The borders come from the SVD of A there.
    pub fn new(
        f: F,
        free: Vec<usize>,
        eq: &[f64],
        x0: &[f64],
        period_s: f64,
        flow: FlowSettings,
    ) -> Result<(Self, Vec<f64>), SolveError> {
        let n = f.dim();
        let (xs, sec) = align_to_section(&f, eq, x0, period_s, &flow)?;
        let (fr, xr) = sec.normal_and_point(n);
        let mut u = DVector::zeros(n + 1);
        u.rows_mut(0, n).copy_from_slice(&xs);
        u[n] = period_s;
        let closure = Closure::for_guess(&f, &xs, period_s, &flow)?;
        let mut full = Shooter::new(Variational::Full, n);
        let (_, j, _, _) = shooting_system(&f, &u, &[], &xr, &fr, &closure, &mut full, &flow)?;
        let svd = nalgebra::linalg::SVD::try_new(j, true, true, 1e-15, 10_000)
            .ok_or(SolveError::Singular)?;
        let k = (0..svd.singular_values.len())
            .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
            .ok_or(SolveError::Singular)?;
        let (Some(uu), Some(vt)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
            return Err(SolveError::Singular);
        };
        let b = uu.column(k).into_owned();
        let c = vt.row(k).transpose();
        Ok((
            FoldSystem {
                f,
                free,
                x_ref: xr,
                f_ref: fr,
                b,
                c,
                closure,
                flow,
                last: None,
            },
            xs,
        ))
    }

    /// The field (at the last accepted point's parameters).
    pub fn field(&self) -> &F {
        &self.f
    }

    fn eval_z(&mut self, z: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        let n = self.f.dim();
        let nf = self.free.len();
        let (r, j, _, g) = shooting_system(
            &self.f,
            z,
            &self.free,
            &self.x_ref,
            &self.f_ref,
            &self.closure,
            &mut Shooter::new(Variational::Full, n),
            &self.flow,
        )?;
        let a = j.view((0, 0), (n + 1, n + 1)).into_owned();
        let k = bordered(&a, &self.b, &self.c);
        let mut e = DVector::zeros(n + 2);
        e[n + 1] = 1.0;
        let vg = k
            .clone()
            .lu()
            .solve(&e)
            .ok_or_else(|| EvalError("singular bordered fold system".into()))?;
        let wg = k
            .transpose()
            .lu()
            .solve(&e)
            .ok_or_else(|| EvalError("singular bordered fold system".into()))?;
        let gval = vg[n + 1];
        let v = vg.rows(0, n + 1).into_owned();
        let w = wg.rows(0, n + 1).into_owned();
        // (∂A/∂z_j) v by forward differences of (∂G/∂x0) v_x + (∂G/∂T) v_T, each side integrated
        // with the one tangent v_x: the integrator's steps follow the tangents' error too
        // (super::flow), so the base and the perturbed shots must carry the same tangents for
        // their steps, and so their truncation errors, to match
        let vx: Vec<f64> = v.rows(0, n).iter().copied().collect();
        let tf = self.closure.time_factor();
        let along = |gp: &F, zp: &DVector<f64>| -> Result<Vec<f64>, EvalError> {
            let x0p: Vec<f64> = zp.rows(0, n).iter().copied().collect();
            let mut end = integrate(
                gp,
                &x0p,
                self.closure.shot_time(zp[n]),
                std::slice::from_ref(&vx),
                &[],
                &self.flow,
                |_, _| true,
            )?;
            let mut fe = vec![0.0; n];
            gp.rhs(&end.x, &mut fe)?;
            self.closure.mirror(&mut fe);
            self.closure.mirror(&mut end.tangents[0]);
            Ok((0..n)
                .map(|i| end.tangents[0][i] + tf * fe[i] * v[n])
                .collect())
        };
        let base = along(&g, z)?;
        let mut dg = DVector::zeros(n + 1 + nf);
        let scale_x = g.state_scale();
        for jz in 0..n + 1 + nf {
            let mut zp = z.clone();
            let h = if jz < n {
                1e-7 * scale_x[jz]
            } else if jz == n {
                1e-7 * z[n].abs().max(1e-3)
            } else {
                1e-7 * g.param_scale(self.free[jz - n - 1])
            };
            zp[jz] += h;
            let mut gp = g.clone();
            if jz > n {
                gp.set_param(self.free[jz - n - 1], zp[jz])?;
            }
            let now = along(&gp, &zp)?;
            let mut d = 0.0;
            for i in 0..n {
                d += w[i] * (now[i] - base[i]) / h;
            }
            dg[jz] = -d;
        }
        let mut res = DVector::zeros(n + 2);
        res.rows_mut(0, n + 1).copy_from(&r);
        res[n + 1] = gval;
        let mut jac = DMatrix::zeros(n + 2, n + 1 + nf);
        jac.view_mut((0, 0), (n + 1, n + 1 + nf)).copy_from(&j);
        jac.row_mut(n + 1).copy_from(&dg.transpose());
        self.last = Some((z.clone(), v, w));
        Ok((res, jac))
    }

    fn accept_z(&mut self, z: &DVector<f64>) {
        let n = self.f.dim();
        let mut g = self.f.clone();
        for (k, &i) in self.free.iter().enumerate() {
            if g.set_param(i, z[n + 1 + k]).is_err() {
                return;
            }
        }
        self.f = g;
        if let Some((lz, v, w)) = &self.last
            && lz == z
        {
            let (vn, wn) = (v.norm(), w.norm());
            if vn > 0.0 && wn > 0.0 {
                self.c = v / vn;
                self.b = w / wn;
            }
        }
    }

    /// The fold at z (after a solve) as a [`FoldPoint`].
    pub fn point(&self, z: &DVector<f64>) -> FoldPoint {
        let n = self.f.dim();
        let mut g = self.f.clone();
        for (k, &i) in self.free.iter().enumerate() {
            let _ = g.set_param(i, z[n + 1 + k]);
        }
        FoldPoint {
            params: (0..g.param_names().len()).map(|i| g.param(i)).collect(),
            period_s: z[n],
            x0: z.rows(0, n).iter().copied().collect(),
        }
    }
}

impl<F: Family> Curve for FoldSystem<F> {
    fn eval(&mut self, u: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        self.eval_z(u)
    }
    fn accept(&mut self, u: &DVector<f64>) {
        self.accept_z(u);
    }
}

/// Refines the fold a branch passed between points `after` and `after + 1` (free parameter: the
/// branch's), by Newton on the fold system.
pub fn refine_fold<F: Family>(
    branch: &Branch<F>,
    event: &BranchEvent,
) -> Result<FoldPoint, SolveError> {
    let BranchEvent::Fold { after, value } = *event else {
        return Err(SolveError::BadStart("not a fold event".into()));
    };
    let p = branch.settings().param;
    let (a, b) = match (branch.points.get(after), branch.points.get(after + 1)) {
        (Some(a), Some(b)) => (a, b),
        _ => {
            return Err(SolveError::BadStart(format!(
                "no points around index {after}"
            )));
        }
    };
    let n = a.x0.len();
    let x0: Vec<f64> = (0..n).map(|i| 0.5 * (a.x0[i] + b.x0[i])).collect();
    let period = 0.5 * (a.period_s + b.period_s);
    let f = branch.field().with_param(p, value)?;
    let flow = branch.settings().flow;
    let (mut sys, xs) = FoldSystem::new(f, vec![p], branch.equilibrium(), &x0, period, flow)?;
    let mut z = DVector::zeros(n + 2);
    z.rows_mut(0, n).copy_from_slice(&xs);
    z[n] = period;
    z[n + 1] = value;
    let sol = newton(
        |z| sys.eval_z(z),
        z,
        &NewtonSettings {
            max_iterations: 15,
            tol: 1e-8,
            damped: true,
        },
    )?;
    // Newton may fall onto another solution of the fold system (a short-period orbit near the
    // equilibrium): a fold must be the orbit the branch turned on
    let sc = sys.field().state_scale();
    let eq = branch.equilibrium();
    let (mut moved, mut size) = (0.0f64, 0.0f64);
    for i in 0..n {
        moved = moved.max((sol.x[i] - xs[i]).abs() / sc[i]);
        size = size.max((xs[i] - eq[i]).abs() / sc[i]);
    }
    if (sol.x[n] - period).abs() > 0.25 * period || moved > 0.5 * size {
        return Err(SolveError::Eval(EvalError(format!(
            "the fold near {value:.6} refined to another orbit (period {:.4} s for {period:.4} s, \
             moved {moved:.3} for a size of {size:.3} in scaled state)",
            sol.x[n]
        ))));
    }
    Ok(sys.point(&sol.x))
}

/// A traced fold curve: its points in order and why each end ended.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FoldCurve {
    /// The points in order.
    pub points: Vec<FoldPoint>,
    /// Why it ended, both ways (its `Display` gives the numbers in words).
    pub end: Ends<FoldStop>,
    /// Generalized Hopf (Bautin) points where it ended on the Hopf boundary.
    pub bautin: Vec<FoldPoint>,
}

/// The event that stops a fold curve.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum FoldStop {
    /// The orbits shrink to the equilibrium: the fold curve meets the Hopf boundary at a
    /// generalized Hopf (Bautin) point, where the Hopf bifurcation changes sense. Detected when
    /// the fold's orbit comes within [`FoldSpan::bautin_size`] of the equilibrium.
    Bautin {
        /// The two parameters there.
        at: (f64, f64),
    },
}

impl std::fmt::Display for FoldStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FoldStop::Bautin { at: (a, b) } => write!(
                f,
                "reached a generalized Hopf (Bautin) point near ({a:.5}, {b:.5}): the orbits shrink to the equilibrium"
            ),
        }
    }
}

/// Where a fold curve may go: its two parameters, their windows and a point bound per direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FoldSpan {
    /// The two parameters (p1, p2).
    pub params: (usize, usize),
    /// p1's window.
    pub range1: (f64, f64),
    /// p2's window.
    pub range2: (f64, f64),
    /// Points per direction.
    pub max_points: usize,
    /// The Bautin event's threshold: the curve stops at a Bautin point ([`FoldStop::Bautin`])
    /// once the fold's orbit passes within this distance of the equilibrium (the largest
    /// |x0,i − x_eq,i| in the field's state scale). [`BAUTIN_SIZE`] by default.
    pub bautin_size: f64,
}

/// The default [`FoldSpan::bautin_size`]: 0.02 of the state scale, the threshold the fold tracer
/// has always used. Towards a Bautin point the fold's orbits shrink to the equilibrium and the
/// shooting system degenerates with them, so the curve is stopped a little before it.
pub const BAUTIN_SIZE: f64 = 0.02;

impl FoldSpan {
    /// `params` within `range1` × `range2`, `max_points` per direction, the default Bautin
    /// threshold.
    pub fn new(
        params: (usize, usize),
        range1: (f64, f64),
        range2: (f64, f64),
        max_points: usize,
    ) -> Self {
        FoldSpan {
            params,
            range1,
            range2,
            max_points,
            bautin_size: BAUTIN_SIZE,
        }
    }
}

/// A fold curve for the branch driver: the fold system in z = (x0, T, p1, p2), clipped to the
/// two parameters' windows (the point outside dropped), stopped by the Bautin event.
#[derive(Debug)]
pub struct FoldTrace<F: Family> {
    sys: FoldSystem<F>,
    z0: DVector<f64>,
    settings: ArclengthSettings,
    eq: Vec<f64>,
    span: FoldSpan,
}

impl<F: Family> BranchProblem for FoldTrace<F> {
    type Curve = FoldSystem<F>;
    type Point = FoldPoint;
    type Mark = FoldPoint;
    type Stop = FoldStop;

    fn locate(
        &mut self,
        st: &mut Arclength<FoldSystem<F>>,
        _points: &[FoldPoint],
    ) -> Result<Located<FoldPoint, FoldStop>, SolveError> {
        let n = self.eq.len();
        let z = st.point();
        let (a, b) = (z[n + 1], z[n + 2]);
        let (r1, r2) = (self.span.range1, self.span.range2);
        if a < r1.0 || a > r1.1 || b < r2.0 || b > r2.1 {
            return Ok(Located::Outside {
                crossing: None,
                at: vec![a, b],
            });
        }
        Ok(Located::Inside {
            point: st.curve().point(&z),
            progress: None,
        })
    }

    /// The Bautin event: the fold's orbit within [`FoldSpan::bautin_size`] of the equilibrium.
    fn event(
        &mut self,
        st: &Arclength<FoldSystem<F>>,
        _points: &[FoldPoint],
        p: &FoldPoint,
    ) -> Hook<FoldPoint, FoldStop> {
        let n = self.eq.len();
        let z = st.point();
        let sc = st.curve().field().state_scale();
        let size = (0..n).fold(0.0f64, |m, i| m.max(((z[i] - self.eq[i]) / sc[i]).abs()));
        if size < self.span.bautin_size {
            Hook {
                mark: Some(p.clone()),
                stop: Some(FoldStop::Bautin {
                    at: (z[n + 1], z[n + 2]),
                }),
            }
        } else {
            Hook::default()
        }
    }
}

impl<F: Family> TwoWay for FoldTrace<F> {
    fn start(&mut self, sense: f64) -> Result<Arclength<FoldSystem<F>>, SolveError> {
        let n = self.eq.len();
        let mut dir = DVector::zeros(n + 3);
        dir[n + 2] = sense;
        dir[n + 1] = sense * 1e-3;
        Arclength::new(
            self.sys.clone(),
            self.z0.clone(),
            &dir,
            self.settings.clone(),
        )
    }
}

/// Continues a fold in two parameters both ways from a start, one point per [`Self::step`].
#[derive(Debug)]
pub struct FoldTracer<F: Family> {
    tracer: Tracer<FoldTrace<F>>,
}

impl<F: Family> FoldTracer<F> {
    /// Prepares the continuation of the fold `start` of `f` within `span`.
    pub fn new(
        f: &F,
        eq: &[f64],
        start: &FoldPoint,
        span: FoldSpan,
        flow: FlowSettings,
    ) -> Result<Self, SolveError> {
        let FoldSpan {
            params,
            range1,
            range2,
            max_points,
            ..
        } = span;
        let n = f.dim();
        let mut g = f.clone();
        for (i, v) in start.params.iter().enumerate() {
            g.set_param(i, *v)?;
        }
        let (sys, xs) = FoldSystem::new(
            g.clone(),
            vec![params.0, params.1],
            eq,
            &start.x0,
            start.period_s,
            flow,
        )?;
        let mut z0 = DVector::zeros(n + 3);
        z0.rows_mut(0, n).copy_from_slice(&xs);
        z0[n] = start.period_s;
        z0[n + 1] = g.param(params.0);
        z0[n + 2] = g.param(params.1);
        let mut scale = g.state_scale();
        scale.push(start.period_s.max(1e-6));
        let w1 = (range1.1 - range1.0).abs();
        let w2 = (range2.1 - range2.0).abs();
        scale.push(g.param_scale(params.0).max(0.1 * w1));
        scale.push(g.param_scale(params.1).max(0.1 * w2));
        let settings = ArclengthSettings {
            h_start: 0.02,
            h_min: 1e-5,
            h_max: 0.15,
            newton: NewtonSettings {
                max_iterations: 7,
                tol: 1e-7,
                damped: false,
            },
            scale,
            ..ArclengthSettings::default()
        };
        let problem = FoldTrace {
            sys,
            z0,
            settings,
            eq: eq.to_vec(),
            span,
        };
        let leg = LegSettings {
            max_points,
            closure: None,
        };
        Ok(FoldTracer {
            tracer: Tracer::new(problem, start.clone(), leg),
        })
    }

    /// One more point (or the start of the second half); `false` once both halves have ended.
    pub fn step(&mut self) -> bool {
        self.tracer.step()
    }

    /// Points so far (both halves, in order, the start between them).
    pub fn curve(&self) -> FoldCurve {
        let Traced { points, ends } = self.tracer.curve();
        FoldCurve {
            points,
            end: ends,
            bautin: self.tracer.marks().to_vec(),
        }
    }

    /// The parameters it varies.
    pub fn params(&self) -> (usize, usize) {
        self.tracer.problem().span.params
    }
}

/// Continues a fold within `span`, both ways from `start`.
pub fn fold_curve<F: Family>(
    f: &F,
    eq: &[f64],
    start: &FoldPoint,
    span: FoldSpan,
    flow: FlowSettings,
) -> Result<FoldCurve, SolveError> {
    let mut t = FoldTracer::new(f, eq, start, span, flow)?;
    while t.step() {}
    Ok(t.curve())
}
