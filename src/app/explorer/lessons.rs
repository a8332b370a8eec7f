//! The explorer's links and lessons: applying a link, opening a lesson step and its example,
//! observing what the lesson asks for.

use super::*;

impl ExplorerApp {
    /// Applies a link edited while the page runs, as at start-up: what it gets wrong is listed in
    /// the notice and not applied.
    pub fn apply_link(&mut self, fragment: &str) {
        let notices = self.take_link(fragment);
        self.set_link_notice(&notices);
        self.links_applied += 1;
    }

    pub(super) fn set_link_notice(&mut self, notices: &[String]) {
        self.link_notice = (!notices.is_empty()).then(|| format!("Link: {}", notices.join("; ")));
    }

    /// Applies a link: its lesson keys open that lesson's step (its state), then the rest of the
    /// link's keys are applied on top (so a link the page wrote during a lesson reproduces both).
    /// Returns what was wrong with it.
    pub(super) fn take_link(&mut self, fragment: &str) -> Vec<String> {
        let (keys, rest) = LessonKeys::split(fragment);
        let mut notices = Vec::new();
        if keys.any() {
            let (at, n) = self.lessons.resolve(&keys);
            notices.extend(n);
            if let Some((l, s)) = at {
                notices.extend(self.open_lesson_step(l, s));
            }
        }
        if !keys.any() || !rest.is_empty() {
            let (state, n) = from_fragment(&rest, &self.state);
            notices.extend(n);
            self.state = state;
            self.on_params_changed();
            self.on_nonlinear_changed();
        }
        notices
    }

    /// Opens a lesson's step (0-based): the state of its link (keeping the theme, projector mode
    /// and count labels), the simulation restarted and playing or paused as the step says. Returns
    /// what the step's link got wrong (the lessons' test asks for nothing).
    pub fn open_lesson_step(&mut self, lesson: usize, step: usize) -> Vec<String> {
        let Some(s) = self.lessons.step(lesson, step).cloned() else {
            return vec![format!(
                "there is no step {} of lesson {}",
                step + 1,
                lesson + 1
            )];
        };
        let (dark, projector, counts) = (
            self.state.dark,
            self.state.projector,
            self.state.show_counts,
        );
        let (state, notices) = from_fragment(&s.link, &self.state);
        self.state = ExplorerState {
            dark,
            projector,
            show_counts: counts,
            ..state
        };
        self.lessons.set(lesson, step);
        self.on_params_changed();
        self.on_nonlinear_changed();
        self.sim.reset(&self.state);
        self.sim.playing = s.play;
        notices
    }

    /// Does the open step's task for the learner ("Show me"): its `example` fragment, or the
    /// condition's own change (a parameter just past its threshold, the mode, model, sliding, play).
    pub fn show_lesson_example(&mut self) -> Vec<String> {
        let Some((_, step)) = self.lessons.current() else {
            return Vec::new();
        };
        let (example, done) = (step.example.clone(), step.done);
        let fragment = match (example, done) {
            (Some(e), _) => e,
            (None, Condition::Above(p, x)) => {
                format!("{}={}", p.name(), x + 0.02 * x.abs().max(0.5))
            }
            (None, Condition::Below(p, x)) => {
                format!("{}={}", p.name(), x - 0.02 * x.abs().max(0.5))
            }
            (None, Condition::Nonlinear(b)) => {
                format!("mode={}", if b { "nonlinear" } else { "linear" })
            }
            (None, Condition::Model(k)) => format!("model={}", k.name()),
            (None, Condition::Sliding(b)) => format!("sliding={}", u8::from(b)),
            (None, Condition::Playing(b)) => {
                self.sim.playing = b;
                return Vec::new();
            }
            (None, Condition::CountAtPoint(_)) => return Vec::new(),
        };
        let (state, notices) = from_fragment(&fragment, &self.state);
        self.state = state;
        self.on_params_changed();
        self.on_nonlinear_changed();
        notices
    }

    /// The unstable-root count at the operating point, when it is known for the current state.
    pub fn unstable_at_point(&self) -> Option<usize> {
        if self.point_stale {
            None
        } else {
            self.point.unstable
        }
    }

    /// Computes the operating point's roots now (the app does it at most every
    /// [`POINT_INTERVAL`]; tests without a window call this).
    pub fn analyse_point_now(&mut self) {
        self.point = PointAnalysis::of(&self.state.params);
        self.point_stale = false;
        self.point_at = Some(web_time::Instant::now());
    }

    /// What the lessons' conditions are judged on.
    pub fn lesson_observation(&self) -> Observation<'_> {
        Observation {
            state: &self.state,
            unstable: self.unstable_at_point(),
            playing: self.sim.playing,
        }
    }

    /// Judges the open step's task against the app as it is now.
    pub fn observe_lesson(&mut self) {
        let o = Observation {
            state: &self.state,
            unstable: self.unstable_at_point(),
            playing: self.sim.playing,
        };
        self.lessons.observe(&o);
    }

    pub(super) fn lesson_action(&mut self, action: LessonAction) {
        let notices = match action {
            LessonAction::TogglePanel => {
                self.lessons.panel_open = !self.lessons.panel_open;
                Vec::new()
            }
            LessonAction::Open(l, s) => self.open_lesson_step(l, s),
            LessonAction::Close => {
                self.lessons.close();
                Vec::new()
            }
            LessonAction::Example => self.show_lesson_example(),
        };
        if !notices.is_empty() {
            self.set_link_notice(&notices);
        }
    }

    pub(super) fn lessons_bar_ui(&mut self, ui: &mut egui::Ui) {
        let mut action = None;
        egui::Panel::top("lessons_bar").show(ui, |ui| {
            action = lessons_bar_ui(ui, &self.lessons);
        });
        if let Some(a) = action {
            self.lesson_action(a);
        }
    }

    pub(super) fn lessons_panel_ui(&mut self, ui: &mut egui::Ui) {
        if !self.lessons.panel_open {
            return;
        }
        let mut action = None;
        egui::Panel::right("lessons")
            .resizable(true)
            .default_size(310.0)
            .min_size(220.0)
            .show(ui, |ui| {
                action = lessons_panel_ui(ui, &self.lessons);
            });
        if let Some(a) = action {
            self.lesson_action(a);
        }
    }
}
