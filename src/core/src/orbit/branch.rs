//! Branches of periodic orbits in one parameter (as AUTO97 in seed sec. 3.4): the shooting system
//! continued by the shared pseudo-arclength stepper, each point with its Floquet multipliers and
//! stability; folds (limit points of cycles) found where the tangent's parameter component changes
//! sign, period doublings and tori where multipliers leave the unit circle at −1 or as a complex
//! pair. One point per [`Branch::step`], so the page can spread a branch over frames.

pub use super::branch_point::{Advance, BranchEnd, BranchEvent, BranchPoint, BranchSettings};
use super::dominant::MapJacobian;
use super::field::Family;
use super::flow::FlowSettings;
use super::shooting::{
    Closure, Orbit, Shooter, Shot, align_to_section, orbit_samples, shooting_system, solve_orbit_on,
};
use crate::continuation::{
    Arclength, BranchProblem, ClosureTest, Curve, End, EvalError, Hook, Leg, LegSettings, Located,
    NewtonSettings, Progress, SolveError,
};
use nalgebra::{DMatrix, DVector};

/// The shooting system in (x0, T, p) as a [`Curve`], with a fixed Poincaré section through the
/// equilibrium as phase condition ([`super::shooting::Section`]): a reference that moved with each
/// point would let x0 slide along the orbits and the branch turn back where it has no fold.
#[derive(Clone, Debug)]
pub struct OrbitCurve<F: Family> {
    f: F,
    free: usize,
    x_ref: Vec<f64>,
    f_ref: Vec<f64>,
    closure: Closure,
    flow: FlowSettings,
    /// The shots' memory: the tangents' basis (all unit vectors, or the dominant subspace carried
    /// along the branch: Newton–Picard, [`super::dominant`]) and the frozen steps of the current
    /// corrector (recorded anew at each accepted point).
    shooter: Shooter,
    last: Option<(DVector<f64>, Shot)>,
    accepted_map: Option<MapJacobian>,
    /// The last accepted point (its secant to the next is the shooter's hint).
    accepted: Option<DVector<f64>>,
    /// Shots integrated so far (work counter for benchmarks).
    pub shots: usize,
    /// Integrator steps taken so far.
    pub flow_steps: usize,
}

impl<F: Family> OrbitCurve<F> {
    /// The curve of orbits of `f` in parameter `free`.
    pub fn new(f: F, free: usize, flow: FlowSettings) -> Self {
        let n = f.dim();
        OrbitCurve {
            f,
            free,
            x_ref: vec![0.0; n],
            f_ref: vec![0.0; n],
            closure: Closure::Full,
            shooter: Shooter::new(flow.variational, n),
            flow,
            last: None,
            accepted_map: None,
            accepted: None,
            shots: 0,
            flow_steps: 0,
        }
    }

    /// The field (at the parameters of the last accepted point).
    pub fn field(&self) -> &F {
        &self.f
    }

    /// How the shots close the orbits (half the period for symmetric ones).
    pub fn closure(&self) -> &Closure {
        &self.closure
    }

    /// The phase condition: the plane ⟨normal, x0 − point⟩ = 0.
    pub fn phase_plane(&self) -> PhasePlane {
        PhasePlane {
            normal: self.f_ref.clone(),
            point: self.x_ref.clone(),
        }
    }
}

impl<F: Family> Curve for OrbitCurve<F> {
    fn eval(&mut self, u: &DVector<f64>) -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        let (r, j, shot, _) = shooting_system(
            &self.f,
            u,
            &[self.free],
            &self.x_ref,
            &self.f_ref,
            &self.closure,
            &mut self.shooter,
            &self.flow,
        )?;
        self.shots += 1;
        self.flow_steps += shot.steps;
        self.last = Some((u.clone(), shot));
        Ok((r, j))
    }

    fn accept(&mut self, u: &DVector<f64>) {
        let n = self.f.dim();
        self.shooter.forget_steps();
        if let Some(prev) = self.accepted.replace(u.clone()) {
            let d: Vec<f64> = (0..n).map(|i| u[i] - prev[i]).collect();
            if d.iter().any(|x| *x != 0.0) {
                self.shooter.basis.set_hint(d);
            }
        }
        if self.f.set_param(self.free, u[n + 1]).is_err() {
            return;
        }
        self.accepted_map = match &self.last {
            Some((lu, shot)) if lu == u => shot.map.clone(),
            _ => None,
        };
    }
}

