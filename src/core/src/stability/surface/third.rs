//! The third axis of the boundary surfaces' space (Figs 4.5, 5.8: ζ; any parameter the model
//! reads): ζ, Σ, K, B or κ, by the names of [`ModelParams::fields`].

use crate::model::{ModelKind, ModelParams};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The third axis of the parameter space, besides V and L: one of the model's own parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub enum ThirdParam {
    /// The damping ratio ζ (4.37), (4.63), (4.77), (3.21): every model.
    #[serde(rename = "zeta")]
    Zeta,
    /// The relaxation length Σ = σ/a (string models).
    #[serde(rename = "Sigma")]
    Sigma,
    /// The steering spring K (4.78, steer model).
    #[serde(rename = "K")]
    K,
    /// The shimmy damper B (4.78, steer model).
    #[serde(rename = "B")]
    B,
    /// κ (3.22, rigid wheel).
    #[serde(rename = "kappa")]
    Kappa,
}

impl ThirdParam {
    /// Every third parameter.
    pub const ALL: [ThirdParam; 5] = [
        ThirdParam::Zeta,
        ThirdParam::Sigma,
        ThirdParam::K,
        ThirdParam::B,
        ThirdParam::Kappa,
    ];

    /// The name the CLI, the URL and [`ModelParams::fields`] use.
    pub fn name(self) -> &'static str {
        match self {
            ThirdParam::Zeta => "zeta",
            ThirdParam::Sigma => "Sigma",
            ThirdParam::K => "K",
            ThirdParam::B => "B",
            ThirdParam::Kappa => "kappa",
        }
    }

    /// From its name.
    pub fn parse(s: &str) -> Option<ThirdParam> {
        ThirdParam::ALL.into_iter().find(|t| t.name() == s)
    }

    /// Its value in `p`.
    pub fn get(self, p: &ModelParams) -> f64 {
        match self {
            ThirdParam::Zeta => p.zeta,
            ThirdParam::Sigma => p.sigma,
            ThirdParam::K => p.k,
            ThirdParam::B => p.b,
            ThirdParam::Kappa => p.kappa,
        }
    }

    /// `p` with this parameter at `x`.
    pub fn with(self, p: &ModelParams, x: f64) -> ModelParams {
        let mut q = *p;
        match self {
            ThirdParam::Zeta => q.zeta = x,
            ThirdParam::Sigma => q.sigma = x,
            ThirdParam::K => q.k = x,
            ThirdParam::B => q.b = x,
            ThirdParam::Kappa => q.kappa = x,
        }
        q
    }

    /// Whether `kind` reads it ([`ModelParams::fields`]).
    pub fn is_read_by(self, kind: ModelKind) -> bool {
        ModelParams::new(kind)
            .fields()
            .iter()
            .any(|(n, _)| *n == self.name())
    }
}

impl fmt::Display for ThirdParam {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
