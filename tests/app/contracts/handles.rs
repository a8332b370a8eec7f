//! The widget handles the end-to-end tests click by (`src/app/widgets/handles.rs`): the panel's widgets
//! are marked under their names, inside the screen, without overlapping, and a click at a place a
//! handle gives does what the test expects of it (the slider's rail maps to its range, a preset
//! button applies its preset). Native, headless: egui frames without a window.

use eframe::egui;
use shimmy::app::ExplorerState;
use shimmy::app::widgets::handles::{Handles, take};
use shimmy::app::widgets::params_ui::params_ui;
use shimmy::app::widgets::presets_ui::presets_ui;

const SCREEN: egui::Vec2 = egui::vec2(1280.0, 800.0);

/// One frame of the parameter and preset panels (as the app's side panel lays them out) with
/// the given input events; returns the frame's handles.
fn frame(ctx: &egui::Context, state: &mut ExplorerState, events: Vec<egui::Event>) -> Handles {
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, SCREEN)),
        events,
        ..Default::default()
    };
    let mut output = ctx.run_ui(input, |ui| {
        egui::Panel::left("parameters")
            .default_size(300.0)
            .show(ui, |ui| {
                params_ui(ui, state);
                presets_ui(ui, state);
            });
    });
    // no renderer takes the font texture here (epaint asserts on a delta dropped unseen)
    output.textures_delta.clear();
    take(ctx)
}

/// A press and a release at `pos` (two frames, after the pointer moved there).
fn click(ctx: &egui::Context, state: &mut ExplorerState, pos: egui::Pos2) -> Handles {
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    frame(ctx, state, vec![egui::Event::PointerMoved(pos)]);
    frame(ctx, state, vec![button(true)]);
    frame(ctx, state, vec![button(false)])
}

fn rect(h: &Handles, name: &str) -> egui::Rect {
    let v = h
        .get(name)
        .unwrap_or_else(|| panic!("no handle {name}: {:?}", h.names().collect::<Vec<_>>()));
    egui::Rect::from_min_size(egui::pos2(v[0], v[1]), egui::vec2(v[2], v[3]))
}

#[test]
fn the_panels_widgets_are_marked_inside_the_screen_without_overlap() {
    let ctx = egui::Context::default();
    let mut state = ExplorerState::default();
    frame(&ctx, &mut state, Vec::new());
    let h = frame(&ctx, &mut state, Vec::new());
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, SCREEN);
    let names = [
        "combo.model",
        "slider.V",
        "slider.L",
        "slider.zeta",
        "slider.Sigma",
        "heading.presets",
        "preset.A",
        "preset.K",
        "preset.M1",
        "preset.rig3.17",
        "preset.fig523",
    ];
    let rects: Vec<_> = names.iter().map(|n| (n, rect(&h, n))).collect();
    for (n, r) in &rects {
        assert!(screen.contains_rect(*r) && r.area() > 20.0, "{n}: {r:?}");
    }
    for (i, (a, ra)) in rects.iter().enumerate() {
        for (b, rb) in &rects[i + 1..] {
            assert!(!ra.intersects(*rb), "{a} {ra:?} overlaps {b} {rb:?}");
        }
    }
    // a string model has no κ slider; a later frame's handles hold only what it drew
    assert!(h.get("slider.kappa").is_none());
}

#[test]
fn a_click_on_a_handle_does_what_the_tests_expect_of_it() {
    let ctx = egui::Context::default();
    let mut state = ExplorerState::default();
    frame(&ctx, &mut state, Vec::new());
    let h = frame(&ctx, &mut state, Vec::new());
    // ζ's rail spans 0..0.3: a click at half its width sets ζ ≈ 0.15 (the handle's radius at each
    // end makes it a little off the exact fraction)
    let rail = rect(&h, "slider.zeta");
    click(
        &ctx,
        &mut state,
        egui::pos2(rail.center().x, rail.center().y),
    );
    assert!(
        (state.params.zeta - 0.15).abs() < 0.02,
        "ζ = {}",
        state.params.zeta
    );
    // preset A of Table 4.2: V = 0.3, L = 5, ζ = 0.01
    let h = frame(&ctx, &mut state, Vec::new());
    click(&ctx, &mut state, rect(&h, "preset.A").center());
    let p = state.params;
    assert!(
        (p.v - 0.3).abs() < 1e-3 && (p.l - 5.0).abs() < 1e-9 && (p.zeta - 0.01).abs() < 1e-3,
        "{p:?}"
    );
}

#[test]
fn handles_are_written_as_json_in_css_pixels_with_data_windows_as_they_are() {
    let mut h = Handles::default();
    h.put("slider.zeta", [8.0, 130.25, 100.0, 18.0]);
    h.put("chart.data", [0.0, -0.015, 0.5, 6.03]);
    h.put("chart.data", [0.0, -0.015, 0.5, 6.0]);
    h.put("bad", [f32::NAN, 0.0, 1.0, 1.0]);
    let v: serde_json::Value = serde_json::from_str(&h.to_json(1.6)).expect("valid JSON");
    let zeta: Vec<f64> = serde_json::from_value(v["slider.zeta"].clone()).expect("numbers");
    assert_eq!(zeta, [12.8, 208.4, 160.0, 28.8]);
    let data: Vec<f64> = serde_json::from_value(v["chart.data"].clone()).expect("numbers");
    assert!(
        (data[1] + 0.015).abs() < 1e-6 && (data[3] - 6.0).abs() < 1e-6,
        "{data:?}"
    );
    assert!(v["bad"][0].is_null());
    assert_eq!(h.names().count(), 3);
}