/// Whether a branch's points pass through the orbit of period `period_s` and amplitudes
/// `amplitude` at `value` of parameter `param`: two consecutive points on either side of it whose
/// interpolated period is within 1 % and amplitudes within 3 % (of the largest) of the orbit's,
/// so that a simulated cycle on a branch already computed is not continued twice, while one on an
/// isola of the same period is.
pub fn passes_through(
    points: &[BranchPoint],
    param: usize,
    value: f64,
    period_s: f64,
    amplitude: &[f64],
) -> bool {
    let top = amplitude.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    points.windows(2).any(|w| {
        let (a, c) = (&w[0], &w[1]);
        let (pa, pc) = (a.params[param], c.params[param]);
        if (pa - value) * (pc - value) > 0.0 || pa == pc {
            return false;
        }
        let t = (value - pa) / (pc - pa);
        let per = a.period_s + t * (c.period_s - a.period_s);
        let amp_ok = a
            .amplitude
            .iter()
            .zip(&c.amplitude)
            .zip(amplitude)
            .all(|((x, y), z)| (x + t * (y - x) - z).abs() <= 0.03 * top);
        (per - period_s).abs() < 0.01 * period_s && amp_ok
    })
}

/// A phase condition ⟨normal, x0 − point⟩ = 0: a hyperplane the orbits cross.
#[derive(Clone, Debug, PartialEq)]
pub struct PhasePlane {
    /// Its normal.
    pub normal: Vec<f64>,
    /// A point on it.
    pub point: Vec<f64>,
}

/// A branch being computed: one direction of the branch driver ([`Leg`]) on the shooting
/// system, its points (the start first), events and end.
#[derive(Debug)]
pub struct Branch<F: Family> {
    leg: Leg<OrbitTrace<F>>,
    trace: OrbitTrace<F>,
    /// The points so far.
    pub points: Vec<BranchPoint>,
    /// Folds, period doublings and tori met so far.
    pub events: Vec<BranchEvent>,
    /// Set when the branch has ended.
    pub end: Option<BranchEnd>,
}

/// The orbit branch for the branch driver: its window in the free parameter, the period and
/// amplitude bounds, each point with its Floquet multipliers, and the event hook that marks
/// folds, period doublings and tori and stops where the orbits shrink to the equilibrium.
#[derive(Debug)]
struct OrbitTrace<F: Family> {
    s: BranchSettings,
    equilibrium: Vec<f64>,
    last_tangent_p: f64,
    /// The point before the last fold marked, if any.
    last_fold_after: Option<usize>,
    _family: std::marker::PhantomData<F>,
}

/// Scales of the unknowns (x0, T, p): the field's state scale, the period, and for the parameter
/// the larger of its own scale and a tenth of the window (so wide windows take long steps).
fn unknown_scale<F: Family>(f: &F, period_s: f64, param: usize, range: (f64, f64)) -> Vec<f64> {
    let mut s = f.arclength_scale();
    s.push(period_s.abs().max(1e-6));
    let w = (range.1 - range.0).abs();
    s.push(
        f.param_scale(param)
            .max(if w.is_finite() { 0.1 * w } else { 0.0 }),
    );
    s
}

impl<F: Family> Branch<F> {
    /// Starts at a solved orbit of `f` (at f's current parameters), heading towards larger
    /// (`sense` > 0) or smaller values of the free parameter. `equilibrium` is the state the
    /// amplitudes are measured from.
    pub fn from_orbit(
        f: F,
        orbit: &Orbit,
        equilibrium: Vec<f64>,
        sense: f64,
        s: BranchSettings,
    ) -> Result<Self, SolveError> {
        let n = f.dim();
        let mut u = DVector::zeros(n + 2);
        u.rows_mut(0, n).copy_from_slice(&orbit.x0);
        u[n] = orbit.period_s;
        u[n + 1] = f.param(s.param);
        let mut dir = DVector::zeros(n + 2);
        dir[n + 1] = sense.signum();
        Self::from_point(f, u, dir, equilibrium, s)
    }

