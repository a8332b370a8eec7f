//! The page's orbit branches of the Fig 5.23 row against the live simulation started on a
//! picked orbit.

use crate::common::pool::here;
use crate::common::tyre_branches::*;
use shimmy::app::ExplorerApp;
use shimmy::app::state::explorer_state::ExplorerState;
use shimmy::app::state::tyre_sweep_state::TyreBranchSettings;
use shimmy::app::tasks::PoolJob;
use shimmy::app::tyre_nonlinear::sweep_pick::{
    ORBIT_INSIDE, ORBIT_OUTSIDE, PickBranch, SimStart, pick_at,
};
use shimmy::app::tyre_nonlinear::tyre_sweep_view::SweepAction;
use shimmy::orbit::tyre::param;
use shimmy::sim::sweep::SweepResult;
use web_time::Duration;

/// The sweep's pure-rolling orbit branches in the page (the Fig 5.23 row: l = 0.3 m, J_A+ = 3.17,
/// 0.2–0.9 m/s, mesh 20), stepped under a 6 ms frame budget: one branch from the lower Hopf speed
/// to the upper one (the core's test `derived::orbit_tyre_row` checks its orbits against the simulation).
/// A click on its unstable part picks that orbit; the two starts put the live simulation on the
/// rig in pure rolling at the branch's mesh from 0.95 and 1.05 × the orbit's state, and the runs
/// part: the inside one decays, the outside one grows to the large stable cycle.
#[test]
fn orbit_branches_are_stepped_and_a_picked_orbit_starts_the_simulation_on_it() {
    // the page's default is mesh 100 (issue 21); the quick preview's mesh 20 here
    assert_eq!(
        ExplorerState::default().tyre_branches,
        TyreBranchSettings {
            on: true,
            mesh: 100
        }
    );
    let state = ExplorerState {
        params: shimmy::model::ModelParams::new(shimmy::model::ModelKind::Steer),
        tyre_sweep_on: true,
        tyre_branches: TyreBranchSettings { on: true, mesh: 20 },
        ..ExplorerState::default()
    };
    let mut app = ExplorerApp::with_state(state, false);
    let m = app.tyre_nl.as_mut().expect("the tyre's picture is on");
    m.sweep.cancel();
    let mut frames = 0u64;
    while m.branches.advance(Duration::from_millis(6), &mut here()) {
        frames += 1;
        assert!(frames < 100_000);
    }
    let b = &m.branches;
    eprintln!(
        "{frames} frames, {} points, Hopf {:?}",
        b.points(),
        b.hopf_speeds()
    );
    assert!(
        b.tasks.error.is_none() && b.notes().is_empty(),
        "{:?} {:?}",
        b.tasks.error,
        b.notes()
    );
    assert_eq!(b.branches().len(), 1);
    assert_eq!(b.hopf_speeds().len(), 2);
    assert!(b.points() > 100);
    // the unstable orbit nearest to v = 0.40 m/s, below the lower Hopf speed (0.437)
    let hopf = b.hopf_speeds()[0];
    let target = b.branches()[0]
        .points
        .iter()
        .filter(|p| !p.stable && p.params[param::V] < hopf - 0.02)
        .min_by(|x, y| {
            let d = |p: &shimmy::orbit::BranchPoint| (p.params[param::V] - 0.40).abs();
            d(x).total_cmp(&d(y))
        })
        .expect("an unstable orbit below the Hopf speed")
        .clone();
    let (v, a) = (target.params[param::V], target.amplitude[0]);
    let pick =
        pick_at(&SweepResult::default(), b.branches(), 20, v, a, (0.7, 0.6)).expect("a pick");
    assert_eq!(pick.branch, PickBranch::Orbit { stable: false });
    assert_eq!((pick.v_m_per_s, pick.amplitude_psi_rad), (v, a));
    for (k, c) in [ORBIT_INSIDE, ORBIT_OUTSIDE].into_iter().enumerate() {
        assert_eq!(
            pick.starts[k].1,
            SimStart::Orbit {
                state: target.x0.clone(),
                scale: c,
                mesh: 20
            }
        );
    }
    let settle = |app: &mut ExplorerApp, action: SweepAction| {
        app.sweep_action(action);
        assert!(!app.state.sim.sliding && app.state.sim.mesh == 20 && app.sim.playing);
        let (pv, pl) = app.state.point_m();
        assert!(
            (pv - v).abs() < 1e-9 && (pl - 0.3).abs() < 1e-9,
            "({pv}, {pl})"
        );
        let sim = app.sim.sim().expect("a simulation");
        assert!(
            (sim.psi_rad() / target.x0[0] - app_scale(sim.psi_dot_rad_per_s(), &target)).abs()
                < 1e-9
        );
        app.sim.advance(40.0, Duration::from_secs(600));
        app.sim.recent_amplitude_rad(3.0)
    };
    let inside = settle(&mut app, SweepAction::Picked(pick));
    let outside = settle(&mut app, SweepAction::Start(1));
    eprintln!("orbit A_ψ {a:.4} at v = {v:.4}: inside → {inside:.5}, outside → {outside:.4}");
    assert!(inside < 0.5 * a, "the inside start decays: {inside}");
    assert!(outside > 1.1 * a, "the outside start grows: {outside}");
}
