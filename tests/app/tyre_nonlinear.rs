//! The tyre's nonlinear picture without a window (issue 10, the seed's Fig 5.23): the speed sweep
//! driven to its end in frame-budget slices, with the seed's numbers; Cancel; a pick on the
//! diagram setting the rig's operating point and the live simulation's start, whose motion then
//! decays from inside the unstable cycle and grows from outside it; the "Fig 5.23" preset; the
//! link keys.

use shimmy::app::ExplorerApp;
use shimmy::app::presets_ui::apply_fig_5_23;
use shimmy::app::state::{ExplorerState, RigChart};
use shimmy::app::sweep_pick::{ORBIT_INSIDE, ORBIT_OUTSIDE, PickBranch, SimStart, pick_at};
use shimmy::app::tyre_branch_job::TyreBranchSettings;
use shimmy::app::tyre_sweep_job::TyreSweepJob;
use shimmy::app::tyre_sweep_state::TyreSweepSettings;
use shimmy::app::tyre_sweep_view::SweepAction;
use shimmy::app::url_state::{from_fragment, to_fragment};
use shimmy::orbit::tyre::param;
use shimmy::sim::sweep::Direction;
use shimmy::sim::sweep::SweepResult;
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
    assert!(
        job.max_step_s < 0.5,
        "a step stays short: {} s",
        job.max_step_s
    );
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
    let live = shimmy::app::sim_job::config_for(&app.state).expect("config");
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

/// The senses job on the string's (V, L) chart of Fig 4.10 (ζ = 0.01, Σ = 2), where the CLI finds
/// both senses, and on the Fig 5.23 state (the rig's chart at J_A+ = 3.17): the points along the
/// linear Hopf boundaries, one per step at the page's coarse mesh, each with a sense or a reason,
/// drawn as runs of one sense; on the rig also the bistable zones from the subcritical points'
/// branches, stepped one continuation point at a time.
#[test]
fn the_senses_job_steps_point_by_point_and_gives_both_senses() {
    use shimmy::app::sense_job::{PAGE_MESH, SenseJob};
    use shimmy::app::sense_view::sense_runs;
    let mut string = ExplorerState::default();
    string.params.zeta = 0.01;
    string.params.sigma = 2.0;
    string.senses_on = true;
    let mut rig = ExplorerState::default();
    assert!(apply_fig_5_23(&mut rig));
    rig.zones_on = true;
    for (name, state) in [("string ζ = 0.01, Σ = 2", string), ("rig J_A+ = 3.17", rig)] {
        let mut job = SenseJob::default();
        job.sync(&state);
        assert!(job.error.is_none(), "{name}: {:?}", job.error);
        let n = job.points.len();
        assert!(n >= 10, "{name}: {n} points");
        let t0 = Instant::now();
        let mut frames = 0;
        while job.done < n {
            assert!(job.advance(Duration::from_millis(6)) || job.done == n);
            frames += 1;
            assert!(frames <= n, "one point per frame at most under 6 ms");
        }
        let senses_s = t0.elapsed().as_secs_f64();
        let (sup, sub, none) = job.counts();
        let per_point = job.busy_s / n as f64;
        let longest = job.max_step_s;
        // the zones: the subcritical points' branches come first, one continuation point per
        // step (the supercritical ones follow; not waited for here)
        let mut steps = 0;
        while job.zone_done < sub && job.advance(Duration::from_millis(6)) {
            steps += 1;
            assert!(steps < 20_000, "{name}: the branches end");
        }
        eprintln!(
            "{name}: {n} points at mesh {PAGE_MESH} in {senses_s:.1} s ({per_point:.3} s per point, longest {longest:.2} s): \
             {sup} super, {sub} sub, {none} without; zones: {:?} branches in {:.1} s (longest {:.1} s), {} zones",
            job.zone_progress(),
            t0.elapsed().as_secs_f64() - senses_s,
            job.max_step_s,
            job.zones.len()
        );
        for p in job.points.iter().filter(|p| p.error.is_some()).take(3) {
            eprintln!("  ({:.3}, {:.3}): {:?}", p.v, p.l, p.error);
        }
        assert!(sup + sub >= n / 2, "{name}: most points get a sense");
        assert!(
            job.max_step_s < 2.0,
            "{name}: a branch step stays short too: {} s",
            job.max_step_s
        );
        assert!(
            longest < 2.0,
            "{name}: a sense step stays short: {longest} s"
        );
        assert!(!sense_runs(&job.points).is_empty());
        if name.starts_with("string") {
            assert!(
                sup > 0 && sub > 0,
                "{name}: both senses along the islands' boundaries"
            );
            assert!(job.zone_progress().is_none() && job.zones.is_empty());
            assert!(!job.pending());
        } else {
            assert_eq!(job.zone_progress(), Some((sub, sub + sup)));
            assert!(
                !job.zones.is_empty(),
                "{name}: the subcritical points' zones"
            );
        }
    }
}