    /// Starts at u = (x0, T, p) on the branch, heading along `direction` (in u's units).
    pub fn from_point(
        f: F,
        u: DVector<f64>,
        direction: DVector<f64>,
        equilibrium: Vec<f64>,
        s: BranchSettings,
    ) -> Result<Self, SolveError> {
        let n = f.dim();
        if u.len() != n + 2 || equilibrium.len() != n {
            return Err(SolveError::BadStart(format!(
                "{} unknowns for a field of dimension {n}",
                u.len()
            )));
        }
        let mut f0 = f.clone();
        f0.set_param(s.param, u[n + 1])?;
        let x0: Vec<f64> = u.rows(0, n).iter().copied().collect();
        // the phase condition: the section through the equilibrium, and the start moved onto it
        let (xs, sec) = align_to_section(&f0, &equilibrium, &x0, u[n], &s.flow)?;
        let orbit = solve_orbit_on(
            &f0,
            &xs,
            u[n],
            &sec,
            &s.flow,
            &NewtonSettings {
                max_iterations: 10,
                tol: s.start_tol.max(1e-9),
                damped: true,
            },
        )?;
        let (normal, point) = sec.normal_and_point(n);
        let mut u = u;
        u.rows_mut(0, n).copy_from_slice(&orbit.x0);
        u[n] = orbit.period_s;
        Self::from_solution(
            f0,
            u,
            direction,
            equilibrium,
            s,
            PhasePlane { normal, point },
            orbit.closure,
        )
    }

    /// Starts at u = (x0, T, p) that already solves the shooting system of `closure` with the
    /// phase condition `phase` (e.g. the small orbits at a Hopf point, [`super::hopf`]), heading
    /// along `direction`. The phase plane stays fixed along the branch.
    pub fn from_solution(
        f: F,
        u: DVector<f64>,
        direction: DVector<f64>,
        equilibrium: Vec<f64>,
        mut s: BranchSettings,
        phase: PhasePlane,
        closure: Closure,
    ) -> Result<Self, SolveError> {
        let n = f.dim();
        if u.len() != n + 2
            || equilibrium.len() != n
            || phase.normal.len() != n
            || phase.point.len() != n
        {
            return Err(SolveError::BadStart(format!(
                "{} unknowns, a phase plane in {} dimensions for a field of dimension {n}",
                u.len(),
                phase.normal.len()
            )));
        }
        if s.arclength.scale.is_empty() {
            s.arclength.scale = unknown_scale(&f, u[n], s.param, s.range);
        }
        let mut f0 = f;
        f0.set_param(s.param, u[n + 1])?;
        let mut curve = OrbitCurve::new(f0, s.param, s.flow);
        curve
            .shooter
            .basis
            .set_hint(direction.rows(0, n).iter().copied().collect());
        curve.x_ref = phase.point;
        curve.f_ref = phase.normal;
        curve.closure = closure;
        let stepper = Arclength::new(curve, u.clone(), &direction, s.arclength.clone())?;
        let trace = OrbitTrace {
            last_tangent_p: stepper.tangent_scaled()[n + 1],
            last_fold_after: None,
            s,
            equilibrium,
            _family: std::marker::PhantomData,
        };
        let mut leg = Leg::new(stepper, trace.leg_settings());
        // the start point: its monodromy from one more evaluation
        let p0 = trace.point_here(leg.stepper_mut(), &u, None)?;
        Ok(Branch {
            leg,
            trace,
            points: vec![p0],
            events: Vec::new(),
            end: None,
        })
    }

    /// The equilibrium the amplitudes are measured from.
    pub fn equilibrium(&self) -> &[f64] {
        &self.trace.equilibrium
    }

    /// The settings.
    pub fn settings(&self) -> &BranchSettings {
        &self.trace.s
    }

    /// The shooting curve (work counters).
    pub fn curve(&self) -> &OrbitCurve<F> {
        self.leg.stepper().curve()
    }

