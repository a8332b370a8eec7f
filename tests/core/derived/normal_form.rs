//! The Hopf normal form (issue 18): the first Lyapunov coefficient l₁ from exact Taylor-jet
//! derivatives, checked against independent facts:
//! - the rigid wheel: l₁ of the dimensional field (3.19) equals the seed's closed-form
//!   Poincaré–Lyapunov parameter Δ (3.34) converted to the same normalisation,
//!   l₁ = 4Δ / (|s1_ψ|² ω) (an independent derivation: the cubic terms of (3.23) in the
//!   eigenbasis (3.31), no jets), and its sign changes at the seed's ζ_cr = 0.117 (Fig 3.5);
//! - the tyre at Table 4.2's l = 0.1975 m (point B's row): subcritical (l₁ > 0) at mesh
//!   100/200/400 and for every tail reading, as the seed infers from experiment (sec. 5.3.1), and
//!   l₁ agrees with the branch computed by shooting (its side and its amplitude);
//! - the jets against calculus (in `num::jet`'s unit tests).

use crate::common::normal_form::*;
use shimmy_core::orbit::BranchSettings;
use shimmy_core::orbit::criticality::{Sense, criticality};
use shimmy_core::orbit::find_hopf_points;
use shimmy_core::orbit::normal_form::normal_form;
use shimmy_core::orbit::rigid::{RigidFamily, param as rparam};
use shimmy_core::orbit::trolley::trolley;
use shimmy_core::orbit::tyre::{TyreFamily, equilibrium, param};
use shimmy_core::orbit::tyre_sense::tyre_criticality;
use shimmy_core::sim::tyre::config::TailTransport;
use shimmy_core::stability::rigid::Rigid;

#[test]
fn rigid_l1_from_jets_equals_the_seeds_delta() {
    for (v, bl) in [
        (3.0, 0.5),
        (2.52, 0.5),
        (5.0, 0.269),
        (3.0, 0.2),
        (1.0, 1.0),
    ] {
        let (l1, from_delta, l) = rigid_l1_and_delta(v, bl);
        eprintln!(
            "v = {v}, b_l = {bl}: Hopf l = {l:.5}, l1 = {l1:.6e}, 4Δ/(|s1ψ|²ω) = {from_delta:.6e}"
        );
        assert!(
            (l1 - from_delta).abs() <= 1e-6 * from_delta.abs().max(1e-12),
            "l1 {l1} vs Δ-converted {from_delta}"
        );
    }
}

/// The Hopf point in v of point B's row (l = 0.1975 m, v_H ≈ 0.3704 m/s) is subcritical by l₁
/// at mesh 100, 200 and 400 (converging: the 200/400 difference below the 100/200 one), for the
/// rim reading of the tails.
#[test]
fn point_b_row_hopf_is_subcritical_at_every_mesh() {
    let mut l1s = Vec::new();
    for mesh in [100, 200, 400] {
        let cfg = row_b(mesh, TailTransport::Rim);
        let f = TyreFamily::new(&cfg).unwrap();
        let eq = equilibrium(mesh);
        let h = find_hopf_points(&f, &eq, param::V, (0.36, 0.38), 4).unwrap()[0].clone();
        let nf = normal_form(&f, &eq, &h, 0).unwrap();
        eprintln!("mesh {mesh}: v_H = {:.8}, l1 = {:.8}", h.value, nf.l1);
        assert!(nf.l1 > 0.0);
        assert!(nf.re_lambda.abs() < 1e-8 * nf.omega_rad_per_s);
        assert!(nf.quadratic_ratio < 1e-12, "the field is odd: B = 0");
        l1s.push(nf.l1);
    }
    assert!((l1s[2] - l1s[1]).abs() < (l1s[1] - l1s[0]).abs());
}

/// Every tail reading (docs/physics/nonlinear.md's open ẋ options) gives the same sense at point B's row, and
/// the branch's orbit at A_ψ ≈ 0.04 rad lies on the linearly stable side (v > v_H, where B at
/// 0.3971 m/s is stable), with the amplitude l₁ predicts to 2 %.
#[test]
fn point_b_row_sense_agrees_with_the_branch_for_every_tail_reading() {
    for tails in [
        TailTransport::Rim,
        TailTransport::Edge,
        TailTransport::TailLocal,
        TailTransport::Straight,
    ] {
        let cfg = row_b(100, tails);
        let f = TyreFamily::new(&cfg).unwrap();
        let h =
            find_hopf_points(&f, &equilibrium(100), param::V, (0.36, 0.38), 4).unwrap()[0].clone();
        let (c, m) = tyre_criticality(&cfg, &h, (0.36, 0.40), true).unwrap();
        let check = c.check.as_ref().unwrap();
        eprintln!(
            "{tails:?}: l1 {:.6} ± {:.1e} (mesh {} / {}: {:.6}), branch Δv = {:.3e}, A_ψ {:.5} vs predicted {:?}",
            c.normal_form.l1,
            c.l1_error,
            m.mesh,
            m.other_mesh,
            m.l1_other,
            check.offset,
            check.orbit.amplitude[0],
            check.predicted_amplitude_psi_rad
        );
        assert_eq!(c.sense, Sense::Subcritical, "{tails:?}");
        assert_eq!(check.sense, Sense::Subcritical, "{tails:?}");
        assert_eq!(c.agree(), Some(true));
        assert!(check.offset > 0.0, "cycles on the stable side v > v_H");
        let a = check.orbit.amplitude[0];
        let pred = check.predicted_amplitude_psi_rad.unwrap();
        assert!((a - pred).abs() < 0.02 * a, "A_ψ {a} vs l1's {pred}");
    }
}

/// The rigid wheel's criticality by both methods at Fig 3.8's b_l = 0.5 N s/m (l₁ to its
/// rounding floor): the jets' sense, the branch's side and Δ's sign agree.
#[test]
fn rigid_criticality_agrees_with_delta_and_the_branch() {
    for (v, bl) in [(3.0, 0.5), (5.0, 0.269), (1.0, 1.0)] {
        let t = trolley(v, 0.1, bl, 100.0);
        let f = RigidFamily::new(t).unwrap();
        let eq = [0.0; 3];
        let h = find_hopf_points(&f, &eq, rparam::L, (0.001, 0.3), 300).unwrap()[0].clone();
        let c = criticality(&f, &eq, &h, BranchSettings::new(rparam::L, (0.001, 0.3))).unwrap();
        let mut td = t;
        td.caster_m = h.value;
        let delta = Rigid::of(&td.to_params().unwrap()).delta().unwrap();
        eprintln!(
            "v {v}, b_l {bl}: l1 {:.4e}, Δ {delta:.4e}, check {:?}",
            c.normal_form.l1,
            c.check.as_ref().map(|k| (k.offset, k.sense))
        );
        assert_eq!(c.sense == Sense::Subcritical, delta > 0.0);
        assert_eq!(c.agree(), Some(true), "{:?}", c.check);
    }
}
