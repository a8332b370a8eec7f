//! Non-trivial stationary rolling ψ ≡ ψs (sec. 4.7, eqs 4.85–4.89).

use super::dimensional::TyreDimensional;

/// Residual of (4.88) as corrected in docs/physics/linear.md:
/// `k_t ψ − 2bv(σ+a)² sin ψ + 2k[l(σ+a)² + σa(σ+a) + a³/3] tan ψ`.
pub fn residual(t: &TyreDimensional, psi: f64) -> f64 {
    let (a, s, l) = (t.half_contact_m, t.relaxation_m, t.caster_m);
    let stiff =
        2.0 * t.stiffness_n_per_m2 * (l * (s + a).powi(2) + s * a * (s + a) + a.powi(3) / 3.0);
    t.torsional_stiffness_nm_per_rad * psi
        - 2.0 * t.damping_ns_per_m2 * t.speed_m_per_s * (s + a).powi(2) * psi.sin()
        + stiff * psi.tan()
}

/// ψs for k_t = 0 in closed form (4.89): `cos ψs = (k/(bv))[l + σa/(σ+a) + a³/(3(σ+a)²)]`.
/// `None` when the right-hand side is outside (0, 1): no non-trivial stationary solution.
pub fn psi_s_closed_form(t: &TyreDimensional) -> Option<f64> {
    let (a, s, l) = (t.half_contact_m, t.relaxation_m, t.caster_m);
    let c = t.stiffness_n_per_m2 / (t.damping_ns_per_m2 * t.speed_m_per_s)
        * (l + s * a / (s + a) + a.powi(3) / (3.0 * (s + a).powi(2)));
    (c > 0.0 && c < 1.0).then(|| c.acos())
}

/// The positive root ψs ∈ (0, π/2) of (4.88) (any k_t), by bisection on a sign change;
/// `None` if (4.88) has none there.
pub fn psi_s(t: &TyreDimensional) -> Option<f64> {
    let f = |x: f64| residual(t, x) / x.sin();
    // f is continuous on (0, π/2); scan for the first sign change.
    let n = 2000;
    let h = std::f64::consts::FRAC_PI_2 / n as f64;
    let mut x0 = 1e-6;
    let mut f0 = f(x0);
    for i in 1..n {
        let x1 = i as f64 * h;
        let f1 = f(x1);
        if f0.signum() != f1.signum() {
            let (mut lo, mut hi, mut flo) = (x0, x1, f0);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                let fm = f(mid);
                if fm.signum() == flo.signum() {
                    lo = mid;
                    flo = fm;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        x0 = x1;
        f0 = f1;
    }
    None
}