    /// The field at the last accepted point.
    pub fn field(&self) -> &F {
        self.leg.stepper().curve().field()
    }

    /// Computes one more point; returns `false` once the branch has ended (see [`Self::end`]).
    pub fn step(&mut self) -> bool {
        loop {
            match self.advance() {
                Advance::Working => {}
                Advance::Point => return true,
                Advance::Ended => return false,
            }
        }
    }

    /// A slice of [`Self::step`]: one shooting residual of the corrector
    /// ([`Arclength::step_slice`]), and when that accepts a point, the point with its Floquet
    /// multipliers and the checks that may end the branch ([`Leg::advance`]).
    pub fn advance(&mut self) -> Advance {
        if self.end.is_some() {
            return Advance::Ended;
        }
        let a = self
            .leg
            .advance(&mut self.trace, &mut self.points, &mut self.events);
        if a == Advance::Ended {
            let end = match self.leg.end() {
                Some(End::LeftWindow { at }) => BranchEnd::Window {
                    value: at.first().copied().unwrap_or(f64::NAN),
                },
                Some(End::Closed) => BranchEnd::Closed,
                Some(End::Stopped(e)) => e.clone(),
                Some(e @ (End::StepTooSmall { .. } | End::Failed(_) | End::StartFailed(_))) => {
                    BranchEnd::Failed(e.error().unwrap_or(SolveError::Singular))
                }
                Some(End::MaxPoints { .. }) | None => BranchEnd::MaxPoints,
            };
            if let BranchEnd::Equilibrium { .. } = end {
                // the parameter turns at the Hopf point itself, where the orbits shrink to the
                // equilibrium: that is not a fold of cycles
                if let Some(BranchEvent::Fold { after: a, .. }) = self.events.last()
                    && *a + 2 >= self.points.len()
                {
                    self.events.pop();
                }
            }
            self.end = Some(end);
        }
        a
    }

    /// Steps until the branch ends.
    pub fn run(&mut self) -> &BranchEnd {
        while self.step() {}
        self.end.as_ref().unwrap_or(&BranchEnd::MaxPoints)
    }
}

impl<F: Family> OrbitTrace<F> {
    /// The driver's settings: the point bound, and closed when back at the start (scaled
    /// distance in p, T and the amplitudes below two steps) after two events and nine points.
    fn leg_settings(&self) -> LegSettings {
        LegSettings {
            max_points: self.s.max_points,
            closure: Some(ClosureTest {
                after_travel: None,
                min_points: 9,
                min_marks: 2,
                factor: 2.0,
                floor: self.s.arclength.h_max * 0.1,
            }),
        }
    }

    /// The branch point at u (its return map's Jacobian `m` if the corrector kept it, else from
    /// one more evaluation).
    fn point_here(
        &self,
        st: &mut Arclength<OrbitCurve<F>>,
        u: &DVector<f64>,
        m: Option<MapJacobian>,
    ) -> Result<BranchPoint, SolveError> {
        let n = st.curve().field().dim();
        let m = match m {
            Some(m) => m,
            None => {
                let (_, j) = st.curve_mut().eval(u)?;
                match st
                    .curve()
                    .last
                    .as_ref()
                    .and_then(|(_, shot)| shot.map.clone())
                {
                    Some(m) => m,
                    None => MapJacobian::Dense(
                        j.view((0, 0), (n, n)).into_owned() + DMatrix::identity(n, n),
                    ),
                }
            }
        };
        let x0: Vec<f64> = u.rows(0, n).iter().copied().collect();
        let closure = st.curve().closure().clone();
        // a symmetric orbit about an equilibrium the symmetry fixes reaches its extremes in
        // either half
        let mut mirrored_eq = self.equilibrium.clone();
        closure.mirror(&mut mirrored_eq);
        let span = if mirrored_eq == self.equilibrium {
            closure.shot_time(u[n])
        } else {
            u[n]
        };
        let orbit = Orbit::from_map(x0.clone(), u[n], &m, closure)?;
        let mut g = st.curve().field().clone();
        g.set_param(self.s.param, u[n + 1])?;
        let samples = orbit_samples(&g, &x0, span, 4, &self.s.flow)?;
        let mut amp = vec![0.0f64; n];
        for (_, x) in &samples {
            for i in 0..n {
                amp[i] = amp[i].max((x[i] - self.equilibrium[i]).abs());
            }
        }
        let params = g
            .param_names()
            .iter()
            .enumerate()
            .map(|(i, _)| g.param(i))
            .collect();
        Ok(BranchPoint {
            params,
            period_s: u[n],
            x0,
            amplitude: amp,
            floquet_max_abs: orbit.floquet_max_abs(),
            unstable_multipliers: orbit.unstable_multipliers(),
            stable: orbit.stable(),
            multipliers: orbit.nontrivial_multipliers(),
        })
    }

