//! The seed's linear-stability statements (chapters 3–4) as numbers.

use shimmy_core::model::presets::Presets;
use shimmy_core::model::stationary;
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::dde::DdeSystem;
use shimmy_core::stability::rigid::{self, Rigid};
use shimmy_core::stability::{C64, Region, char_fn, spectrum, unstable_count};

fn tyre(kind: ModelKind, v: f64, l: f64, zeta: f64, sigma: f64, k: f64, b: f64) -> ModelParams {
    ModelParams {
        v,
        l,
        zeta,
        sigma,
        k,
        b,
        ..ModelParams::new(kind)
    }
}

fn count(p: &ModelParams) -> usize {
    unstable_count(&char_fn(p).expect("valid")).expect("count")
}

#[test]
fn closed_form_d_equals_scaled_determinant_of_the_dde_matrices() {
    let pts = [
        ModelParams {
            v: 3.0,
            l: 2.0,
            zeta: 0.1,
            ..ModelParams::new(ModelKind::Rigid)
        },
        tyre(ModelKind::Brush, 0.3, 2.2, 0.03, 0.0, 0.0, 0.0),
        tyre(ModelKind::String, 0.41, 3.3, 0.02, 2.0, 0.0, 0.0),
        tyre(ModelKind::String, 0.2, -0.4, 0.08, 3.29, 0.0, 0.0),
        tyre(ModelKind::Steer, 0.37, 1.7, 0.04, 2.5, 3.0, 7.0),
    ];
    let lams = [
        C64::new(0.3, 1.7),
        C64::new(-0.8, 11.0),
        C64::new(1e-3, 2e-3),
        C64::new(2.5, -0.4),
    ];
    for p in &pts {
        let d = char_fn(p).unwrap();
        let sys = DdeSystem::new(p).unwrap();
        for &l in &lams {
            let a = d.eval(l);
            let b = sys.scaled_det(l);
            assert!(
                (a - b).norm() <= 1e-12 * (1.0 + a.norm()),
                "{:?} at {l}: {a} vs {b}",
                p.kind
            );
        }
    }
}

#[test]
fn steer_model_with_k_b_zero_is_the_stretched_string() {
    let s = tyre(ModelKind::String, 0.33, 2.7, 0.02, 2.0, 0.0, 0.0);
    let st = ModelParams {
        kind: ModelKind::Steer,
        ..s
    };
    let (a, b) = (char_fn(&s).unwrap(), char_fn(&st).unwrap());
    for l in [C64::new(0.1, 3.0), C64::new(-0.5, 20.0)] {
        assert!((a.eval(l) - b.eval(l)).norm() < 1e-13 * a.eval(l).norm());
    }
}

// ---------- rigid wheel (ch. 3) ----------

#[test]
fn rigid_routh_hurwitz_boundary_matches_the_exact_count() {
    let (kappa, chi) = (0.203, 5.67);
    for &zeta in &[0.05, 0.1, 0.2] {
        for &v in &[0.5, 2.0, 4.0, 8.0] {
            let r = Rigid {
                v,
                zeta,
                kappa,
                chi,
            };
            let lcr = r.l_cr();
            if lcr <= 0.05 {
                continue;
            }
            let p = ModelParams {
                v,
                zeta,
                ..ModelParams::new(ModelKind::Rigid)
            };
            assert_eq!(count(&p.at(v, lcr * 0.98)), 2, "ζ={zeta} V={v} below L_cr");
            assert_eq!(count(&p.at(v, lcr * 1.02)), 0, "ζ={zeta} V={v} above L_cr");
            // on the boundary the roots are ±iω and λ3 (3.28)–(3.29)
            let d = char_fn(&p.at(v, lcr)).unwrap();
            let w = r.hopf_omega().unwrap();
            assert!(d.eval(C64::new(0.0, w)).norm() < 1e-10);
            assert!(d.eval(C64::new(r.lambda3(), 0.0)).norm() < 1e-10);
        }
    }
}

#[test]
fn rigid_v_ext_is_the_maximum_and_v_max_the_zero_of_l_cr() {
    let (zeta, kappa) = (0.1, 0.203);
    let lcr = |v: f64| {
        Rigid {
            v,
            zeta,
            kappa,
            chi: 5.67,
        }
        .l_cr()
    };
    let ve = rigid::v_ext(zeta, kappa);
    assert!((ve - 3.9409).abs() < 1e-3, "V_ext = {ve}");
    assert!(lcr(ve) > lcr(ve - 0.01) && lcr(ve) > lcr(ve + 0.01));
    assert!((lcr(ve) - (1.0 - 2.0 * zeta).powi(2) / kappa).abs() < 1e-12);
    let vm = rigid::v_max(zeta, kappa);
    assert!((vm - 23.645).abs() < 1e-2, "V_max = {vm}");
    assert!(lcr(vm).abs() < 1e-12);
}

#[test]
fn rigid_eigenvectors_of_3_30_are_eigenvectors() {
    let r = Rigid {
        v: 5.0,
        zeta: 0.07,
        kappa: 0.203,
        chi: 5.67,
    };
    let a = r.matrix(r.l_cr()).map(|x| C64::new(x, 0.0));
    let (s1, s3) = r.eigenvectors().unwrap();
    let w = r.hopf_omega().unwrap();
    assert!((a * s1 - s1 * C64::new(0.0, w)).norm() < 1e-12 * s1.norm());
    let a3 = r.matrix(r.l_cr());
    assert!((a3 * s3 - s3 * r.lambda3()).norm() < 1e-12);
}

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

