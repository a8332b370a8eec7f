//! Dimensionless parameter points of the four linear models.
//!
//! One flat struct for all models keeps charts, the CLI and the app uniform; each model reads its
//! own subset (documented per field) and [`ModelParams::validate`] rejects values that make its
//! equations meaningless.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Which model of the seed a parameter point belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// Rigid wheel, single contact point (ch. 3, eqs 3.23–3.24).
    Rigid,
    /// Brush tyre (sec. 4.5, eqs 4.42–4.55).
    Brush,
    /// Stretched-string tyre (sec. 4.6, eqs 4.66–4.75).
    String,
    /// Stretched string with steering spring and shimmy damper (eqs 4.76–4.84).
    Steer,
}

impl ModelKind {
    /// All models, in the seed's order.
    pub const ALL: [ModelKind; 4] = [
        ModelKind::Rigid,
        ModelKind::Brush,
        ModelKind::String,
        ModelKind::Steer,
    ];

    /// The CLI / URL name.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Rigid => "rigid",
            ModelKind::Brush => "brush",
            ModelKind::String => "string",
            ModelKind::Steer => "steer",
        }
    }

    /// A human label.
    pub fn label(self) -> &'static str {
        match self {
            ModelKind::Rigid => "Rigid wheel (single contact point)",
            ModelKind::Brush => "Brush tyre",
            ModelKind::String => "Stretched-string tyre",
            ModelKind::Steer => "String + steering spring & damper",
        }
    }

    /// Parse a CLI / URL name.
    pub fn parse(s: &str) -> Option<ModelKind> {
        ModelKind::ALL.into_iter().find(|m| m.name() == s)
    }

    /// True for the elastic tyre models (time scale T of (4.38)).
    pub fn is_tyre(self) -> bool {
        !matches!(self, ModelKind::Rigid)
    }

    /// Dimension of the DDE state: (ψ, β, q/l_c) for the rigid wheel, (ψ, Ω) brush, (ψ, Ω, Q) strings.
    pub fn state_dim(self) -> usize {
        match self {
            ModelKind::Brush => 2,
            _ => 3,
        }
    }
}

impl fmt::Display for ModelKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A dimensionless parameter point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelParams {
    /// The model.
    pub kind: ModelKind,
    /// Towing speed V: rigid `v/(ω_n l_c)` (3.20); tyres `v/(2aω_n)` (4.38).
    #[serde(rename = "V")]
    pub v: f64,
    /// Caster length L: rigid `l/l_c`; tyres `l/a`. Negative for a pushed wheel.
    #[serde(rename = "L")]
    pub l: f64,
    /// Damping ratio ζ: rigid (3.21); tyres (4.37), (4.63), (4.77).
    pub zeta: f64,
    /// Relaxation length Σ = σ/a (string models).
    #[serde(rename = "Sigma")]
    pub sigma: f64,
    /// Steering spring K = k_t/(2a³k) (4.78, steer model).
    #[serde(rename = "K")]
    pub k: f64,
    /// Shimmy damper B = b_t/(2a³b) (4.78, steer model).
    #[serde(rename = "B")]
    pub b: f64,
    /// κ = m_c l_c (l − l_c)/J_0 (3.22, rigid wheel).
    pub kappa: f64,
    /// χ = ((m_c+m_w) l² + J_wy l²/R²)/J_0 (3.22, rigid wheel).
    pub chi: f64,
}

/// A parameter point that the model's equations cannot take, with the offending numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Parameter name as the user sees it (`V`, `Sigma`, ...).
    pub name: &'static str,
    /// The value given.
    pub value: f64,
    /// Why it is rejected.
    pub reason: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}: {}", self.name, self.value, self.reason)
    }
}

impl std::error::Error for ParamError {}

/// Largest magnitude accepted for any dimensionless parameter (beyond it the scales of the
/// characteristic function over- or underflow).
pub const PARAM_LIMIT: f64 = 1e6;

impl ModelParams {
    /// Defaults of each model: the stretched string at Table 4.2's ζ = 0.01, Σ = 2 (Fig 4.10),
    /// the trolley's κ, χ (Table 3.1).
    pub fn new(kind: ModelKind) -> Self {
        let (v, l, zeta) = match kind {
            ModelKind::Rigid => (4.0, 3.0, 0.05),
            _ => (0.3, 2.0, 0.01),
        };
        ModelParams {
            kind,
            v,
            l,
            zeta,
            sigma: 2.0,
            k: 0.0,
            b: 0.0,
            kappa: 0.203,
            chi: 5.67,
        }
    }

    /// Same parameters at another (V, L).
    pub fn at(&self, v: f64, l: f64) -> Self {
        ModelParams { v, l, ..*self }
    }

    /// Σ as the model sees it: the brush tyre is the Σ → 0 limit of the string (S → L² + 1/3).
    pub fn effective_sigma(&self) -> f64 {
        match self.kind {
            ModelKind::String | ModelKind::Steer => self.sigma,
            _ => 0.0,
        }
    }

    /// (K, B) as the model reads them: the steer model's, zero for every other model.
    pub fn steering(&self) -> (f64, f64) {
        match self.kind {
            ModelKind::Steer => (self.k, self.b),
            _ => (0.0, 0.0),
        }
    }

    /// S = L² + 1/3 + Σ(L² + 1 + Σ) (notation of EQUATIONS.md; S_b = L² + 1/3 for the brush).
    pub fn s(&self) -> f64 {
        let sg = self.effective_sigma();
        self.l * self.l + 1.0 / 3.0 + sg * (self.l * self.l + 1.0 + sg)
    }

    /// Checks every parameter this model reads.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |name, value, reason: &str| {
            Err(ParamError {
                name,
                value,
                reason: reason.to_string(),
            })
        };
        let mut fields: Vec<(&'static str, f64)> =
            vec![("V", self.v), ("L", self.l), ("zeta", self.zeta)];
        match self.kind {
            ModelKind::Rigid => fields.extend([("kappa", self.kappa), ("chi", self.chi)]),
            ModelKind::Brush => {}
            ModelKind::String => fields.push(("Sigma", self.sigma)),
            ModelKind::Steer => {
                fields.extend([("Sigma", self.sigma), ("K", self.k), ("B", self.b)])
            }
        }
        for (name, value) in fields {
            if !value.is_finite() {
                return err(name, value, "must be a finite number");
            }
            if value.abs() > PARAM_LIMIT {
                return err(name, value, "is out of range (|value| ≤ 1e6)");
            }
        }
        if self.v <= 0.0 {
            return err("V", self.v, "towing speed must be positive");
        }
        if self.zeta < 0.0 {
            return err("zeta", self.zeta, "damping ratio must be ≥ 0");
        }
        match self.kind {
            ModelKind::Rigid if self.l == 0.0 => err(
                "L",
                self.l,
                "the rigid-wheel equations (3.23) divide by L: L = 0 is singular",
            ),
            ModelKind::String | ModelKind::Steer if self.sigma <= 0.0 => err(
                "Sigma",
                self.sigma,
                "relaxation length must be positive (Σ → 0 is the brush model)",
            ),
            ModelKind::Steer if self.k < 0.0 => err("K", self.k, "steering stiffness must be ≥ 0"),
            ModelKind::Steer if self.b < 0.0 => err("B", self.b, "shimmy damper must be ≥ 0"),
            _ => Ok(()),
        }
    }
}
