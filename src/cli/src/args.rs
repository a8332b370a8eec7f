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

/// A sense study's error, in its own words (as before it was typed).
impl From<crate::orbit::sense_error::SenseError> for CliError {
    fn from(e: crate::orbit::sense_error::SenseError) -> Self {
        CliError(e.to_string())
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

/// The model of a command line: `--model`, or the one `--preset` carries (a rig point's is the
/// steer model, with the king pin's k_t, b_t); a `--model` that conflicts with the preset's is an
/// error that says why. Without either: `default`.
pub fn model_for(
    model: Option<ModelArg>,
    preset: Option<&str>,
    default: ModelKind,
) -> Result<ModelKind, CliError> {
    let given = model.map(ModelKind::from);
    let Some(p) = preset.and_then(|n| Presets::get().tyre(n)) else {
        return Ok(given.unwrap_or(default));
    };
    match (given, p.model()) {
        (Some(g), Some(carried)) if g != carried => Err(CliError(format!(
            "--preset {} is a point of the rig ({}), whose king pin has its own stiffness k_t = {} N m/rad \
             and damping b_t = {} N m s/rad: its model is `{}` (4.76)–(4.84), and --model {} would drop them; \
             leave out --model or give --model {}",
            p.name,
            p.source,
            p.tyre.torsional_stiffness_nm_per_rad,
            p.tyre.torsional_damping_nms_per_rad,
            carried.name(),
            g.name(),
            carried.name()
        ))),
        (Some(g), _) => Ok(g),
        (None, Some(carried)) => Ok(carried),
        (None, None) => Ok(default),
    }
}

impl Point {
    /// The model: `--model`, or the preset's, default `string` (see [`model_for`]).
    pub fn kind(&self) -> Result<ModelKind, CliError> {
        model_for(self.model, self.preset.as_deref(), ModelKind::String)
    }

    /// The flags given, by their names.
    fn given(&self) -> [(&'static str, Option<f64>); 8] {
        [
            ("V", self.v),
            ("L", self.l),
            ("zeta", self.zeta),
            ("Sigma", self.sigma),
            ("K", self.k),
            ("B", self.b),
            ("kappa", self.kappa),
            ("chi", self.chi),
        ]
    }

    /// An error if any of `names` is given: the command does not read it (`why`).
    pub fn refuse(&self, names: &[&str], why: &str) -> Result<(), CliError> {
        match self
            .given()
            .iter()
            .find(|(n, x)| x.is_some() && names.contains(n))
        {
            Some((n, _)) => Err(CliError(format!("--{n} is not read here: {why}"))),
            None => Ok(()),
        }
    }

    /// The parameter point: the model's defaults, then `--preset` (a dimensional point of the seed),
    /// then any dimensionless flag, checked against the accepted ranges
    /// ([`ModelParams::check_ranges`]). V and L are left at the defaults when `need_vl` is false. A
    /// flag the model does not read (`--kappa` for a tyre, `--K` for the plain string) is an error.
    pub fn params(&self, need_vl: bool) -> Result<ModelParams, CliError> {
        let kind = self.kind()?;
        let mut p = ModelParams::new(kind);
        let read: Vec<&str> = p.fields().iter().map(|f| f.0).collect();
        if let Some((name, _)) = self
            .given()
            .iter()
            .find(|(n, x)| x.is_some() && !read.contains(n))
        {
            return Err(CliError(format!(
                "--{name} is not a parameter of the {} model (it reads {})",
                kind.name(),
                read.iter()
                    .map(|r| format!("--{r}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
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
        check.check_ranges()?;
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
