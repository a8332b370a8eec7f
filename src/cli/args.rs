//! Typed flags shared by the commands (clap derive), their value parsers, and the parameter point
//! a command line describes.

use crate::model::presets::Presets;
use crate::model::{ModelKind, ModelParams};
use clap::{Args, ValueEnum};
use std::fmt;

/// A user error: one line, printed to stderr with a non-zero exit.
#[derive(Clone, Debug, PartialEq)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CliError {}

impl From<crate::model::ParamError> for CliError {
    fn from(e: crate::model::ParamError) -> Self {
        CliError(format!("invalid parameter: {e}"))
    }
}

/// Value parser: a finite number (`nan`, `inf` and non-numbers are rejected).
pub fn finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err("must be a finite number".into()),
    }
}

/// Value parser: a positive integer.
pub fn positive(s: &str) -> Result<usize, String> {
    s.trim()
        .parse::<usize>()
        .ok()
        .filter(|&n| n > 0)
        .ok_or_else(|| "must be a positive integer".into())
}

/// `--model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// Rigid wheel, single contact point (ch. 3).
    Rigid,
    /// Brush tyre (sec. 4.5).
    Brush,
    /// Stretched-string tyre (sec. 4.6).
    String,
    /// Stretched string with steering spring and shimmy damper (eqs 4.76–4.84).
    Steer,
}

impl From<ModelArg> for ModelKind {
    fn from(m: ModelArg) -> Self {
        match m {
            ModelArg::Rigid => ModelKind::Rigid,
            ModelArg::Brush => ModelKind::Brush,
            ModelArg::String => ModelKind::String,
            ModelArg::Steer => ModelKind::Steer,
        }
    }
}

/// The dimensionless parameter point: `--model`, `--preset`, then any of `--V --L --zeta --Sigma
/// --K --B --kappa --chi` overriding the preset.
#[derive(Args, Clone, Debug, Default)]
pub struct Point {
    /// Model (default string).
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// A dimensional point of the seed: A..K (Table 4.2), M1..M4, S1..S4 (Table 5.5), Q (Fig 5.18).
    #[arg(long)]
    pub preset: Option<String>,
    /// Towing speed V (3.20), (4.38).
    #[arg(long = "V", value_parser = finite, allow_hyphen_values = true)]
    pub v: Option<f64>,
    /// Caster length L = l/l_c (rigid) or l/a (tyres); negative: pushed.
    #[arg(long = "L", value_parser = finite, allow_hyphen_values = true)]
    pub l: Option<f64>,
    /// Damping ratio ζ (3.21), (4.37), (4.63), (4.77).
    #[arg(long = "zeta", value_parser = finite, allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// Relaxation length Σ = σ/a (string models).
    #[arg(long = "Sigma", value_parser = finite, allow_hyphen_values = true)]
    pub sigma: Option<f64>,
    /// Steering spring K (4.78, steer model).
    #[arg(long = "K", value_parser = finite, allow_hyphen_values = true)]
    pub k: Option<f64>,
    /// Shimmy damper B (4.78, steer model).
    #[arg(long = "B", value_parser = finite, allow_hyphen_values = true)]
    pub b: Option<f64>,
    /// κ (3.22, rigid wheel).
    #[arg(long = "kappa", value_parser = finite, allow_hyphen_values = true)]
    pub kappa: Option<f64>,
    /// χ (3.22, rigid wheel).
    #[arg(long = "chi", value_parser = finite, allow_hyphen_values = true)]
    pub chi: Option<f64>,
}

impl Point {
    /// The model (`--model`, default `string`).
    pub fn kind(&self) -> ModelKind {
        self.model.map_or(ModelKind::String, ModelKind::from)
    }

    /// The parameter point: the model's defaults, then `--preset` (a dimensional point of the seed),
    /// then any dimensionless flag. V and L are left at the defaults when `need_vl` is false.
    pub fn params(&self, need_vl: bool) -> Result<ModelParams, CliError> {
        let kind = self.kind();
        let mut p = ModelParams::new(kind);
        if let Some(name) = &self.preset {
            let preset = Presets::get().tyre(name).ok_or_else(|| {
                CliError(format!("unknown --preset `{name}` (A–K, M1–M4, S1–S4, Q)"))
            })?;
            if kind == ModelKind::Rigid {
                return Err(CliError(
                    "tyre presets need a tyre model (--model brush|string|steer)".into(),
                ));
            }
            p = preset.tyre.to_params(kind)?;
        }
        for (given, slot) in [
            (self.v, &mut p.v),
            (self.l, &mut p.l),
            (self.zeta, &mut p.zeta),
            (self.sigma, &mut p.sigma),
            (self.k, &mut p.k),
            (self.b, &mut p.b),
            (self.kappa, &mut p.kappa),
            (self.chi, &mut p.chi),
        ] {
            if let Some(x) = given {
                *slot = x;
            }
        }
        if need_vl && self.preset.is_none() {
            for (flag, given) in [("V", self.v), ("L", self.l)] {
                if given.is_none() {
                    return Err(CliError(format!("missing --{flag}")));
                }
            }
        }
        let check = if need_vl {
            p
        } else {
            p.at(1.0, if kind == ModelKind::Rigid { 1.0 } else { p.l })
        };
        check.validate()?;
        Ok(p)
    }
}

/// A (V, L) window of the dimensionless plane.
#[derive(Args, Clone, Debug, Default)]
pub struct Window {
    /// Smallest V of the window.
    #[arg(long = "V-min", value_parser = finite, allow_hyphen_values = true)]
    pub v_min: Option<f64>,
    /// Largest V of the window.
    #[arg(long = "V-max", value_parser = finite, allow_hyphen_values = true)]
    pub v_max: Option<f64>,
    /// Smallest L of the window.
    #[arg(long = "L-min", value_parser = finite, allow_hyphen_values = true)]
    pub l_min: Option<f64>,
    /// Largest L of the window.
    #[arg(long = "L-max", value_parser = finite, allow_hyphen_values = true)]
    pub l_max: Option<f64>,
}

/// A required value, or "missing --name".
pub fn req(x: Option<f64>, name: &str) -> Result<f64, CliError> {
    x.ok_or_else(|| CliError(format!("missing --{name}")))
}

/// ((V-min, V-max), (L-min, L-max)).
pub type Ranges = ((f64, f64), (f64, f64));

impl Window {
    /// ((V-min, V-max), (L-min, L-max)), all required.
    pub fn get(&self) -> Result<Ranges, CliError> {
        Ok((
            (req(self.v_min, "V-min")?, req(self.v_max, "V-max")?),
            (req(self.l_min, "L-min")?, req(self.l_max, "L-max")?),
        ))
    }
}
