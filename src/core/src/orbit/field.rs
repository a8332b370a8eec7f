//! The vector fields whose periodic orbits the layer computes: an autonomous ODE ẋ = f(x; p)
//! with a handful of named parameters p. The rigid wheel (3.19), n = 3, and the semi-discretised
//! contact line of the elastic tyre (4.5), (4.20), n ≈ 100–400, implement these traits.

use crate::continuation::EvalError;

/// An autonomous vector field ẋ = f(x).
pub trait VectorField {
    /// State dimension n.
    fn dim(&self) -> usize;

    /// f(x) into `out`; an error where x is outside the model's domain (e.g. |ψ| → π/2).
    fn rhs(&self, x: &[f64], out: &mut [f64]) -> Result<(), EvalError>;

    /// The Jacobian–vector product J(x)·v. Default: a central difference of [`Self::rhs`]
    /// (two evaluations, relative error ≈ 1e-10 for smooth fields).
    fn jvp(&self, x: &[f64], v: &[f64], out: &mut [f64]) -> Result<(), EvalError> {
        let n = self.dim();
        let vn = v.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        if vn == 0.0 {
            out.iter_mut().for_each(|o| *o = 0.0);
            return Ok(());
        }
        let xn = x.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let eps = 6e-6 * (1.0 + xn) / vn;
        let mut xp = vec![0.0; n];
        let mut fm = vec![0.0; n];
        for i in 0..n {
            xp[i] = x[i] + eps * v[i];
        }
        self.rhs(&xp, out)?;
        for i in 0..n {
            xp[i] = x[i] - eps * v[i];
        }
        self.rhs(&xp, &mut fm)?;
        for i in 0..n {
            out[i] = (out[i] - fm[i]) / (2.0 * eps);
        }
        Ok(())
    }

    /// The dense Jacobian J(x), row-major n × n into `out`, where the field has a cheap exact one
    /// (then `Ok(true)`); `Ok(false)` makes the variational equations use [`Self::jvp`] instead.
    fn jacobian(&self, _x: &[f64], _out: &mut [f64]) -> Result<bool, EvalError> {
        Ok(false)
    }

    /// f(x) into `out_f` and the dense Jacobian J(x) into `out_j` in one evaluation, where the
    /// field has a cheap exact Jacobian (then `Ok(true)`, as [`Self::jacobian`]; `out_f` is
    /// filled either way). The default
    /// calls [`Self::rhs`] and [`Self::jacobian`]; a field whose Jacobian comes from dual numbers
    /// gets f(x) from their real parts for free.
    fn rhs_and_jacobian(
        &self,
        x: &[f64],
        out_f: &mut [f64],
        out_j: &mut [f64],
    ) -> Result<bool, EvalError> {
        self.rhs(x, out_f)?;
        self.jacobian(x, out_j)
    }

    /// A symmetry of the field: the diagonal involution S = diag(s), every sᵢ = ±1, with
    /// f(S x) = S f(x). Then an orbit may be symmetric, x(t + T/2) = S x(t), and the shooting
    /// closes it after half the period ([`super::shooting::Closure`]). The rigid wheel (3.19)
    /// and the tyre's contact line (4.5), (4.20) are odd: S = −I (a shimmy to the left mirrors
    /// one to the right half a period later). Default: none.
    fn symmetry(&self) -> Option<Vec<f64>> {
        None
    }

    /// The Jacobian J(x) in compressed sparse rows into `out`, where the field has a cheap exact
    /// one with few entries per row (then `Ok(true)`). Preferred by the variational equations over
    /// [`Self::jacobian`] and [`Self::jvp`]: k tangents cost k·nnz per stage instead of k·n² (the
    /// semi-discretised contact line (4.5) is banded but for the caster's row (4.20)).
    fn sparse_jacobian(&self, _x: &[f64], _out: &mut SparseJacobian) -> Result<bool, EvalError> {
        Ok(false)
    }

    /// f(x) into `out_f` and the sparse Jacobian into `out_j` in one evaluation (then `Ok(true)`,
    /// as [`Self::sparse_jacobian`]; `out_f` is filled either way). The default calls
    /// [`Self::rhs`] and [`Self::sparse_jacobian`]; a field whose Jacobian needs f's parts
    /// computes them once.
    fn rhs_and_sparse_jacobian(
        &self,
        x: &[f64],
        out_f: &mut [f64],
        out_j: &mut SparseJacobian,
    ) -> Result<bool, EvalError> {
        self.rhs(x, out_f)?;
        self.sparse_jacobian(x, out_j)
    }

