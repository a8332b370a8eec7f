//! The arithmetic a right-hand side is written over, so that one function gives values (`f64`),
//! exact Jacobians ([`super::Dual`]) and exact higher directional derivatives ([`super::Jet3`]).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic a right-hand side needs; `f64`, [`super::Dual`] and [`super::Jet3`] implement it.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A constant.
    fn cst(x: f64) -> Self;
    /// sin.
    fn sin(self) -> Self;
    /// cos.
    fn cos(self) -> Self;
    /// The value part.
    fn value(self) -> f64;
}

impl Real for f64 {
    fn cst(x: f64) -> Self {
        x
    }
    fn sin(self) -> Self {
        libm::sin(self)
    }
    fn cos(self) -> Self {
        libm::cos(self)
    }
    fn value(self) -> f64 {
        self
    }
}
