//! Links (`src/app/state/url_state.rs`): a state survives the round trip through its URL fragment
//! exactly, and garbage in a link is reported and never applied.

use shimmy::app::state::explorer_state::{ChartWindow, ExplorerState, RigChart};
use shimmy::app::state::url_state::{from_fragment, to_fragment};
use shimmy::model::ModelKind;

#[test]
fn a_state_survives_the_round_trip_exactly() {
    let mut s = ExplorerState::for_model(ModelKind::Steer);
    s.params.v = 0.123456789012345;
    s.params.k = 3.5;
    s.params.b = 260.0;
    s.window.l = (-1.0, 7.5);
    s.sim.sliding = true;
    s.sim.normal_load_n = 180.0;
    s.sim.mu_static = 1.5;
    s.sim.mu_dynamic = 1.0;
    s.sim.kick_rad_per_s = -0.1;
    s.sim.omega_n_rad_per_s = 7.25;
    s.sim.tilt_deg = 35.0;
    s.dimensional_axes = true;
    let (back, notices) = from_fragment(&to_fragment(&s), &ExplorerState::default());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, s);
}

#[test]
fn the_rig_chart_survives_the_round_trip_and_a_bad_inertia_is_refused() {
    let mut s = ExplorerState::for_model(ModelKind::Steer);
    let rig = RigChart::fig_5_10(3.17);
    assert!(s.set_rig_point(&rig, 0.7, 0.14));
    s.rig_chart = Some(rig);
    let (back, notices) = from_fragment(&to_fragment(&s), &ExplorerState::default());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, s);
    let (bad, notices) = from_fragment("#model=steer&rig=-4", &ExplorerState::default());
    assert_eq!(bad.rig_chart, None);
    assert!(notices.iter().any(|n| n.contains("rig")), "{notices:?}");
}

#[test]
fn garbage_is_reported_and_never_applied() {
    let base = ExplorerState::default();
    let (s, n) = from_fragment("#model=rigid&V=abc&zeta=NaN&L=0&foo=1&Vmin=5&Vmax=1", &base);
    assert_eq!(s.params.kind, ModelKind::Rigid);
    assert!(s.params.validate().is_ok());
    assert_eq!(s.window, ChartWindow::default_for(ModelKind::Rigid));
    assert!(n.len() >= 4, "{n:?}");
    assert!(n.iter().any(|x| x.contains("foo")) && n.iter().any(|x| x.contains("not a number")));
    let (s3, n3) = from_fragment("#sliding=1&mus=0.5&mud=0.9&speed=1e9", &base);
    assert_eq!(s3.sim, base.sim);
    assert!(
        n3.iter().any(|x| x.contains("simulation settings")),
        "{n3:?}"
    );
    let (s2, n2) = from_fragment("model=hovercraft&V=1e308&L=-1e308", &base);
    assert_eq!(s2.params.kind, base.params.kind);
    assert!(!n2.is_empty() && s2.params.validate().is_ok());
}

/// The link-key table is the one list of keys: every key a state writes is in it once, reading
/// the written link back gives no notice, and the user guide names every key.
#[test]
fn every_link_key_is_written_read_and_documented() {
    use shimmy::app::state::link_keys::{LINK_KEYS, link_key};
    let mut s = ExplorerState::for_model(ModelKind::Steer);
    s.rig_chart = Some(RigChart::fig_5_10(3.17));
    let f = to_fragment(&s);
    let written: Vec<&str> = f
        .split('&')
        .map(|kv| kv.split_once('=').map_or(kv, |(k, _)| k))
        .collect();
    let names: Vec<&str> = LINK_KEYS.iter().map(|k| k.name).collect();
    assert_eq!(
        written, names,
        "a link writes every key of the table, in its order"
    );
    for n in &names {
        assert_eq!(names.iter().filter(|m| *m == n).count(), 1, "{n} twice");
        assert!(link_key(n).is_some());
    }
    let (_, notices) = from_fragment(&f, &ExplorerState::default());
    assert!(notices.is_empty(), "{notices:?}");
    let guide = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/user-guide.md"))
        .expect("docs/user-guide.md");
    let section = guide
        .split("## Links (URL keys)")
        .nth(1)
        .and_then(|s| s.split("\n## ").next())
        .expect("the user guide's links section");
    let missing: Vec<&&str> = names
        .iter()
        .filter(|n| !section.contains(&format!("`{n}`")))
        .collect();
    assert!(
        missing.is_empty(),
        "keys the user guide does not name: {missing:?}"
    );
}

/// The lessons may name exactly the table's keys marked for them (the operating point's
/// parameters, the rig's J_A+, the nonlinear mode's point and the simulation's kick and speed).
#[test]
fn the_lessons_parameters_come_from_the_link_key_table() {
    use shimmy::app::lessons::course::Param;
    let names: Vec<&str> = Param::all().map(|p| p.name()).collect();
    for n in [
        "V", "L", "zeta", "Sigma", "K", "B", "kappa", "chi", "rig", "bl", "nlv", "nll", "psi0",
        "kick", "speed",
    ] {
        assert!(names.contains(&n), "{n}: {names:?}");
        assert_eq!(Param::parse(n).map(|p| p.name()), Some(n));
    }
    assert_eq!(names.len(), 15, "{names:?}");
    assert!(Param::parse("Vmin").is_none() && Param::parse("model").is_none());
    let s = ExplorerState::default();
    assert_eq!(
        Param::parse("zeta").and_then(|p| p.value(&s)),
        Some(s.params.zeta)
    );
    assert_eq!(Param::parse("rig").and_then(|p| p.value(&s)), None);
}

/// The chart's finest grid from a link (`cells`): one of the offered sides, kept with its
/// notice otherwise; a 400² chart refined by the pool's threads has 400 cells a side.
#[test]
fn a_link_sets_the_charts_finest_grid() {
    use shimmy::app::chart::chart_job::ChartJob;
    use shimmy::app::pool::WorkerPool;
    use shimmy::app::state::explorer_state::CHART_CELLS;
    let base = ExplorerState::default();
    assert_eq!(base.chart_cells, 300);
    let frag = to_fragment(&ExplorerState {
        chart_cells: 400,
        ..base.clone()
    });
    assert!(frag.contains("cells=400"), "{frag}");
    let (s, notices) = from_fragment(&frag, &base);
    assert_eq!((s.chart_cells, notices.len()), (400, 0));
    let (s, notices) = from_fragment(&frag.replace("cells=400", "cells=123"), &base);
    assert_eq!(s.chart_cells, 300);
    assert!(
        notices.iter().any(|n| n.contains("cells = 123")),
        "{notices:?}"
    );
    assert!(CHART_CELLS.contains(&400));
    let mut job = ChartJob::new(s.chart_key(), 400);
    crate::common::chart::finish(&mut job, &mut WorkerPool::with_workers(2));
    let chart = job.shown.as_ref().expect("a chart");
    assert_eq!((chart.v_axis.len(), chart.l_axis.len()), (400, 400));
}
