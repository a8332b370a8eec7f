//! The tyre's nonlinear picture without a window (issue 10, the seed's Fig 5.23): the speed sweep
//! driven to its end in frame-budget slices, with the seed's numbers; Cancel; a pick on the
//! diagram setting the rig's operating point and the live simulation's start, whose motion then
//! decays from inside the unstable cycle and grows from outside it; the "Fig 5.23" preset; the
//! link keys.

use shimmy::app::ExplorerApp;
use shimmy::app::state::explorer_state::{ExplorerState, RigChart};
use shimmy::app::state::presets::apply_fig_5_23;
use shimmy::app::state::tyre_sweep_state::TyreBranchSettings;
use shimmy::app::state::tyre_sweep_state::TyreSweepSettings;
use shimmy::app::state::url_state::{from_fragment, to_fragment};
use shimmy::app::tyre_nonlinear::sweep_pick::{PickBranch, pick_at};
use shimmy::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use shimmy::app::tyre_nonlinear::tyre_sweep_view::SweepAction;
use shimmy::sim::sweep::Direction;
use web_time::{Duration, Instant};

fn settings(from: f64, to: f64, n: usize) -> TyreSweepSettings {
    TyreSweepSettings {
        from_m_per_s: from,
        to_m_per_s: to,
        speeds: n,
        ..TyreSweepSettings::default()
    }
}

/// Panels (b)–(d) of Fig 5.23 from the page's job, stepped under a 6 ms budget as the frames do:
/// the linearly unstable interval ≈ 0.44–0.75 m/s, the stable branch ≲ 0.02 rad, the down
/// sweep's cycle below the lower Hopf speed with the unstable branch under it, the heating
/// inside 0.25–0.6 m/s.
#[test]
fn the_sweep_job_gives_fig_5_23_in_slices() {
    let s = settings(0.3, 0.8, 6);
    let mut job = TyreSweepJob::default();
    job.sync(&s);
    assert!(job.error.is_none(), "{:?}", job.error);
    assert_eq!(
        job.unstable_intervals.len(),
        1,
        "{:?}",
        job.unstable_intervals
    );
    let (lo, hi) = job.unstable_intervals[0];
    eprintln!("linearly unstable {lo:.4}–{hi:.4} m/s");
    assert!((lo - 0.44).abs() <= 0.02 && (hi - 0.75).abs() <= 0.02);
    let t0 = Instant::now();
    let (mut frames, mut last_done) = (0u64, 0usize);
    while job.advance(Duration::from_millis(6)) {
        frames += 1;
        assert!(frames < 1_000_000);
        let (done, all) = job.progress();
        assert!(done >= last_done && done <= all, "{done}/{all}");
        last_done = done;
    }
    let (done, all) = job.progress();
    eprintln!(
        "sweep: {frames} frames, {:.1} s of work ({:.1} s wall), {} steps, longest step {:.1} ms; progress {done}/{all}",
        job.busy_s,
        t0.elapsed().as_secs_f64(),
        job.steps,
        1e3 * job.max_step_s
    );
    assert_eq!(done, all);
    assert!(frames > 100, "sliced over frames: {frames}");
    let r = &job.result;
    assert_eq!(r.points.len(), 12);
    for p in &r.points {
        eprintln!(
            "{:?} v = {:.2}: {} A = {:.3e} rad P = {:.4} W",
            p.direction, p.v_m_per_s, p.outcome, p.amplitude_psi_rad, p.mean_sliding_power_w
        );
        // the stable branch stays small (≲ 0.02 rad)
        assert!(p.amplitude_psi_rad <= 0.021, "{p:?}");
    }
    for e in &r.unstable {
        eprintln!("edge {e:?}");
    }
    let down = r
        .points
        .iter()
        .find(|p| p.direction == Direction::Down && (p.v_m_per_s - 0.4).abs() < 1e-9)
        .expect("down sweep at 0.4");
    assert!(
        down.outcome == "cycle" && down.amplitude_psi_rad > 5e-3,
        "{down:?}"
    );
    let edge = r
        .unstable
        .iter()
        .find(|e| (e.v_m_per_s - 0.4).abs() < 1e-9)
        .expect("the unstable branch at 0.4 m/s");
    assert!(edge.amplitude_psi_rad > 0.0 && edge.amplitude_psi_rad < down.amplitude_psi_rad);
    let hot = r
        .points
        .iter()
        .max_by(|a, b| a.mean_sliding_power_w.total_cmp(&b.mean_sliding_power_w))
        .expect("points");
    assert!(
        (0.25..=0.6).contains(&hot.v_m_per_s) && hot.mean_sliding_power_w > 0.1,
        "{hot:?}"
    );
}

#[test]
fn cancel_stops_the_sweep_and_keeps_what_it_found() {
    let s = settings(0.3, 0.8, 6);
    let mut job = TyreSweepJob::default();
    job.sync(&s);
    while job.result.points.is_empty() {
        assert!(job.advance(Duration::from_millis(20)));
    }
    job.cancel();
    let (points, steps, progress) = (job.result.points.len(), job.steps, job.progress());
    assert!(job.cancelled && !job.pending());
    for _ in 0..10 {
        assert!(!job.advance(Duration::from_millis(50)));
    }
    assert_eq!((job.result.points.len(), job.steps), (points, steps));
    assert_eq!(job.progress(), progress);
    // the same settings do not restart it; Restart does
    let restarts = job.restarts;
    job.sync(&s);
    assert!(job.cancelled && job.restarts == restarts);
    job.restart(&s);
    assert!(job.pending() && !job.cancelled && job.result.points.is_empty());
}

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
    m.sweep.run_to_end();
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
    let app = ExplorerApp::with_state(state.clone(), false);
    let m = app.tyre_nl.as_ref().expect("the tyre's picture");
    assert!(m.sweep.pending() && m.sweep.settings() == Some(&state.tyre_sweep));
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
        job.error
            .as_deref()
            .is_some_and(|e| e.starts_with("Sweep:"))
    );
    assert!(!job.advance(Duration::from_millis(10)));
}
