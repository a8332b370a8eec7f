//! What a branch of periodic orbits is made of and how it is followed: its points, events and
//! end, and the settings of [`super::branch::Branch`].

use super::flow::FlowSettings;
pub use crate::continuation::Advance;
use crate::continuation::{ArclengthSettings, NewtonSettings, SolveError};
use crate::stability::C64;
use serde::Serialize;

/// One computed orbit of a branch.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct BranchPoint {
    /// All the family's parameters here.
    pub params: Vec<f64>,
    /// Period [s].
    pub period_s: f64,
    /// A point on the orbit.
    pub x0: Vec<f64>,
    /// max |x_i − x_eq,i| over the orbit, per state component (amplitudes).
    pub amplitude: Vec<f64>,
    /// Largest |μ| of the nontrivial Floquet multipliers.
    pub floquet_max_abs: f64,
    /// Nontrivial multipliers outside the unit circle.
    pub unstable_multipliers: usize,
    /// Orbitally stable.
    pub stable: bool,
    /// The nontrivial multipliers (as `[re, im]` pairs in JSON).
    #[serde(with = "crate::num::wire::complex_vec")]
    pub multipliers: Vec<C64>,
}

/// Something met between two consecutive points.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BranchEvent {
    /// A limit point of cycles: the branch turns back in the parameter.
    Fold {
        /// Index of the point before it.
        after: usize,
        /// The parameter there (quadratic estimate).
        value: f64,
    },
    /// A multiplier leaves (or enters) the unit circle through −1.
    PeriodDoubling {
        /// Index of the point before it.
        after: usize,
        /// The parameter there (linear estimate).
        value: f64,
    },
    /// A complex pair crosses the unit circle (Neimark–Sacker: a torus).
    Torus {
        /// Index of the point before it.
        after: usize,
        /// The parameter there (linear estimate).
        value: f64,
    },
}

/// Why a branch ended.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum BranchEnd {
    /// The parameter left the window.
    Window {
        /// The parameter's value outside.
        #[serde(with = "crate::num::wire::f64_any")]
        value: f64,
    },
    /// The point bound was reached.
    MaxPoints,
    /// The orbit shrank to the equilibrium (the branch came back to a Hopf point).
    Equilibrium {
        /// The parameter there.
        value: f64,
    },
    /// The period grew beyond the bound (a homoclinic orbit, or an orbit leaving the domain).
    PeriodBound {
        /// The period [s].
        period_s: f64,
    },
    /// The amplitude of the bounded component grew beyond [`BranchSettings::amplitude_max`].
    AmplitudeBound {
        /// The amplitude there.
        amplitude: f64,
    },
    /// The branch closed on itself (an isola, or a loop through two Hopf points' branches).
    Closed,
    /// The corrector failed even with the smallest step (the reason carries the numbers), e.g.
    /// the orbit reached |ψ| → π/2.
    Failed(SolveError),
}

impl std::fmt::Display for BranchEnd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BranchEnd::Window { value } => write!(f, "left the window at {value:.6}"),
            BranchEnd::MaxPoints => f.write_str("reached the point bound"),
            BranchEnd::Closed => f.write_str("closed on itself (an isola)"),
            BranchEnd::Equilibrium { value } => {
                write!(f, "shrank to the equilibrium (a Hopf point) at {value:.6}")
            }
            BranchEnd::PeriodBound { period_s } => write!(f, "period grew to {period_s:.3} s"),
            BranchEnd::AmplitudeBound { amplitude } => write!(
                f,
                "not computed beyond A_ψ = {amplitude:.4} rad (the branch's amplitude bound, below the model's own limit)"
            ),
            BranchEnd::Failed(e) => write!(f, "continuation failed: {e}"),
        }
    }
}

/// What to continue and how far.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchSettings {
    /// Index of the free parameter.
    pub param: usize,
    /// Its window.
    pub range: (f64, f64),
    /// Point bound.
    pub max_points: usize,
    /// Period bound [s].
    pub period_max_s: f64,
    /// An amplitude bound (state component, largest amplitude) beyond which the branch ends, or
    /// none: e.g. the Fig 3.8 chart's seed branches stop at A_ψ = 1.35 rad, where the orbits near
    /// |ψ| = π/2 cost the integrator ten times the steps and hold no fold of the chart.
    pub amplitude_max: Option<(usize, f64)>,
    /// The integrator.
    pub flow: FlowSettings,
    /// Step control (the scale is set from the field if left empty).
    pub arclength: ArclengthSettings,
    /// Newton's tolerance on the start orbits (the small orbits at a Hopf point use it, the
    /// branch's first point the larger of it and 1e-9). Default 1e-10; a large field whose shots
    /// carry more integration noise (the tyre's contact line) needs a looser one.
    pub start_tol: f64,
}

impl BranchSettings {
    /// Defaults for parameter `param` over `range`.
    pub fn new(param: usize, range: (f64, f64)) -> Self {
        BranchSettings {
            param,
            range,
            max_points: 400,
            period_max_s: 60.0,
            amplitude_max: None,
            flow: FlowSettings::default(),
            arclength: ArclengthSettings {
                h_start: 0.01,
                h_min: 1e-5,
                h_max: 0.08,
                newton: NewtonSettings {
                    max_iterations: 7,
                    tol: 1e-6,
                    damped: false,
                },
                ..ArclengthSettings::default()
            },
            start_tol: 1e-10,
        }
    }
}
