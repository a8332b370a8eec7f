//! App logic without a window: chart jobs refine and restart, presets and model switches.
#![cfg(feature = "app")]

use shimmy::app::chart_job::{ChartJob, LEVELS};
use shimmy::app::{ExplorerApp, ExplorerState};
use shimmy::model::ModelKind;
use shimmy::stability::chart::count_at;
use web_time::Duration;

#[test]
fn a_chart_job_refines_to_the_finest_level_with_exact_counts() {
    let state = ExplorerState::default();
    let mut job = ChartJob::new(state.chart_key());
    let mut frames = 0;
    while job.advance(Duration::from_millis(50)) {
        frames += 1;
        assert!(frames < 10_000);
    }
    let chart = job.shown.as_ref().expect("a chart");
    assert_eq!(chart.v_axis.len(), LEVELS[LEVELS.len() - 1]);
    assert_eq!(job.generation, LEVELS.len() as u64);
    assert!(
        job.boundaries
            .as_ref()
            .is_some_and(|b| !b.curves.is_empty())
    );
    let (i, j) = (chart.l_axis.len() / 3, chart.v_axis.len() / 2);
    assert_eq!(
        chart.unstable[i][j],
        count_at(&state.params, chart.v_axis[j], chart.l_axis[i])
    );
}

#[test]
fn changing_zeta_restarts_the_chart_but_moving_the_point_does_not() {
    let mut app = ExplorerApp::with_state(ExplorerState::default(), false);
    let key = *app.chart.key();
    app.state.params.v = 0.21;
    app.state.params.l = 4.0;
    app.on_params_changed();
    assert_eq!(
        *app.chart.key(),
        key,
        "the operating point is not a chart input"
    );
    app.state.params.zeta = 0.03;
    app.on_params_changed();
    assert_ne!(*app.chart.key(), key);
}

#[test]
fn bad_parameters_give_a_notice_not_a_panic() {
    let mut app = ExplorerApp::with_state(ExplorerState::default(), false);
    app.state.params.sigma = f64::NAN;
    app.on_params_changed();
    assert!(app.notice.as_deref().is_some_and(|n| n.contains("Sigma")));
    assert!(app.chart.error.is_some());
    app.state.params.sigma = 2.0;
    app.on_params_changed();
    assert!(app.notice.is_none());
}

#[test]
fn switching_model_keeps_zeta_and_takes_the_model_window() {
    let mut s = ExplorerState::default();
    s.params.zeta = 0.07;
    s.set_model(ModelKind::Rigid);
    assert_eq!(s.params.kind, ModelKind::Rigid);
    assert_eq!(s.params.zeta, 0.07);
    assert_eq!(s.window.v, (0.0, 25.0));
}
