//! The rigid wheel's nonlinear mode without a window: its link keys, its jobs advancing under the
//! frame budget, restarting when b_l changes, and bad input shown, not applied.

use crate::common::pool::here;
use shimmy::app::ExplorerApp;
use shimmy::app::rigid_nonlinear::fold_job::FoldJob;
use shimmy::app::state::explorer_state::ExplorerState;
use shimmy::app::state::nonlinear_state::{DiagramParam, NonlinearSettings};
use shimmy::app::state::url_state::{from_fragment, to_fragment};
use shimmy::app::tasks::PoolJob;
use web_time::Duration;

#[test]
fn the_nonlinear_keys_survive_the_round_trip() {
    let mut s = ExplorerState {
        nonlinear_mode: true,
        ..ExplorerState::default()
    };
    s.nonlinear = NonlinearSettings {
        v_m_per_s: 2.52,
        l_m: 0.06,
        bl_ns_per_m: 0.269,
        diagram: DiagramParam::Damping,
        psi0_rad: -0.75,
    };
    let f = to_fragment(&s);
    assert!(f.contains("mode=nonlinear") && f.contains("diagram=bl") && f.contains("psi0=-0.75"));
    let (back, notices) = from_fragment(&f, &ExplorerState::default());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, s);
}

#[test]
fn bad_nonlinear_values_in_a_link_are_reported_and_not_applied() {
    let base = ExplorerState::default();
    let (s, n) = from_fragment("#mode=sideways&bl=7&psi0=abc&diagram=zeta&nll=-1", &base);
    assert!(!s.nonlinear_mode);
    assert_eq!(s.nonlinear, NonlinearSettings::default());
    for word in ["mode", "diagram", "not a number", "b_l"] {
        assert!(n.iter().any(|x| x.contains(word)), "{word}: {n:?}");
    }
}

#[test]
fn the_fold_chart_advances_under_the_budget_and_restarts_when_bl_changes() {
    let mut job = FoldJob::new(0.5);
    let budget = Duration::from_millis(6);
    let mut frames = 0;
    while job.advance(budget, &mut here()) {
        frames += 1;
        assert!(frames < 100_000);
        if frames == 3 {
            assert!(job.progress().is_some());
        }
    }
    assert!(frames > 10, "sliced over frames: {frames}");
    assert!(job.tasks.error.is_none(), "{:?}", job.tasks.error);
    assert!(!job.chart.hopf.is_empty() && !job.chart.folds.is_empty());
    assert!(
        !job.chart.bistable.is_empty(),
        "Fig 3.8's bistable region: {:?}",
        job.chart.notes
    );
    let restarts = job.restarts;
    job.sync(0.5);
    assert_eq!(job.restarts, restarts, "same b_l: no restart");
    job.sync(0.3);
    assert_eq!(job.restarts, restarts + 1);
    assert!(job.chart.hopf.is_empty() && job.progress().is_some());
}

#[test]
fn one_frame_of_the_mode_stays_near_its_budget() {
    let s = ExplorerState {
        nonlinear_mode: true,
        ..ExplorerState::default()
    };
    let mut app = ExplorerApp::with_state(s, false);
    let budget = Duration::from_millis(6);
    let settings = app.state.nonlinear;
    let m = app.nonlinear.as_mut().expect("the mode's jobs");
    let mut frames = 0;
    while m.frame(
        &settings,
        budget,
        0.016,
        Duration::from_millis(4),
        &mut here(),
    ) && frames < 400
    {
        frames += 1;
    }
    assert!(m.phase.t_s() > 1.0, "the trajectory advanced");
    // a b_l change restarts the chart and the diagram, ψ0 only the trajectory
    let (fr, dr) = (m.fold.restarts, m.diagram.restarts);
    app.state.nonlinear.psi0_rad = 1.2;
    app.on_nonlinear_changed();
    let m = app.nonlinear.as_ref().expect("jobs");
    assert_eq!((m.fold.restarts, m.diagram.restarts), (fr, dr));
    assert!(m.phase.t_s() == 0.0);
    app.state.nonlinear.bl_ns_per_m = 0.4;
    app.on_nonlinear_changed();
    let m = app.nonlinear.as_ref().expect("jobs");
    assert_eq!((m.fold.restarts, m.diagram.restarts), (fr + 1, dr + 1));
    app.state.nonlinear_mode = false;
    app.on_nonlinear_changed();
    assert!(app.nonlinear.is_none(), "leaving the mode cancels its jobs");
}

/// Fig 3.8's chart (b_l = 0.5) with its stages' parts in a pool of two equals the chart stepped
/// here and the core's one-thread job, bit for bit (compared as exact JSON); the pool's run goes
/// through all three stages.
#[test]
fn the_fold_chart_in_a_pool_of_two_equals_the_stepped_one() {
    use crate::common::pool::frames_until_done;
    use shimmy::app::pool::WorkerPool;
    use shimmy::orbit::fold_chart::{FoldChart, FoldChartJob, FoldChartSpec};
    let run = |pool: &mut WorkerPool| {
        let mut job = FoldJob::new(0.5);
        frames_until_done(pool, |pool| {
            let reports = pool.poll();
            job.receive(&reports, pool);
            job.advance(Duration::from_millis(8), pool);
            job.pending()
        });
        assert!(job.tasks.error.is_none(), "{:?}", job.tasks.error);
        assert!(job.finished_after_s.is_some());
        job.chart
    };
    let here = run(&mut here());
    let pooled = run(&mut WorkerPool::with_workers(2));
    let core = FoldChartJob::new(FoldChartSpec::fig_3_8(0.5))
        .expect("a job")
        .run();
    let json = |c: &FoldChart| serde_json::to_string(c).expect("a chart");
    assert_eq!(json(&here), json(&core));
    assert_eq!(json(&pooled), json(&core));
    assert_eq!((core.folds.len(), core.bistable.is_empty()), (2, false));
}
