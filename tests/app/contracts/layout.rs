//! The classroom layouts (issue 12): the layout chosen by the window's size, the main views of a
//! whole app frame inside the window with a useful size at a phone's, a tablet's, a laptop's and a
//! projector's size, the tabs of the narrow layout, and the tyre view's hero toggle (the central
//! area, the whole window, back). Native, headless: egui frames of the app without a window.

use eframe::egui;
use shimmy::app::ExplorerApp;
use shimmy::app::ExplorerState;
use shimmy::app::widgets::handles::{Handles, take};
use shimmy::app::widgets::layout::{Hero, LayoutKind, Tab};

/// One frame of the app's panels on a `size` window (points) with the given events.
fn frame(
    ctx: &egui::Context,
    app: &mut ExplorerApp,
    size: egui::Vec2,
    events: Vec<egui::Event>,
) -> Handles {
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
        events,
        ..Default::default()
    };
    let mut output = ctx.run_ui(input, |ui| app.panels_ui(ui));
    output.textures_delta.clear();
    take(ctx)
}

/// A few frames (egui sizes panels over the first frames).
fn settle(ctx: &egui::Context, app: &mut ExplorerApp, size: egui::Vec2) -> Handles {
    for _ in 0..3 {
        frame(ctx, app, size, Vec::new());
    }
    frame(ctx, app, size, Vec::new())
}

fn rect(h: &Handles, name: &str) -> egui::Rect {
    let v = h
        .get(name)
        .unwrap_or_else(|| panic!("no handle {name}: {:?}", h.names().collect::<Vec<_>>()));
    egui::Rect::from_min_size(egui::pos2(v[0], v[1]), egui::vec2(v[2], v[3]))
}

/// `name` lies inside the window (to half a point) and is at least `min` large.
fn visible(h: &Handles, name: &str, screen: egui::Vec2, min: egui::Vec2) -> egui::Rect {
    let r = rect(h, name);
    let window = egui::Rect::from_min_size(egui::Pos2::ZERO, screen).expand(0.5);
    assert!(
        window.contains_rect(r),
        "{name} {r:?} is cut off by the {screen:?} window"
    );
    assert!(
        r.width() >= min.x && r.height() >= min.y,
        "{name} {r:?} is smaller than {min:?} in the {screen:?} window"
    );
    r
}

fn app() -> ExplorerApp {
    ExplorerApp::with_state(ExplorerState::default(), false)
}

#[test]
fn the_layout_follows_the_windows_size() {
    // phone upright and landscape, a portrait tablet: tabs; a laptop, a 1080p projector at the
    // projector mode's zoom 1.6 (1200 × 675 points), a landscape tablet: side panels
    for (w, h, want) in [
        (390.0, 844.0, LayoutKind::Tabs),
        (844.0, 390.0, LayoutKind::Tabs),
        (820.0, 1180.0, LayoutKind::Tabs),
        (1400.0, 900.0, LayoutKind::Wide),
        (1920.0 / 1.6, 1080.0 / 1.6, LayoutKind::Wide),
        (1920.0, 1080.0, LayoutKind::Wide),
        (1180.0, 820.0, LayoutKind::Wide),
    ] {
        assert_eq!(LayoutKind::for_screen(w, h), want, "{w} × {h}");
    }
}

#[test]
fn on_a_laptop_and_a_projector_every_main_view_is_inside_the_window() {
    for size in [
        egui::vec2(1400.0, 900.0),
        egui::vec2(1200.0, 675.0),
        egui::vec2(1180.0, 820.0),
    ] {
        let ctx = egui::Context::default();
        let mut a = app();
        let h = settle(&ctx, &mut a, size);
        assert_eq!(a.layout, LayoutKind::Wide);
        let chart = visible(&h, "view.chart", size, egui::vec2(300.0, 200.0));
        let tyre = visible(&h, "view.tyre", size, egui::vec2(150.0, 100.0));
        let locus = visible(&h, "view.locus", size, egui::vec2(200.0, 150.0));
        // the a_t spectrum, last of the simulation's plots, was cut off at 1400 × 900
        for p in ["plot.psi", "plot.contact", "plot.phase", "plot.spectrum"] {
            let r = visible(&h, p, size, egui::vec2(80.0, 50.0));
            assert!(r.area() < chart.area(), "{p} is larger than the chart");
        }
        assert!(!chart.intersects(tyre.shrink(1.0)) && !chart.intersects(locus.shrink(1.0)));
        println!("{size:?}: chart {chart:?}, tyre {tyre:?}, locus {locus:?}");
    }
}

