//! The tyre's senses and orbit branches in the app: the senses job, picking on the drawn
//! diagram, the sense runs, the branches stepped and restarted.

use crate::common::pool::here;
use shimmy::app::pool::WorkerPool;
use shimmy::app::state::explorer_state::ExplorerState;
use shimmy::app::state::presets::apply_fig_5_23;
use shimmy::app::state::tyre_sweep_state::TyreBranchSettings;
use shimmy::app::state::tyre_sweep_state::TyreSweepSettings;
use shimmy::app::tasks::PoolJob;
use shimmy::app::tyre_nonlinear::sweep_pick::{PickBranch, SimStart};
use shimmy::app::tyre_nonlinear::tyre_sweep_view::SweepAction;
use shimmy::sim::sweep::Direction;
use web_time::Duration;

/// The senses job on the string's (V, L) chart of Fig 4.10 (ζ = 0.01, Σ = 2), where the CLI finds
/// both senses: its points along the linear Hopf boundaries, their senses and the Bautin points
/// between them are tasks, run in a pool of two and stepped here, the same numbers bit for bit.
#[test]
fn the_senses_job_in_a_pool_of_two_equals_the_stepped_one() {
    use shimmy::app::tyre_nonlinear::sense_job::SenseJob;
    let mut state = ExplorerState::default();
    state.params.zeta = 0.01;
    state.params.sigma = 2.0;
    state.senses_on = true;
    let senses = |pool: &mut WorkerPool| {
        let mut job = SenseJob::default();
        job.sync(&state);
        let mut frames = 0;
        while job.pending() {
            let finished = pool.poll();
            job.receive(&finished, pool);
            job.advance(Duration::from_millis(6), pool);
            frames += 1;
            assert!(frames < 1_000_000, "the senses end");
            if pool.pending() > 0 {
                std::thread::sleep(Duration::from_millis(1));
            }
        }
        assert!(job.tasks.error.is_none(), "{:?}", job.tasks.error);
        (job.points, job.bautin_points)
    };
    let (stepped, stepped_bautin) = senses(&mut WorkerPool::with_workers(0));
    let (pooled, pooled_bautin) = senses(&mut WorkerPool::with_workers(2));
    assert!(stepped.len() >= 10, "{} points", stepped.len());
    assert_eq!(stepped.len(), pooled.len());
    for (a, b) in stepped.iter().zip(&pooled) {
        assert_eq!(a.sense, b.sense);
        assert_eq!(
            a.hopf_value.map(f64::to_bits),
            b.hopf_value.map(f64::to_bits)
        );
        assert_eq!(a.summary, b.summary);
        assert_eq!(
            a.error.as_ref().map(ToString::to_string),
            b.error.as_ref().map(ToString::to_string)
        );
    }
    assert!(stepped.iter().filter(|p| p.sense.is_some()).count() >= stepped.len() / 2);
    // both senses on the islands' boundaries: a Bautin point between them, found alike
    assert!(!stepped_bautin.is_empty(), "no Bautin point");
    assert_eq!(stepped_bautin, pooled_bautin);
    for (a, b) in stepped_bautin.iter().zip(&pooled_bautin) {
        assert_eq!(
            [a.v.to_bits(), a.l.to_bits()],
            [b.v.to_bits(), b.l.to_bits()]
        );
    }
}

