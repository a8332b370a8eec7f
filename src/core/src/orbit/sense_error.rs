//! Why the sense studies of the tyre's Hopf boundaries ([`super::chart_sense`],
//! [`super::plane_sense`], [`super::bautin`]) found no sense, no branch or no Bautin point at a
//! boundary point: one typed error for the studies, each variant with its numbers. It prints as
//! a sentence, and the CLI's JSON carries that sentence (the `error` of a sense point).

use crate::continuation::{EvalError, SolveError};
use crate::model::ParamError;
use serde::{Serialize, Serializer};
use std::fmt;

/// Why a sense study failed, for the whole study (its settings) or at one point.
#[derive(Clone, Debug, PartialEq)]
pub enum SenseError {
    /// The study's settings are outside what it accepts.
    Spec {
        /// The study ("chart senses", "plane senses").
        study: &'static str,
        /// What it needs.
        needs: &'static str,
        /// What it was given.
        got: String,
    },
    /// The chart's parameters, or the dimensional tyre at the point, are not a model point.
    Params(ParamError),
    /// The plane's model has no contact line (the rigid trolley).
    NoContactLine,
    /// The meshed contact line's equations could not be evaluated.
    Eval(EvalError),
    /// A Newton solve or a continuation step failed (the normal form, the check orbit, the
    /// branch's start).
    Solve(SolveError),
    /// The meshed contact line has no Hopf point within ±3 % of the linear boundary.
    NoHopfNear {
        /// Mesh intervals of the contact line.
        mesh: usize,
    },
    /// The point's sense is known but its branch (for the bistable zones) could not be started.
    Branch(Box<SenseError>),
    /// The error of a point computed in a worker of the page (issue 20), in its words: the
    /// worker's typed error crosses the worker boundary as its sentence.
    Elsewhere(String),
}

impl fmt::Display for SenseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SenseError::Spec { study, needs, got } => {
                write!(f, "{study}: need {needs} (got {got})")
            }
            SenseError::Params(e) => e.fmt(f),
            SenseError::NoContactLine => {
                f.write_str("plane senses: the trolley has no contact line")
            }
            SenseError::Eval(e) => e.fmt(f),
            SenseError::Solve(e) => e.fmt(f),
            SenseError::NoHopfNear { mesh } => write!(
                f,
                "no Hopf point of the mesh-{mesh} contact line within ±3 % of the linear boundary"
            ),
            SenseError::Branch(e) => write!(f, "its branch: {e}"),
            SenseError::Elsewhere(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for SenseError {}

impl From<ParamError> for SenseError {
    fn from(e: ParamError) -> Self {
        SenseError::Params(e)
    }
}

impl From<EvalError> for SenseError {
    fn from(e: EvalError) -> Self {
        SenseError::Eval(e)
    }
}

impl From<SolveError> for SenseError {
    fn from(e: SolveError) -> Self {
        SenseError::Solve(e)
    }
}

/// As its sentence (the JSON of the CLI's sense points).
impl Serialize for SenseError {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// A Bautin bracket that could not be bisected: where, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct BracketFailure {
    /// The boundary curve.
    pub curve: usize,
    /// The bracket's midpoint (chart coordinates).
    pub v: f64,
    /// The bracket's midpoint (chart coordinates).
    pub l: f64,
    /// Why l₁ could not be computed there.
    pub error: SenseError,
}

impl fmt::Display for BracketFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the Bautin bracket on curve {} near ({:.4}, {:.4}): {}",
            self.curve, self.v, self.l, self.error
        )
    }
}
