//! Newton–Picard shooting (Lust, Roose, Spence & Champneys 1998, SIAM J. Sci. Comput. 19): the
//! return map's Jacobian ∂G/∂x0 only on its dominant invariant subspace.
//!
//! A shot with all n unit tangents builds the whole n × n Jacobian, so its cost grows with n²
//! (n tangents of a banded field, each O(n) per stage), and the tyre's contact line has n = mesh + 3.
//! But the tyre is dissipative: of the half-period map's multipliers only two or three (the
//! trivial one, the caster's modes) exceed 1e-3; the rest lie below 1e-7 (measured on the Fig 5.23
//! row at mesh 40 and 100: 1, 0.76, 0.59, then 1.5e-8). A shot here carries p ≈ 6 tangents, the
//! columns of an orthonormal basis V of the dominant subspace, and gets W = (∂G/∂x0) V. Newton then
//! uses J̃ = W Vᵀ − I: exact on span V, −I on its complement. In the basis [V, Q] (Schur form
//! ∂G/∂x0 = [S E; 0 F]) the error of one step is e_q ← F e_q, e_p ← −(S − I)⁻¹ E e_q: the
//! complement converges as the Picard iteration does, at the rate ‖F‖ (6e-4 at p = 4 on that row,
//! 2e-5 at p = 8), and the subspace's part one step behind it — though ‖E‖ ≈ 20 there (the
//! contact line's transport makes the map far from normal). Each shot also moves V one step of
//! subspace iteration (V ← orth(W)), so the basis follows the orbit along a branch; the dominant
//! Floquet multipliers are the Ritz values, the eigenvalues of Vᵀ W (p × p), which is all stability
//! and fold detection need.
//!
//! The basis grows (two vectors at a time, up to [`DominantSettings::max_basis`]) while its
//! smallest Ritz value exceeds [`DominantSettings::grow_above`], so a multiplier that matters is
//! never left out; a fresh basis (the trivial direction f(x0) and pseudo-random vectors, the same
//! bits on every platform) is first iterated [`DominantSettings::warm_up`] times at the first
//! point it meets.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Which tangents a shot's variational equations carry: all n (the whole Jacobian) or the
/// dominant subspace only (Newton–Picard).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Variational {
    /// All n unit tangents: the whole return-map Jacobian (dense Newton, every multiplier).
    Full,
    /// The dominant invariant subspace ([`ShotBasis`]).
    Dominant(DominantSettings),
    /// [`Variational::Full`] below [`AUTO_MIN_DIM`] components (the rigid wheel, n = 3), else
    /// [`Variational::Dominant`] with the default settings (the tyre's contact line).
    Auto,
}

/// Fields of at least this dimension shoot on the dominant subspace under [`Variational::Auto`].
pub const AUTO_MIN_DIM: usize = 16;

/// The dominant subspace's size rules.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DominantSettings {
    /// Basis vectors at least (and at the start).
    pub min_basis: usize,
    /// Basis vectors at most.
    pub max_basis: usize,
    /// The basis grows while its smallest Ritz value |ν| (a half-map multiplier) is above this.
    pub grow_above: f64,
    /// Subspace iterations a fresh basis takes at its first point before its first Jacobian.
    pub warm_up: usize,
}

impl Default for DominantSettings {
    fn default() -> Self {
        DominantSettings {
            min_basis: 6,
            max_basis: 48,
            grow_above: 0.02,
            warm_up: 2,
        }
    }
}

/// The return map's Jacobian ∂G/∂x0 from one shot.
#[derive(Clone, Debug, PartialEq)]
pub enum MapJacobian {
    /// The whole n × n matrix.
    Dense(DMatrix<f64>),
    /// Its action on the dominant subspace: `image` = (∂G/∂x0) `basis`, basis orthonormal n × p,
    /// whose first `dominant` columns are the subspace iteration's and the rest the previous
    /// shot's ∂G/∂T and ∂G/∂p ([`ShotBasis::absorb`]).
    Dominant {
        /// V (n × p, orthonormal columns).
        basis: DMatrix<f64>,
        /// W = (∂G/∂x0) V.
        image: DMatrix<f64>,
        /// Columns of V that span the dominant subspace (the Ritz values are theirs).
        dominant: usize,
    },
}

