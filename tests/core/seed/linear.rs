//! The seed's linear-stability statements (chapters 3–4) as numbers.

use crate::common::linear::*;
use shimmy_core::model::ModelKind;
use shimmy_core::model::presets::Presets;
use shimmy_core::model::stationary;
use shimmy_core::stability::rigid::{self, Rigid};
use shimmy_core::stability::{Region, spectrum};

// ---------- rigid wheel (ch. 3) ----------

#[test]
fn rigid_critical_damping_at_v8_is_0_117_and_the_estimate_0_132() {
    let z = rigid::zeta_cr(8.0, 0.203, 5.67, 0.01, 0.2).expect("sign change of Δ");
    assert!((z - 0.117).abs() < 0.001, "ζ_cr = {z}");
    // subcritical below, supercritical above (Fig 3.5), and the sign factor X agrees
    for (zeta, positive) in [(0.05, true), (0.15, false)] {
        let r = Rigid {
            v: 8.0,
            zeta,
            kappa: 0.203,
            chi: 5.67,
        };
        assert_eq!(r.delta().unwrap() > 0.0, positive);
        assert_eq!(r.delta_sign_factor().unwrap() > 0.0, positive);
    }
    let est = Rigid {
        v: 8.0,
        zeta: 0.1,
        kappa: 0.203,
        chi: 5.67,
    }
    .zeta_cr_est();
    assert!((est - 0.132).abs() < 0.0005, "ζ_cr^est = {est}");
}

/// Table 3.1 gives the seed's κ = 0.203, and χ = 5.67 with the χ-consistent J_wy. Also checks the
/// χ = 5.169 of the printed J_wy, which the seed does not print (this program's value, derived in
/// docs/physics/nonlinear.md, correction 2).
#[test]
fn trolley_table_3_1_gives_kappa_0_203() {
    let t = Presets::get().trolley;
    let p = t.to_params().unwrap();
    assert!((p.kappa - 0.203).abs() < 1e-3, "κ = {}", p.kappa);
    // the printed J_wy gives χ = 5.169 (docs/physics/nonlinear.md correction 2); the χ-consistent J_wy gives 5.67
    assert!((p.chi - 5.169).abs() < 1e-3, "χ = {}", p.chi);
    let t2 = shimmy_core::model::TrolleyDimensional {
        wheel_jy_kgm2: Presets::get().trolley_jwy_chi_consistent_kgm2,
        ..t
    };
    assert!((t2.to_params().unwrap().chi - 5.67).abs() < 5e-3);
}

// ---------- brush tyre (sec. 4.5) ----------

// ---------- Table 4.2 points (Figs 4.10, 4.11) ----------

#[test]
fn table_4_2_points_convert_to_round_dimensionless_values() {
    let expect = [
        ("A", 0.30, 5.0, 0.01),
        ("B", 0.40, 5.0, 0.01),
        ("C", 0.45, 2.5, 0.01),
        ("D", 0.55, 2.5, 0.01),
        ("E", 0.15, 0.6, 0.01),
        ("F", 0.20, 0.6, 0.01),
        ("G", 0.15, 0.25, 0.01),
        ("H", 0.20, 0.25, 0.01),
        ("I", 1.0, -0.10, 0.08),
        ("J", 1.75, -0.10, 0.08),
        ("K", 2.5, -0.10, 0.08),
    ];
    for (n, v, l, z) in expect {
        let p = table_point(n);
        let wn = Presets::get()
            .tyre(n)
            .unwrap()
            .tyre
            .omega_n_rad_per_s(ModelKind::String);
        assert!(
            (wn / (4.0 * std::f64::consts::PI) - 1.0).abs() < 5e-4,
            "{n}: ω_n = {wn}"
        );
        assert!(
            (p.v - v).abs() < 2e-3 && (p.l - l).abs() < 2e-3 && (p.zeta - z).abs() < 2e-4,
            "{n}: {p:?}"
        );
        assert!((p.sigma - 2.0).abs() < 1e-12);
    }
}

#[test]
fn table_4_2_points_have_the_stability_the_text_describes() {
    let n = |name: &str| count(&table_point(name));
    assert!(n("A") > 0, "A lies in the upper unstable island");
    assert_eq!(n("B"), 0, "B is stable");
    assert!(
        (n("C") == 0) != (n("D") == 0),
        "C and D lie on opposite sides of the Hopf boundary"
    );
    assert!(
        n("I") >= 2 && n("I") % 2 == 0,
        "I: pushed tyre, dynamically unstable"
    );
    assert_eq!(n("J"), 0, "J: pushed tyre, stable");
    assert_eq!(n("K") % 2, 1, "K: statically unstable (a real root > 0)");
    let s = spectrum(&table_point("K"), Region::default()).unwrap();
    assert!(s.roots.iter().any(|r| r.im == 0.0 && r.re > 0.0));
}

#[test]
fn stationary_caster_angle_at_k_is_0_718() {
    let k = Presets::get().tyre("K").unwrap().tyre;
    let closed = stationary::psi_s_closed_form(&k).unwrap();
    let root = stationary::psi_s(&k).unwrap();
    assert!((closed - 0.718).abs() < 5e-4, "ψs = {closed}");
    assert!((root - closed).abs() < 1e-9);
    assert!(stationary::residual(&k, root).abs() < 1e-9);
    // J is below the static divergence: no non-trivial stationary solution
    assert!(stationary::psi_s_closed_form(&Presets::get().tyre("J").unwrap().tyre).is_none());
}

// ---------- roots: two independent methods ----------

/// Table 4.2's points are the Table 4.1 tyre's (a = 39.5 mm, k = 62 600 N/m²): the presets' file
/// and the constant the page and the senses start from agree.
#[test]
fn table_4_2_points_carry_table_4_1s_tyre() {
    use shimmy_core::model::presets::TABLE_4_1;
    assert_eq!(TABLE_4_1.half_contact_m, 0.0395);
    assert_eq!(TABLE_4_1.stiffness_n_per_m2, 62600.0);
    assert!((TABLE_4_1.omega_n_rad_per_s / (2.0 * std::f64::consts::PI) - 2.0).abs() < 1e-12);
    let ps = Presets::get();
    assert_eq!(ps.table_4_2.len(), 11);
    for p in &ps.table_4_2 {
        assert_eq!(
            p.tyre.half_contact_m, TABLE_4_1.half_contact_m,
            "{}",
            p.name
        );
        assert_eq!(
            p.tyre.stiffness_n_per_m2, TABLE_4_1.stiffness_n_per_m2,
            "{}",
            p.name
        );
    }
}
