//! Floquet multipliers: the eigenvalues of a monodromy matrix (or of a return map's Jacobian, or
//! of its restriction to the dominant subspace, [`super::dominant`]).

use crate::stability::C64;
use nalgebra::DMatrix;

/// Floquet multipliers of a monodromy matrix (bounded Schur iteration); `None` if it fails.
pub fn floquet_multipliers(m: &DMatrix<f64>) -> Option<Vec<C64>> {
    if m.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let schur = nalgebra::Schur::try_new(m.clone(), 1e-14, 20_000)?;
    Some(
        schur
            .complex_eigenvalues()
            .iter()
            .map(|c| C64::new(c.re, c.im))
            .collect(),
    )
}
