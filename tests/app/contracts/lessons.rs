//! The guided lessons (`assets/lessons.json`, `src/app/lessons/course.rs`): every lesson parses, every
//! step's link (and example) applies without a notice, every condition names a known parameter,
//! and on a headless app each step's task is not done right after the step is opened and becomes
//! done when the state is changed as the task asks. Also the lesson keys of the link
//! (`#lesson=2&step=3`, 1-based), bad numbers in them, and the panel's widget handles.

use eframe::egui;
use shimmy::app::ExplorerApp;
use shimmy::app::ExplorerState;
use shimmy::app::lessons::course::{Condition, LESSONS_JSON, Lesson};
use shimmy::app::lessons::lesson_progress::{LessonKeys, LessonProgress};
use shimmy::app::lessons::lessons_view::{LessonAction, lessons_panel_ui};
use shimmy::app::state::url_state::{from_fragment, to_fragment};
use shimmy::app::widgets::handles::take;

fn lessons() -> Vec<Lesson> {
    Lesson::builtin().expect("assets/lessons.json parses")
}

fn app() -> ExplorerApp {
    ExplorerApp::with_state(ExplorerState::default(), false)
}

/// Judges the open step on the app as it is (the operating point's roots computed now).
fn done(app: &mut ExplorerApp) -> bool {
    app.analyse_point_now();
    app.observe_lesson();
    app.lessons.done
}

#[test]
fn the_lessons_parse_and_cover_the_seed() {
    let all = lessons();
    assert!(all.len() >= 5, "{} lessons", all.len());
    for (i, l) in all.iter().enumerate() {
        assert!(
            l.steps.len() >= 2,
            "lesson {} has {} steps",
            i + 1,
            l.steps.len()
        );
        for (j, s) in l.steps.iter().enumerate() {
            let at = format!("lesson {} step {}", i + 1, j + 1);
            assert!(!s.title.is_empty() && !s.task.is_empty(), "{at}");
            // two to four sentences, each citing what it shows somewhere in the step
            let sentences = s.text.matches(". ").count() + 1;
            assert!((2..=4).contains(&sentences), "{at}: {sentences} sentences");
            assert!(
                ["Fig", "(3.", "(4.", "(5.", "sec. ", "Table"]
                    .iter()
                    .any(|c| s.text.contains(c)),
                "{at} cites no figure, equation, section or table"
            );
        }
    }
    let titles: Vec<&str> = all.iter().map(|l| l.title.as_str()).collect();
    for want in ["caster", "tyre", "damper", "onlinear", "experiment"] {
        assert!(
            titles.iter().any(|t| t.contains(want)),
            "{want}: {titles:?}"
        );
    }
}