    fn prev_u(&self, prev: &BranchPoint) -> DVector<f64> {
        let n = prev.x0.len();
        let mut u = DVector::zeros(n + 2);
        u.rows_mut(0, n).copy_from_slice(&prev.x0);
        u[n] = prev.period_s;
        u[n + 1] = prev.params[self.s.param];
        u
    }
}

/// The fold between the stepper's previous point A and its current one B (scaled distance `h`,
/// the tangent's parameter components `ta` at A and `tb` at B, of opposite signs): the extreme
/// value of the parameter p along the curve there. Near a fold p(s) is a parabola in the
/// arclength s, so three corrector solves of a copy of the stepper turned round, at s* (where
/// the tangent's component, linear between A and B, vanishes) and s* ± δ back from B, give its
/// vertex; the values are as accurate as the corrector, while the tangent's component itself
/// carries the Jacobian's error (≈ 1e-4 with Newton–Picard), so its zero is not sought. `None`
/// if a solve fails (then the caller keeps the quadratic estimate from A and B). On the tyre's
/// row this moves the folds by ~1e-4 m/s from that estimate at the branch's usual steps.
fn refine_fold<C: crate::continuation::Curve + Clone>(
    st: &Arclength<C>,
    h: f64,
    ta: f64,
    tb: f64,
    p: usize,
) -> Option<f64> {
    if !(h > 0.0 && ta != tb) {
        return None;
    }
    let s_star = (h * tb / (tb - ta)).clamp(0.1 * h, 0.9 * h);
    let delta = 0.5 * s_star.min(h - s_star).min(0.1 * h);
    let at = |s: f64| -> Option<f64> {
        let mut back = st.clone();
        back.reverse();
        back.set_step_length(s);
        let info = back.step().ok()?;
        // a halved step is not where it was asked
        ((info.h - s).abs() <= 1e-12 * s.max(1.0)).then(|| back.point()[p])
    };
    let (vm, v0, vp) = (at(s_star - delta)?, at(s_star)?, at(s_star + delta)?);
    let curv = vp - 2.0 * v0 + vm;
    let offset = if curv != 0.0 {
        0.5 * (vm - vp) / curv
    } else {
        f64::INFINITY
    };
    let value = if offset.abs() <= 2.0 {
        v0 - 0.125 * (vp - vm) * (vp - vm) / curv
    } else {
        // not parabolic over the three: the most extreme of them
        let ext = if ta > 0.0 { f64::max } else { f64::min };
        ext(ext(vm, v0), vp)
    };
    value.is_finite().then_some(value)
}

impl<F: Family> BranchProblem for OrbitTrace<F> {
    type Curve = OrbitCurve<F>;
    type Point = BranchPoint;
    type Mark = BranchEvent;
    type Stop = BranchEnd;

