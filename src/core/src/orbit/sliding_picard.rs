//! Newton–Picard for the sliding tyre's half-period map ([`super::sliding_map`]; Lust, Roose,
//! Spence, Champneys 1998, as [`super::dominant`] for the smooth field): Newton on a few dominant
//! directions of the Poincaré map of the section ψ = 0, whose images are taken by central
//! differences at 1 % of the orbit's size, and Picard (the map's own contraction) on the rest.
//!
//! The map is not smooth node by node (a single node's stick/slip onset moves in sub-steps), but
//! along the dominant directions — smooth profiles of the contact line, found by subspace
//! iteration on the map's images — it is piecewise linear with rare jumps (≈ 1e-3 relative), so
//! these differences are its slope. The complement contracts: the half map's third multiplier is
//! ≈ 1e-2 at v = 0.5 m/s (mesh 100), so the Picard part converges in a step or two.
//!
//! Coordinates: the state x = [ψ, ψ̇, q …] scaled by the orbit's size ([`OrbitScale`]); the basis
//! is orthonormal there, lies in the section (ψ component zero) and holds e_ψ̇ first, so that the
//! amplitude ψ̇(0) can be the branch's local parameter.

use super::sliding_map::{OrbitScale, SlidingMap, SlidingShot};
use crate::continuation::EvalError;
use crate::stability::C64;
use nalgebra::{DMatrix, DVector};

/// Directions in the basis (e_ψ̇ and the dominant ones).
pub const BASIS_SIZE: usize = 5;

/// The dominant subspace: orthonormal vectors in the scaled state space, ψ components zero, e_ψ̇
/// first.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingBasis {
    vectors: Vec<Vec<f64>>,
}

impl SlidingBasis {
    /// e_ψ̇ and the contact line's smooth modes sin(kπ(i + ½)/(m + 1)), k = 1, 2, …: a start that
    /// subspace iteration turns into the dominant subspace.
    pub fn seeded(n: usize) -> Self {
        let m = n - 2;
        let mut cands = Vec::new();
        for k in 1..BASIS_SIZE {
            let mut v = vec![0.0; n];
            for (i, x) in v[2..].iter_mut().enumerate() {
                *x = libm::sin(k as f64 * std::f64::consts::PI * (i as f64 + 0.5) / m as f64);
            }
            cands.push(v);
        }
        SlidingBasis {
            vectors: orthonormal(n, &cands),
        }
    }

    /// The vectors.
    pub fn vectors(&self) -> &[Vec<f64>] {
        &self.vectors
    }
}

