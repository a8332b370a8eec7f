//! The rigid wheel's nonlinear motion (3.19) at point B of Fig 3.8 (trolley, v = 3 m/s,
//! l = 0.1 m, b_l = 0.5 N s/m; k_l = 100 N/m and the χ-consistent J_wy as docs/physics/nonlinear.md infers):
//! bistable — a small perturbation decays, a large one settles on the stable cycle of 3.40 Hz.

use shimmy_core::model::TrolleyDimensional;
use shimmy_core::model::presets::Presets;
use shimmy_core::sim::rigid::RigidSim;
use shimmy_core::sim::signal::amplitude_and_frequency;
use shimmy_core::sim::{Divergence, Status};

fn point_b() -> TrolleyDimensional {
    let ps = Presets::get();
    TrolleyDimensional {
        speed_m_per_s: 3.0,
        caster_m: 0.1,
        lateral_damping_ns_per_m: 0.5,
        lateral_stiffness_n_per_m: 100.0,
        wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2,
        ..ps.trolley
    }
}

fn settle(psi0: f64, t_end: f64) -> (Status, Vec<f64>, Vec<f64>) {
    let mut sim = RigidSim::new(point_b(), [psi0, 0.0, 0.0], 2e-4).unwrap();
    let (mut t, mut psi) = (Vec::new(), Vec::new());
    let s = sim.run_until(t_end, |tt, y| {
        t.push(tt);
        psi.push(y[0]);
    });
    (s, t, psi)
}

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

#[test]
fn bad_input_is_rejected_and_blow_up_is_reported() {
    assert!(
        RigidSim::new(
            TrolleyDimensional {
                speed_m_per_s: f64::NAN,
                ..point_b()
            },
            [0.0; 3],
            1e-3
        )
        .is_err()
    );
    assert!(RigidSim::new(point_b(), [2.0, 0.0, 0.0], 1e-3).is_err());
    assert!(RigidSim::new(point_b(), [0.0; 3], 0.0).is_err());
    // a time step far beyond RK4's stability limit blows the run up: it stops with a reason and
    // the state handed out stays finite
    let mut sim = RigidSim::new(point_b(), [1.0, 0.0, 0.0], 0.09).unwrap();
    let st = sim.run_until(60.0, |_, y| assert!(y.iter().all(|x| x.is_finite())));
    match st {
        Status::Diverged { reason, t } => assert!(
            matches!(
                reason,
                Divergence::RigidCasterAngle { .. } | Divergence::NonFinite { .. }
            ) && t < 60.0,
            "{reason:?} at {t}"
        ),
        other => panic!("expected a stop, got {other:?}"),
    }
    assert!(sim.state.iter().all(|x| x.is_finite()));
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
