//! The tyre's simulator: bad input refused with the value named, the brush's leading point, a kick
//! restarts a settled run but never a diverged one.

use crate::common::sim_tyre::*;
use shimmy_core::sim::Status;
use shimmy_core::sim::trace::record;
use shimmy_core::sim::tyre::{Friction, TyreSim, TyreSimConfig};

#[test]
fn brush_model_runs_and_keeps_q_zero_at_the_leading_point() {
    let cfg = TyreSimConfig {
        contact: shimmy_core::sim::tyre::ContactModel::Brush,
        ..config("B")
    };
    let mut sim = TyreSim::new(cfg).unwrap();
    let (s, _) = record(&mut sim, 0.3, 5);
    assert_running(&s);
    let q = sim.deformation_m();
    assert_eq!(q[q.len() - 1], 0.0);
    assert!(q.iter().any(|x| x.abs() > 1e-4));
    assert_eq!(sim.deformation_at_m(0.1), 0.0);
}

#[test]
fn invalid_input_is_rejected_with_the_value() {
    let bad = [
        TyreSimConfig {
            mesh: 3,
            ..config("A")
        },
        TyreSimConfig {
            dt_s: f64::NAN,
            ..config("A")
        },
        TyreSimConfig {
            psi0_rad: 2.0,
            ..config("A")
        },
    ];
    for (cfg, names) in bad.into_iter().zip(["mesh = 3", "dt = NaN", "ψ(0)"]) {
        let e = TyreSim::new(cfg).unwrap_err();
        assert!(e.0.contains(names), "{e} should name {names}");
    }
    let mut t = config("A");
    t.tyre.speed_m_per_s = -1.0;
    assert!(TyreSim::new(t).unwrap_err().0.contains("v = -1"));
    let mut f = config("A");
    f.friction = Some(Friction {
        mu_dynamic: 2.0,
        ..Friction::fig_4_17()
    });
    assert!(TyreSim::new(f).unwrap_err().0.contains("µd"));
}

#[test]
fn kick_restarts_a_settled_run() {
    let mut sim = TyreSim::new(config("J")).unwrap();
    let _ = record(&mut sim, 8.0, 50);
    let before = sim.psi_dot_rad_per_s();
    sim.kick(-2.0).unwrap();
    assert!((sim.psi_dot_rad_per_s() - before + 2.0).abs() < 1e-12);
    assert_eq!(*sim.status(), Status::Running);
    assert!(sim.kick(f64::NAN).unwrap_err().0.contains("finite"));
    assert!(sim.kick(1e3).is_err());
    assert!(sim.psi_dot_rad_per_s().is_finite());
}

/// E leaves the model (near-vertical contact line, sec. 4.8): a kick must not set it running.
#[test]
fn a_kick_after_divergence_does_not_restart_the_run() {
    let mut sim = TyreSim::new(config("E")).unwrap();
    let (status, _) = record(&mut sim, 32.0, 50);
    assert!(matches!(status, Status::Diverged { .. }), "{status:?}");
    let (t, psi_dot) = (sim.t(), sim.psi_dot_rad_per_s());
    let e = sim.kick(-2.0).unwrap_err();
    assert!(e.0.contains("diverged") && e.0.contains("reset"), "{e}");
    assert!(matches!(sim.status(), Status::Diverged { .. }));
    assert!(matches!(sim.step(), Status::Diverged { .. }));
    assert_eq!((sim.t(), sim.psi_dot_rad_per_s()), (t, psi_dot));
}