    /// The window in the free parameter (the point just outside kept: a crossing of the
    /// window's edge stays on the branch), the period and amplitude bounds, the point with its
    /// Floquet multipliers, and its distance from the start.
    fn locate(
        &mut self,
        st: &mut Arclength<OrbitCurve<F>>,
        points: &[BranchPoint],
    ) -> Result<Located<BranchPoint, BranchEnd>, SolveError> {
        let n = st.curve().field().dim();
        let u = st.point();
        let p = u[n + 1];
        if p < self.s.range.0 || p > self.s.range.1 {
            let m = st.curve_mut().accepted_map.take();
            return Ok(Located::Outside {
                crossing: self.point_here(st, &u, m).ok(),
                at: vec![p],
            });
        }
        if u[n] > self.s.period_max_s {
            return Ok(Located::Stopped(BranchEnd::PeriodBound { period_s: u[n] }));
        }
        let too_large = self.s.amplitude_max.and_then(|(k, max)| {
            let a = points.last()?.amplitude.get(k).copied()?;
            (a > max).then_some(a)
        });
        if let Some(amplitude) = too_large {
            return Ok(Located::Stopped(BranchEnd::AmplitudeBound { amplitude }));
        }
        let m = st.curve_mut().accepted_map.take();
        let pt = self.point_here(st, &u, m)?;
        let scale = &self.s.arclength.scale;
        let sc = st.curve().field().state_scale();
        // back at the start: the scaled distance in p, T and the amplitudes
        let gap = points.first().map_or(f64::INFINITY, |first| {
            ((p - first.params[self.s.param]) / scale[n + 1])
                .abs()
                .max((pt.period_s - first.period_s).abs() / scale[n])
                .max(
                    pt.amplitude
                        .iter()
                        .zip(&first.amplitude)
                        .zip(&sc)
                        .fold(0.0f64, |m, ((a, b), s)| m.max((a - b).abs() / s)),
                )
        });
        Ok(Located::Inside {
            point: pt,
            progress: Some(Progress {
                moved: 0.0,
                to_start: gap,
            }),
        })
    }

    /// Folds where the tangent's parameter component changes sign, period doublings and tori
    /// where the unstable multipliers change; stops where the orbits shrink to the equilibrium.
    fn event(
        &mut self,
        st: &Arclength<OrbitCurve<F>>,
        points: &[BranchPoint],
        pt: &BranchPoint,
    ) -> Hook<BranchEvent, BranchEnd> {
        let n = st.curve().field().dim();
        let u = st.point();
        let p = u[n + 1];
        let scale = &self.s.arclength.scale;
        let tp = st.tangent_scaled()[n + 1];
        let after = points.len() - 1;
        let mut mark = None;
        if let Some(prev) = points.last() {
            let pa = prev.params[self.s.param];
            if tp.signum() != self.last_tangent_p.signum() && tp != 0.0 {
                // p(s) quadratic between the two points: p' linear, zero at s*
                let h = ((&u - self.prev_u(prev))
                    .component_div(&DVector::from_column_slice(scale)))
                .norm();
                let (ta, tb) = (self.last_tangent_p, tp);
                let ds = h * ta / (ta - tb);
                let estimate = pa + 0.5 * ta * ds * scale[n + 1];
                let value = refine_fold(st, h, ta, tb, n + 1).unwrap_or(estimate);
                mark = Some(BranchEvent::Fold { after, value });
                self.last_fold_after = Some(after);
            } else if prev.unstable_multipliers != pt.unstable_multipliers
                // at a fold a real multiplier crosses 1 beside the trivial one; where the tangent's
                // sign change falls a point or two from the stability change (the tangent carries
                // Newton–Picard's Jacobian error there), the two multipliers near 1 can read as a
                // complex pair: that is the fold's crossing, not a torus
                && self.last_fold_after.is_none_or(|a| after > a + 2)
            {
                let value = 0.5 * (pa + p);
                let near = pt
                    .multipliers
                    .iter()
                    .chain(prev.multipliers.iter())
                    .min_by(|a, b| (a.norm() - 1.0).abs().total_cmp(&(b.norm() - 1.0).abs()));
                mark = match near {
                    Some(m) if m.im.abs() > 1e-3 * m.norm() => {
                        Some(BranchEvent::Torus { after, value })
                    }
                    Some(m) if m.re < 0.0 => Some(BranchEvent::PeriodDoubling { after, value }),
                    _ => None,
                };
            }
        }
        self.last_tangent_p = tp;
        let collapsed = pt
            .amplitude
            .iter()
            .zip(st.curve().field().state_scale())
            .all(|(a, s)| *a < 1e-4 * s);
        Hook {
            mark,
            stop: collapsed.then_some(BranchEnd::Equilibrium { value: p }),
        }
    }
}
