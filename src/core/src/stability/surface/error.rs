//! Why a surface computation cannot start: one typed error per kind of bad input, each
//! printed in one line with the numbers.

use super::third::ThirdParam;
use crate::model::{ModelKind, ModelParams, ParamError};
use std::fmt;

/// Why a surface computation cannot start.
#[derive(Clone, Debug, PartialEq)]
pub enum SurfaceError {
    /// The model does not read the third parameter (κ for a tyre, K for the brush).
    NotAParameter {
        /// The parameter asked for.
        third: ThirdParam,
        /// The model.
        model: ModelKind,
    },
    /// The slice count is outside 2..=max.
    Slices {
        /// The count asked for.
        n: usize,
        /// The most accepted.
        max: usize,
    },
    /// A number that is not finite.
    NotFinite {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// An interval whose end is not above its start.
    EmptyRange {
        /// Which interval.
        name: &'static str,
        /// Its start.
        from: f64,
        /// Its end.
        to: f64,
    },
    /// A setting out of its bounds (seed rows, count cells, ω_max, re-seeding period).
    Setting {
        /// Which setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Its accepted bounds, in words.
        bounds: &'static str,
    },
    /// A parameter point of the stack that the model refuses (outside its accepted ranges).
    Param(ParamError),
    /// The rig's parameter surfaces asked for with a model or parameters that are not the rig's.
    Rig(String),
}

impl fmt::Display for SurfaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SurfaceError::NotAParameter { third, model } => {
                let reads: Vec<String> = ModelParams::new(*model)
                    .fields()
                    .iter()
                    .map(|(n, _)| n.to_string())
                    .filter(|n| n != "V" && n != "L" && n != "chi")
                    .collect();
                write!(
                    f,
                    "{third} is not a parameter of the {model} model (its third axis can be {})",
                    reads.join(", ")
                )
            }
            SurfaceError::Slices { n, max } => {
                write!(f, "{n} slices: the surfaces take 2 to {max} slices")
            }
            SurfaceError::NotFinite { name, value } => {
                write!(f, "{name} = {value}: must be a finite number")
            }
            SurfaceError::EmptyRange { name, from, to } => write!(
                f,
                "the {name} range [{from}, {to}] is empty: its end must be above its start"
            ),
            SurfaceError::Setting {
                name,
                value,
                bounds,
            } => write!(f, "{name} = {value} is outside {bounds}"),
            SurfaceError::Param(e) => write!(f, "invalid parameter: {e}"),
            SurfaceError::Rig(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for SurfaceError {}

impl From<ParamError> for SurfaceError {
    fn from(e: ParamError) -> Self {
        SurfaceError::Param(e)
    }
}
