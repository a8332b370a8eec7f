//! The rigid wheel's nonlinear motion (3.19) at point B of Fig 3.8 (trolley, v = 3 m/s,
//! l = 0.1 m, b_l = 0.5 N s/m; k_l = 100 N/m and the χ-consistent J_wy as docs/physics/nonlinear.md infers):
//! bistable — a small perturbation decays, a large one settles on the stable cycle of 3.40 Hz.

use crate::common::sim_rigid::*;
use shimmy_core::sim::Status;
use shimmy_core::sim::signal::amplitude_and_frequency;

#[test]
fn small_perturbation_decays_at_point_b() {
    let (s, _, psi) = settle(0.02, 20.0);
    assert_eq!(s, Status::Running);
    let tail = psi[psi.len() - 5000..]
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(tail < 1e-3, "|ψ| at the end = {tail}");
}

#[test]
fn large_perturbation_settles_on_the_3_40_hz_cycle() {
    let (s, t, psi) = settle(1.0, 30.0);
    assert_eq!(s, Status::Running, "{s:?}");
    let (amp, f) = amplitude_and_frequency(&t, &psi, 20.0).expect("an oscillation");
    assert!((f - 3.40).abs() < 0.02, "f = {f} Hz (amplitude {amp} rad)");
    assert!(amp > 1.0 && amp < 1.3, "amplitude {amp}");
}
