//! Single shooting for periodic orbits: x0 on the orbit and the period T solve G(x0; T) − x0 = 0
//! with a phase condition ⟨f(x_ref), x0 − x_ref⟩ = 0, where the return map G is the flow over the
//! period, G = Φ(T; ·), or for an orbit symmetric under the field's involution S (x(t + T/2) =
//! S x(t)) the mirrored flow over half of it, G = S Φ(T/2; ·), which halves the work
//! ([`Closure`]). The Jacobian comes from the variational equations: ∂G/∂x0 (at a solution the
//! monodromy matrix M, or for the half map its square root, M = (∂G/∂x0)²), ∂G/∂T from f at the
//! end, and ∂G/∂p by a forced tangent. Floquet multipliers are M's eigenvalues. A large field
//! (the tyre's contact line) carries only the dominant subspace's tangents ([`super::dominant`]:
//! Newton–Picard), and its multipliers are the dominant ones.

use super::dominant::{MapJacobian, Monodromy, ShotBasis, Variational};
use super::field::Family;
pub use super::floquet::floquet_multipliers;
use super::flow::{FlowSettings, Forcing, StepSchedule, Steps, integrate, integrate_on};
use crate::continuation::{EvalError, NewtonSettings, SolveError, newton};
use crate::stability::C64;
use nalgebra::{DMatrix, DVector};

/// Newton for a single orbit: damped, 15 iterations, corrections to 1e-8 (scaled by nothing: the
/// integrator's rtol of 1e-7 puts a floor of that order under what a shot can resolve).
pub const ORBIT_NEWTON: NewtonSettings = NewtonSettings {
    max_iterations: 15,
    tol: 1e-8,
    damped: true,
};

/// How a shot closes an orbit: after the whole period, x(T) = x0, or, for an orbit symmetric
/// under the field's involution S ([`super::field::VectorField::symmetry`]), after half of it,
/// x(T/2) = S x0. The half shot integrates half as far for the same orbit.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Closure {
    /// G = Φ(T; ·).
    Full,
    /// G = S Φ(T/2; ·) with S = diag(the signs).
    Half(Vec<f64>),
}

impl Closure {
    /// The time a shot of period `period_s` integrates over.
    pub fn shot_time(&self, period_s: f64) -> f64 {
        match self {
            Closure::Full => period_s,
            Closure::Half(_) => 0.5 * period_s,
        }
    }

    /// ∂(shot time)/∂T.
    pub fn time_factor(&self) -> f64 {
        match self {
            Closure::Full => 1.0,
            Closure::Half(_) => 0.5,
        }
    }

    /// x ↦ S x (the identity for [`Closure::Full`]).
    pub fn mirror(&self, x: &mut [f64]) {
        if let Closure::Half(signs) = self {
            x.iter_mut().zip(signs).for_each(|(v, s)| *v *= s);
        }
    }

    /// The closure for an orbit guess (x0, T) of `f`: [`Closure::Half`] if the field has a
    /// symmetry and the guess is nearly symmetric (S Φ(T/2; x0) within a fifth of the half
    /// orbit's extent from x0, in the field's state scale), else [`Closure::Full`].
    pub fn for_guess<F: Family>(
        f: &F,
        x0: &[f64],
        period_s: f64,
        s: &FlowSettings,
    ) -> Result<Self, EvalError> {
        let Some(signs) = f.symmetry() else {
            return Ok(Closure::Full);
        };
        if signs.len() != f.dim() || signs.iter().any(|v| v.abs() != 1.0) {
            return Ok(Closure::Full);
        }
        let half = Closure::Half(signs);
        let end = integrate(f, x0, 0.5 * period_s, &[], &[], s, |_, _| true)?;
        let sc = f.state_scale();
        let mut mirrored = end.x.clone();
        half.mirror(&mut mirrored);
        let (mut off, mut extent) = (0.0f64, 0.0f64);
        for i in 0..x0.len() {
            off = off.max((mirrored[i] - x0[i]).abs() / sc[i]);
            extent = extent.max((end.x[i] - x0[i]).abs() / sc[i]);
        }
        Ok(if off <= 0.2 * extent {
            half
        } else {
            Closure::Full
        })
    }

    /// The monodromy matrix over the whole period from the return map's Jacobian ∂G/∂x0 at a
    /// solution: itself, or its square for the half map (M = S M_h S M_h = (S M_h)², as
    /// DΦ(S x) = S DΦ(x) S); on the dominant subspace, its restriction Vᵀ W (squared likewise).
    pub fn monodromy(&self, map: &MapJacobian) -> Monodromy {
        let square = |m: DMatrix<f64>| match self {
            Closure::Full => m,
            Closure::Half(_) => super::dominant::product(&m, &m),
        };
        match map {
            MapJacobian::Dense(m) => Monodromy::Full(square(m.clone())),
            MapJacobian::Dominant { .. } => Monodromy::Dominant {
                basis: map.dominant_basis().unwrap_or_default(),
                restricted: square(map.spectral_matrix()),
            },
        }
    }

