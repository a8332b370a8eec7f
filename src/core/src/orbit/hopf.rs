//! Hopf points of a family's equilibrium, found from its linearisation (independent of the
//! closed forms of `stability`), and the start of a periodic-orbit branch there: the orbit of
//! small amplitude ε along the critical eigenvector, x0 = x_eq + ε Re s1, T = 2π/ω (the linear
//! part of (3.40)), corrected by Newton with the amplitude fixed and the parameter free, so that
//! the branch leaves on whichever side the cycles exist (sub- or supercritical).

use super::branch::{Branch, BranchSettings, PhasePlane};
use super::field::Family;
use super::shooting::{Closure, Shooter};
use crate::continuation::{EvalError, NewtonSettings, SolveError, newton};
use crate::stability::C64;
use nalgebra::{DMatrix, DVector};

/// A Hopf point in one parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct HopfPoint {
    /// Parameter index.
    pub param: usize,
    /// Its value at the Hopf point.
    pub value: f64,
    /// The critical frequency ω [rad/s].
    pub omega_rad_per_s: f64,
    /// d(Re λ)/dp there (sign: which side is unstable).
    pub re_dlambda_dp: f64,
}

/// J(x) as a dense matrix, column by column from the field's Jacobian–vector products.
pub fn jacobian_matrix<F: Family>(f: &F, x: &[f64]) -> Result<DMatrix<f64>, EvalError> {
    let n = f.dim();
    let mut j = DMatrix::zeros(n, n);
    let mut e = vec![0.0; n];
    let mut col = vec![0.0; n];
    for c in 0..n {
        e.iter_mut().for_each(|v| *v = 0.0);
        e[c] = 1.0;
        f.jvp(x, &e, &mut col)?;
        for r in 0..n {
            j[(r, c)] = col[r];
        }
    }
    Ok(j)
}

/// The rightmost complex eigenvalue (Im > 0) of J (without its eigenvector: the samples of
/// [`find_hopf_points`] need only this).
pub fn critical_eigenvalue(j: &DMatrix<f64>) -> Option<C64> {
    let schur = nalgebra::Schur::try_new(j.clone(), 1e-14, 20_000)?;
    let ev = schur.complex_eigenvalues();
    ev.iter()
        .filter(|c| c.im > 1e-9 * (1.0 + c.norm()))
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .map(|l| C64::new(l.re, l.im))
}

/// The rightmost complex eigenvalue (Im > 0) of J and its eigenvector.
pub fn critical_pair(j: &DMatrix<f64>) -> Option<(C64, Vec<C64>)> {
    let n = j.nrows();
    let schur = nalgebra::Schur::try_new(j.clone(), 1e-14, 20_000)?;
    let ev = schur.complex_eigenvalues();
    let lam = ev
        .iter()
        .filter(|c| c.im > 1e-9 * (1.0 + c.norm()))
        .max_by(|a, b| a.re.total_cmp(&b.re))?;
    let lam = C64::new(lam.re, lam.im);
    // (J − λI) v = 0 with v_k = 1 for the k that gives the best-conditioned system
    let mut best: Option<(f64, Vec<C64>)> = None;
    for k in 0..n {
        let mut a = DMatrix::<C64>::from_fn(n, n, |r, c| {
            C64::new(j[(r, c)], 0.0) - if r == c { lam } else { C64::new(0.0, 0.0) }
        });
        let mut rhs = nalgebra::DVector::<C64>::zeros(n);
        for c in 0..n {
            a[(k, c)] = C64::new(if c == k { 1.0 } else { 0.0 }, 0.0);
        }
        rhs[k] = C64::new(1.0, 0.0);
        if let Some(v) = a.lu().solve(&rhs) {
            let res = {
                let jm = DMatrix::<C64>::from_fn(n, n, |r, c| C64::new(j[(r, c)], 0.0));
                (jm * &v - &v * lam).norm() / v.norm()
            };
            if res.is_finite() && best.as_ref().is_none_or(|b| res < b.0) {
                best = Some((res, v.iter().copied().collect()));
            }
        }
    }
    best.map(|(_, v)| {
        let nrm = v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
        (lam, v.into_iter().map(|c| c / nrm).collect())
    })
}