/// The sweep panel drawn headless (as the page lays it out): its widgets are marked, and a click
/// on the diagram at the unstable branch's point picks that point.
#[test]
fn a_click_on_the_drawn_diagram_picks_the_nearest_point() {
    use eframe::egui;
    use shimmy::app::tyre_nonlinear_mode::TyreNonlinearMode;
    use shimmy::sim::sweep::{EdgePoint, SweepPoint};
    let state = ExplorerState {
        tyre_sweep_on: true,
        ..ExplorerState::default()
    };
    let mut m = TyreNonlinearMode::new(&state);
    let point = |v: f64, d: Direction, a: f64| SweepPoint {
        v_m_per_s: v,
        direction: d,
        amplitude_psi_rad: a,
        frequency_hz: Some(3.6),
        mean_sliding_power_w: 0.3 * a / 0.02,
        settled: true,
        outcome: "cycle",
        note: None,
        simulated_s: 20.0,
    };
    m.sweep.result.points = vec![
        point(0.4, Direction::Up, 1e-6),
        point(0.5, Direction::Up, 0.0156),
        point(0.5, Direction::Down, 0.0156),
        point(0.4, Direction::Down, 0.0197),
    ];
    m.sweep.result.unstable = vec![EdgePoint {
        v_m_per_s: 0.4,
        amplitude_psi_rad: 0.0031,
        kick_decays_rad_per_s: 0.0723,
        kick_grows_rad_per_s: 0.0730,
        cycle_amplitude_psi_rad: 0.0197,
    }];
    let ctx = egui::Context::default();
    let screen = egui::vec2(1280.0, 800.0);
    let run = |events: Vec<egui::Event>| {
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, screen)),
            events,
            ..Default::default()
        };
        let mut action = None;
        let mut output = ctx.run_ui(input, |ui| {
            egui::Panel::right("tyre_sweep")
                .default_size(560.0)
                .show(ui, |ui| action = m.panel_ui(ui));
        });
        output.textures_delta.clear();
        (shimmy::app::handles::take(&ctx), action)
    };
    run(Vec::new());
    let (h, _) = run(Vec::new());
    for name in [
        "panel.sweep",
        "sweep.progress",
        "sweep.cancel",
        "sweep.diagram",
        "sweep.power",
    ] {
        assert!(
            h.get(name).is_some(),
            "{name}: {:?}",
            h.names().collect::<Vec<_>>()
        );
    }
    let f = h.get("sweep.diagram").expect("frame");
    let d = h.get("sweep.diagram.data").expect("data window");
    let at = |v: f64, a: f64| {
        egui::pos2(
            f[0] + ((v as f32 - d[0]) / d[2]) * f[2],
            f[1] + f[3] - ((a as f32 - d[1]) / d[3]) * f[3],
        )
    };
    let pos = at(0.401, 0.0033);
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    run(vec![egui::Event::PointerMoved(pos)]);
    let (_, a1) = run(vec![button(true)]);
    let (_, a2) = run(vec![button(false)]);
    let picked = a1.or(a2).expect("a click on the diagram is an action");
    match picked {
        SweepAction::Picked(p) => {
            assert_eq!((p.branch, p.v_m_per_s), (PickBranch::Unstable, 0.4));
            assert_eq!(p.starts[0].1, SimStart::Kick(-0.9 * 0.0723));
            assert_eq!(p.starts[1].1, SimStart::Kick(-1.1 * 0.0730));
        }
        other => panic!("{other:?}"),
    }
}