    /// The Floquet multipliers from ∂G/∂x0: its eigenvalues (on the dominant subspace, the Ritz
    /// values), squared for the half map (more accurate than the eigenvalues of the squared
    /// matrix when some are tiny).
    pub fn multipliers(&self, map: &MapJacobian) -> Option<Vec<C64>> {
        let nu = floquet_multipliers(&map.spectral_matrix())?;
        Some(match self {
            Closure::Full => nu,
            Closure::Half(_) => nu.iter().map(|v| v * v).collect(),
        })
    }
}

/// One shot over a period candidate: the return map G of the [`Closure`] and its derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct Shot {
    /// G(x0; T): Φ(T; x0), or S Φ(T/2; x0).
    pub x_end: Vec<f64>,
    /// ∂G/∂T: f(Φ(T; x0)), or ½ S f(Φ(T/2; x0)).
    pub f_end: Vec<f64>,
    /// ∂G/∂x0, if asked for (the monodromy matrix, or S M_h for the half map): whole, or on the
    /// dominant subspace.
    pub map: Option<MapJacobian>,
    /// ∂G/∂p_i for each parameter asked for.
    pub sensitivities: Vec<Vec<f64>>,
    /// Integrator steps.
    pub steps: usize,
}

/// What the shots of one solve, or of one branch, carry from one to the next: the tangents'
/// basis (all unit vectors, or the dominant subspace: [`ShotBasis`]) and the frozen step
/// schedule ([`StepSchedule`]: the first shot records its steps, the next ones replay them, so
/// the return map Newton solves is smooth in (x0, T) and its Jacobian exact).
#[derive(Clone, Debug)]
pub struct Shooter {
    /// The tangents' basis.
    pub basis: ShotBasis,
    schedule: Option<StepSchedule>,
}

impl Shooter {
    /// A shooter for a field of dimension `n` whose Jacobians come from `variational`.
    pub fn new(variational: Variational, n: usize) -> Self {
        Shooter {
            basis: ShotBasis::new(variational, n),
            schedule: None,
        }
    }

    /// Drops the frozen steps: the next shot records new ones (a branch does this at each
    /// accepted point, so the schedule follows the orbits).
    pub fn forget_steps(&mut self) {
        self.schedule = None;
    }

    /// The frozen steps, once a shot has recorded them.
    pub fn frozen_steps(&self) -> Option<&StepSchedule> {
        self.schedule.as_ref()
    }

    /// Freezes these steps for the next shots (two shooters on one schedule solve the same
    /// discrete return map).
    pub fn freeze_steps(&mut self, steps: StepSchedule) {
        self.schedule = Some(steps);
    }

    /// Integrates one shot of the return map `closure` from `x0` for the period `period_s` on
    /// the frozen steps (recorded by this shot if there are none, or if they no longer fit:
    /// [`super::flow::FROZEN_ERROR_LIMIT`]), with ∂G/∂x0 if `jacobian` (all n unit tangents, or the dominant
    /// subspace's, which then moves on one step of subspace iteration; a fresh dominant basis is
    /// first iterated at x0) and the sensitivities to the parameters `params` (forward
    /// differences of the field at p + 1e-7·scale, [`Forcing`]).
    #[allow(clippy::too_many_arguments)]
    pub fn shoot<F: Family>(
        &mut self,
        f: &F,
        x0: &[f64],
        period_s: f64,
        closure: &Closure,
        jacobian: bool,
        params: &[usize],
        s: &FlowSettings,
    ) -> Result<Shot, EvalError> {
        let n = f.dim();
        let t_shot = closure.shot_time(period_s);
        let mut f0 = vec![0.0; n];
        if jacobian {
            f.rhs(x0, &mut f0)?;
        }
        let mut pm = Vec::with_capacity(params.len());
        for &i in params {
            let h = 1e-7 * f.param_scale(i);
            pm.push((f.with_param(i, f.param(i) + h)?, h));
        }
        let forced: Vec<Forcing<'_, F>> =
            pm.iter().map(|(plus, h)| Forcing { plus, h: *h }).collect();
        // a fresh dominant basis is iterated here first: the same shot, its Jacobian dropped
        let passes = 1 + if jacobian {
            self.basis.warm_up_left()
        } else {
            0
        };
        for pass in 1..=passes {
            let tangents: Vec<Vec<f64>> = if jacobian {
                self.basis.seeds(&f0)
            } else {
                Vec::new()
            };
            let mut end = self.integrate(f, x0, t_shot, &tangents, &forced, s)?;
            let mut f_end = vec![0.0; n];
            f.rhs(&end.x, &mut f_end)?;
            closure.mirror(&mut end.x);
            closure.mirror(&mut f_end);
            f_end.iter_mut().for_each(|v| *v *= closure.time_factor());
            for t in end.tangents.iter_mut() {
                closure.mirror(t);
            }
            let k = tangents.len();
            let map = jacobian.then(|| {
                let mut extra = Vec::with_capacity(1 + end.tangents.len() - k);
                extra.extend_from_slice(&end.tangents[k..]);
                self.basis.absorb(&end.tangents[..k], &extra)
            });
            if pass == passes {
                return Ok(Shot {
                    x_end: end.x,
                    f_end,
                    map,
                    sensitivities: end.tangents[k..].to_vec(),
                    steps: end.steps,
                });
            }
        }
        Err(EvalError("no shot was integrated".into()))
    }