#[test]
fn the_senses_job_steps_point_by_point_and_gives_both_senses() {
    use shimmy::app::tyre_nonlinear::sense_job::sense_runs;
    use shimmy::app::tyre_nonlinear::sense_job::{PAGE_MESH, SenseJob};
    let mut string = ExplorerState::default();
    string.params.zeta = 0.01;
    string.params.sigma = 2.0;
    string.senses_on = true;
    let mut rig = ExplorerState::default();
    assert!(apply_fig_5_23(&mut rig));
    rig.zones_on = true;
    for (name, state) in [("string ζ = 0.01, Σ = 2", string), ("rig J_A+ = 3.17", rig)] {
        let mut job = SenseJob::default();
        let mut here = WorkerPool::with_workers(0);
        job.sync(&state);
        // the first task: the points along the boundaries
        assert!(job.points.is_empty());
        job.advance(Duration::from_millis(6), &mut here);
        assert!(job.tasks.error.is_none(), "{name}: {:?}", job.tasks.error);
        let n = job.points.len();
        assert!(n >= 10, "{name}: {n} points");
        let mut frames = 0;
        while job.done < n {
            assert!(job.advance(Duration::from_millis(6), &mut here) || job.done == n);
            frames += 1;
            assert!(frames <= n, "one point per frame at most under 6 ms");
        }
        let (sup, sub, none) = job.counts();
        // the zones: the subcritical points' branches come first, one continuation point per
        // step (the supercritical ones follow; not waited for here)
        let mut steps = 0;
        while job.zone_done < sub && job.advance(Duration::from_millis(6), &mut here) {
            steps += 1;
            assert!(steps < 20_000, "{name}: the branches end");
        }
        eprintln!(
            "{name}: {n} points at mesh {PAGE_MESH}: {sup} super, {sub} sub, {none} without; \
             zones: {:?} branches, {} zones",
            job.zone_progress(),
            job.zones.len()
        );
        for p in job.points.iter().filter(|p| p.error.is_some()).take(3) {
            eprintln!("  ({:.3}, {:.3}): {:?}", p.v, p.l, p.error);
        }
        assert!(sup + sub >= n / 2, "{name}: most points get a sense");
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
    use shimmy::app::tyre_nonlinear::tyre_nonlinear_mode::TyreNonlinearMode;
    use shimmy::sim::sweep::{EdgePoint, SweepPoint};
    let state = ExplorerState {
        tyre_sweep_on: true,
        ..ExplorerState::default()
    };
    let mut m = TyreNonlinearMode::new(&state);
    let point = |v: f64, d: Direction, a: f64| SweepPoint {
        v_m_per_s: v,
        l_m: 0.3,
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
        l_m: 0.3,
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
        (shimmy::app::widgets::handles::take(&ctx), action)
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
    use shimmy::app::tyre_nonlinear::sense_job::sense_runs;
    use shimmy::orbit::chart_sense::SensePoint;
    use shimmy::orbit::criticality::Sense;
    let pt = |v: f64, l: f64, sense: Option<Sense>| SensePoint {
        v,
        l,
        omega: 1.0,
        curve: 0,
        hopf_value: None,
        scanned: shimmy::orbit::chart_sense::Scanned::V,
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

/// Stop keeps what the orbit branches found and does no more work; unticking and ticking the
/// branches again starts them afresh; a mesh the page does not offer is refused with a message.
#[test]
fn orbit_branches_stop_keep_their_points_and_restart_when_asked() {
    use shimmy::app::tyre_nonlinear::tyre_branch_job::TyreBranchJob;
    let s = TyreSweepSettings::default();
    let on = TyreBranchSettings::default();
    let mut job = TyreBranchJob::default();
    job.sync(&s, &on);
    while job.points() < 10 {
        assert!(job.advance(Duration::from_millis(6), &mut here()));
    }
    job.stop();
    let n = job.points();
    assert!(!job.pending() && !job.advance(Duration::from_millis(50), &mut here()));
    assert_eq!(job.points(), n);
    job.sync(&s, &on); // the same row: still stopped
    assert!(!job.pending() && job.points() == n);
    job.sync(&s, &TyreBranchSettings { on: false, ..on });
    assert_eq!((job.points(), job.pending()), (0, false));
    job.sync(&s, &on);
    assert!(job.pending() && job.tasks.error.is_none());
    let mut bad = TyreBranchJob::default();
    bad.sync(&s, &TyreBranchSettings { on: true, mesh: 30 });
    assert!(
        bad.tasks
            .error
            .as_deref()
            .is_some_and(|e| e.contains("mesh 30")),
        "{:?}",
        bad.tasks.error
    );
    assert!(!bad.pending());
}
