//! App logic without a window: chart jobs refine and restart, presets and model switches.

use shimmy::app::{ExplorerApp, ExplorerState};
use shimmy::model::ModelKind;
use web_time::Duration;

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

/// The live simulation follows the operating point: preset A's chart state gives the Table 4.2 tyre.
#[test]
fn the_live_simulation_runs_the_operating_point_and_restarts_only_on_physics() {
    use shimmy::app::sim::sim_job::SimJob;
    use shimmy::model::presets::Presets;
    let a = Presets::get().tyre("A").unwrap().tyre;
    let mut state = ExplorerState {
        params: a.to_params(ModelKind::String).unwrap(),
        ..Default::default()
    };
    let mut job = SimJob::default();
    job.sync(&state);
    let cfg = *job.sim().expect("a simulation").config();
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
    assert!(rel(cfg.tyre.speed_m_per_s, a.speed_m_per_s) < 1e-3);
    assert!(rel(cfg.tyre.caster_m, a.caster_m) < 1e-3);
    assert!(rel(cfg.tyre.damping_ns_per_m2, a.damping_ns_per_m2) < 1e-3);
    assert!(rel(cfg.tyre.inertia_kgm2, a.inertia_kgm2) < 1e-3);
    job.playing = true;
    for _ in 0..60 {
        job.frame(&state.sim, 1.0 / 60.0, Duration::from_millis(50));
    }
    let t = job.sim().unwrap().t();
    assert!((t - 1.0).abs() < 0.01, "t = {t}");
    // speed and drawing do not restart; sliding does
    state.sim.speed = 4.0;
    state.sim.exaggeration = 5.0;
    job.sync(&state);
    assert_eq!(job.sim().unwrap().t(), t);
    state.sim.sliding = true;
    job.sync(&state);
    assert_eq!(job.sim().unwrap().t(), 0.0);
    assert!(job.sim().unwrap().config().friction.is_some());
    // the rigid wheel runs its cubic form (3.23) at the chart's parameters
    state.set_model(ModelKind::Rigid);
    job.sync(&state);
    assert!(job.sim().is_none() && job.error.is_none());
    let r = job.rigid().expect("rigid motion").clone();
    state.sim.speed = 1.0;
    job.playing = true;
    for _ in 0..30 {
        job.frame(&state.sim, 1.0 / 60.0, Duration::from_millis(50));
    }
    assert!((job.time_s().unwrap() - 0.5).abs() < 0.01);
    // same ψ as the dimensionless model stepped by hand over T = ω_n · 0.5 s
    let mut by_hand = r.sim.clone();
    for _ in 0..500 {
        by_hand.step();
    }
    assert_eq!(job.rigid().unwrap().psi_rad(), by_hand.state[0]);
}

/// A run that leaves the model's domain stops playing and keeps its reason.
#[test]
fn a_diverging_live_simulation_stops_with_a_reason() {
    use shimmy::app::sim::sim_job::SimJob;
    use shimmy::model::presets::Presets;
    use shimmy::sim::Status;
    let mut state = ExplorerState {
        params: Presets::get()
            .tyre("E")
            .unwrap()
            .tyre
            .to_params(ModelKind::String)
            .unwrap(),
        ..Default::default()
    };
    let mut job = SimJob::default();
    job.sync(&state);
    job.playing = true;
    state.sim.speed = 20.0;
    for _ in 0..200 {
        job.frame(&state.sim, 0.1, Duration::from_millis(500));
    }
    assert!(!job.playing);
    assert!(
        matches!(job.status, Status::Diverged { .. }),
        "{:?}",
        job.status
    );
}

/// The rig chart's texture carries its boundaries (it has no traced curves): Hopf edge cells where
/// the count jumps by a pair, and none in a (V, L) chart's texture.
#[test]
fn the_rig_chart_image_draws_its_boundaries_into_the_texture() {
    use shimmy::app::chart::chart_view::chart_image;
    use shimmy::stability::chart::{ChartSpec, StabilityChart};
    use shimmy::stability::plane::DimensionalPlane;
    let hopf = egui::Color32::from_rgb(150, 20, 20);
    let rig =
        StabilityChart::new_dimensional(DimensionalPlane::rig(0.0), (0.0, 4.0), (0.0, 0.3), 40, 30)
            .unwrap()
            .compute_all();
    let edge = chart_image(&rig)
        .pixels
        .iter()
        .filter(|&&c| c == hopf)
        .count();
    assert!((30..200).contains(&edge), "{edge} boundary cells");
    let state = ExplorerState::default();
    let plain = StabilityChart::new(&ChartSpec {
        base: state.params,
        v_range: state.window.v,
        l_range: state.window.l,
        n_v: 40,
        n_l: 30,
    })
    .unwrap()
    .compute_all();
    assert!(!chart_image(&plain).pixels.contains(&hopf));
}