    /// One integration on the frozen steps, or recording them.
    fn integrate<F: Family>(
        &mut self,
        f: &F,
        x0: &[f64],
        t_shot: f64,
        tangents: &[Vec<f64>],
        forced: &[Forcing<'_, F>],
        s: &FlowSettings,
    ) -> Result<super::flow::FlowEnd, EvalError> {
        if let Some(sched) = &self.schedule
            && let Ok(end) = integrate_on(
                f,
                x0,
                t_shot,
                tangents,
                forced,
                s,
                Steps::Frozen(sched),
                |_, _| true,
            )
        {
            return Ok(end);
        }
        let mut sched = StepSchedule::default();
        let end = integrate_on(
            f,
            x0,
            t_shot,
            tangents,
            forced,
            s,
            Steps::Record(&mut sched),
            |_, _| true,
        )?;
        self.schedule = Some(sched);
        Ok(end)
    }
}

/// One adaptive shot without memory: [`Shooter::shoot`] from a fresh shooter.
#[allow(clippy::too_many_arguments)]
pub fn shoot<F: Family>(
    f: &F,
    x0: &[f64],
    period_s: f64,
    closure: &Closure,
    jacobian: bool,
    params: &[usize],
    s: &FlowSettings,
) -> Result<Shot, EvalError> {
    Shooter::new(s.variational, f.dim()).shoot(f, x0, period_s, closure, jacobian, params, s)
}

/// A periodic orbit.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Orbit {
    /// A point on it (on the phase condition's plane).
    pub x0: Vec<f64>,
    /// Its period [s].
    pub period_s: f64,
    /// The monodromy matrix at x0 (over the whole period), whole or on the dominant subspace.
    pub monodromy: Monodromy,
    /// The Floquet multipliers, the trivial one (= 1) included: all n, or the dominant subspace's
    /// (every other one is smaller than the least of these, [`super::dominant`]).
    #[serde(with = "crate::num::wire::complex_vec")]
    pub multipliers: Vec<C64>,
    /// How the shots closed it (a symmetric orbit: over half the period).
    pub closure: Closure,
}

impl Orbit {
    /// The multipliers without the trivial one (the one closest to 1).
    pub fn nontrivial_multipliers(&self) -> Vec<C64> {
        let mut m = self.multipliers.clone();
        if let Some(i) = (0..m.len()).min_by(|&a, &b| {
            (m[a] - C64::new(1.0, 0.0))
                .norm()
                .total_cmp(&(m[b] - C64::new(1.0, 0.0)).norm())
        }) {
            m.remove(i);
        }
        m
    }

    /// The largest |μ| of the nontrivial multipliers.
    pub fn floquet_max_abs(&self) -> f64 {
        self.nontrivial_multipliers()
            .iter()
            .fold(0.0f64, |a, m| a.max(m.norm()))
    }

    /// Nontrivial multipliers outside the unit circle.
    pub fn unstable_multipliers(&self) -> usize {
        self.nontrivial_multipliers()
            .iter()
            .filter(|m| m.norm() > 1.0)
            .count()
    }

    /// Orbitally asymptotically stable: every nontrivial multiplier inside the unit circle.
    pub fn stable(&self) -> bool {
        self.unstable_multipliers() == 0
    }