impl MapJacobian {
    /// The state dimension n.
    pub fn dim(&self) -> usize {
        match self {
            MapJacobian::Dense(m) => m.nrows(),
            MapJacobian::Dominant { basis, .. } => basis.nrows(),
        }
    }

    /// The matrix Newton uses: ∂G/∂x0 itself, or W Vᵀ (exact on span V, zero on its complement).
    pub fn matrix(&self) -> DMatrix<f64> {
        match self {
            MapJacobian::Dense(m) => m.clone(),
            MapJacobian::Dominant { basis, image, .. } => product(image, &basis.transpose()),
        }
    }

    /// Writes the Jacobian's block minus the identity into the n × n top-left corner of `out`
    /// (the shooting system's ∂(G − x0)/∂x0).
    pub fn write_minus_identity(&self, out: &mut DMatrix<f64>) {
        let n = self.dim();
        let m = self.matrix();
        for a in 0..n {
            for b in 0..n {
                out[(a, b)] = m[(a, b)] - if a == b { 1.0 } else { 0.0 };
            }
        }
    }

    /// The matrix whose eigenvalues are the multipliers of the map: ∂G/∂x0, or the Rayleigh
    /// quotient V_dᵀ W_d (p × p) of the dominant columns, whose eigenvalues (the Ritz values)
    /// are the dominant multipliers.
    pub fn spectral_matrix(&self) -> DMatrix<f64> {
        match self {
            MapJacobian::Dense(m) => m.clone(),
            MapJacobian::Dominant {
                basis,
                image,
                dominant,
            } => product(
                &basis.columns(0, *dominant).transpose(),
                &image.columns(0, *dominant).into_owned(),
            ),
        }
    }

    /// The dominant columns V_d (all n unit vectors for a dense Jacobian: `None`).
    pub fn dominant_basis(&self) -> Option<DMatrix<f64>> {
        match self {
            MapJacobian::Dense(_) => None,
            MapJacobian::Dominant {
                basis, dominant, ..
            } => Some(basis.columns(0, *dominant).into_owned()),
        }
    }

    /// How far the dominant span is from invariant: ‖W_d − V_d (V_dᵀ W_d)‖_max / ‖W_d‖_max (0 for
    /// a dense Jacobian).
    pub fn invariance_defect(&self) -> f64 {
        match self {
            MapJacobian::Dense(_) => 0.0,
            MapJacobian::Dominant {
                basis,
                image,
                dominant,
            } => {
                let v = basis.columns(0, *dominant).into_owned();
                let w = image.columns(0, *dominant).into_owned();
                let r = &w - product(&v, &product(&v.transpose(), &w));
                r.amax() / w.amax().max(f64::MIN_POSITIVE)
            }
        }
    }
}

/// The monodromy matrix of an orbit over its whole period.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Monodromy {
    /// The whole n × n matrix.
    Full(#[serde(with = "crate::num::wire::matrix")] DMatrix<f64>),
    /// Its restriction to the dominant invariant subspace span V: M V ≈ V R.
    Dominant {
        /// V (n × p, orthonormal columns).
        #[serde(with = "crate::num::wire::matrix")]
        basis: DMatrix<f64>,
        /// R = Vᵀ M V (p × p).
        #[serde(with = "crate::num::wire::matrix")]
        restricted: DMatrix<f64>,
    },
}

impl Monodromy {
    /// The n × n matrix: M, or V R Vᵀ (M on span V, zero on its complement, where every
    /// multiplier is below the basis's smallest).
    pub fn matrix(&self) -> DMatrix<f64> {
        match self {
            Monodromy::Full(m) => m.clone(),
            Monodromy::Dominant { basis, restricted } => {
                product(&product(basis, restricted), &basis.transpose())
            }
        }
    }
}

