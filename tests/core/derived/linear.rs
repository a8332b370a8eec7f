//! The linear theory (chapters 3–4) by a second route: the closed form D(λ) against the DDE's
//! matrices, the steer model's limit, Routh–Hurwitz's L_cr against exact counts, V_ext and V_max
//! as the maximum and the zero of L_cr, the eigenvectors (3.30), Re λ′ against a difference
//! quotient, L_SN against the count's parity, the argument principle against the root lists, the
//! round trip of (4.76)–(4.78).

use crate::common::linear::*;
use shimmy_core::model::presets::Presets;
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::dde::DdeSystem;
use shimmy_core::stability::rigid::{self, Rigid};
use shimmy_core::stability::{C64, Region, char_fn, spectrum};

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

/// V_ext is the maximum of L_cr(V), with L_cr(V_ext) = (1 − 2ζ)²/κ, and V_max its zero. The values
/// 3.9409 and 23.645 are this program's (the seed prints neither): pins inside a derivation.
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