    /// Builds the orbit from a converged shot's return-map Jacobian ∂G/∂x0.
    pub fn from_map(
        x0: Vec<f64>,
        period_s: f64,
        map: &MapJacobian,
        closure: Closure,
    ) -> Result<Self, SolveError> {
        let multipliers = closure.multipliers(map).ok_or_else(|| {
            SolveError::Eval(EvalError(
                "the Floquet multipliers could not be computed (Schur iteration bound)".into(),
            ))
        })?;
        Ok(Orbit {
            x0,
            period_s,
            monodromy: closure.monodromy(map),
            multipliers,
            closure,
        })
    }
}

/// Residual and Jacobian of the shooting system in unknowns u = (x0, T, p_free...), equations
/// [G(x0; T) − x0; ⟨f_ref, x0 − x_ref⟩] with the return map of `closure`, shot by `shooter`
/// (∂G/∂x0 whole, or on the dominant subspace: then the Jacobian is Newton–Picard's,
/// [`super::dominant`]; on its frozen steps).
/// Returns the shot as well.
#[allow(clippy::too_many_arguments)]
pub fn shooting_system<F: Family>(
    f: &F,
    u: &DVector<f64>,
    free: &[usize],
    x_ref: &[f64],
    f_ref: &[f64],
    closure: &Closure,
    shooter: &mut Shooter,
    s: &FlowSettings,
) -> Result<(DVector<f64>, DMatrix<f64>, Shot, F), EvalError> {
    let n = f.dim();
    let mut g = f.clone();
    for (k, &i) in free.iter().enumerate() {
        g.set_param(i, u[n + 1 + k])?;
    }
    let x0: Vec<f64> = u.rows(0, n).iter().copied().collect();
    let period = u[n];
    if !(period.is_finite() && period > 0.0) {
        return Err(EvalError(format!("period {period} s is not positive")));
    }
    let shot = shooter.shoot(&g, &x0, period, closure, true, free, s)?;
    let mut r = DVector::zeros(n + 1);
    let mut j = DMatrix::zeros(n + 1, n + 1 + free.len());
    shot.map
        .as_ref()
        .ok_or_else(|| EvalError("no return-map Jacobian".into()))?
        .write_minus_identity(&mut j);
    for a in 0..n {
        r[a] = shot.x_end[a] - x0[a];
        r[n] += f_ref[a] * (x0[a] - x_ref[a]);
        j[(a, n)] = shot.f_end[a];
        for (k, w) in shot.sensitivities.iter().enumerate() {
            j[(a, n + 1 + k)] = w[a];
        }
        j[(n, a)] = f_ref[a];
    }
    Ok((r, j, shot, g))
}

/// Newton on the shooting system at fixed parameters from a guess (x0, T); the phase condition's
/// reference is the plane through the guess across the flow there, the closure the guess's
/// ([`Closure::for_guess`]). Damped, bounded by `newton`'s settings.
pub fn solve_orbit<F: Family>(
    f: &F,
    x0: &[f64],
    period_s: f64,
    flow: &FlowSettings,
    ns: &NewtonSettings,
) -> Result<Orbit, SolveError> {
    let mut normal = vec![0.0; f.dim()];
    f.rhs(x0, &mut normal)?;
    solve_with_phase(f, x0, period_s, &normal, x0, flow, ns)
}

/// Newton on [G(x0; T) − x0; ⟨normal, x0 − point⟩] at fixed parameters.
fn solve_with_phase<F: Family>(
    f: &F,
    x0: &[f64],
    period_s: f64,
    normal: &[f64],
    point: &[f64],
    flow: &FlowSettings,
    ns: &NewtonSettings,
) -> Result<Orbit, SolveError> {
    let n = f.dim();
    let closure = Closure::for_guess(f, x0, period_s, flow)?;
    let mut u = DVector::zeros(n + 1);
    u.rows_mut(0, n).copy_from_slice(x0);
    u[n] = period_s;
    let mut shooter = Shooter::new(flow.variational, n);
    let mut last: Option<(DVector<f64>, MapJacobian)> = None;
    let sol = newton(
        |u| {
            let (r, j, shot, _) =
                shooting_system(f, u, &[], point, normal, &closure, &mut shooter, flow)?;
            last = shot.map.map(|m| (u.clone(), m));
            Ok((r, j))
        },
        u,
        ns,
    )?;
    let x: Vec<f64> = sol.x.rows(0, n).iter().copied().collect();
    let map = match last {
        Some((lu, m)) if lu == sol.x => m,
        _ => MapJacobian::Dense(
            sol.jacobian.view((0, 0), (n, n)).into_owned() + DMatrix::identity(n, n),
        ),
    };
    Orbit::from_map(x, sol.x[n], &map, closure)
}

