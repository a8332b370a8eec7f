//! The flow x(t) = Φ(t; x0) of a [`VectorField`] with its variational equations: Dormand–Prince
//! 5(4) on the state and the tangents together (columns of the monodromy matrix ∂Φ/∂x0, and
//! parameter sensitivities ∂Φ/∂p), all on the same steps. The step's error norm is the largest of
//! the state's and each tangent's ([`integrate`]): a tangent excites every mode of the linearised
//! field, the state of a small orbit only the slow ones, so a controller that watched the state
//! alone took steps beyond the explicit method's stability limit for the stiff modes of the tyre's
//! contact line (4.5) (upwind transport, eigenvalues of J down to ≈ −650 s⁻¹ at mesh 100), and the
//! tangents, hence the Floquet multipliers, blew up (issue 18). Bounded in steps; a field that
//! leaves its domain makes the step shrink, then stops the integration with the reason.

use super::field::{SparseJacobian, VectorField};
use crate::continuation::EvalError;

/// Tolerances and bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlowSettings {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance (in the state's units).
    pub atol: f64,
    /// Relative tolerance of the tangents (each to its own size, [`integrate`]). Loose: the
    /// tangents' test is there to keep the step inside the method's stability region for the
    /// stiff modes they carry and the state does not; their slow part is as accurate as the
    /// state's steps make it. At 1e-3 the tyre's multipliers at mesh 100 agree with those of a
    /// 5× finer integration (rtol 1e-12) to 1e-9, for 17 % (full shot) to 40 % (half shot)
    /// more steps than the state alone; at 1e-4 and 1e-6 the half shot takes 2× and 5× the steps.
    pub tangent_rtol: f64,
    /// Step bound.
    pub max_steps: usize,
    /// Which tangents a shot's variational equations carry when it needs ∂G/∂x0: all n, or the
    /// dominant subspace's ([`super::dominant`], Newton–Picard); by default the dominant
    /// subspace for large fields.
    pub variational: super::dominant::Variational,
}

/// The default [`FlowSettings::tangent_rtol`].
pub const TANGENT_RTOL: f64 = 1e-3;

impl Default for FlowSettings {
    fn default() -> Self {
        FlowSettings {
            rtol: 1e-7,
            atol: 1e-9,
            tangent_rtol: TANGENT_RTOL,
            max_steps: 200_000,
            variational: super::dominant::Variational::Auto,
        }
    }
}

/// A forced tangent w' = J w + g(x), g(x) = (f₊(x) − f(x))/`h`: the sensitivity ∂Φ/∂p when f₊
/// is the field at p + h (a forward difference: f(x) is at hand, so it costs one evaluation of
/// the field per stage; relative error ≈ 1e-7, ample for Newton's Jacobian columns).
pub struct Forcing<'a, F: VectorField> {
    /// The field at p + h.
    pub plus: &'a F,
    /// h.
    pub h: f64,
}

/// The step sizes of an integration, as fractions of its length: recorded by an adaptive
/// integration, replayed by a frozen one ([`integrate_on`]).
///
/// Why freeze them: an adaptive integrator's result is not a smooth function of its start.
/// Its step sizes follow the error estimates, which move with x0, so the global error
/// (≈ 1e-6 in ψ̇ on the tyre's large orbits at rtol 1e-9: 200 steps of 1e-9 · 14 rad/s) jitters
/// by its own size from one x0 to the next. A Newton solve on the shots then stalls at that
/// floor (the residual's second differences along a line in x0 are ≈ 2e-6 however short the
/// line), and the branch's corrector with it: the stall of the mesh-100 row branch at
/// A_ψ ≈ 0.6 rad (issue 21). On frozen steps the shot is a fixed composition of Runge–Kutta
/// stages, smooth in x0 and T, and its tangents are that map's exact derivative (internal
/// differentiation), so Newton converges to rounding; the frozen steps came from a nearby
/// point, so the result is as accurate as the adaptive one.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepSchedule {
    /// Each step's length / the integration's length, in order (they sum to 1).
    pub fractions: Vec<f64>,
}