/// Hopf points of the equilibrium `eq` in parameter `param` over `range`: sign changes of the
/// rightmost complex eigenvalue's real part on `samples` values (geometrically spaced where the
/// window spans more than a decade), refined by the secant method.
pub fn find_hopf_points<F: Family>(
    f: &F,
    eq: &[f64],
    param: usize,
    range: (f64, f64),
    samples: usize,
) -> Result<Vec<HopfPoint>, EvalError> {
    let re_at = |p: f64| -> Result<Option<(f64, f64)>, EvalError> {
        let g = f.with_param(param, p)?;
        let j = jacobian_matrix(&g, eq)?;
        Ok(critical_eigenvalue(&j).map(|l| (l.re, l.im)))
    };
    let samples = samples.clamp(2, 10_000);
    let mut out = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for k in 0..=samples {
        let frac = k as f64 / samples as f64;
        // geometric spacing over windows spanning decades (caster lengths, speeds from near 0)
        let p = if range.0 > 0.0 && range.1 > 10.0 * range.0 {
            range.0 * libm::pow(range.1 / range.0, frac)
        } else {
            range.0 + (range.1 - range.0) * frac
        };
        let Some((re, _)) = re_at(p)? else {
            prev = None;
            continue;
        };
        if let Some((pa, ra)) = prev
            && ra.signum() != re.signum()
        {
            let (mut a, mut fa, mut b, mut fb) = (pa, ra, p, re);
            for _ in 0..60 {
                let m = if fb != fa {
                    b - fb * (b - a) / (fb - fa)
                } else {
                    0.5 * (a + b)
                };
                let m = if m > a.min(b) && m < a.max(b) {
                    m
                } else {
                    0.5 * (a + b)
                };
                let Some((fm, _)) = re_at(m)? else { break };
                if fm.signum() == fa.signum() {
                    a = m;
                    fa = fm;
                } else {
                    b = m;
                    fb = fm;
                }
                if (b - a).abs() < 1e-13 * (1.0 + b.abs()) || fm == 0.0 {
                    break;
                }
            }
            let v = if fa.abs() < fb.abs() { a } else { b };
            if let Some((_, w)) = re_at(v)? {
                out.push(HopfPoint {
                    param,
                    value: v,
                    omega_rad_per_s: w,
                    re_dlambda_dp: (re - ra) / (p - pa),
                });
            }
        }
        prev = Some((p, re));
    }
    Ok(out)
}

/// The closure of the orbits born at a Hopf point of equilibrium `eq`: over half the period where
/// the field has a symmetry that fixes `eq` (the small orbits are then symmetric: to first order
/// they are ε Re(s1 e^{iωt}), which S = −I maps to itself half a period later), else the whole.
pub(crate) fn hopf_closure<F: Family>(f: &F, eq: &[f64]) -> Closure {
    match f.symmetry() {
        Some(signs)
            if signs.len() == eq.len()
                && signs.iter().all(|s| *s == -1.0)
                && eq.iter().all(|x| *x == 0.0) =>
        {
            Closure::Half(signs)
        }
        _ => Closure::Full,
    }
}

/// The orbit of amplitude ε near Hopf point `h`, as u = (x0, T, p) ([`small_orbit_on`] without
/// its phase plane).
pub fn small_orbit<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    eps: f64,
    settings: &BranchSettings,
) -> Result<DVector<f64>, SolveError> {
    small_orbit_on(f, eq, h, eps, settings).map(|(u, _)| u)
}

/// The critical eigenvector s1 at a Hopf point in the field's scaled state (x / state_scale),
/// rotated so that Re s1 ⟂ Im s1 and scaled to |Re s1| = 1: the small orbits start at
/// x_eq + ε Re s1 (scaled).
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalPlane {
    /// The critical eigenvalue.
    pub lambda: C64,
    /// Re s1 (scaled).
    pub re: Vec<f64>,
    /// Im s1 (scaled).
    pub im: Vec<f64>,
    /// The field's state scale.
    pub scale: Vec<f64>,
}

impl CriticalPlane {
    /// The plane of `f`'s Hopf point `h` of equilibrium `eq`.
    pub fn at<F: Family>(f: &F, eq: &[f64], h: &HopfPoint) -> Result<Self, SolveError> {
        let n = f.dim();
        let g = f.with_param(h.param, h.value)?;
        let j = jacobian_matrix(&g, eq)?;
        let (lam, v) = critical_pair(&j).ok_or(SolveError::Singular)?;
        let sc = f.state_scale();
        let a0: Vec<f64> = v.iter().zip(&sc).map(|(c, s)| c.re / s).collect();
        let b0: Vec<f64> = v.iter().zip(&sc).map(|(c, s)| c.im / s).collect();
        let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(a, b)| a * b).sum::<f64>();
        let th = 0.5 * (-2.0 * dot(&a0, &b0)).atan2(dot(&a0, &a0) - dot(&b0, &b0));
        let (c, s) = (th.cos(), th.sin());
        let mut re: Vec<f64> = (0..n).map(|i| a0[i] * c - b0[i] * s).collect();
        let mut im: Vec<f64> = (0..n).map(|i| a0[i] * s + b0[i] * c).collect();
        let rn = dot(&re, &re).sqrt();
        if !(rn.is_finite() && rn > 0.0) {
            return Err(SolveError::Singular);
        }
        re.iter_mut().for_each(|x| *x /= rn);
        im.iter_mut().for_each(|x| *x /= rn);
        Ok(CriticalPlane {
            lambda: lam,
            re,
            im,
            scale: sc,
        })
    }

    /// The amplitude of component `k` (unscaled) of the linear cycle x_eq + ε Re(s1 e^{iωt}):
    /// ε · scale_k · |s1_k|.
    pub fn amplitude(&self, eps: f64, k: usize) -> f64 {
        eps * self.scale[k] * self.re[k].hypot(self.im[k])
    }
}