#[test]
fn on_a_phone_the_views_go_under_tabs_and_fill_the_width() {
    for size in [
        egui::vec2(390.0, 844.0),
        egui::vec2(844.0, 390.0),
        egui::vec2(820.0, 1180.0),
    ] {
        let ctx = egui::Context::default();
        let mut a = app();
        let h = settle(&ctx, &mut a, size);
        assert_eq!(a.layout, LayoutKind::Tabs, "{size:?}");
        for t in Tab::ALL {
            visible(&h, t.handle(), size, egui::vec2(30.0, 20.0));
        }
        // the chart tab: the chart takes most of the width (at 390 × 844 it was ≈ 90 points wide)
        let chart = visible(
            &h,
            "view.chart",
            size,
            egui::vec2(0.8 * size.x.min(1.4 * size.y), 150.0),
        );
        visible(&h, "view.locus", size, egui::vec2(200.0, 100.0));
        assert!(
            h.get("slider.V").is_none(),
            "the parameters are on their own tab"
        );
        // a tap on the Tyre tab: the tyre view fills the screen's width
        let tab = rect(&h, "tab.tyre").center();
        tap(&ctx, &mut a, size, tab);
        let h = settle(&ctx, &mut a, size);
        assert_eq!(a.tab, Tab::Tyre);
        let tyre = visible(
            &h,
            "view.tyre",
            size,
            egui::vec2(0.9 * size.x, 0.35 * size.y),
        );
        assert!(h.get("view.chart").is_none());
        // the Parameters tab has the sliders, touch-sized
        a.tab = Tab::Parameters;
        let h = settle(&ctx, &mut a, size);
        let v = visible(&h, "slider.V", size, egui::vec2(100.0, 28.0));
        // the Simulation tab: the four plots, none cut off sideways
        a.tab = Tab::Simulation;
        let h = settle(&ctx, &mut a, size);
        let plot = visible(&h, "plot.psi", size, egui::vec2(150.0, 100.0));
        println!("{size:?}: chart {chart:?}, tyre {tyre:?}, slider {v:?}, psi plot {plot:?}");
    }
}

fn tap(ctx: &egui::Context, a: &mut ExplorerApp, size: egui::Vec2, pos: egui::Pos2) {
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    frame(ctx, a, size, vec![egui::Event::PointerMoved(pos)]);
    frame(ctx, a, size, vec![button(true)]);
    frame(ctx, a, size, vec![button(false)]);
}

#[test]
fn the_tyre_view_becomes_the_hero_and_goes_back() {
    let size = egui::vec2(1400.0, 900.0);
    let ctx = egui::Context::default();
    let mut a = app();
    let h = settle(&ctx, &mut a, size);
    let small = rect(&h, "view.tyre");
    // "Enlarge": the tyre in the central area, in the chart's place
    tap(&ctx, &mut a, size, rect(&h, "button.hero").center());
    assert_eq!(a.hero, Hero::Central);
    let h = settle(&ctx, &mut a, size);
    let big = visible(&h, "view.tyre", size, egui::vec2(500.0, 300.0));
    assert!(big.area() > 2.5 * small.area(), "{big:?} vs {small:?}");
    assert!(h.get("view.chart").is_none(), "the chart gave its place");
    assert!(h.get("plot.spectrum").is_some(), "the plots stay");
    // "Full screen": the tyre over the whole window
    tap(&ctx, &mut a, size, rect(&h, "button.fullscreen").center());
    assert_eq!(a.hero, Hero::Full);
    let h = settle(&ctx, &mut a, size);
    let full = visible(
        &h,
        "view.tyre",
        size,
        egui::vec2(0.95 * size.x, 0.85 * size.y),
    );
    assert!(h.get("slider.V").is_none() && h.get("plot.psi").is_none());
    // "Back", then Escape from the central hero
    tap(&ctx, &mut a, size, rect(&h, "button.hero").center());
    assert_eq!(a.hero, Hero::Off);
    let h = settle(&ctx, &mut a, size);
    assert!(h.get("view.chart").is_some());
    a.set_hero(&ctx, Hero::Central);
    let esc = egui::Event::Key {
        key: egui::Key::Escape,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: Default::default(),
    };
    frame(&ctx, &mut a, size, vec![esc]);
    assert_eq!(a.hero, Hero::Off);
    println!("tyre view: {small:?} -> central {big:?} -> full {full:?}");
}
