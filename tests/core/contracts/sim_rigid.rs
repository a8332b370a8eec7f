//! The rigid wheel's simulator refuses bad input and reports a blow-up with its reason.

use crate::common::sim_rigid::*;
use shimmy_core::model::TrolleyDimensional;
use shimmy_core::sim::rigid::RigidSim;
use shimmy_core::sim::{Divergence, Status};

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