    /// The exact second and third directional derivatives D²f(x)[u, u] into `d2` and
    /// D³f(x)[u, u, u] into `d3`, where the field is written over [`crate::num::Real`] and can be
    /// evaluated in Taylor jets ([`crate::num::Jet3`]; then `Ok(true)`). The Hopf normal form
    /// ([`super::normal_form`]) needs them. Default: `Ok(false)`.
    fn directional_derivatives(
        &self,
        _x: &[f64],
        _u: &[f64],
        _d2: &mut [f64],
        _d3: &mut [f64],
    ) -> Result<bool, EvalError> {
        Ok(false)
    }

    /// Typical size of each state component, for scaling continuation steps (default 1).
    fn state_scale(&self) -> Vec<f64> {
        vec![1.0; self.dim()]
    }

    /// The scale of each state component in a branch's arclength (default: [`Self::state_scale`]).
    /// A field that discretises a function on a mesh weights the nodes so that the norm
    /// approximates the function's mean square and does not grow with the mesh: then a branch
    /// takes the same steps at every mesh.
    fn arclength_scale(&self) -> Vec<f64> {
        self.state_scale()
    }
}

/// A vector field with named parameters that continuation may vary.
pub trait Family: VectorField + Clone {
    /// The parameters' names (index = position), e.g. `["v", "l", "bl", "kl"]`.
    fn param_names(&self) -> &'static [&'static str];

    /// The value of parameter `i`.
    fn param(&self, i: usize) -> f64;

    /// Sets parameter `i`; an error outside the model's range.
    fn set_param(&mut self, i: usize, value: f64) -> Result<(), EvalError>;

    /// Typical size of parameter `i` (for scaling and difference steps).
    fn param_scale(&self, i: usize) -> f64 {
        self.param(i).abs().max(1e-3)
    }

    /// The index of the parameter called `name`.
    fn param_index(&self, name: &str) -> Option<usize> {
        self.param_names().iter().position(|n| *n == name)
    }

    /// A copy with parameter `i` set to `value`.
    fn with_param(&self, i: usize, value: f64) -> Result<Self, EvalError> {
        let mut f = self.clone();
        f.set_param(i, value)?;
        Ok(f)
    }
}

/// A square matrix in compressed sparse rows: row r holds `val[row_start[r]..row_start[r + 1]]`
/// at the columns `col[..]` of the same range.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SparseJacobian {
    /// Row starts, n + 1 entries.
    pub row_start: Vec<usize>,
    /// Column of each entry.
    pub col: Vec<usize>,
    /// Value of each entry.
    pub val: Vec<f64>,
}

impl SparseJacobian {
    /// Empties it, keeping the allocations.
    pub fn clear(&mut self) {
        self.row_start.clear();
        self.col.clear();
        self.val.clear();
        self.row_start.push(0);
    }

    /// Appends an entry to the current row.
    pub fn push(&mut self, col: usize, val: f64) {
        self.col.push(col);
        self.val.push(val);
    }

    /// Ends the current row.
    pub fn end_row(&mut self) {
        self.row_start.push(self.col.len());
    }

    /// Rows completed.
    pub fn rows(&self) -> usize {
        self.row_start.len().saturating_sub(1)
    }

    /// out_i = J v_i for each block v_i of `n` entries of `vs` (and of `out`), in one pass over the
    /// matrix: the same sums, in the same order, as [`Self::mul`] of each block (columns beyond
    /// `n` count as 0).
    pub fn mul_blocks(&self, vs: &[f64], out: &mut [f64], n: usize) {
        if n == 0 {
            return;
        }
        let rows = self.rows().min(n);
        for (v, o) in vs.chunks_exact(n).zip(out.chunks_exact_mut(n)) {
            for (r, or) in o.iter_mut().enumerate().take(rows) {
                let (a, e) = (self.row_start[r], self.row_start[r + 1]);
                *or = self.col[a..e]
                    .iter()
                    .zip(&self.val[a..e])
                    .map(|(&c, w)| if c < n { w * v[c] } else { 0.0 })
                    .sum();
            }
        }
    }

    /// out = J v (out has `rows()` entries; columns beyond v's length count as 0).
    pub fn mul(&self, v: &[f64], out: &mut [f64]) {
        for (r, o) in out.iter_mut().enumerate().take(self.rows()) {
            let (a, b) = (self.row_start[r], self.row_start[r + 1]);
            *o = self.col[a..b]
                .iter()
                .zip(&self.val[a..b])
                .map(|(&c, w)| w * v.get(c).copied().unwrap_or(0.0))
                .sum();
        }
    }
}
