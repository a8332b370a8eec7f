//! Linear stability of stationary rolling: characteristic functions, exact root counts, roots,
//! stability charts and D-subdivision boundaries (seed chapters 3 and 4).

pub mod asymptote;
pub mod boundary;
pub mod charfn;
pub mod chart;
pub mod chart_band;
pub mod count;
pub mod crossing_lines;
pub mod crossings;
pub mod dde;
pub mod locus;
pub mod plane;
pub mod quasi;
pub mod rigid;
pub mod spectrum;
pub mod surface;

pub use charfn::{CharFnInV, char_fn};
pub use count::{CountError, unstable_count};
pub use quasi::{C64, QuasiPoly};
pub use spectrum::{Region, Root, Spectrum, spectrum};
