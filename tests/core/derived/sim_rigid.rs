//! The rigid wheel's simulation (3.19) against the linear roots and the cubic truncation (3.23).

use crate::common::sim_rigid::*;
use shimmy_core::sim::Status;
use shimmy_core::sim::rigid::RigidSim;
use shimmy_core::sim::signal::amplitude_and_frequency;

#[test]
fn linearised_motion_matches_the_rigid_characteristic_roots() {
    // small amplitude: the decay rate and frequency of ψ follow the rightmost root of (3.24)
    let b = point_b();
    let p = b.to_params().unwrap();
    let wn = b.omega_n_rad_per_s();
    let s =
        shimmy_core::stability::spectrum(&p, shimmy_core::stability::Region::default()).unwrap();
    let r = s.roots.iter().find(|r| r.im > 0.0).unwrap();
    let (s_run, t, psi) = settle(1e-4, 3.0);
    assert_eq!(s_run, Status::Running);
    let (_, f) = amplitude_and_frequency(&t, &psi, 1.0).unwrap();
    assert!(
        (f - r.im * wn / (2.0 * std::f64::consts::PI)).abs() < 0.02,
        "f = {f}, root {r:?}"
    );
}

/// The cubic truncation (3.23) follows the full model (3.19) at small amplitude, in T = ω_n t and
/// q/l_c, and departs from it at large amplitude.
#[test]
fn cubic_truncation_matches_the_full_model_at_small_amplitude() {
    use shimmy_core::sim::rigid_cubic::CubicRigidSim;
    use shimmy_core::stability::rigid::Rigid;
    let t = point_b();
    let p = t.to_params().unwrap();
    let wn = t.omega_n_rad_per_s();
    let rigid = Rigid::of(&p);
    let gap = |psi0: f64| {
        let mut full = RigidSim::new(t, [psi0, 0.0, 0.0], 1e-5).unwrap();
        let mut cubic = CubicRigidSim::new(rigid, p.l, [psi0, 0.0, 0.0], 1e-5 * wn).unwrap();
        let mut worst = 0.0f64;
        for _ in 0..50_000 {
            assert_eq!(full.step(), Status::Running);
            if cubic.step() != Status::Running {
                return f64::INFINITY; // the truncation left its range: as far apart as it gets
            }
            worst = worst.max((full.state[0] - cubic.state[0]).abs());
            let q = (full.state[2] / t.caster_cg_m - cubic.state[2]).abs();
            worst = worst.max(q * 1e-3);
        }
        worst
    };
    let small = gap(0.02);
    assert!(small < 2e-6, "ψ0 = 0.02: {small}");
    let large = gap(0.3);
    assert!(large > 1e3 * small, "ψ0 = 0.3: {large} vs {small}");
}