/// The tangents of the next shot and the dominant basis carried from shot to shot (one step of
/// subspace iteration each), for [`super::shooting::shoot`].
#[derive(Clone, Debug, PartialEq)]
pub struct ShotBasis {
    /// `None`: all unit tangents.
    settings: Option<DominantSettings>,
    /// The current basis (orthonormal columns), once made: the dominant subspace's first…
    v: Option<DMatrix<f64>>,
    /// …its number of columns (the rest: directions of the last shot's ∂G/∂T and ∂G/∂p).
    dominant: usize,
    /// Subspace iterations still owed before the basis is used for a Jacobian.
    warm_up_left: usize,
    /// A direction the next Jacobians should be exact along (a branch's last secant).
    hint: Option<Vec<f64>>,
    rng: u64,
}

impl ShotBasis {
    /// The basis of `variational` for a field of dimension `n`.
    pub fn new(variational: Variational, n: usize) -> Self {
        let settings = match variational {
            Variational::Full => None,
            Variational::Dominant(s) => Some(s),
            Variational::Auto => (n >= AUTO_MIN_DIM).then(DominantSettings::default),
        }
        .filter(|s| s.min_basis < n);
        ShotBasis {
            warm_up_left: settings.map_or(0, |s| s.warm_up),
            settings,
            v: None,
            dominant: 0,
            hint: None,
            rng: 0x9E37_79B9_7F4A_7C15,
        }
    }

    /// A direction the next shots' Jacobians should also be exact along: a branch's secant
    /// between its last two points (in x0), so the tangent there, whose parameter component
    /// decides a fold, is right where it is nearly zero (at a Hopf point's small orbits).
    pub fn set_hint(&mut self, direction: Vec<f64>) {
        self.hint = Some(direction);
    }

    /// Whether shots carry the dominant subspace only.
    pub fn is_dominant(&self) -> bool {
        self.settings.is_some()
    }

    /// The basis's current size (n for all unit tangents, 0 before the first shot).
    pub fn size(&self, n: usize) -> usize {
        match (&self.settings, &self.v) {
            (None, _) => n,
            (Some(_), Some(v)) => v.ncols(),
            (Some(_), None) => 0,
        }
    }

    /// Subspace iterations owed before the next shot's Jacobian may be used (a fresh basis).
    pub fn warm_up_left(&self) -> usize {
        self.warm_up_left
    }

    /// The tangents of the next shot from x0, where the field is `f0` = f(x0): unit vectors, or
    /// the basis's columns (a fresh basis: f0 and pseudo-random vectors, orthonormalised).
    pub fn seeds(&mut self, f0: &[f64]) -> Vec<Vec<f64>> {
        let n = f0.len();
        let Some(s) = self.settings else {
            return (0..n)
                .map(|i| {
                    let mut e = vec![0.0; n];
                    e[i] = 1.0;
                    e
                })
                .collect();
        };
        let v = match self.v.take() {
            Some(v) if v.nrows() == n => v,
            _ => {
                let p = s.min_basis.clamp(1, n);
                let mut cols: Vec<Vec<f64>> = Vec::with_capacity(p);
                if f0.iter().any(|x| *x != 0.0 && x.is_finite()) {
                    cols.push(f0.to_vec());
                }
                let mut v = DMatrix::zeros(n, 0);
                while v.ncols() < p {
                    let c = cols.pop().unwrap_or_else(|| self.random(n));
                    if let Some(u) = orthogonal_unit(&v, &c) {
                        v = append_column(v, &u);
                    }
                }
                self.dominant = v.ncols();
                v
            }
        };
        let seeds = (0..v.ncols())
            .map(|k| v.column(k).iter().copied().collect())
            .collect();
        self.v = Some(v);
        seeds
    }