/// The boundary is drawn as runs of one sense: a change of sense splits a stretch at its middle,
/// a jump (the rig's "k-th crossing of a row" moving to another boundary) or a point without a
/// sense ends a run.
#[test]
fn sense_runs_split_at_sense_changes_and_jumps() {
    use shimmy::app::sense_view::sense_runs;
    use shimmy::orbit::chart_sense::SensePoint;
    use shimmy::orbit::criticality::Sense;
    let pt = |v: f64, l: f64, sense: Option<Sense>| SensePoint {
        v,
        l,
        omega: 1.0,
        curve: 0,
        hopf_value: None,
        scanned: "V",
        sense,
        amplitude_psi_rad: None,
        stable: None,
        summary: None,
        branch: None,
        error: None,
    };
    let (sup, sub) = (Some(Sense::Supercritical), Some(Sense::Subcritical));
    let pts = vec![
        pt(0.10, 0.00, sup),
        pt(0.10, 0.01, sup),
        pt(0.10, 0.02, sub),
        pt(0.10, 0.03, sub),
        pt(0.90, 0.04, sub), // a jump across the window
        pt(0.90, 0.05, sub),
        pt(0.90, 0.06, None),
        pt(0.90, 0.07, sup),
    ];
    let runs = sense_runs(&pts);
    let shape: Vec<(Sense, usize)> = runs.iter().map(|(s, r)| (*s, r.len())).collect();
    assert_eq!(
        shape,
        [
            (Sense::Supercritical, 3),
            (Sense::Subcritical, 3),
            (Sense::Subcritical, 2),
            (Sense::Supercritical, 1)
        ],
        "{runs:?}"
    );
    // the super and sub runs meet at the middle of their stretch
    assert_eq!(runs[0].1[2], runs[1].1[0]);
    assert!((runs[0].1[2][1] - 0.015).abs() < 1e-12);
}

/// The sweep's pure-rolling orbit branches in the page (the Fig 5.23 row: l = 0.3 m, J_A+ = 3.17,
/// 0.2–0.9 m/s, mesh 20), stepped under a 6 ms frame budget: one branch from the lower Hopf speed
/// to the upper one (the core's test `orbit_tyre_row` checks its orbits against the simulation).
/// A click on its unstable part picks that orbit; the two starts put the live simulation on the
/// rig in pure rolling at the branch's mesh from 0.95 and 1.05 × the orbit's state, and the runs
/// part: the inside one decays, the outside one grows to the large stable cycle.
#[test]
fn orbit_branches_are_stepped_and_a_picked_orbit_starts_the_simulation_on_it() {
    let state = ExplorerState {
        params: shimmy::model::ModelParams::new(shimmy::model::ModelKind::Steer),
        tyre_sweep_on: true,
        ..ExplorerState::default()
    };
    assert_eq!(
        state.tyre_branches,
        TyreBranchSettings { on: true, mesh: 20 }
    );
    let mut app = ExplorerApp::with_state(state, false);
    let m = app.tyre_nl.as_mut().expect("the tyre's picture is on");
    m.sweep.cancel();
    let mut frames = 0u64;
    while m.branches.advance(Duration::from_millis(6)) {
        frames += 1;
        assert!(frames < 100_000);
    }
    let b = &m.branches;
    eprintln!(
        "{frames} frames, {} points, {:.1} s of work, longest step {:.3} s, Hopf {:?}",
        b.points(),
        b.busy_s,
        b.max_step_s,
        b.hopf_speeds()
    );
    assert!(
        b.error.is_none() && b.notes().is_empty(),
        "{:?} {:?}",
        b.error,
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

/// The factor a simulation's start carries on the orbit's state (from ψ̇ against the orbit's).
fn app_scale(psi_dot: f64, o: &shimmy::orbit::BranchPoint) -> f64 {
    psi_dot / o.x0[1]
}

/// Stop keeps what the orbit branches found and does no more work; unticking and ticking the
/// branches again starts them afresh; a mesh the page does not offer is refused with a message.
#[test]
fn orbit_branches_stop_keep_their_points_and_restart_when_asked() {
    use shimmy::app::tyre_branch_job::TyreBranchJob;
    let s = TyreSweepSettings::default();
    let on = TyreBranchSettings::default();
    let mut job = TyreBranchJob::default();
    job.sync(&s, &on);
    while job.points() < 10 {
        assert!(job.advance(Duration::from_millis(6)));
    }
    job.stop();
    let n = job.points();
    assert!(!job.pending() && !job.advance(Duration::from_millis(50)));
    assert_eq!(job.points(), n);
    job.sync(&s, &on); // the same row: still stopped
    assert!(!job.pending() && job.points() == n);
    job.sync(&s, &TyreBranchSettings { on: false, ..on });
    assert_eq!((job.points(), job.pending()), (0, false));
    job.sync(&s, &on);
    assert!(job.pending() && job.error.is_none());
    let mut bad = TyreBranchJob::default();
    bad.sync(&s, &TyreBranchSettings { on: true, mesh: 30 });
    assert!(
        bad.error.as_deref().is_some_and(|e| e.contains("mesh 30")),
        "{:?}",
        bad.error
    );
    assert!(!bad.pending());
}
