//! Closed-form stability and Hopf results of the rigid wheel (seed sec. 3.2–3.3, eqs 3.25–3.41),
//! with ω_n = 1 (time in units of 1/ω_n).

use super::quasi::C64;
use nalgebra::{Matrix3, Vector3};

/// Dimensionless rigid-wheel parameters used by these formulas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rigid {
    /// V.
    pub v: f64,
    /// ζ.
    pub zeta: f64,
    /// κ.
    pub kappa: f64,
    /// χ.
    pub chi: f64,
}

impl Rigid {
    /// The rigid-wheel part of a parameter point (V, ζ, κ, χ; L is passed where it is needed).
    pub fn of(p: &crate::model::ModelParams) -> Self {
        Rigid {
            v: p.v,
            zeta: p.zeta,
            kappa: p.kappa,
            chi: p.chi,
        }
    }

    /// a = 2ζ + κV.
    pub fn a(&self) -> f64 {
        2.0 * self.zeta + self.kappa * self.v
    }

    /// Routh–Hurwitz critical caster length L_cr(V) = V(1 − 4ζ² − 2ζκV)/(2ζ+κV) (3.25): stable for L > L_cr.
    pub fn l_cr(&self) -> f64 {
        self.v * (1.0 - 4.0 * self.zeta * self.zeta - 2.0 * self.zeta * self.kappa * self.v)
            / self.a()
    }

    /// κ_cr = −2ζ/V (3.26): (3.25) holds for κ > κ_cr.
    pub fn kappa_cr(&self) -> f64 {
        -2.0 * self.zeta / self.v
    }

    /// Hopf frequency on the boundary, ω = 1/√(1 − 4ζ² − 2ζκV) (3.29); `None` where the root is imaginary.
    pub fn hopf_omega(&self) -> Option<f64> {
        let s = 1.0 - 4.0 * self.zeta * self.zeta - 2.0 * self.zeta * self.kappa * self.v;
        (s > 0.0).then(|| 1.0 / s.sqrt())
    }

    /// The real eigenvalue on the boundary λ3 = −(2ζ+κV) (3.28).
    pub fn lambda3(&self) -> f64 {
        -self.a()
    }

    /// The linear matrix of (3.23) at caster length L.
    pub fn matrix(&self, l: f64) -> Matrix3<f64> {
        let (v, z) = (self.v, self.zeta);
        Matrix3::new(
            0.0,
            1.0,
            0.0,
            -2.0 * z * v / l,
            -self.a(),
            -1.0 / l,
            v,
            l,
            0.0,
        )
    }

    /// Eigenvectors s1 (of iω) and s3 (of λ3) at L = L_cr (3.30).
    pub fn eigenvectors(&self) -> Option<(Vector3<C64>, Vector3<f64>)> {
        let w = self.hopf_omega()?;
        let a = self.a();
        let s1 = Vector3::new(
            C64::new(a, a * a * w),
            C64::new(-a * w * a * w, a * w),
            C64::new(self.v * (a * a + 1.0 / (w * w)), 0.0),
        );
        let s3 = Vector3::new(-1.0, a, 2.0 * self.zeta * self.v);
        Some((s1, s3))
    }

    /// Re dλ/dL at L_cr (3.37): `−a²/(2V(1 + a²/ω²))` (ω_n = 1), negative: increasing L stabilises.
    pub fn re_dlambda_dl(&self) -> Option<f64> {
        let w = self.hopf_omega()?;
        let a = self.a();
        Some(-a * a / (2.0 * self.v * (1.0 + a * a / (w * w))))
    }

    /// Cubic terms of (3.23) (docs/physics/linear.md, ω_n = 1) at state (ψ, β, q/l_c) and caster length L.
    pub fn cubic_terms(&self, l: f64, y: Vector3<f64>) -> Vector3<f64> {
        let (v, z, k, c) = (self.v, self.zeta, self.kappa, self.chi);
        let (psi, beta, q) = (y[0], y[1], y[2]);
        let a = self.a();
        let db = -(a * (1.0 - c) + v * (c / l - k / 2.0)) * psi * psi * beta
            - c * psi * beta * beta
            - (0.5 - c) / l * psi * psi * q
            - 2.0 * z * v / l * (5.0 / 6.0 - c) * psi.powi(3);
        let dq = v / 3.0 * psi.powi(3) + l / 2.0 * psi * psi * beta;
        Vector3::new(0.0, db, dq)
    }