    /// Takes the shot's images of [`Self::seeds`] (already mirrored by the closure): the map's
    /// Jacobian of this shot, and the basis moves on: the dominant part by one step of subspace
    /// iteration (V_d ← orth(W_d), grown if its smallest Ritz value is above the threshold), and
    /// the directions `extra` appended (the shot's ∂G/∂T and ∂G/∂p: a branch's tangent and a
    /// corrector's step lie mostly in their span beyond the dominant subspace, so the next
    /// Jacobian is exact there too, and the tangent from it, which a fold's detection reads, is
    /// right — without them it missed the term Vᵀ M Q τ, ‖Vᵀ M Q‖ ≈ 20 on the tyre).
    pub fn absorb(&mut self, images: &[Vec<f64>], extra: &[Vec<f64>]) -> MapJacobian {
        let n = images.first().map_or(0, Vec::len);
        let image = DMatrix::from_fn(n, images.len(), |r, c| images[c][r]);
        let Some(s) = self.settings else {
            return MapJacobian::Dense(image);
        };
        let basis = match self.v.take() {
            Some(v) if v.shape() == image.shape() => v,
            _ => DMatrix::identity(n, images.len()),
        };
        let dominant = self.dominant.clamp(1, image.ncols());
        let map = MapJacobian::Dominant {
            basis,
            image: image.clone(),
            dominant,
        };
        // subspace iteration: the next basis spans W_d
        let mut next = DMatrix::zeros(n, 0);
        for k in 0..dominant {
            let c: Vec<f64> = image.column(k).iter().copied().collect();
            let u = orthogonal_unit(&next, &c).unwrap_or_else(|| {
                // W rank-deficient to rounding (multipliers ≈ 0): any direction will do
                let r = self.random(n);
                orthogonal_unit(&next, &r).unwrap_or_else(|| vec![0.0; n])
            });
            next = append_column(next, &u);
        }
        let smallest = super::floquet::floquet_multipliers(&map.spectral_matrix())
            .map(|nu| nu.iter().fold(f64::INFINITY, |m, z| m.min(z.norm())))
            .unwrap_or(f64::INFINITY);
        if smallest > s.grow_above {
            let target = (next.ncols() + 2).min(s.max_basis).min(n);
            while next.ncols() < target {
                let r = self.random(n);
                match orthogonal_unit(&next, &r) {
                    Some(u) => next = append_column(next, &u),
                    None => break,
                }
            }
        }
        self.dominant = next.ncols();
        for e in extra.iter().chain(self.hint.as_ref()) {
            if next.ncols() >= n {
                break;
            }
            if let Some(u) = orthogonal_unit(&next, e) {
                next = append_column(next, &u);
            }
        }
        self.v = Some(next);
        self.warm_up_left = self.warm_up_left.saturating_sub(1);
        map
    }