#[test]
fn rigid_re_dlambda_dl_matches_a_difference_quotient_of_the_roots() {
    let r = Rigid {
        v: 4.0,
        zeta: 0.1,
        kappa: 0.203,
        chi: 5.67,
    };
    let p = ModelParams {
        v: 4.0,
        zeta: 0.1,
        ..ModelParams::new(ModelKind::Rigid)
    };
    let h = 1e-5;
    let re_at = |l: f64| {
        let s = spectrum(&p.at(4.0, l), Region::default()).unwrap();
        s.roots.iter().find(|x| x.im > 0.5).unwrap().re
    };
    let fd = (re_at(r.l_cr() + h) - re_at(r.l_cr() - h)) / (2.0 * h);
    assert!(
        (fd - r.re_dlambda_dl().unwrap()).abs() < 1e-6,
        "{fd} vs {}",
        r.re_dlambda_dl().unwrap()
    );
}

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

#[test]
fn brush_saddle_node_line_is_l_sn() {
    for &(v, zeta) in &[(0.3, 0.0), (0.3, 0.05), (1.2, 0.1)] {
        let lsn = -1.0 / (3.0 * (1.0 + 4.0 * zeta * v));
        let d = char_fn(&tyre(ModelKind::Brush, v, lsn, zeta, 0.0, 0.0, 0.0)).unwrap();
        assert!(d.at_zero().abs() < 1e-12);
        // one real root crosses: the count differs by one across the line
        let above = count(&tyre(ModelKind::Brush, v, lsn + 0.01, zeta, 0.0, 0.0, 0.0));
        let below = count(&tyre(ModelKind::Brush, v, lsn - 0.01, zeta, 0.0, 0.0, 0.0));
        // one real root crosses λ = 0: the parity of the unstable count flips across the line
        assert_eq!((below + above) % 2, 1, "V={v} ζ={zeta}: {below} / {above}");
    }
}

// ---------- Table 4.2 points (Figs 4.10, 4.11) ----------

fn table_point(name: &str) -> ModelParams {
    Presets::get()
        .tyre(name)
        .unwrap()
        .tyre
        .to_params(ModelKind::String)
        .unwrap()
}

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

#[test]
fn root_lists_and_argument_principle_counts_agree_on_a_grid() {
    let mut checked = 0;
    for kind in [ModelKind::Brush, ModelKind::String, ModelKind::Steer] {
        for i in 0..6 {
            for j in 0..6 {
                let v = 0.06 + 0.09 * i as f64;
                let l = -0.5 + 1.2 * j as f64;
                let p = tyre(kind, v, l, 0.02, 2.0, 2.0, 5.0);
                let Ok(s) = spectrum(&p, Region::default()) else {
                    continue;
                };
                assert_eq!(
                    s.unstable,
                    s.unstable_from_roots,
                    "{kind} V={v} L={l}: {:?}",
                    s.roots.iter().take(4).collect::<Vec<_>>()
                );
                let d = char_fn(&p).unwrap();
                let sys = DdeSystem::new(&p).unwrap();
                for r in &s.roots {
                    let z = r.lambda();
                    assert!(d.eval(z).norm() < 1e-8 * (1.0 + d.eval_with_derivative(z).1.norm()));
                    assert!(
                        sys.char_matrix(z).determinant().norm() * sys.scale
                            < 1e-7 * (1.0 + z.norm().powi(3))
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 90);
}

/// `TyreDimensional::from_params` inverts (4.76)–(4.78): every Table 4.2 and Table 5.5 point comes back
/// from its dimensionless form, given a, k and its ω_n.
#[test]
fn the_dimensional_tyre_is_recovered_from_the_dimensionless_point() {
    use shimmy_core::model::TyreDimensional;
    let ps = Presets::get();
    for t in ps.table_4_2.iter().chain(ps.rig_points.iter()) {
        let kind = if t.tyre.torsional_damping_nms_per_rad > 0.0 {
            ModelKind::Steer
        } else {
            ModelKind::String
        };
        let p = t.tyre.to_params(kind).unwrap();
        let back = TyreDimensional::from_params(
            &p,
            t.tyre.half_contact_m,
            t.tyre.stiffness_n_per_m2,
            t.tyre.omega_n_rad_per_s(kind),
        )
        .unwrap();
        let pairs = [
            (back.speed_m_per_s, t.tyre.speed_m_per_s),
            (back.caster_m, t.tyre.caster_m),
            (back.damping_ns_per_m2, t.tyre.damping_ns_per_m2),
            (back.inertia_kgm2, t.tyre.inertia_kgm2),
            (back.relaxation_m, t.tyre.relaxation_m),
            (
                back.torsional_damping_nms_per_rad,
                t.tyre.torsional_damping_nms_per_rad,
            ),
        ];
        for (x, y) in pairs {
            assert!(
                (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
                "{}: {x} vs {y}",
                t.name
            );
        }
    }
}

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
