//! `--flag value` parsing and the parameter point a command line describes.

use crate::model::presets::Presets;
use crate::model::{ModelKind, ModelParams};
use std::collections::BTreeMap;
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

/// Flags that take no value.
const SWITCHES: [&str; 8] = [
    "json",
    "boundaries",
    "csv",
    "quick",
    "dimensional",
    "sliding",
    "coupled",
    "cubic",
];

/// Parsed flags.
#[derive(Clone, Debug, Default)]
pub struct Args {
    values: BTreeMap<String, String>,
    switches: Vec<String>,
}

impl Args {
    /// Parses `--name value` pairs and the switches `--json`, `--csv`, `--quick`.
    pub fn parse(argv: &[String]) -> Result<Args, CliError> {
        let mut a = Args::default();
        let mut it = argv.iter();
        while let Some(tok) = it.next() {
            let Some(name) = tok.strip_prefix("--") else {
                return Err(CliError(format!(
                    "unexpected argument `{tok}` (flags are --name value)"
                )));
            };
            if SWITCHES.contains(&name) {
                a.switches.push(name.to_string());
                continue;
            }
            let Some(value) = it.next() else {
                return Err(CliError(format!("flag --{name} needs a value")));
            };
            if a.values.insert(name.to_string(), value.clone()).is_some() {
                return Err(CliError(format!("flag --{name} given twice")));
            }
        }
        Ok(a)
    }

    /// A switch.
    pub fn has(&self, name: &str) -> bool {
        self.switches.iter().any(|s| s == name)
    }

    /// A raw value.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.values.get(name).map(String::as_str)
    }

    /// A number, if given.
    pub fn num(&self, name: &str) -> Result<Option<f64>, CliError> {
        match self.get(name) {
            None => Ok(None),
            Some(s) => match s.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Some(x)),
                _ => Err(CliError(format!(
                    "--{name} must be a finite number, got `{s}`"
                ))),
            },
        }
    }

    /// A required number.
    pub fn req(&self, name: &str) -> Result<f64, CliError> {
        self.num(name)?
            .ok_or_else(|| CliError(format!("missing --{name}")))
    }

    /// A count (positive integer) with a default.
    pub fn count(&self, name: &str, default: usize) -> Result<usize, CliError> {
        match self.get(name) {
            None => Ok(default),
            Some(s) => {
                s.parse::<usize>().ok().filter(|&n| n > 0).ok_or_else(|| {
                    CliError(format!("--{name} must be a positive integer, got `{s}`"))
                })
            }
        }
    }

    /// The model (`--model`, default `string`).
    pub fn model(&self) -> Result<ModelKind, CliError> {
        match self.get("model") {
            None => Ok(ModelKind::String),
            Some(s) => ModelKind::parse(s).ok_or_else(|| {
                CliError(format!(
                    "unknown --model `{s}` (rigid, brush, string, steer)"
                ))
            }),
        }
    }

    /// The parameter point: the model's defaults, then `--preset` (a dimensional point of the seed),
    /// then any dimensionless flag. V and L are left at the defaults when `need_vl` is false.
    pub fn params(&self, need_vl: bool) -> Result<ModelParams, CliError> {
        let kind = self.model()?;
        let mut p = ModelParams::new(kind);
        if let Some(name) = self.get("preset") {
            let preset = Presets::get().tyre(name).ok_or_else(|| {
                CliError(format!("unknown --preset `{name}` (A–K, M1–M4, S1–S4)"))
            })?;
            if kind == ModelKind::Rigid {
                return Err(CliError(
                    "tyre presets need a tyre model (--model brush|string|steer)".into(),
                ));
            }
            p = preset.tyre.to_params(kind)?;
        }
        for (flag, field) in [
            ("V", 0),
            ("L", 1),
            ("zeta", 2),
            ("Sigma", 3),
            ("K", 4),
            ("B", 5),
            ("kappa", 6),
            ("chi", 7),
        ] {
            if let Some(x) = self.num(flag)? {
                let slot = match field {
                    0 => &mut p.v,
                    1 => &mut p.l,
                    2 => &mut p.zeta,
                    3 => &mut p.sigma,
                    4 => &mut p.k,
                    5 => &mut p.b,
                    6 => &mut p.kappa,
                    _ => &mut p.chi,
                };
                *slot = x;
            }
        }
        if need_vl && self.get("preset").is_none() {
            for flag in ["V", "L"] {
                if self.get(flag).is_none() {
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
