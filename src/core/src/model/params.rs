//! Dimensionless parameter points of the four linear models.
//!
//! One flat struct for all models keeps charts, the CLI and the app uniform; each model reads its
//! own subset (documented per field) and [`ModelParams::validate`] rejects values that make its
//! equations meaningless.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Which model of the seed a parameter point belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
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
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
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
        write!(f, "{} = {}: {}", self.name, fmt_g(self.value), self.reason)
    }
}

impl std::error::Error for ParamError {}

/// Largest magnitude accepted for any dimensionless parameter (beyond it the scales of the
/// characteristic function over- or underflow). The per-parameter [`RANGES`] are narrower.
pub const PARAM_LIMIT: f64 = 1e6;

/// An accepted interval of one dimensionless parameter (both ends included), and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Parameter name as the user sees it.
    pub name: &'static str,
    /// Smallest accepted value.
    pub min: f64,
    /// Largest accepted value.
    pub max: f64,
    /// What limits it.
    pub why: &'static str,
}

/// The accepted ranges (README, "Accepted parameter ranges"). Outside them the characteristic
/// function's coefficients span more than the argument-principle count and the pseudospectral
/// eigenvalues can resolve in bounded work: the tyre DDEs (4.42), (4.66), (4.79) carry 1/V² and
/// 2/Σ, their crossing frequencies grow like 1/V (4.53), and the count's Rouché radius with them.
pub const RANGES: [Range; 8] = [
    Range {
        name: "V",
        min: 1e-4,
        max: 1e4,
        why: "the roots' frequencies grow like 1/V; below 1e-4 the DDE matrices (1/V²) and the count's radius leave bounded work",
    },
    Range {
        name: "L",
        min: -1e3,
        max: 1e3,
        why: "caster length in contact half-lengths (tyres) or l_c (rigid)",
    },
    Range {
        name: "zeta",
        min: 0.0,
        max: 1e3,
        why: "damping ratio",
    },
    Range {
        name: "Sigma",
        min: 1e-3,
        max: 1e5,
        why: "relaxation length σ/a; the string's DDE (4.66) carries 2/Σ (the brush model is its limit Σ = 0)",
    },
    Range {
        name: "K",
        min: 0.0,
        max: 1e4,
        why: "steering spring (4.78)",
    },
    Range {
        name: "B",
        min: 0.0,
        max: 1e4,
        why: "shimmy damper (4.78)",
    },
    Range {
        name: "kappa",
        min: -100.0,
        max: 100.0,
        why: "κ = m_c l_c (l − l_c)/J_0 (3.22)",
    },
    Range {
        name: "chi",
        min: 0.0,
        max: 1e4,
        why: "χ (3.22) is a ratio of positive inertias",
    },
];

/// Smallest |L| of the rigid wheel, whose equations (3.23) divide by L.
pub const RIGID_L_MIN: f64 = 1e-3;

/// The accepted range of a parameter, by name.
pub fn range(name: &str) -> Option<&'static Range> {
    RANGES.iter().find(|r| r.name == name)
}

impl Range {
    /// Checks one value against the range; the error gives the accepted interval.
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        if value.is_finite() && value >= self.min && value <= self.max {
            return Ok(());
        }
        Err(ParamError {
            name: self.name,
            value,
            reason: if value.is_finite() {
                format!(
                    "is outside the accepted range [{}, {}] ({})",
                    fmt_g(self.min),
                    fmt_g(self.max),
                    self.why
                )
            } else {
                format!(
                    "must be a finite number in [{}, {}]",
                    fmt_g(self.min),
                    fmt_g(self.max)
                )
            },
        })
    }
}

/// A number as a user typed it: 1e-4, 1e-200, 0.5, -1000 (exponent form below 1e-3 and from 1e4).
fn fmt_g(x: f64) -> String {
    if x.is_finite() && x != 0.0 && (x.abs() >= 1e4 || x.abs() < 1e-3) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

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

    /// S = L² + 1/3 + Σ(L² + 1 + Σ) (notation of docs/physics/linear.md; S_b = L² + 1/3 for the brush).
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
        for (name, value) in self.fields() {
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
            ModelKind::Rigid if self.l == 0.0 => {
                return err(
                    "L",
                    self.l,
                    "the rigid-wheel equations (3.23) divide by L: L = 0 is singular",
                );
            }
            ModelKind::String | ModelKind::Steer if self.sigma <= 0.0 => {
                return err(
                    "Sigma",
                    self.sigma,
                    "relaxation length must be positive (the brush model is its limit Σ = 0)",
                );
            }
            ModelKind::Steer if self.k < 0.0 => {
                return err("K", self.k, "steering stiffness must be ≥ 0");
            }
            ModelKind::Steer if self.b < 0.0 => {
                return err("B", self.b, "shimmy damper must be ≥ 0");
            }
            _ => {}
        }
        Ok(())
    }

    /// The parameters this model reads, by name.
    pub fn fields(&self) -> Vec<(&'static str, f64)> {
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
        fields
    }

    /// [`Self::validate`] and the accepted [`RANGES`]: the check of user input (CLI, links, the
    /// panel) before any computation, so that a point the numerics cannot take in bounded work is
    /// refused with the accepted interval rather than computed for minutes. Internal callers
    /// (continuation of boundaries towards V → 0) use [`Self::validate`] alone.
    pub fn check_ranges(&self) -> Result<(), ParamError> {
        self.validate()?;
        for (name, value) in self.fields() {
            if let Some(r) = range(name) {
                r.check(value)?;
            }
        }
        if self.kind == ModelKind::Rigid && self.l.abs() < RIGID_L_MIN {
            return Err(ParamError {
                name: "L",
                value: self.l,
                reason: "the rigid-wheel equations (3.23) divide by L: |L| must be ≥ 0.001".into(),
            });
        }
        Ok(())
    }
}
