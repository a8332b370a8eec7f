//! Fig 3.5: the seed's Δ (3.35) changes sign at ζ_cr = 0.117.

use shimmy_core::stability::rigid::{Rigid, zeta_cr};

/// Δ (3.35) in the seed's normalisation at V = 8, κ = 0.203, χ = 5.67 (Fig 3.5): positive
/// (subcritical) below ζ_cr = 0.117, negative above, within the figure's ±0.1 axis.
#[test]
fn fig_3_5_delta_changes_sign_at_zeta_cr() {
    let (kappa, chi) = (0.203, 5.67);
    let zc = zeta_cr(8.0, kappa, chi, 1e-6, 0.2).unwrap();
    assert!((zc - 0.117).abs() < 5e-4, "ζ_cr = {zc} (seed 0.117)");
    for k in 0..=24 {
        let zeta = 0.005 * k as f64;
        let r = Rigid {
            v: 8.0,
            zeta,
            kappa,
            chi,
        };
        let d = r.delta_seed().unwrap();
        assert!(d.abs() < 0.1, "Δ({zeta}) = {d} outside Fig 3.5's axis");
        assert_eq!(d > 0.0, zeta < zc, "Δ({zeta}) = {d}");
        assert_eq!(d.signum(), r.delta().unwrap().signum());
    }
}
