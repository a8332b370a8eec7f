//! The rigid wheel's nonlinear mode at Fig 3.8's point B: the seed's stable 3.40 Hz orbit and the
//! unstable one inside it.

use crate::common::pool::here;
use shimmy::app::ExplorerApp;
use shimmy::app::state::explorer_state::ExplorerState;
use shimmy::app::tasks::PoolJob;
use web_time::Duration;

#[test]
fn point_b_diagram_finds_the_stable_3_40_hz_orbit_and_an_unstable_one_inside() {
    let s = ExplorerState {
        nonlinear_mode: true,
        ..ExplorerState::default()
    };
    let mut app = ExplorerApp::with_state(s, false);
    let settings = app.state.nonlinear;
    let m = app.nonlinear.as_mut().expect("jobs");
    let mut frames = 0;
    while (m.diagram.pending() || !m.diagram.cycles_ready) && frames < 20_000 {
        m.diagram.advance(Duration::from_millis(6), &mut here());
        frames += 1;
    }
    m.frame(&settings, Duration::ZERO, 0.0, Duration::ZERO, &mut here());
    assert!(
        m.diagram.tasks.error.is_none(),
        "{:?}",
        m.diagram.tasks.error
    );
    let stable = m.phase.orbits.iter().filter(|o| o.stable).count();
    let unstable = m.phase.orbits.len() - stable;
    assert!(
        stable >= 1 && unstable >= 1,
        "orbits at B: {:?}",
        m.phase
            .orbits
            .iter()
            .map(|o| (o.stable, o.frequency_hz, o.amplitude_psi_rad))
            .collect::<Vec<_>>()
    );
    assert!(m.phase.orbits.iter().all(|o| o.points.len() > 10));
    // the seed's numbers (Fig 3.10): the stable orbit at 3.40 Hz, the unstable one inside it
    // (the core's test `seed::orbit_trolley` asserts the same orbits to 0.01 Hz)
    let s = m
        .phase
        .orbits
        .iter()
        .find(|o| o.stable)
        .expect("a stable orbit");
    assert!(
        (s.frequency_hz - 3.40).abs() < 0.01,
        "stable f = {} Hz (seed 3.40)",
        s.frequency_hz
    );
    assert!(
        m.phase
            .orbits
            .iter()
            .filter(|o| !o.stable)
            .all(|o| o.amplitude_psi_rad < s.amplitude_psi_rad),
        "the unstable orbit lies inside the stable one"
    );
}
