//! Guided lessons (issue 12) as data: `assets/lessons.json`, included in the binary so that the
//! static page needs no fetch, parsed into [`Lesson`]s. Each step carries a link fragment (the
//! state it sets, applied by the link machinery of `url_state.rs`), whether the simulation plays,
//! its explanation, the learner's task and a [`Condition`] from a small closed vocabulary that says
//! when the task is done:
//!
//! - `{"param": "zeta", "above": 0.13}` or `{"param": "L", "below": 3.15}`: a parameter of the link
//!   (see [`Param`]) beyond a value;
//! - `{"count_at_point": 2}`: the exact unstable-root count at the operating point;
//! - `{"playing": true}`: the live simulation plays (or is paused, `false`);
//! - `{"mode": "nonlinear"}` (or `"linear"`): the rigid wheel's nonlinear picture is on (off);
//! - `{"model": "steer"}`: the model chosen;
//! - `{"sliding": true}`: partial sliding in the simulation on (off).
//!
//! A step may also carry `example`, a fragment applied on top of its state that does the task
//! (the panel's "Show me"; the tests use it where the task is not a single parameter).

use crate::app::state::explorer_state::ExplorerState;
use crate::model::ModelKind;
use serde::Deserialize;

use crate::app::state::link_keys::{LINK_KEYS, LinkKey, LinkValue};

/// The lessons' text, in the binary.
pub const LESSONS_JSON: &str = include_str!("../../../assets/lessons.json");

/// A parameter a condition can name: a numeric key of the link that the link-key table
/// ([`LINK_KEYS`]) marks for the lessons (`in_lessons`).
#[derive(Clone, Copy)]
pub struct Param(&'static LinkKey);

impl PartialEq for Param {
    fn eq(&self, other: &Self) -> bool {
        self.0.name == other.0.name
    }
}

impl std::fmt::Debug for Param {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Param({})", self.0.name)
    }
}

impl Param {
    /// Every parameter a condition can name, in the link's order.
    pub fn all() -> impl Iterator<Item = Param> {
        LINK_KEYS
            .iter()
            .filter(|k| k.in_lessons && matches!(k.value, LinkValue::Number { .. }))
            .map(Param)
    }

    /// The link key.
    pub fn name(self) -> &'static str {
        self.0.name
    }

    /// From a link key.
    pub fn parse(s: &str) -> Option<Param> {
        Self::all().find(|p| p.name() == s)
    }

    /// Its value in `s` (none for `rig` without the rig chart, which only a tyre model shows).
    pub fn value(self, s: &ExplorerState) -> Option<f64> {
        if self.0.name == "rig" {
            return s.rig_chart().map(|r| r.extra_inertia_kgm2);
        }
        self.0.number(s)
    }
}

/// When a step's task is done.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Condition {
    /// The parameter is above the value.
    Above(Param, f64),
    /// The parameter is below the value.
    Below(Param, f64),
    /// The operating point has this many unstable roots.
    CountAtPoint(usize),
    /// The simulation plays (true) or is paused (false).
    Playing(bool),
    /// The nonlinear mode is on (true) or off (false).
    Nonlinear(bool),
    /// This model is chosen.
    Model(ModelKind),
    /// Partial sliding is on (true) or off (false).
    Sliding(bool),
}

/// What a condition is judged on.
#[derive(Clone, Copy, Debug)]
pub struct Observation<'a> {
    /// The state.
    pub state: &'a ExplorerState,
    /// The unstable-root count at the operating point, if it is known for the current state.
    pub unstable: Option<usize>,
    /// Whether the live simulation plays.
    pub playing: bool,
}

impl Condition {
    /// Whether it holds.
    pub fn holds(&self, o: &Observation<'_>) -> bool {
        let s = o.state;
        match *self {
            Self::Above(p, x) => p.value(s).is_some_and(|v| v > x),
            Self::Below(p, x) => p.value(s).is_some_and(|v| v < x),
            Self::CountAtPoint(n) => !s.nonlinear_mode && o.unstable == Some(n),
            Self::Playing(b) => !s.nonlinear_mode && o.playing == b,
            Self::Nonlinear(b) => s.nonlinear_mode == b,
            Self::Model(k) => s.params.kind == k,
            Self::Sliding(b) => s.sim.sliding == b,
        }
    }

