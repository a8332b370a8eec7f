//! The chart jobs, refined in slices, against the exact per-cell counts (the (V, L) chart) and
//! the rig plane's counts (the (v, l) chart).

use crate::common::chart::finish;
use shimmy::app::chart::chart_job::{COARSE_LEVELS, ChartJob};
use shimmy::app::pool::WorkerPool;
use shimmy::app::{ExplorerApp, ExplorerState};
use shimmy::model::ModelKind;
use shimmy::stability::chart::{ChartSpec, StabilityChart, count_at};

#[test]
fn a_chart_job_refines_to_the_finest_level_with_exact_counts() {
    let state = ExplorerState::default();
    let mut job = ChartJob::new(state.chart_key(), state.chart_cells);
    finish(&mut job, &mut WorkerPool::with_workers(0));
    let chart = job.shown.as_ref().expect("a chart");
    assert_eq!(chart.v_axis.len(), 300);
    assert_eq!(job.generation, (COARSE_LEVELS.len() + 1) as u64);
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

/// A new resolution of the same chart refines the chart shown: its boundaries are kept (not
/// traced again), it goes straight to the new grid (one generation more), and the grid equals a
/// fresh job's at that resolution bit for bit, counted in a pool of two; the job's own wall time
/// and its workers' busy time are kept for the page.
#[test]
fn a_new_resolution_refines_the_chart_shown() {
    let state = ExplorerState::default();
    let mut pool = WorkerPool::with_workers(2);
    let mut job = ChartJob::new(state.chart_key(), 160);
    finish(&mut job, &mut pool);
    let curves = job.boundaries.clone().expect("boundaries");
    let generation = job.generation;
    job.refine_to(200);
    assert!(job.finished_after_s.is_none() && job.pending());
    assert_eq!(
        job.shown.as_ref().map(|c| c.v_axis.len()),
        Some(160),
        "the old grid stays shown"
    );
    finish(&mut job, &mut pool);
    assert_eq!(job.generation, generation + 1);
    assert_eq!(job.boundaries.as_ref(), Some(&curves));
    assert!(job.finished_after_s.is_some_and(|s| s > 0.0) && job.pool_busy_s > 0.0);
    let mut fresh = ChartJob::new(state.chart_key(), 200);
    finish(&mut fresh, &mut WorkerPool::with_workers(0));
    assert_eq!(job.shown, fresh.shown);
    assert_eq!(job.finest(), 200);
}

/// The chart's rows counted in bands by a pool of 1 and of 3 threads equal the chart counted on
/// one thread, bit for bit (issue 20), for the (V, L) chart and the rig's (v, l) chart.
#[test]
fn a_pooled_chart_equals_the_single_thread_chart() {
    use shimmy::app::state::rig_chart::RigChart;
    let state = ExplorerState::default();
    let mut rig_state = ExplorerState::for_model(ModelKind::Steer);
    rig_state.rig_chart = Some(RigChart::fig_5_10(3.17));
    for key in [state.chart_key(), rig_state.chart_key()] {
        let mut here = ChartJob::new(key, 300);
        finish(&mut here, &mut WorkerPool::with_workers(0));
        let single = here.shown.clone().expect("a chart");
        for workers in [1, 3] {
            let mut pool = WorkerPool::with_workers(workers);
            assert_eq!(pool.ready(), workers);
            let mut pooled = ChartJob::new(key, 300);
            finish(&mut pooled, &mut pool);
            assert_eq!(pooled.generation, (COARSE_LEVELS.len() + 1) as u64);
            assert_eq!(pooled.shown.as_ref(), Some(&single), "{workers} workers");
        }
    }
    // and against the chart of the core alone (no job, no pool)
    let w = state.window;
    let alone = StabilityChart::new(&ChartSpec {
        base: state.params.at(1.0, 1.0),
        v_range: w.v,
        l_range: w.l,
        n_v: 300,
        n_l: 300,
    })
    .unwrap()
    .compute_all();
    let mut pooled = ChartJob::new(state.chart_key(), state.chart_cells);
    finish(&mut pooled, &mut WorkerPool::with_workers(2));
    assert_eq!(pooled.shown.map(|c| c.unstable), Some(alone.unstable));
}

/// The rig's (v, l) chart (Figs 5.9–5.10): a point put on the rig at S4 has the preset's own
/// dimensionless parameters and ω_n, the job refines a dimensional chart whose cells are the plane's
/// counts, scans its rows for crossings, and moving the point does not restart it.
#[test]
fn the_rig_chart_job_follows_the_rig_plane() {
    use shimmy::app::state::explorer_state::RigChart;
    use shimmy::model::presets::Presets;
    let s4 = Presets::get().tyre("S4").unwrap().tyre;
    let mut app = ExplorerApp::with_state(ExplorerState::for_model(ModelKind::Steer), false);
    let rig = RigChart::fig_5_10(3.17);
    assert!(app.state.set_rig_point(&rig, s4.speed_m_per_s, s4.caster_m));
    app.state.rig_chart = Some(rig);
    app.on_params_changed();
    let p = s4.to_params(ModelKind::Steer).unwrap();
    assert!(
        (app.state.params.v - p.v).abs() < 1e-12 && (app.state.params.zeta - p.zeta).abs() < 1e-12
    );
    assert_eq!(
        app.state.sim.omega_n_rad_per_s,
        s4.omega_n_rad_per_s(ModelKind::Steer)
    );
    let (v, l) = app.state.point_m();
    assert!((v - 0.7).abs() < 1e-12 && (l - 0.14).abs() < 1e-12);
    let key = *app.chart.key();
    finish(&mut app.chart, &mut app.pool);
    let chart = app.chart.shown.as_ref().expect("a chart");
    assert!(chart.is_dimensional());
    let plane = rig.plane();
    let (i, j) = (chart.l_axis.len() / 2, chart.v_axis.len() / 5);
    assert_eq!(
        chart.unstable[i][j],
        plane.count_at(chart.v_axis[j], chart.l_axis[i])
    );
    assert!(
        app.chart
            .crossings
            .iter()
            .any(|c| (c.caster_m - 0.14).abs() < 0.002 && (c.speed_m_per_s - 0.572).abs() < 0.01),
        "the Hopf boundary below S4 at l = 0.14 m"
    );
    assert!(app.state.set_rig_point(&rig, 0.3, 0.25));
    app.on_params_changed();
    assert_eq!(*app.chart.key(), key, "the point is not a chart input");
    app.state.set_model(ModelKind::Rigid);
    assert_eq!(app.state.rig_chart, None);
}