    /// A pseudo-random vector in [−½, ½)ⁿ (a 64-bit LCG: the same on every platform).
    fn random(&mut self, n: usize) -> Vec<f64> {
        (0..n)
            .map(|_| {
                self.rng = self
                    .rng
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (self.rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect()
    }
}

/// The matrix product a b by plain loops in a fixed order: the same bits on every platform
/// (nalgebra's products of dynamic matrices go through a gemm whose native kernels fuse
/// multiply–adds and whose wasm ones do not, and the golden tests ask native = wasm bit for bit).
pub fn product(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, m, p) = (a.nrows(), a.ncols(), b.ncols());
    let mut out = DMatrix::zeros(n, p);
    if b.nrows() != m {
        return out;
    }
    for j in 0..p {
        for i in 0..n {
            let mut s = 0.0;
            for k in 0..m {
                s += a[(i, k)] * b[(k, j)];
            }
            out[(i, j)] = s;
        }
    }
    out
}

/// `c` orthogonalised against the orthonormal columns of `v` (Gram–Schmidt, twice) and
/// normalised; `None` if nothing of it is left (below 1e-10 of its norm) or it is not finite.
fn orthogonal_unit(v: &DMatrix<f64>, c: &[f64]) -> Option<Vec<f64>> {
    let norm0 = c.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !(norm0.is_finite() && norm0 > 0.0) {
        return None;
    }
    let mut u: Vec<f64> = c.iter().map(|x| x / norm0).collect();
    for _ in 0..2 {
        for k in 0..v.ncols() {
            let col = v.column(k);
            let d: f64 = col.iter().zip(&u).map(|(a, b)| a * b).sum();
            for (x, a) in u.iter_mut().zip(col.iter()) {
                *x -= d * a;
            }
        }
    }
    let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    (norm > 1e-10).then(|| u.iter().map(|x| x / norm).collect())
}

fn append_column(v: DMatrix<f64>, u: &[f64]) -> DMatrix<f64> {
    let k = v.ncols();
    let mut out = v.resize_horizontally(k + 1, 0.0);
    out.column_mut(k).copy_from_slice(u);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fresh_basis_is_orthonormal_and_holds_the_flow_direction() {
        let mut b = ShotBasis::new(Variational::Auto, 30);
        let f0: Vec<f64> = (0..30).map(|i| (i as f64).sin()).collect();
        let seeds = b.seeds(&f0);
        assert_eq!(seeds.len(), DominantSettings::default().min_basis);
        for (i, a) in seeds.iter().enumerate() {
            for (j, c) in seeds.iter().enumerate() {
                let d: f64 = a.iter().zip(c).map(|(x, y)| x * y).sum();
                assert!((d - f64::from(i == j)).abs() < 1e-12, "{i} {j} {d}");
            }
        }
        let nf = f0.iter().map(|x| x * x).sum::<f64>().sqrt();
        let cos: f64 = seeds[0].iter().zip(&f0).map(|(x, y)| x * y).sum::<f64>() / nf;
        assert!((cos.abs() - 1.0).abs() < 1e-12);
        assert!(!ShotBasis::new(Variational::Auto, 3).is_dominant());
    }

    /// Subspace iteration on a known matrix shaped like the tyre's half map: block triangular
    /// [S E; 0 F] with S = diag(0.9, 0.5, −0.3), a strong coupling E (entries up to ±2: far from
    /// normal) and a tiny rest F (~1e-6), seen in a rotated basis. Its three dominant eigenvalues
    /// come out as the Ritz values after a few absorbed shots.
    #[test]
    fn subspace_iteration_finds_the_dominant_eigenvalues_of_a_non_normal_map() {
        let n = 40;
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut block = DMatrix::zeros(n, n);
        for r in 0..n {
            for c in 0..n {
                block[(r, c)] = match (r < 3, c < 3) {
                    (true, true) => 0.0,
                    (true, false) => 4.0 * rnd(),
                    (false, true) => 0.0,
                    (false, false) => 2e-6 * rnd(),
                };
            }
        }
        block[(0, 0)] = 0.9;
        block[(1, 1)] = 0.5;
        block[(2, 2)] = -0.3;
        let q = DMatrix::from_fn(n, n, |_, _| rnd()).qr().q();
        let m = &q * block * q.transpose();
        let mut b = ShotBasis::new(Variational::Auto, n);
        let f0 = vec![1.0; n];
        let mut map = None;
        for _ in 0..6 {
            let seeds = b.seeds(&f0);
            let images: Vec<Vec<f64>> = seeds
                .iter()
                .map(|s| {
                    (&m * nalgebra::DVector::from_column_slice(s))
                        .iter()
                        .copied()
                        .collect()
                })
                .collect();
            map = Some(b.absorb(&images, &[]));
        }
        let map = map.expect("shots");
        let mut nu: Vec<f64> = super::super::floquet::floquet_multipliers(&map.spectral_matrix())
            .expect("Ritz values")
            .iter()
            .map(|z| z.re)
            .collect();
        nu.sort_by(|a, b| b.abs().total_cmp(&a.abs()));
        assert!((nu[0] - 0.9).abs() < 1e-9, "{nu:?}");
        assert!((nu[1] - 0.5).abs() < 1e-9, "{nu:?}");
        assert!((nu[2] + 0.3).abs() < 1e-9, "{nu:?}");
        assert!(nu[3].abs() < 1e-4, "{nu:?}");
        assert!(
            map.invariance_defect() < 1e-4,
            "{}",
            map.invariance_defect()
        );
    }
}