#[test]
fn bad_conditions_are_refused_when_parsing() {
    let step = |done: &str| {
        format!(
            r#"{{"lessons":[{{"title":"t","covers":"c","steps":[{{"title":"s","link":"V=1",
            "text":"x","task":"y","done":{done}}}]}}]}}"#
        )
    };
    assert!(Lesson::parse_all(&step(r#"{"param":"zeta","above":0.13}"#)).is_ok());
    for bad in [
        r#"{"param":"speedy","above":1}"#,
        r#"{"param":"zeta"}"#,
        r#"{"param":"zeta","above":1,"below":2}"#,
        r#"{"count_at_point":2,"playing":true}"#,
        r#"{"mode":"sideways"}"#,
        r#"{"model":"hovercraft"}"#,
        r#"{"above":1}"#,
        r#"{"colour":"red"}"#,
        r#"{}"#,
    ] {
        assert!(Lesson::parse_all(&step(bad)).is_err(), "{bad} was accepted");
    }
    assert!(Lesson::parse_all(r#"{"lessons":[{"title":"t","covers":"c","steps":[]}]}"#).is_err());
}

#[test]
fn every_link_and_example_applies_without_a_notice() {
    for (i, l) in lessons().iter().enumerate() {
        for (j, s) in l.steps.iter().enumerate() {
            let at = format!("lesson {} step {}", i + 1, j + 1);
            let (state, notices) = from_fragment(&s.link, &ExplorerState::default());
            assert!(notices.is_empty(), "{at}: {notices:?}");
            if let Some(e) = &s.example {
                let (_, notices) = from_fragment(e, &state);
                assert!(notices.is_empty(), "{at} example: {notices:?}");
            }
            // a parameter condition can be read on the step's state
            if let Condition::Above(p, _) | Condition::Below(p, _) = s.done {
                assert!(p.value(&state).is_some(), "{at}: {} has no value", p.name());
            }
            // a count needs an example that reaches it (the tests' and the panel's "Show me")
            if matches!(s.done, Condition::CountAtPoint(_)) {
                assert!(
                    s.example.is_some(),
                    "{at}: a count condition without an example"
                );
            }
        }
    }
}

/// The change a task asks for, made on the app as a learner would make it.
fn do_the_task(app: &mut ExplorerApp, done: Condition, example: Option<&str>) {
    let past = |x: f64, up: bool| {
        let step = 0.05 * x.abs().max(1e-3);
        if up { x + step } else { x - step }
    };
    match done {
        Condition::Above(p, x) => app.apply_link(&format!("{}={}", p.name(), past(x, true))),
        Condition::Below(p, x) => app.apply_link(&format!("{}={}", p.name(), past(x, false))),
        Condition::CountAtPoint(_) => app.apply_link(example.expect("an example")),
        Condition::Playing(b) => app.sim.playing = b,
        Condition::Nonlinear(b) => {
            app.state.nonlinear_mode = b;
            app.on_nonlinear_changed();
        }
        Condition::Model(k) => {
            app.state.set_model(k);
            app.on_params_changed();
        }
        Condition::Sliding(b) => {
            app.state.sim.sliding = b;
            app.on_params_changed();
        }
    }
}

#[test]
fn each_step_is_not_done_when_opened_and_done_when_the_task_is_done() {
    for (i, l) in lessons().iter().enumerate() {
        for (j, s) in l.steps.iter().enumerate() {
            let at = format!("lesson {} step {} ({})", i + 1, j + 1, s.title);
            let mut a = app();
            let notices = a.open_lesson_step(i, j);
            assert!(notices.is_empty(), "{at}: {notices:?}");
            assert_eq!(a.lessons.at, Some((i, j)));
            assert_eq!(a.sim.playing, s.play, "{at}");
            assert!(
                !done(&mut a),
                "{at}: already done ({:?}, count {:?})",
                s.done,
                a.unstable_at_point()
            );
            do_the_task(&mut a, s.done, s.example.as_deref());
            assert!(a.link_notice.is_none(), "{at}: {:?}", a.link_notice);
            assert!(
                done(&mut a),
                "{at}: not done after the task ({:?}, count {:?})",
                s.done,
                a.unstable_at_point()
            );
            assert_eq!(a.lessons.status(), format!("{}/{}:done=true", i + 1, j + 1));
            // "Show me" does it too, from a freshly opened step
            let mut b = app();
            b.open_lesson_step(i, j);
            let notices = b.show_lesson_example();
            assert!(notices.is_empty(), "{at}: {notices:?}");
            assert!(done(&mut b), "{at}: Show me did not do it");
        }
    }
}

#[test]
fn a_link_opens_a_lesson_at_a_step_and_the_page_writes_it_back() {
    let mut a = app();
    a.apply_link("#lesson=2&step=3");
    assert!(a.link_notice.is_none(), "{:?}", a.link_notice);
    assert_eq!(a.lessons.at, Some((1, 2)));
    assert!(a.lessons.panel_open);
    assert_eq!(a.lessons.status(), "2/3:done=false");
    let step = &a.lessons.lessons[1].steps[2];
    let (want, _) = from_fragment(&step.link, &ExplorerState::default());
    assert_eq!(a.state.params, want.params);
    // the page's fragment: the state, then the lesson keys; it reproduces both
    a.state.params.zeta = 0.025;
    let written = format!("{}{}", to_fragment(&a.state), a.lessons.fragment_suffix());
    assert!(written.ends_with("&lesson=2&step=3"), "{written}");
    let mut b = app();
    b.apply_link(&written);
    assert!(b.link_notice.is_none(), "{:?}", b.link_notice);
    assert_eq!(b.lessons.at, Some((1, 2)));
    assert_eq!(b.state, a.state);
    // only a lesson: step 1
    let mut c = app();
    c.apply_link("#lesson=4");
    assert_eq!(c.lessons.at, Some((3, 0)));
    assert!(
        c.state.nonlinear_mode
            == from_fragment(
                &c.lessons.lessons[3].steps[0].link,
                &ExplorerState::default()
            )
            .0
            .nonlinear_mode
    );
    let (keys, rest) = LessonKeys::split("#V=0.2&lesson=1&step=2&L=3");
    assert_eq!(
        (keys.lesson.as_deref(), keys.step.as_deref(), rest.as_str()),
        (Some("1"), Some("2"), "V=0.2&L=3")
    );
}

#[test]
fn bad_lesson_numbers_give_a_notice_and_the_page_keeps_working() {
    let n = lessons().len();
    for (link, want_at, word) in [
        ("#lesson=99&step=1", None, "lesson"),
        ("#lesson=0", None, "lesson"),
        ("#lesson=abc&V=0.2", None, "lesson"),
        ("#lesson=1&step=42", Some((0, 0)), "step"),
        ("#lesson=1&step=-1", Some((0, 0)), "step"),
        ("#step=2", None, "step"),
    ] {
        let mut a = app();
        a.apply_link(link);
        let notice = a.link_notice.clone().unwrap_or_default();
        assert!(notice.contains(word), "{link}: {notice:?}");
        assert_eq!(a.lessons.at, want_at, "{link}");
        assert!(a.state.params.validate().is_ok(), "{link}");
        if want_at.is_none() {
            assert_eq!(a.lessons.status(), "off");
        }
    }
    let mut a = app();
    a.apply_link("#lesson=abc&V=0.2");
    assert!(
        (a.state.params.v - 0.2).abs() < 1e-12,
        "the rest of the link still applies"
    );
    assert!(n >= 5);
    // Next and Back walk across lessons; the first step has no Back, the last no Next
    let mut p = LessonProgress::new(lessons());
    p.set(0, 0);
    assert_eq!(p.back(), None);
    let last = p.lessons[0].steps.len() - 1;
    p.set(0, last);
    assert_eq!(p.next(), Some((1, 0)));
    p.set(1, 0);
    assert_eq!(p.back(), Some((0, last)));
    let l = n - 1;
    p.set(l, p.lessons[l].steps.len() - 1);
    assert_eq!(p.next(), None);
    p.close();
    assert_eq!(
        (p.at, p.panel_open, p.status()),
        (None, false, "off".to_string())
    );
}

#[test]
fn the_panel_marks_its_widgets_and_next_advances() {
    let ctx = egui::Context::default();
    let mut p = LessonProgress::new(lessons());
    p.set(0, 0);
    let frame = |ctx: &egui::Context, p: &LessonProgress, events: Vec<egui::Event>| {
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(1280.0, 800.0),
            )),
            events,
            ..Default::default()
        };
        let mut action = None;
        let mut out = ctx.run_ui(input, |ui| {
            egui::Panel::right("lessons")
                .default_size(310.0)
                .show(ui, |ui| action = lessons_panel_ui(ui, p));
        });
        out.textures_delta.clear();
        (take(ctx), action)
    };
    // the first frame lays the panel out; its places are final from the second
    frame(&ctx, &p, Vec::new());
    let (h, _) = frame(&ctx, &p, Vec::new());
    for name in [
        "lessons.close",
        "lessons.next",
        "lessons.back",
        "lessons.example",
        "lessons.done",
        "lessons.lesson1",
        "lessons.lesson5",
    ] {
        let r = h
            .get(name)
            .unwrap_or_else(|| panic!("{name} not marked: {:?}", h.names().collect::<Vec<_>>()));
        assert!(
            r[0] >= 0.0 && r[1] >= 0.0 && r[0] + r[2] <= 1280.5 && r[1] + r[3] <= 800.5,
            "{name}: {r:?}"
        );
    }
    let next = h.get("lessons.next").expect("marked");
    let pos = egui::pos2(next[0] + 0.5 * next[2], next[1] + 0.5 * next[3]);
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    frame(&ctx, &p, vec![egui::Event::PointerMoved(pos)]);
    frame(&ctx, &p, vec![button(true)]);
    let (_, action) = frame(&ctx, &p, vec![button(false)]);
    assert_eq!(action, Some(LessonAction::Open(0, 1)));
}

#[test]
fn the_lessons_characters_are_in_eguis_fonts() {
    let ctx = egui::Context::default();
    let mut output = ctx.run_ui(Default::default(), |_| {});
    output.textures_delta.clear();
    let font = egui::FontId::proportional(14.0);
    let missing: Vec<String> = LESSONS_JSON
        .chars()
        .filter(|c| !c.is_ascii())
        .filter(|c| !ctx.fonts_mut(|f| f.has_glyph(&font, *c)))
        .map(|c| format!("{c:?} (U+{:04X})", c as u32))
        .collect();
    assert!(
        missing.is_empty(),
        "characters egui cannot draw: {missing:?}"
    );
}