/// A Poincaré section x_k = value, the phase condition of branches: through the equilibrium,
/// crossed upwards, in the component that oscillates most (so the orbit crosses it transversally;
/// a section through an orbit's own extremum would be tangent to it and end the branch early).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// The component.
    pub k: usize,
    /// Its value on the section.
    pub value: f64,
}

impl Section {
    /// The section as the phase row's normal e_k and a point on it.
    pub fn normal_and_point(&self, n: usize) -> (Vec<f64>, Vec<f64>) {
        let mut e = vec![0.0; n];
        let mut x = vec![0.0; n];
        if self.k < n {
            e[self.k] = 1.0;
            x[self.k] = self.value;
        }
        (e, x)
    }
}

/// Moves the start of the orbit (x0, T) of `f` to its upward crossing of the section through
/// `eq` in the most oscillating (scaled) component; returns the new start and the section.
pub fn align_to_section<F: Family>(
    f: &F,
    eq: &[f64],
    x0: &[f64],
    period_s: f64,
    flow: &FlowSettings,
) -> Result<(Vec<f64>, Section), EvalError> {
    let n = f.dim();
    let samples = orbit_samples(f, x0, period_s, 8, flow)?;
    let sc = f.state_scale();
    let mut amp = vec![0.0f64; n];
    for (_, x) in &samples {
        for i in 0..n {
            amp[i] = amp[i].max(((x[i] - eq[i]) / sc[i]).abs());
        }
    }
    let k = (0..n)
        .max_by(|&a, &b| amp[a].total_cmp(&amp[b]))
        .unwrap_or(0);
    let sec = Section { k, value: eq[k] };
    let mut fx = vec![0.0; n];
    f.rhs(x0, &mut fx)?;
    if (x0[k] - eq[k]).abs() <= 1e-9 * sc[k] && fx[k] > 0.0 {
        return Ok((x0.to_vec(), sec)); // already there
    }
    for w in samples.windows(2) {
        let (a, b) = (&w[0].1, &w[1].1);
        if a[k] < eq[k] && b[k] >= eq[k] {
            let t = (eq[k] - a[k]) / (b[k] - a[k]);
            let x: Vec<f64> = (0..n).map(|i| a[i] + t * (b[i] - a[i])).collect();
            return Ok((x, sec));
        }
    }
    Err(EvalError(format!(
        "the orbit (period {period_s:.4} s) does not cross the equilibrium's value in component {k}"
    )))
}

/// Newton on the shooting system at fixed parameters with `section` as phase condition.
pub fn solve_orbit_on<F: Family>(
    f: &F,
    x0: &[f64],
    period_s: f64,
    section: &Section,
    flow: &FlowSettings,
    ns: &NewtonSettings,
) -> Result<Orbit, SolveError> {
    let (normal, point) = section.normal_and_point(f.dim());
    solve_with_phase(f, x0, period_s, &normal, &point, flow, ns)
}

/// Samples along an orbit for drawing and amplitudes: the integrator's steps, each subdivided
/// by cubic Hermite interpolation into `sub` pieces. Returns (t, x) pairs over one period.
pub fn orbit_samples<F: Family>(
    f: &F,
    x0: &[f64],
    period_s: f64,
    sub: usize,
    s: &FlowSettings,
) -> Result<Vec<(f64, Vec<f64>)>, EvalError> {
    let n = f.dim();
    let mut steps: Vec<(f64, Vec<f64>)> = Vec::new();
    integrate(f, x0, period_s, &[], &[], s, |t, x| {
        steps.push((t, x.to_vec()));
        true
    })?;
    let mut out = Vec::with_capacity(steps.len() * sub.max(1));
    let mut fa = vec![0.0; n];
    let mut fb = vec![0.0; n];
    for w in steps.windows(2) {
        let ((ta, xa), (tb, xb)) = (&w[0], &w[1]);
        f.rhs(xa, &mut fa)?;
        f.rhs(xb, &mut fb)?;
        let h = tb - ta;
        for k in 0..sub.max(1) {
            let th = k as f64 / sub.max(1) as f64;
            let (h00, h10, h01, h11) = (
                2.0 * th.powi(3) - 3.0 * th * th + 1.0,
                th.powi(3) - 2.0 * th * th + th,
                -2.0 * th.powi(3) + 3.0 * th * th,
                th.powi(3) - th * th,
            );
            let x: Vec<f64> = (0..n)
                .map(|i| h00 * xa[i] + h10 * h * fa[i] + h01 * xb[i] + h11 * h * fb[i])
                .collect();
            out.push((ta + th * h, x));
        }
    }
    if let Some(last) = steps.last() {
        out.push(last.clone());
    }
    Ok(out)
}
