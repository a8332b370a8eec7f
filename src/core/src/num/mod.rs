//! Number types for exact derivatives, below every physics layer: a right-hand side written over
//! [`Real`] evaluates in `f64`, in forward-mode [`Dual`] numbers (its Jacobian) and in truncated
//! Taylor [`Jet3`]s (its second and third directional derivatives, the multilinear forms B and C
//! of a Hopf point's normal form, [`crate::orbit::normal_form`]).

pub mod dual;
pub mod jet;
pub mod real;
pub mod wire;

pub use dual::Dual;
pub use jet::Jet3;
pub use real::Real;