    /// Poincaré–Lyapunov coefficient Δ = (3a30 + a12 + b21 + 3b03)/8 (3.34) in the eigenbasis
    /// T = [Re s1, Im s1, s3] of (3.31), computed from the cubic terms. Positive: subcritical Hopf.
    /// Its sign equals that of the factor X of (3.35) (docs/physics/linear.md correction 4).
    pub fn delta(&self) -> Option<f64> {
        let (s1, s3) = self.eigenvectors()?;
        let l = self.l_cr();
        let t = Matrix3::from_columns(&[s1.map(|c| c.re), s1.map(|c| c.im), s3]);
        let ti = t.try_inverse()?;
        let g = |x1: f64, x2: f64| ti * self.cubic_terms(l, t * Vector3::new(x1, x2, 0.0));
        // coefficients of the homogeneous cubics g_1 (a_jk) and g_2 (b_jk) in (x1, x2)
        let (g10, g01, gpp, gpm) = (g(1.0, 0.0), g(0.0, 1.0), g(1.0, 1.0), g(1.0, -1.0));
        let a30 = g10[0];
        let b03 = g01[1];
        let a12 = 0.5 * (gpp[0] + gpm[0]) - a30;
        let b21 = 0.5 * (gpp[1] - gpm[1]) - g01[1];
        Some((3.0 * a30 + a12 + b21 + 3.0 * b03) / 8.0)
    }

    /// Δ in the seed's printed normalisation (3.35), ω_n = 1:
    /// Δ = a² X / (8V (a² + u)(1 + a² u)), u = ω², X of [`Self::delta_sign_factor`]. It is
    /// [`Self::delta`] divided by V(1 + a²u)² (a positive factor from the eigenvectors'
    /// normalisation, docs/physics), so the sign and ζ_cr are the same; this is the curve of
    /// Fig 3.5 (V = 8, κ = 0.203, χ = 5.67: 0.0236 at ζ = 0, zero at ζ_cr = 0.117).
    pub fn delta_seed(&self) -> Option<f64> {
        let w = self.hopf_omega()?;
        let (a, u) = (self.a(), w * w);
        let x = self.delta_sign_factor()?;
        Some(a * a * x / (8.0 * self.v * (a * a + u) * (1.0 + a * a * u)))
    }

    /// The sign-setting factor X = ζ + κV − a u (2 − ζκV + χ(u − 2)), u = ω² (3.35).
    pub fn delta_sign_factor(&self) -> Option<f64> {
        let w = self.hopf_omega()?;
        let u = w * w;
        let (z, kv) = (self.zeta, self.kappa * self.v);
        Some(z + kv - self.a() * u * (2.0 - z * kv + self.chi * (u - 2.0)))
    }

    /// Upper estimate of the critical damping ζ_cr^est = (√(κ²V² + 2) − κV)/4 (3.36).
    pub fn zeta_cr_est(&self) -> f64 {
        let kv = self.kappa * self.v;
        ((kv * kv + 2.0).sqrt() - kv) / 4.0
    }

    /// Hopf amplitude r = √(−Re λ'(L − L_cr)/Δ) (3.38) and the amplitudes (A_ψ, A_β, A_q/l_c) of (3.41);
    /// `None` where no cycle branches off on this side of L_cr.
    pub fn hopf_amplitudes(&self, l: f64) -> Option<(f64, f64, f64, f64)> {
        let re = self.re_dlambda_dl()?;
        let delta = self.delta()?;
        let r2 = -re * (l - self.l_cr()) / delta;
        if r2.is_nan() || r2 <= 0.0 {
            return None;
        }
        let r = r2.sqrt();
        let (s1, _) = self.eigenvectors()?;
        let w = self.hopf_omega()?;
        let a_psi = r * s1[0].norm();
        Some((r, a_psi, w * a_psi, r * s1[2].norm()))
    }
}

/// V_ext = (1 − 2ζ)/κ, where L_cr(V) is largest (3.27).
pub fn v_ext(zeta: f64, kappa: f64) -> f64 {
    (1.0 - 2.0 * zeta) / kappa
}

/// V_max = (1 − 4ζ²)/(2ζκ), where L_cr(V) = 0 (3.27): stationary rolling is stable for V > V_max.
pub fn v_max(zeta: f64, kappa: f64) -> f64 {
    (1.0 - 4.0 * zeta * zeta) / (2.0 * zeta * kappa)
}

/// The damping ratio where Δ changes sign at speed V (degenerate Hopf point; 0.117 at V = 8 for the
/// trolley, Fig 3.5), by bisection of Δ(ζ) on (lo, hi). `None` without a sign change.
pub fn zeta_cr(v: f64, kappa: f64, chi: f64, lo: f64, hi: f64) -> Option<f64> {
    let f = |z: f64| {
        Rigid {
            v,
            zeta: z,
            kappa,
            chi,
        }
        .delta()
    };
    let (mut a, mut b) = (lo, hi);
    let (mut fa, fb) = (f(a)?, f(b)?);
    if fa.signum() == fb.signum() {
        return None;
    }
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        let fm = f(m)?;
        if fm.signum() == fa.signum() {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    Some(0.5 * (a + b))
}