/// Every non-ASCII character in a string literal of the crate (labels, hover texts, notices and the
/// core's error messages, which the page shows; the CLI's `src/cli` aside) and in the lessons
/// (assets/lessons.json) is in the app's fonts (src/app/widgets/fonts.rs: egui's fonts cut to the scripts
/// the explorer shows by web/subset_fonts.sh). A missing one is drawn
/// by eframe's browser fallback (a Canvas 2D readback per glyph, which Chromium warns about on the
/// console), natively as a replacement box. Comment lines are skipped.
#[test]
fn every_character_in_the_crates_strings_is_in_eguis_fonts() {
    fn rust_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        for entry in std::fs::read_dir(dir).expect("src/ is readable").flatten() {
            let path = entry.path();
            if path.is_dir() && !path.ends_with("cli") {
                rust_files(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    let mut files = Vec::new();
    rust_files(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    let ctx = eframe::egui::Context::default();
    ctx.set_fonts(shimmy::app::widgets::fonts::definitions());
    let mut output = ctx.run_ui(Default::default(), |_| {});
    output.textures_delta.clear();
    let font = eframe::egui::FontId::proportional(14.0);
    let mut missing = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("a source file is readable");
        for (n, line) in text.lines().enumerate() {
            let code = line.trim_start();
            if code.starts_with("//") || code.starts_with("assert") {
                continue;
            }
            // the characters between double quotes
            for (k, part) in line.split('"').enumerate() {
                if k % 2 == 0 {
                    continue;
                }
                for c in part.chars().filter(|c| !c.is_ascii()) {
                    if !ctx.fonts_mut(|f| f.has_glyph(&font, c)) {
                        missing.push(format!(
                            "{}:{}: {c:?} (U+{:04X})",
                            file.display(),
                            n + 1,
                            c as u32
                        ));
                    }
                }
            }
        }
    }
    let lessons = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/lessons.json"),
    )
    .expect("assets/lessons.json is readable");
    for c in lessons.chars().filter(|c| !c.is_ascii()) {
        if !ctx.fonts_mut(|f| f.has_glyph(&font, c)) {
            missing.push(format!("assets/lessons.json: {c:?} (U+{:04X})", c as u32));
        }
    }
    // the subset really is one: Ubuntu-Light's Cyrillic (outside the kept scripts) is gone
    assert!(!ctx.fonts_mut(|f| f.has_glyph(&font, '\u{0416}')));
    assert!(
        missing.is_empty(),
        "characters the app's fonts cannot draw: {missing:#?}"
    );
}

/// The chart's share of a frame: the 6 ms floor at 60 frames/s, a quarter of a slow frame, at
/// most 30 ms; a frame time that is not a number gives the floor.
#[test]
fn chart_refinement_gets_a_quarter_of_a_slow_frame() {
    use shimmy::app::explorer::{
        ANALYSIS_BUDGET_MAX, CHART_BUDGET, CHART_BUDGET_MAX, analysis_budget, chart_budget,
    };
    assert_eq!(chart_budget(1.0 / 60.0), CHART_BUDGET);
    assert_eq!(chart_budget(0.08), Duration::from_millis(20));
    assert_eq!(chart_budget(0.22), CHART_BUDGET_MAX);
    assert_eq!(CHART_BUDGET_MAX, Duration::from_millis(30));
    // the long analyses: a quarter of a slow frame up to 80 ms
    assert_eq!(analysis_budget(1.0 / 60.0), CHART_BUDGET);
    assert_eq!(analysis_budget(0.22), Duration::from_millis(55));
    assert_eq!(analysis_budget(0.5), ANALYSIS_BUDGET_MAX);
    assert_eq!(ANALYSIS_BUDGET_MAX, Duration::from_millis(80));
    assert_eq!(analysis_budget(f64::NAN), CHART_BUDGET);
    assert_eq!(chart_budget(f64::NAN), CHART_BUDGET);
    assert_eq!(chart_budget(-1.0), CHART_BUDGET);
}

/// The persisted state (stored as JSON in localStorage or eframe's file, src/app/explorer.rs) comes
/// back equal from a non-default state with the nonlinear mode, a rig chart and a lesson open.
#[test]
fn persisted_state_round_trips_through_json() {
    let mut app = ExplorerApp::with_state(ExplorerState::default(), false);
    app.apply_link("lesson=2&step=2");
    let mut s = app.state.clone();
    s.params.zeta = 0.037;
    s.sim.sliding = true;
    let json = serde_json::to_string(&s).expect("the state serialises to JSON");
    let back: ExplorerState = serde_json::from_str(&json).expect("and back");
    assert_eq!(back, s);
}