/// A frozen step whose error estimate exceeds this many tolerances stops the integration:
/// the schedule belongs to a point too far away, and the caller records a new one.
pub const FROZEN_ERROR_LIMIT: f64 = 100.0;

/// How [`integrate_on`] chooses its steps.
#[derive(Debug)]
pub enum Steps<'a> {
    /// Adaptively (error control), the steps not kept.
    Adaptive,
    /// Adaptively, the accepted steps recorded into the schedule (cleared first).
    Record(&'a mut StepSchedule),
    /// The schedule's steps scaled to this integration's length, none refused.
    Frozen(&'a StepSchedule),
}

/// The end of an integration.
#[derive(Clone, Debug, PartialEq)]
pub struct FlowEnd {
    /// Φ(t_end; x0).
    pub x: Vec<f64>,
    /// The images of the tangents, in the order given (free ones first, then forced ones).
    pub tangents: Vec<Vec<f64>>,
    /// Accepted steps.
    pub steps: usize,
}

const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order minus 4th-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Integrates ẋ = f(x) from `x0` over [0, `t_end`] with `tangents` (v' = J v) and `forced`
/// tangents (w' = J w + g(x), starting at 0). `on_step(t, x)` sees every accepted step (and the
/// start) and may stop the integration early by returning `false`.
///
/// A step is accepted when the local error estimate (5th minus 4th order) meets the tolerances in
/// the state (RMS of e_j / (atol + rtol |x_j|)) and in every tangent v alike (RMS of
/// e_j / (tangent_rtol (|v_j| + ‖v‖ s_j)), ‖v‖ = max_j |v_j| / s_j with s the field's
/// [`VectorField::state_scale`]: each tangent relative to its own size). The tangents
/// carry the stiff modes that a small orbit's state lacks, so their error estimate is what holds
/// the step inside the method's stability region there (on the negative real axis |hλ| ≲ 3.3).
pub fn integrate<F: VectorField>(
    f: &F,
    x0: &[f64],
    t_end: f64,
    tangents: &[Vec<f64>],
    forced: &[Forcing<'_, F>],
    s: &FlowSettings,
    on_step: impl FnMut(f64, &[f64]) -> bool,
) -> Result<FlowEnd, EvalError> {
    integrate_on(f, x0, t_end, tangents, forced, s, Steps::Adaptive, on_step)
}

/// [`integrate`] with its steps chosen by `steps`: adaptive, adaptive and recorded, or frozen
/// ([`StepSchedule`]: every step taken as given, an error if one's estimate exceeds
/// [`FROZEN_ERROR_LIMIT`] tolerances).
#[allow(clippy::too_many_arguments)]
pub fn integrate_on<F: VectorField>(
    f: &F,
    x0: &[f64],
    t_end: f64,
    tangents: &[Vec<f64>],
    forced: &[Forcing<'_, F>],
    s: &FlowSettings,
    mut steps_how: Steps<'_>,
    mut on_step: impl FnMut(f64, &[f64]) -> bool,
) -> Result<FlowEnd, EvalError> {
    if let Steps::Record(sched) = &mut steps_how {
        sched.fractions.clear();
    }
    if let Steps::Frozen(sched) = &steps_how
        && sched.fractions.is_empty()
    {
        return Err(EvalError("an empty step schedule".into()));
    }
    let n = f.dim();
    if x0.len() != n || tangents.iter().any(|v| v.len() != n) {
        return Err(EvalError(format!(
            "state of {} components for a field of dimension {n}",
            x0.len()
        )));
    }
    if !(t_end.is_finite() && t_end > 0.0) || x0.iter().any(|v| !v.is_finite()) {
        return Err(EvalError(format!(
            "cannot integrate over {t_end} s from {x0:?}"
        )));
    }
    // the tangents' error scale: the field's typical component sizes (positive, else 1)
    let scale: Vec<f64> = {
        let sc = f.state_scale();
        (0..n)
            .map(|j| match sc.get(j) {
                Some(v) if v.is_finite() && *v > 0.0 => *v,
                _ => 1.0,
            })
            .collect()
    };
    let kf = tangents.len();
    let k = kf + forced.len();
    // y = [x, v_1 .. v_k], each block n long
    let len = n * (1 + k);
    let mut y = vec![0.0; len];
    y[..n].copy_from_slice(x0);
    for (i, v) in tangents.iter().enumerate() {
        y[n * (1 + i)..n * (2 + i)].copy_from_slice(v);
    }
    let mut ks: Vec<Vec<f64>> = vec![vec![0.0; len]; 7];
    let mut stage = vec![0.0; len];
    let mut acc = vec![0.0; len];
    let mut ynew = vec![0.0; len];
    let mut tmp = vec![0.0; n];
    let mut jac: Vec<f64> = Vec::new();
    let mut sparse_jac = SparseJacobian::default();
    let mut eval = |yv: &[f64], out: &mut [f64], tmp: &mut [f64]| {
        let (x, vs) = yv.split_at(n);
        let (fx, fv) = out.split_at_mut(n);
        // f and its sparse Jacobian in one evaluation where the field has one
        let sparse =
            k > 0 && f.rhs_and_sparse_jacobian(x, fx, &mut sparse_jac)? && sparse_jac.rows() == n;
        if k > 0 && !sparse && jac.len() != n * n {
            jac = vec![0.0; n * n];
        }
        // f and a dense Jacobian in one evaluation where the field has one (dual numbers)
        let dense = if k > 0 && !sparse {
            f.rhs_and_jacobian(x, fx, &mut jac)?
        } else {
            if k == 0 {
                f.rhs(x, fx)?;
            }
            false
        };
        if sparse {
            sparse_jac.mul_blocks(vs, fv, n);
        }
        for i in 0..k {
            let v = &vs[n * i..n * (i + 1)];
            let o = &mut fv[n * i..n * (i + 1)];
            if sparse {
                // done above, all tangents in one pass over the matrix
            } else if dense {
                for (r, oo) in o.iter_mut().enumerate() {
                    let row = &jac[n * r..n * (r + 1)];
                    *oo = row.iter().zip(v).map(|(a, b)| a * b).sum();
                }
            } else {
                f.jvp(x, v, o)?;
            }
            if i >= kf {
                let g = &forced[i - kf];
                g.plus.rhs(x, tmp)?;
                for j in 0..n {
                    o[j] += (tmp[j] - fx[j]) / g.h;
                }
            }
        }
        Ok::<(), EvalError>(())
    };
    eval(&y, &mut ks[0], &mut tmp)?;
    if !on_step(0.0, &y[..n]) {
        return Ok(end(&y, n, k, 0));
    }
    let mut t = 0.0;
    let mut h = t_end / 100.0;
    let h_min = 1e-12 * t_end;
    let mut steps = 0usize;
    let mut attempts = 0usize;
    let mut last_err: Option<EvalError> = None;
    while t < t_end {
        attempts += 1;
        if attempts > 4 * s.max_steps {
            return Err(EvalError(format!(
                "the integrator gave up after {attempts} attempts ({steps} steps) at t = {t:.6} s"
            )));
        }
        if steps >= s.max_steps {
            return Err(EvalError(format!(
                "the integration took more than {} steps (t = {t:.6} of {t_end:.6} s)",
                s.max_steps
            )));
        }
        let (last, hs) = match &steps_how {
            Steps::Frozen(sched) => {
                let last = steps + 1 >= sched.fractions.len();
                let hs = if last {
                    t_end - t
                } else {
                    sched.fractions[steps] * t_end
                };
                if hs.is_nan() || hs <= 0.0 {
                    return Err(EvalError(format!(
                        "the frozen steps end at t = {t:.6} of {t_end:.6} s"
                    )));
                }
                (last, hs)
            }
            _ => {
                let last = t + h >= t_end * (1.0 - 1e-12);
                (last, if last { t_end - t } else { h })
            }
        };
        let mut ok = true;
        for st in 1..7 {
            // stage = y + hs Σ_m a_m k_m, summed in the same order per component as a scalar loop
            // (so the bits do not depend on the loop's shape), over whole slices
            acc.iter_mut().for_each(|v| *v = 0.0);
            for (m, a) in A[st].iter().enumerate().take(st) {
                for (v, k) in acc.iter_mut().zip(&ks[m]) {
                    *v += a * k;
                }
            }
            for ((s, yj), v) in stage.iter_mut().zip(&y).zip(&acc) {
                *s = yj + hs * v;
            }
            if let Err(e) = eval(&stage, &mut ks[st], &mut tmp) {
                last_err = Some(e);
                ok = false;
                break;
            }
        }
        let mut err = f64::INFINITY;
        if ok {
            // stage 6 (index 6) was evaluated at the 5th-order solution: that is y_new
            ynew.copy_from_slice(&stage);
            err = 0.0;
            for j in 0..n {
                let mut e = 0.0;
                for (m, w) in E.iter().enumerate() {
                    e += w * ks[m][j];
                }
                let sc = s.atol + s.rtol * y[j].abs().max(ynew[j].abs());
                err += (hs * e / sc).powi(2);
            }
            err = (err / n as f64).sqrt();
            // each tangent's own norm, relative to its size in the field's state scale
            for b in 1..=k {
                let off = n * b;
                let size = (0..n).fold(0.0f64, |m, j| {
                    m.max(y[off + j].abs().max(ynew[off + j].abs()) / scale[j])
                });
                if size == 0.0 {
                    continue; // a forced tangent at its start, before any forcing
                }
                let mut eb = 0.0;
                for j in 0..n {
                    let mut e = 0.0;
                    for (m, w) in E.iter().enumerate() {
                        e += w * ks[m][off + j];
                    }
                    let mag = y[off + j].abs().max(ynew[off + j].abs());
                    let sc = s.tangent_rtol * (mag + size * scale[j]);
                    eb += (hs * e / sc).powi(2);
                }
                err = err.max((eb / n as f64).sqrt());
            }
            if !err.is_finite() || ynew.iter().any(|v| !v.is_finite()) {
                err = f64::INFINITY;
            }
        }
        if let Steps::Frozen(_) = steps_how
            && (err.is_nan() || err > FROZEN_ERROR_LIMIT)
        {
            let why = last_err
                .map(|e| e.0)
                .unwrap_or_else(|| format!("error estimate {err:.3e} tolerances"));
            return Err(EvalError(format!(
                "a frozen step at t = {t:.6} s lost accuracy: {why}"
            )));
        }
        if err <= 1.0 || matches!(steps_how, Steps::Frozen(_)) {
            if let Steps::Record(sched) = &mut steps_how {
                sched.fractions.push(hs / t_end);
            }
            t = if last { t_end } else { t + hs };
            y.copy_from_slice(&ynew);
            ks.swap(0, 6);
            steps += 1;
            let fac = if err == 0.0 {
                5.0
            } else {
                (0.9 * libm::pow(err, -0.2)).clamp(0.2, 5.0)
            };
            h = hs * fac;
            if !on_step(t, &y[..n]) {
                break;
            }
        } else {
            let fac = if err.is_finite() {
                (0.9 * libm::pow(err, -0.2)).clamp(0.1, 0.9)
            } else {
                0.25
            };
            h = hs * fac;
            if h < h_min {
                let why = last_err
                    .map(|e| e.0)
                    .unwrap_or_else(|| "the local error stayed above tolerance".into());
                return Err(EvalError(format!(
                    "the step fell below {h_min:.1e} s at t = {t:.6} s: {why}"
                )));
            }
        }
    }
    Ok(end(&y, n, k, steps))
}

fn end(y: &[f64], n: usize, k: usize, steps: usize) -> FlowEnd {
    FlowEnd {
        x: y[..n].to_vec(),
        tangents: (0..k)
            .map(|i| y[n * (1 + i)..n * (2 + i)].to_vec())
            .collect(),
        steps,
    }
}
