//! A pick on the sweep's unstable branch against the live simulation: started just inside the
//! cycle the motion decays, just outside it grows (the branch is the basin's edge).

use crate::common::pool::frames_until_done;
use crate::common::tyre_nonlinear::*;
use shimmy::app::ExplorerApp;
use shimmy::app::pool::WorkerPool;
use shimmy::app::state::explorer_state::{ExplorerState, RigChart};
use shimmy::app::tasks::PoolJob;
use shimmy::app::tyre_nonlinear::sweep_pick::{PickBranch, pick_at};
use shimmy::app::tyre_nonlinear::tyre_sweep_view::SweepAction;
use web_time::Duration;

/// A click on the unstable branch at 0.40 m/s puts the operating point on the rig there and starts
/// the simulation just inside the unstable cycle; it decays, while the start just outside grows to
/// the stable cycle (Fig 5.23c's dashed branch as the basin's edge, seen live).
#[test]
fn a_pick_sets_the_point_and_the_start_and_the_motion_parts_at_the_edge() {
    let state = ExplorerState {
        tyre_sweep: settings(0.38, 0.40, 2),
        tyre_sweep_on: true,
        ..ExplorerState::default()
    };
    let mut app = ExplorerApp::with_state(state, false);
    let m = app.tyre_nl.as_mut().expect("the tyre's picture is on");
    // in the native pool's threads, as the window runs it
    let mut pool = WorkerPool::with_workers(2);
    frames_until_done(&mut pool, |pool| {
        let reports = pool.poll();
        m.sweep.receive(&reports, pool);
        m.sweep.advance(Duration::from_millis(6), pool);
        m.sweep.pending()
    });
    let r = m.sweep.result.clone();
    let edge = r
        .unstable
        .iter()
        .find(|e| (e.v_m_per_s - 0.40).abs() < 1e-9)
        .expect("edge at 0.40")
        .clone();
    eprintln!("edge {edge:?}");
    let pick = pick_at(
        &r,
        &[],
        0,
        0.401,
        edge.amplitude_psi_rad * 1.05,
        (0.1, 0.02),
    )
    .expect("a pick");
    assert_eq!(pick.branch, PickBranch::Unstable);
    assert_eq!(pick.v_m_per_s, 0.40);
    app.sweep_action(SweepAction::Picked(pick));
    let (v, l) = app.state.point_m();
    assert!(
        (v - 0.40).abs() < 1e-9 && (l - 0.3).abs() < 1e-9,
        "({v}, {l})"
    );
    assert_eq!(app.state.rig_chart, Some(RigChart::fig_5_10(3.17)));
    assert!(app.state.sim.sliding && app.sim.playing);
    assert_eq!(
        app.state.sim.kick_rad_per_s,
        -0.9 * edge.kick_decays_rad_per_s
    );
    // the live simulation runs the sweep's tyre
    let live = shimmy::app::sim::sim_job::config_for(&app.state).expect("config");
    let swept = app.state.tyre_sweep.spec().expect("spec").at(0.40);
    for (a, b) in [
        (live.tyre.speed_m_per_s, swept.tyre.speed_m_per_s),
        (live.tyre.caster_m, swept.tyre.caster_m),
        (live.tyre.inertia_kgm2, swept.tyre.inertia_kgm2),
        (live.tyre.damping_ns_per_m2, swept.tyre.damping_ns_per_m2),
        (live.tyre.relaxation_m, swept.tyre.relaxation_m),
    ] {
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1e-9),
            "{live:?} vs {swept:?}"
        );
    }
    let run = |app: &mut ExplorerApp| {
        for _ in 0..6 {
            app.sim.advance(10.0, Duration::from_secs(30));
        }
        app.sim.recent_amplitude_rad(2.0)
    };
    let inside = run(&mut app);
    app.sweep_action(SweepAction::Start(1));
    assert_eq!(
        app.state.sim.kick_rad_per_s,
        -1.1 * edge.kick_grows_rad_per_s
    );
    assert!(app.sim.time_s().is_some_and(|t| t == 0.0), "restarted");
    let outside = run(&mut app);
    eprintln!(
        "after 60 s: inside {inside:.3e} rad, outside {outside:.3e} rad (edge {:.3e}, cycle {:.3e})",
        edge.amplitude_psi_rad, edge.cycle_amplitude_psi_rad
    );
    assert!(
        inside < 0.5 * edge.amplitude_psi_rad,
        "inside decays: {inside}"
    );
    assert!(
        outside > 0.9 * edge.cycle_amplitude_psi_rad,
        "outside grows to the cycle: {outside}"
    );
}
