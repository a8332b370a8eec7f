//! The tyre's nonlinear picture without a window (issue 10, the seed's Fig 5.23): the speed sweep
//! driven to its end in frame-budget slices, with the seed's numbers; Cancel; a pick on the
//! diagram setting the rig's operating point and the live simulation's start, whose motion then
//! decays from inside the unstable cycle and grows from outside it; the "Fig 5.23" preset; the
//! link keys.

use crate::common::pool::here;
use crate::common::tyre_nonlinear::*;
use shimmy::app::ExplorerApp;
use shimmy::app::state::explorer_state::{ExplorerState, RigChart};
use shimmy::app::state::presets::apply_fig_5_23;
use shimmy::app::state::tyre_sweep_state::TyreBranchSettings;
use shimmy::app::state::tyre_sweep_state::TyreSweepSettings;
use shimmy::app::state::url_state::{from_fragment, to_fragment};
use shimmy::app::tasks::PoolJob;
use shimmy::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use web_time::Duration;

#[test]
fn cancel_stops_the_sweep_and_keeps_what_it_found() {
    let s = settings(0.3, 0.8, 6);
    let mut job = TyreSweepJob::default();
    job.sync(&s);
    while job.result.points.is_empty() {
        assert!(job.advance(Duration::from_millis(20), &mut here()));
    }
    job.cancel();
    let (points, steps, progress) = (
        job.result.points.len(),
        job.tasks.steps_here,
        job.progress(),
    );
    assert!(job.cancelled && !job.pending());
    for _ in 0..10 {
        assert!(!job.advance(Duration::from_millis(50), &mut here()));
    }
    assert_eq!(
        (job.result.points.len(), job.tasks.steps_here),
        (points, steps)
    );
    assert_eq!(job.progress(), progress);
    // the same settings do not restart it; Restart does
    let restarts = job.restarts;
    job.sync(&s);
    assert!(job.cancelled && job.restarts == restarts);
    job.restart(&s);
    assert!(job.pending() && !job.cancelled && job.result.points.is_empty());
}

#[test]
fn the_fig_5_23_preset_opens_the_whole_set() {
    let mut state = ExplorerState::default();
    assert!(apply_fig_5_23(&mut state));
    assert_eq!(state.rig_chart, Some(RigChart::fig_5_10(3.17)));
    let (v, l) = state.point_m();
    assert!((v - 0.5).abs() < 1e-9 && (l - 0.3).abs() < 1e-9);
    let m = &state.sim;
    assert!(m.sliding && !m.coupled);
    assert_eq!(
        (m.normal_load_n, m.mu_static, m.mu_dynamic),
        (180.0, 1.5, 1.0)
    );
    assert_eq!((m.kick_rad_per_s, m.mesh), (-0.1, 100));
    assert!(state.tyre_sweep_on && state.senses_on && !state.nonlinear_mode);
    assert_eq!(state.tyre_sweep, TyreSweepSettings::default());
    let mut app = ExplorerApp::with_state(state.clone(), false);
    let m = app.tyre_nl.as_mut().expect("the tyre's picture");
    assert!(m.sweep.pending() && m.sweep.settings() == Some(&state.tyre_sweep));
    // the sweep's plan, its first task (stepped here)
    let mut here = here();
    let mut frames = 0;
    while m.sweep.unstable_intervals.is_empty() && frames < 10 {
        m.sweep.advance(Duration::from_millis(50), &mut here);
        frames += 1;
    }
    assert!(m.sweep.tasks.error.is_none(), "{:?}", m.sweep.tasks.error);
    // linearly unstable straight rolling at the point: the upper island
    assert!(
        m.sweep
            .unstable_intervals
            .iter()
            .any(|&(a, b)| a < 0.5 && 0.5 < b)
    );
    // and the link reproduces it
    let (back, notices) = from_fragment(&to_fragment(&state), &ExplorerState::default());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, state);
}

#[test]
fn the_sweep_keys_survive_the_round_trip_and_bad_ones_are_refused() {
    let s = ExplorerState {
        tyre_sweep_on: true,
        senses_on: true,
        zones_on: true,
        tyre_sweep: TyreSweepSettings {
            caster_m: 0.25,
            extra_inertia_kgm2: 1.0,
            from_m_per_s: 0.3,
            to_m_per_s: 1.2,
            speeds: 9,
            sliding: false,
            unstable_branch: false,
        },
        tyre_branches: TyreBranchSettings {
            on: false,
            mesh: 40,
        },
        ..ExplorerState::default()
    };
    let f = to_fragment(&s);
    assert!(
        f.contains("sweep=1") && f.contains("swl=0.25") && f.contains("senses=1"),
        "{f}"
    );
    let (back, notices) = from_fragment(&f, &ExplorerState::default());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, s);
    let base = ExplorerState::default();
    for bad in [
        "swl=7",
        "swn=1",
        "swn=2.5",
        "swfrom=0.9&swto=0.2",
        "swja=-1",
        "swto=abc",
    ] {
        let (t, n) = from_fragment(&format!("#sweep=1&{bad}"), &base);
        assert_eq!(t.tyre_sweep, base.tyre_sweep, "{bad}");
        assert!(!n.is_empty(), "{bad}");
    }
    for bad in ["swbm=30", "swbm=-20", "swbm=1e9", "swbm=x"] {
        let (t, n) = from_fragment(&format!("#sweep=1&{bad}"), &base);
        assert_eq!(t.tyre_branches, base.tyre_branches, "{bad}");
        assert!(!n.is_empty(), "{bad}");
    }
    // the picture is for tyre models only
    let (rigid, _) = from_fragment("#model=rigid&sweep=1&senses=1", &base);
    let app = ExplorerApp::with_state(rigid, false);
    assert!(app.tyre_nl.is_none());
}

#[test]
fn bad_sweep_settings_give_a_message_not_a_panic() {
    let bad = TyreSweepSettings {
        speeds: 0,
        to_m_per_s: f64::NAN,
        ..TyreSweepSettings::default()
    };
    let e = bad.check().expect_err("refused");
    assert!(e.contains("speeds") && e.contains("n = 0"), "{e}");
    let mut job = TyreSweepJob::default();
    job.sync(&bad);
    assert!(
        job.tasks
            .error
            .as_deref()
            .is_some_and(|e| e.starts_with("Sweep:"))
    );
    assert!(!job.advance(Duration::from_millis(10), &mut here()));
}