/// The orbit of amplitude ε (in the field's scaled state) near Hopf point `h`: Newton on
/// [G(x0; T) − x0 (the return map of the field's closure, [`Closure`]); ⟨Im s1, x0 − x_eq⟩; ⟨Re s1, x0 − x_eq⟩ − ε|Re s1|²] in (x0, T, p).
/// Returns u = (x0, T, p) and the phase plane's normal (through `eq`): the same for every ε at
/// one Hopf point, so a branch can go on with it.
pub fn small_orbit_on<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    eps: f64,
    settings: &BranchSettings,
) -> Result<(DVector<f64>, Vec<f64>), SolveError> {
    let n = f.dim();
    let plane = CriticalPlane::at(f, eq, h)?;
    let (re, lam) = (&plane.re, plane.lambda);
    // condition rows act on x (unscaled): weights re_i / sc_i, im_i / sc_i
    let re_w: Vec<f64> = re.iter().zip(&plane.scale).map(|(a, s)| a / s).collect();
    let im_w: Vec<f64> = plane
        .im
        .iter()
        .zip(&plane.scale)
        .map(|(a, s)| a / s)
        .collect();
    let sc = &plane.scale;
    let mut u = DVector::zeros(n + 2);
    for i in 0..n {
        u[i] = eq[i] + eps * re[i] * sc[i];
    }
    u[n] = 2.0 * std::f64::consts::PI / lam.im;
    u[n + 1] = h.value;
    let flow = settings.flow;
    let closure = hopf_closure(f, eq);
    // a chord method: the Jacobian (a shot with all n tangents) is refreshed every few
    // iterations only; the shots between integrate the state alone, which for the tyre's
    // contact line (n ≈ 100) is about n times cheaper
    let mut chord: Option<(DMatrix<f64>, usize)> = None;
    let mut shooter = Shooter::new(flow.variational, n);
    let sol = newton(
        |u: &DVector<f64>| {
            let gf = f.with_param(h.param, u[n + 1])?;
            let x0: Vec<f64> = u.rows(0, n).iter().copied().collect();
            let refresh = chord.as_ref().is_none_or(|(_, age)| *age >= CHORD_REFRESH);
            let shot = if refresh {
                shooter.shoot(&gf, &x0, u[n], &closure, true, &[h.param], &flow)?
            } else {
                shooter.shoot(&gf, &x0, u[n], &closure, false, &[], &flow)?
            };
            let mut r = DVector::zeros(n + 2);
            for a in 0..n {
                r[a] = shot.x_end[a] - x0[a];
                r[n] += im_w[a] * (x0[a] - eq[a]);
                r[n + 1] += re_w[a] * (x0[a] - eq[a]);
            }
            r[n + 1] -= eps;
            if refresh {
                let mut jm = DMatrix::zeros(n + 2, n + 2);
                shot.map
                    .as_ref()
                    .ok_or_else(|| EvalError("no return-map Jacobian".into()))?
                    .write_minus_identity(&mut jm);
                for a in 0..n {
                    jm[(a, n)] = shot.f_end[a];
                    jm[(a, n + 1)] = shot.sensitivities[0][a];
                    jm[(n, a)] = im_w[a];
                    jm[(n + 1, a)] = re_w[a];
                }
                chord = Some((jm, 0));
            }
            let (jm, age) = chord
                .as_mut()
                .ok_or_else(|| EvalError("no Jacobian".into()))?;
            *age += 1;
            Ok((r, jm.clone()))
        },
        u,
        &NewtonSettings {
            max_iterations: 40,
            // the chord converges linearly: stop well below the start tolerance, so the orbit
            // is as accurate as Newton's quadratic last step made it
            tol: 0.01 * settings.start_tol,
            damped: true,
        },
    )?;
    Ok((sol.x, im_w))
}

/// Shots between two Jacobian refreshes of [`small_orbit`]'s chord method.
const CHORD_REFRESH: usize = 4;

/// The branch of periodic orbits born at Hopf point `h`, started from the orbits of amplitude ε
/// and 2ε (their secant gives the first direction).
pub fn branch_from_hopf<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    eps: f64,
    settings: BranchSettings,
) -> Result<Branch<F>, SolveError> {
    let n = f.dim();
    let (u1, normal) = small_orbit_on(f, eq, h, eps, &settings)?;
    let (u2, _) = small_orbit_on(f, eq, h, 2.0 * eps, &settings)?;
    // both on the same phase plane (through eq, across the critical eigenvector's imaginary
    // part): they solve the branch's own shooting system, so their secant is a direction along
    // the branch and no start needs solving again (a solve at fixed parameter is near-singular
    // here, where the orbits' radial multiplier tends to 1)
    let g = f.with_param(h.param, u1[n + 1])?;
    Branch::from_solution(
        g,
        u1.clone(),
        &u2 - &u1,
        eq.to_vec(),
        settings,
        PhasePlane {
            normal,
            point: eq.to_vec(),
        },
        hopf_closure(f, eq),
    )
}
