//! Where the learner is in the lessons (`course.rs`): the open lesson and step, whether the
//! step's task has been done (once done it stays done until the step changes, so that a count
//! flickering during a drag does not take the tick away), and the lesson keys of the link:
//! `#lesson=2&step=3` opens lesson 2 at its step 3 (both 1-based); while a lesson is open the page
//! adds `&lesson=..&step=..` to the fragment it writes, after the state's keys.

use crate::app::lessons::course::{Lesson, Observation, Step};

/// The lessons and the learner's place in them.
#[derive(Clone, Debug)]
pub struct LessonProgress {
    /// The lessons (empty if the file did not parse: see `load_error`).
    pub lessons: Vec<Lesson>,
    /// Why there are no lessons.
    pub load_error: Option<String>,
    /// The lessons panel is shown.
    pub panel_open: bool,
    /// The open lesson and step, 0-based.
    pub at: Option<(usize, usize)>,
    /// The open step's task is done.
    pub done: bool,
}

/// The lesson keys of a link, as written (1-based numbers, not yet checked).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LessonKeys {
    /// `lesson=`.
    pub lesson: Option<String>,
    /// `step=`.
    pub step: Option<String>,
}

impl LessonKeys {
    /// Takes `lesson` and `step` out of a fragment; returns them and the rest of the fragment.
    pub fn split(fragment: &str) -> (LessonKeys, String) {
        let mut keys = LessonKeys::default();
        let mut rest = Vec::new();
        for kv in fragment.trim_start_matches('#').split('&') {
            match kv.split_once('=') {
                Some(("lesson", v)) => keys.lesson = Some(v.to_string()),
                Some(("step", v)) => keys.step = Some(v.to_string()),
                _ if kv.is_empty() => {}
                _ => rest.push(kv),
            }
        }
        (keys, rest.join("&"))
    }

    /// Whether the link names a lesson or a step.
    pub fn any(&self) -> bool {
        self.lesson.is_some() || self.step.is_some()
    }
}

impl LessonProgress {
    /// Over given lessons, nothing open.
    pub fn new(lessons: Vec<Lesson>) -> Self {
        LessonProgress {
            lessons,
            load_error: None,
            panel_open: false,
            at: None,
            done: false,
        }
    }

    /// The lessons in the binary; a file that does not parse leaves the list empty, with the reason.
    pub fn builtin() -> Self {
        match Lesson::builtin() {
            Ok(l) => Self::new(l),
            Err(e) => LessonProgress {
                load_error: Some(e),
                ..Self::new(Vec::new())
            },
        }
    }

    /// A step, by 0-based numbers.
    pub fn step(&self, lesson: usize, step: usize) -> Option<&Step> {
        self.lessons.get(lesson)?.steps.get(step)
    }

    /// The open lesson and step.
    pub fn current(&self) -> Option<(&Lesson, &Step)> {
        let (l, s) = self.at?;
        let lesson = self.lessons.get(l)?;
        Some((lesson, lesson.steps.get(s)?))
    }

    /// Opens a step (0-based; the caller applies its state); its task is not done yet.
    pub fn set(&mut self, lesson: usize, step: usize) {
        if self.step(lesson, step).is_some() {
            self.at = Some((lesson, step));
            self.done = false;
            self.panel_open = true;
        }
    }

    /// Ends the lesson and hides the panel.
    pub fn close(&mut self) {
        self.at = None;
        self.done = false;
        self.panel_open = false;
    }

    /// The step after the open one: the next of its lesson, else the next lesson's first.
    pub fn next(&self) -> Option<(usize, usize)> {
        let (l, s) = self.at?;
        if self.step(l, s + 1).is_some() {
            Some((l, s + 1))
        } else {
            self.step(l + 1, 0).map(|_| (l + 1, 0))
        }
    }

    /// The step before the open one: the previous of its lesson, else the previous lesson's last.
    pub fn back(&self) -> Option<(usize, usize)> {
        let (l, s) = self.at?;
        if s > 0 {
            Some((l, s - 1))
        } else if l > 0 {
            let last = self.lessons.get(l - 1)?.steps.len().checked_sub(1)?;
            Some((l - 1, last))
        } else {
            None
        }
    }

    /// Judges the open step's task; returns true when it has just become done.
    pub fn observe(&mut self, o: &Observation<'_>) -> bool {
        let holds = self.current().is_some_and(|(_, s)| s.done.holds(o));
        let now_done = holds && !self.done;
        self.done |= holds;
        now_done
    }

    /// The lesson keys for the link the page writes (empty when no lesson is open).
    pub fn fragment_suffix(&self) -> String {
        match self.at {
            Some((l, s)) => format!("&lesson={}&step={}", l + 1, s + 1),
            None => String::new(),
        }
    }

    /// `"<lesson>/<step>:done=<bool>"` (1-based), or `"off"`: published for tests as `data-lesson`.
    pub fn status(&self) -> String {
        match self.at {
            Some((l, s)) => format!("{}/{}:done={}", l + 1, s + 1, self.done),
            None => "off".to_string(),
        }
    }

    /// The step a link's lesson keys name (0-based), and what is wrong with them: a lesson that
    /// does not exist opens none; a step that does not exist opens the lesson's first.
    pub fn resolve(&self, keys: &LessonKeys) -> (Option<(usize, usize)>, Vec<String>) {
        let n = self.lessons.len();
        let mut notices = Vec::new();
        let number = |v: &str| v.parse::<usize>().ok().filter(|x| *x >= 1);
        let Some(text) = keys.lesson.as_deref() else {
            if keys.step.is_some() {
                notices.push("step= without lesson= in the link: no lesson opened".to_string());
            }
            return (None, notices);
        };
        let Some(l) = number(text).filter(|l| *l <= n) else {
            notices.push(format!(
                "lesson = `{}` is not a lesson number (1–{n}): no lesson opened",
                truncate(text)
            ));
            return (None, notices);
        };
        let steps = self.lessons[l - 1].steps.len();
        let s = match keys.step.as_deref() {
            None => 1,
            Some(t) => match number(t).filter(|s| *s <= steps) {
                Some(s) => s,
                None => {
                    notices.push(format!(
                        "step = `{}` is not a step of lesson {l} (1–{steps}): opened its step 1",
                        truncate(t)
                    ));
                    1
                }
            },
        };
        (Some((l - 1, s - 1)), notices)
    }
}

fn truncate(s: &str) -> String {
    s.chars().take(24).collect()
}