    /// What the panel says the learner is aiming for.
    pub fn describe(&self) -> String {
        let on = |b: bool| if b { "on" } else { "off" };
        match *self {
            Self::Above(p, x) => format!("{} above {x}", p.name()),
            Self::Below(p, x) => format!("{} below {x}", p.name()),
            Self::CountAtPoint(n) => format!("{n} unstable root(s) at the operating point"),
            Self::Playing(b) => format!("the simulation {}", if b { "playing" } else { "paused" }),
            Self::Nonlinear(b) => format!("the nonlinear picture {}", on(b)),
            Self::Model(k) => format!("the model: {}", k.label()),
            Self::Sliding(b) => format!("sliding {}", on(b)),
        }
    }
}

/// A condition as written in the file: exactly one kind of field set.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCondition {
    param: Option<String>,
    above: Option<f64>,
    below: Option<f64>,
    count_at_point: Option<usize>,
    playing: Option<bool>,
    mode: Option<String>,
    model: Option<String>,
    sliding: Option<bool>,
}

impl TryFrom<RawCondition> for Condition {
    type Error = String;

    fn try_from(r: RawCondition) -> Result<Self, String> {
        let kinds = [
            r.param.is_some(),
            r.count_at_point.is_some(),
            r.playing.is_some(),
            r.mode.is_some(),
            r.model.is_some(),
            r.sliding.is_some(),
        ];
        if kinds.iter().filter(|k| **k).count() != 1 {
            return Err(
                "a condition needs exactly one of param, count_at_point, playing, mode, model, \
                 sliding"
                    .into(),
            );
        }
        if let Some(name) = r.param {
            let p = Param::parse(&name).ok_or_else(|| format!("unknown parameter `{name}`"))?;
            return match (r.above, r.below) {
                (Some(x), None) if x.is_finite() => Ok(Self::Above(p, x)),
                (None, Some(x)) if x.is_finite() => Ok(Self::Below(p, x)),
                _ => Err(format!(
                    "param `{name}` needs one finite `above` or `below`"
                )),
            };
        }
        if r.above.is_some() || r.below.is_some() {
            return Err("`above` and `below` go with `param`".into());
        }
        if let Some(n) = r.count_at_point {
            return Ok(Self::CountAtPoint(n));
        }
        if let Some(b) = r.playing {
            return Ok(Self::Playing(b));
        }
        if let Some(m) = r.mode {
            return match m.as_str() {
                "nonlinear" => Ok(Self::Nonlinear(true)),
                "linear" => Ok(Self::Nonlinear(false)),
                _ => Err(format!("mode `{m}` is neither linear nor nonlinear")),
            };
        }
        if let Some(m) = r.model {
            return ModelKind::parse(&m)
                .map(Self::Model)
                .ok_or_else(|| format!("unknown model `{m}`"));
        }
        Ok(Self::Sliding(r.sliding.unwrap_or(false)))
    }
}

impl<'de> Deserialize<'de> for Condition {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = RawCondition::deserialize(d)?;
        Condition::try_from(raw).map_err(serde::de::Error::custom)
    }
}

/// One step of a lesson.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// A short title.
    pub title: String,
    /// The state the step sets: a link fragment (`model=rigid&V=4&...`).
    pub link: String,
    /// Whether the simulation plays once the step is set.
    #[serde(default)]
    pub play: bool,
    /// The explanation (two to four sentences, citing the figure or equation shown).
    pub text: String,
    /// What the learner is asked to do.
    pub task: String,
    /// When the task is done.
    pub done: Condition,
    /// A fragment applied on top of the step's state that does the task ("Show me").
    #[serde(default)]
    pub example: Option<String>,
}

/// A guided lesson.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// Its title.
    pub title: String,
    /// What it covers, in a line.
    pub covers: String,
    /// Its steps, in order.
    pub steps: Vec<Step>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LessonsFile {
    lessons: Vec<Lesson>,
}

impl Lesson {
    /// Parses a lessons file (`{"lessons": [...]}`); every lesson needs a step.
    pub fn parse_all(json: &str) -> Result<Vec<Lesson>, String> {
        let file: LessonsFile =
            serde_json::from_str(json).map_err(|e| format!("the lessons do not parse: {e}"))?;
        if let Some(l) = file.lessons.iter().find(|l| l.steps.is_empty()) {
            return Err(format!("lesson \"{}\" has no steps", l.title));
        }
        Ok(file.lessons)
    }

    /// The lessons in the binary (`assets/lessons.json`).
    pub fn builtin() -> Result<Vec<Lesson>, String> {
        Self::parse_all(LESSONS_JSON)
    }
}