/// e_ψ̇ followed by `cands` orthonormalised (ψ components dropped, near-dependent ones skipped),
/// at most [`BASIS_SIZE`] in all.
fn orthonormal(n: usize, cands: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut e = vec![0.0; n];
    e[1] = 1.0;
    let mut out = vec![e];
    for c in cands {
        if out.len() == BASIS_SIZE {
            break;
        }
        let mut v = c.clone();
        v[0] = 0.0;
        let size = norm(&v);
        // twice Gram–Schmidt, for orthogonality to rounding
        for _ in 0..2 {
            for b in &out {
                let d = dot(&v, b);
                v.iter_mut().zip(b).for_each(|(x, y)| *x -= d * y);
            }
        }
        let left = norm(&v);
        if left > 1e-6 * size && left > 0.0 {
            v.iter_mut().for_each(|x| *x /= left);
            out.push(v);
        }
    }
    out
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// The map linearized at z on a basis.
#[derive(Clone, Debug)]
pub struct Linearization {
    /// R(z) = G(x0) − x0.
    pub r: Vec<f64>,
    /// The shot at z.
    pub shot: SlidingShot,
    /// The orbit's scale at z.
    pub scale: OrbitScale,
    /// The basis it was taken on.
    pub basis: SlidingBasis,
    /// Images ∂G/∂x0 · d_j of the unscaled directions d_j = scale ⊙ v_j.
    pub images: Vec<Vec<f64>>,
    /// ∂G/∂(T/2).
    pub g_t: Vec<f64>,
    /// ∂G/∂v.
    pub g_v: Vec<f64>,
}

impl Linearization {
    /// The map at z and its derivatives along the basis, T/2 and v (central differences).
    pub fn at(map: &mut SlidingMap, z: &[f64], basis: &SlidingBasis) -> Result<Self, EvalError> {
        let (r, shot) = map.residual(z)?;
        let scale = OrbitScale::of_start(z, shot.amplitude_psi_rad);
        let n = r.len();
        let h = map.difference_step();
        let mut images = Vec::with_capacity(basis.vectors.len());
        for v in &basis.vectors {
            let d: Vec<f64> = (0..n).map(|i| h * scale.of(i) * v[i]).collect();
            let minus: Vec<f64> = d.iter().map(|x| -x).collect();
            let gp = map.shoot_moved(z, &d, 0.0, 0.0)?;
            let gm = map.shoot_moved(z, &minus, 0.0, 0.0)?;
            images.push(
                gp.iter()
                    .zip(&gm)
                    .map(|(a, b)| (a - b) / (2.0 * h))
                    .collect(),
            );
        }
        let zl = z.len();
        let (ht, hv) = (h * z[zl - 2], h * z[zl - 1]);
        let zero = vec![0.0; n];
        let central = |map: &mut SlidingMap, dt: f64, dv: f64| -> Result<Vec<f64>, EvalError> {
            let gp = map.shoot_moved(z, &zero, dt, dv)?;
            let gm = map.shoot_moved(z, &zero, -dt, -dv)?;
            Ok(gp.iter().zip(&gm).map(|(a, b)| (a - b) / 2.0).collect())
        };
        let g_t = central(map, ht, 0.0)?.iter().map(|x| x / ht).collect();
        let g_v = central(map, 0.0, hv)?.iter().map(|x| x / hv).collect();
        Ok(Linearization {
            r,
            shot,
            scale,
            basis: basis.clone(),
            images,
            g_t,
            g_v,
        })
    }

    /// The residual's dominant part: the rms (over the n components) of its projection on the
    /// basis and its ψ component, in the orbit's units. The closure residual's rms is dominated
    /// by a few nodes at the sliding zones' edges, where an onset one sub-step earlier or later
    /// moves a node by a tenth of the deformation; this part averages over the contact line and
    /// is what the Newton part drives to zero.
    pub fn dominant_residual(&self) -> f64 {
        let n = self.r.len();
        let scaled: Vec<f64> = (0..n).map(|i| self.r[i] / self.scale.of(i)).collect();
        let along: f64 = self
            .basis
            .vectors
            .iter()
            .map(|v| dot(v, &scaled).powi(2))
            .sum();
        ((scaled[0] * scaled[0] + along) / n as f64).sqrt()
    }

    /// The images projected along the flow onto the section (the Poincaré map's, DP d_j), scaled.
    fn section_images(&self) -> Vec<Vec<f64>> {
        let n = self.r.len();
        let g0 = self.g_t[0];
        self.images
            .iter()
            .map(|w| {
                let a = if g0 != 0.0 { w[0] / g0 } else { 0.0 };
                (0..n)
                    .map(|i| (w[i] - a * self.g_t[i]) / self.scale.of(i))
                    .collect()
            })
            .collect()
    }

    /// The Ritz matrix H = Vᵀ DP V of the Poincaré map on the basis (scaled).
    pub fn ritz(&self) -> DMatrix<f64> {
        let p = self.basis.vectors.len();
        let images = self.section_images();
        DMatrix::from_fn(p, p, |i, j| dot(&self.basis.vectors[i], &images[j]))
    }

    /// The dominant Floquet multipliers: the Ritz values μ squared (the whole period's).
    pub fn multipliers(&self) -> Option<Vec<C64>> {
        let mu = super::floquet::floquet_multipliers(&self.ritz())?;
        Some(mu.iter().map(|v| v * v).collect())
    }

    /// How far the basis is from invariant: ‖DP V − V H‖ (scaled, the largest column).
    pub fn invariance_defect(&self) -> f64 {
        let h = self.ritz();
        let images = self.section_images();
        let p = self.basis.vectors.len();
        (0..p)
            .map(|j| {
                let mut col = images[j].clone();
                for i in 0..p {
                    col.iter_mut()
                        .zip(&self.basis.vectors[i])
                        .for_each(|(c, v)| *c -= h[(i, j)] * v);
                }
                norm(&col)
            })
            .fold(0.0, f64::max)
    }

    /// The next basis: the section images orthonormalised (one step of subspace iteration).
    pub fn next_basis(&self) -> SlidingBasis {
        let n = self.r.len();
        SlidingBasis {
            vectors: orthonormal(n, &self.section_images()[1..]),
        }
    }

    /// The Newton–Picard correction of z with one unknown held: `Held::PsiDot(target)` holds
    /// ψ̇(0) at the target, `Held::Speed(target)` holds v. Newton on the basis, T/2 and v (the ψ
    /// row and the basis rows of the closure), Picard on the rest.
    pub fn correction(&self, z: &[f64], held: Held) -> Option<Vec<f64>> {
        let n = self.r.len();
        let p = self.basis.vectors.len();
        let sc: Vec<f64> = (0..n).map(|i| self.scale.of(i)).collect();
        let dirs: Vec<Vec<f64>> = self
            .basis
            .vectors
            .iter()
            .map(|v| v.iter().zip(&sc).map(|(a, s)| a * s).collect())
            .collect();
        // unknowns: y (p), ΔT, Δv; rows: ψ, the basis, the held one
        let m = p + 2;
        let mut a = DMatrix::zeros(m, m);
        let mut b = DVector::zeros(m);
        // the ψ row, scaled by ψ's scale
        for j in 0..p {
            a[(0, j)] = self.images[j][0] / sc[0];
        }
        a[(0, p)] = self.g_t[0] / sc[0];
        a[(0, p + 1)] = self.g_v[0] / sc[0];
        b[0] = -self.r[0] / sc[0];
        for i in 0..p {
            let vi = &self.basis.vectors[i];
            let proj = |w: &[f64]| -> f64 { (0..n).map(|c| vi[c] * w[c] / sc[c]).sum() };
            for j in 0..p {
                let wd: Vec<f64> = (0..n).map(|c| self.images[j][c] - dirs[j][c]).collect();
                a[(1 + i, j)] = proj(&wd);
            }
            a[(1 + i, p)] = proj(&self.g_t);
            a[(1 + i, p + 1)] = proj(&self.g_v);
            b[1 + i] = -proj(&self.r);
        }
        let zl = z.len();
        match held {
            Held::PsiDot(target) => {
                a[(p + 1, 0)] = 1.0;
                b[p + 1] = (target - z[0]) / sc[1];
            }
            Held::Speed(target) => {
                a[(p + 1, p + 1)] = 1.0;
                b[p + 1] = target - z[zl - 1];
            }
        }
        let sol = a.lu().solve(&b)?;
        if sol.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let (dt, dv) = (sol[p], sol[p + 1]);
        // the predicted residual after the move, for the complement's Picard step
        let mut e: Vec<f64> = (0..n)
            .map(|c| self.r[c] + dt * self.g_t[c] + dv * self.g_v[c])
            .collect();
        for j in 0..p {
            e.iter_mut()
                .zip(&self.images[j])
                .for_each(|(x, w)| *x += sol[j] * w);
        }
        let mut perp: Vec<f64> = e.iter().zip(&sc).map(|(x, s)| x / s).collect();
        for v in &self.basis.vectors {
            let d = dot(&perp, v);
            perp.iter_mut().zip(v).for_each(|(x, y)| *x -= d * y);
        }
        perp[0] = 0.0;
        let mut out = z.to_vec();
        // z = [ψ̇, q …, T/2, v] holds state components 1..n
        for c in 1..n {
            let along: f64 = (0..p).map(|j| sol[j] * dirs[j][c]).sum();
            out[c - 1] += along + perp[c] * sc[c];
        }
        out[zl - 2] += dt;
        out[zl - 1] += dv;
        Some(out)
    }
}

/// The unknown a correction holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Held {
    /// ψ̇(0) at this value [rad/s].
    PsiDot(f64),
    /// v at this value [m/s].
    Speed(f64),
}
