//! Newton correction of an approximate boundary point onto the exact D-subdivision curve (4.50):
//! along a row of fixed L, D(iω; V, L) = 0 in (V, ω) (D(0; V, L) = 0 in V on a saddle-node line),
//! or along a column of fixed V in (L, ω) where the curve runs along the row. The corrector is the
//! shared damped Newton of [`crate::continuation`], in unknowns scaled by (ΔV, ΔL, ω_max).

use super::*;
use crate::continuation::{NewtonSettings, newton};

/// Bounded, damped, to 1e-13 in the scaled unknowns.
const CORRECTOR: NewtonSettings = NewtonSettings {
    max_iterations: 20,
    tol: 1e-13,
    damped: true,
};

/// Largest scaled distance a corrected point may lie from its approximation: beyond it Newton
/// has jumped to another curve.
const MAX_MOVE: f64 = 0.15;

/// The coordinate held fixed by a correction.
#[derive(Clone, Copy, PartialEq)]
enum Fixed {
    /// A row: L fixed, (V, ω) solved.
    L,
    /// A column: V fixed, (L, ω) solved.
    V,
}

/// `approx` corrected with one coordinate fixed; `None` if Newton fails, leaves the window (or
/// 0 < ω ≤ ω_max), or moves farther than [`MAX_MOVE`].
fn correct(pb: &Problem<'_>, approx: &BoundaryPoint, fixed: Fixed) -> Option<BoundaryPoint> {
    let hopf = approx.omega != 0.0;
    let wm = pb.spec.omega_max;
    let (sx, x0) = match fixed {
        Fixed::L => (pb.dv, approx.v),
        Fixed::V => (pb.dl, approx.l),
    };
    let point = |x: &DVector<f64>| {
        let free = x[0] * sx;
        let omega = if hopf { x[1] * wm } else { 0.0 };
        match fixed {
            Fixed::L => (free, approx.l, omega),
            Fixed::V => (approx.v, free, omega),
        }
    };
    let f = |x: &DVector<f64>| -> Result<(DVector<f64>, DMatrix<f64>), EvalError> {
        let (v, l, w) = point(x);
        if !(v > 0.0 && v.is_finite() && l.is_finite()) {
            return Err(EvalError(format!(
                "outside the model at (V, L) = ({v}, {l})"
            )));
        }
        let (d, dv, dl, dw, s) = pb.d(v, l, w);
        if !(d.re.is_finite() && d.im.is_finite()) {
            return Err(EvalError(format!(
                "D is not finite at (V, L, ω) = ({v}, {l}, {w})"
            )));
        }
        let dfree = if fixed == Fixed::L { dv * sx } else { dl * sx };
        Ok(if hopf {
            let dw = dw * wm;
            (
                DVector::from_vec(vec![d.re / s, d.im / s]),
                DMatrix::from_row_slice(2, 2, &[dfree.re / s, dw.re / s, dfree.im / s, dw.im / s]),
            )
        } else {
            (
                DVector::from_vec(vec![d.re / s]),
                DMatrix::from_row_slice(1, 1, &[dfree.re / s]),
            )
        })
    };
    let start = if hopf {
        DVector::from_vec(vec![x0 / sx, approx.omega / wm])
    } else {
        DVector::from_vec(vec![x0 / sx])
    };
    let solved = newton(f, start.clone(), &CORRECTOR).ok()?;
    if (&solved.x - &start).norm() > MAX_MOVE {
        return None;
    }
    let (v, l, omega) = point(&solved.x);
    let ok = pb.inside(v, l) && (!hopf || (omega > 0.0 && omega <= wm));
    ok.then_some(BoundaryPoint { v, l, omega })
}

/// An approximate boundary point (ω > 0: Hopf, ω = 0: saddle-node) on the exact curve: along
/// its row first, else along its column.
pub(super) fn correct_seed(pb: &Problem<'_>, approx: &BoundaryPoint) -> Option<BoundaryPoint> {
    if !(approx.v.is_finite() && approx.l.is_finite() && approx.omega.is_finite()) {
        return None;
    }
    correct(pb, approx, Fixed::L).or_else(|| correct(pb, approx, Fixed::V))
}

/// `approx` corrected onto the exact boundary of `spec`'s parameters along its own row (L fixed):
/// D(iω; V, L) = 0 solved for (V, ω) by Newton from (approx.V, approx.ω), or D(0; V, L) = 0 for
/// V when approx.ω = 0. `None` if Newton fails or the point leaves the window (or 0 < ω ≤ ω_max).
/// Used to put the points of a mesh's section on the exact boundary (the rig's row crossings,
/// sec. 5.3).
pub fn correct_on_row(spec: &BoundarySpec, approx: &BoundaryPoint) -> Option<BoundaryPoint> {
    let (v0, v1) = spec.v_range;
    let (l0, l1) = spec.l_range;
    if !(v1 > v0 && l1 > l0 && approx.v.is_finite() && approx.omega.is_finite()) {
        return None;
    }
    let pb = Problem {
        spec,
        dv: v1 - v0,
        dl: l1 - l0,
    };
    correct(&pb, approx, Fixed::L)
}
