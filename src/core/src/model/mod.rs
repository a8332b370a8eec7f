//! Parameter sets of the seed's models and their dimensional ↔ dimensionless conversions.

pub mod dimensional;
pub mod params;
pub mod presets;
pub mod stationary;

pub use dimensional::{TrolleyDimensional, TyreDimensional};
pub use params::{ModelKind, ModelParams, ParamError};
