//! The caster with an elastic tyre in pure rolling as a [`Family`]: the semi-discretised contact
//! line of the simulation ([`ContactLine`]: the kinematic PDE (4.5) on the mesh, the no-kink
//! inflow condition (4.29)/(4.30) or q = 0 (4.26)) coupled to the caster's equation (4.20) with
//! the tyre moment (4.57). State (ψ [rad], ψ̇ [rad/s], q_0 .. q_n [m]), n + 3 components;
//! parameters v [m/s], l [m], b [N s/m²], k_t [N m/rad], b_t [N m s/rad] (J_A stays as given
//! when l moves, as in the dimensionless charts where J_A and l are independent).
//!
//! The Jacobian is exact and sparse ([`VectorField::sparse_jacobian`]): the q rows are the
//! upwind stencil's band plus the ψ, ψ̇ columns, and the ψ̈ row is dense; so a mesh-100 monodromy
//! matrix costs ≈ 8 n² flops per integrator stage instead of n³.
#![allow(clippy::needless_range_loop)] // mesh stencils read best with the node index

use super::field::{Family, SparseJacobian, VectorField};
use crate::continuation::EvalError;
use crate::num::{Jet3, Real};
use crate::sim::tyre::TyreSimConfig;
use crate::sim::tyre::contact::ContactLine;
use crate::sim::tyre::sim::SLOPE_LIMIT;

/// The mesh whose node weights a branch's arclength uses at every mesh
/// ([`VectorField::arclength_scale`]).
pub const ARCLENGTH_REFERENCE_MESH: usize = 20;

/// Parameter indices of [`TyreFamily`].
pub mod param {
    /// Towing speed v [m/s].
    pub const V: usize = 0;
    /// Caster length l [m].
    pub const L: usize = 1;
    /// Tyre damping b [N s/m²].
    pub const B: usize = 2;
    /// Torsional stiffness of the king pin k_t [N m/rad].
    pub const KT: usize = 3;
    /// Torsional damping of the king pin b_t [N m s/rad].
    pub const BT: usize = 4;
}

const NAMES: [&str; 5] = ["v", "l", "b", "kt", "bt"];

/// |ψ| at which an orbit leaves the model's domain (beyond π/2 the leading and rear points swap,
/// sec. 4.8; the simulation stops there too).
pub const PSI_LIMIT: f64 = std::f64::consts::FRAC_PI_2 - 1e-3;

/// The straight rolling ψ = ψ̇ = 0, q ≡ 0 for a mesh of `mesh` intervals.
pub fn equilibrium(mesh: usize) -> Vec<f64> {
    vec![0.0; mesh + 3]
}

/// One q row of the Jacobian: ∂/∂ψ, ∂/∂ψ̇, the transport speed C, q′ ∂C/∂q_i (the diagonal's
/// extra), and the slope's stencil (node, weight).
type QRow<'a> = (f64, f64, f64, f64, &'a [(usize, f64)]);

/// The upwind slope's stencil at each node, (node, weight) with q′_i = Σ w_j q_j (the slope is
/// linear in q), for each sign of the transport speed: index 0 for C ≥ 0, 1 for C < 0.
type Stencils = [Vec<Vec<(usize, f64)>>; 2];

/// [`Stencils`] of a contact line, read off its slope at unit vectors: the nodes within two of
/// i and the edges' (the tails (4.28) reach back to them).
fn stencils(line: &ContactLine) -> Stencils {
    let n = line.n;
    let mut unit = vec![0.0; n + 1];
    let mut of_sign = |speed: f64| {
        (0..=n)
            .map(|i| {
                let mut cand: Vec<usize> = (i.saturating_sub(2)..=(i + 2).min(n)).collect();
                for e in [0, 1, n - 1, n] {
                    if !cand.contains(&e) {
                        cand.push(e);
                    }
                }
                cand.sort_unstable();
                cand.into_iter()
                    .filter_map(|j| {
                        unit[j] = 1.0;
                        let w = line.slope(&unit, i, speed);
                        unit[j] = 0.0;
                        (w != 0.0).then_some((j, w))
                    })
                    .collect()
            })
            .collect()
    };
    [of_sign(1.0), of_sign(-1.0)]
}

/// The tyre's pure-rolling field at one parameter point.
#[derive(Clone, Debug)]
pub struct TyreFamily {
    cfg: TyreSimConfig,
    line: ContactLine,
    /// ∂M/∂q_j of (4.57) at interior nodes: the stiffness integral k ∫(l − x) q dx, independent
    /// of the state (measured once from the moment itself).
    stiff: Vec<f64>,
    /// The slope's stencils ([`stencils`]), for the sparse Jacobian.
    stencils: Stencils,
}

impl TyreFamily {
    /// The field of a simulation's configuration (pure rolling: friction is ignored).
    pub fn new(cfg: &TyreSimConfig) -> Result<Self, EvalError> {
        let mut cfg = *cfg;
        cfg.friction = None;
        cfg.validate().map_err(|e| EvalError(e.0))?;
        let line = ContactLine::new(&cfg);
        let n = line.n;
        let mut q = vec![0.0; n + 1];
        let qd = vec![0.0; n + 1];
        let m0 = line.moment(0.0, 1.0, 0.0, &q, &qd);
        let mut stiff = vec![0.0; n + 1];
        for j in 1..n {
            q[j] = 1.0;
            stiff[j] = line.moment(0.0, 1.0, 0.0, &q, &qd) - m0;
            q[j] = 0.0;
        }
        let stencils = stencils(&line);
        Ok(TyreFamily {
            cfg,
            line,
            stiff,
            stencils,
        })
    }

    /// The configuration (with the current parameters).
    pub fn config(&self) -> &TyreSimConfig {
        &self.cfg
    }

    /// The contact line.
    pub fn line(&self) -> &ContactLine {
        &self.line
    }

    /// Mesh intervals.
    pub fn mesh(&self) -> usize {
        self.line.n
    }

    fn domain(&self, x: &[f64]) -> Result<(), EvalError> {
        if x.len() != self.line.n + 3 || !x.iter().all(|v| v.is_finite()) {
            return Err(EvalError("the tyre's state became non-finite".into()));
        }
        if x[0].abs() >= PSI_LIMIT {
            return Err(EvalError(format!(
                "the orbit left the model's domain at ψ = {:.4} rad (|ψ| near π/2, sec. 4.8)",
                x[0]
            )));
        }
        let (slope, at) = self.line.steepest(&x[2..]);
        if slope > SLOPE_LIMIT {
            return Err(EvalError(format!(
                "the contact line became near-vertical: |dq/dx| = {slope:.1} at x = {:.1} mm \
                 (outside the model's domain, Fig 4.15 case E)",
                at * 1e3
            )));
        }
        Ok(())
    }

    fn check(&self, i: usize, x: f64) -> Result<(), EvalError> {
        let a = self.cfg.tyre.half_contact_m;
        let ok = x.is_finite()
            && match i {
                param::V => x > 0.0 && x <= 100.0,
                param::L => x.abs() <= 100.0 * a,
                param::B => (0.0..=1e7).contains(&x),
                param::KT | param::BT => x.abs() <= 1e9,
                _ => false,
            };
        if ok {
            Ok(())
        } else {
            let name = NAMES.get(i).copied().unwrap_or("?");
            Err(EvalError(format!(
                "{name} = {x} is outside the tyre's range (v in (0, 100] m/s, |l| ≤ 100 a, \
                 b in [0, 1e7] N s/m², |k_t|, |b_t| ≤ 1e9)"
            )))
        }
    }
}

impl VectorField for TyreFamily {
    fn dim(&self) -> usize {
        self.line.n + 3
    }

    /// (ψ̇, ψ̈ of (4.20), q̇ of (4.5)); an error outside the domain (|ψ| → π/2, |dq/dx| > 20).
    fn rhs(&self, x: &[f64], out: &mut [f64]) -> Result<(), EvalError> {
        self.domain(x)?;
        let m = self.line.rhs(x[0], x[1], &x[2..], &mut out[2..], 0.0);
        out[0] = x[1];
        out[1] = m.psi_ddot;
        Ok(())
    }

    fn sparse_jacobian(&self, x: &[f64], out: &mut SparseJacobian) -> Result<bool, EvalError> {
        let mut fx = vec![0.0; self.dim()];
        self.rhs_and_sparse_jacobian(x, &mut fx, out)
    }

    /// f(x) as [`Self::rhs`] (the same bits) and the Jacobian from its q̇: exact in the q rows
    /// (the slope's stencils), the moment's partials in ψ, ψ̇ and the edges by central
    /// differences of its O(1) part ([`ContactLine::moment_from_stiff`]), the interior q from the
    /// stiffness integral.
    fn rhs_and_sparse_jacobian(
        &self,
        x: &[f64],
        out_f: &mut [f64],
        out: &mut SparseJacobian,
    ) -> Result<bool, EvalError> {
        self.domain(x)?;
        let ln = &self.line;
        let n = ln.n;
        let (psi, pd) = (x[0], x[1]);
        let q = &x[2..];
        let (s, c) = (libm::sin(psi), libm::cos(psi));
        let m = ln.rhs(psi, pd, q, &mut out_f[2..], 0.0);
        out_f[0] = x[1];
        out_f[1] = m.psi_ddot;
        let qd = &out_f[2..];
        let h = 1e-7;
        // q row i: (∂/∂ψ, ∂/∂ψ̇) and its stencil's entries ∂q̇_i/∂q_j = w_j C (+ q′ ∂C/∂q_i at j = i)
        let row = |i: usize| -> Option<QRow<'_>> {
            let speed = ln.transport(c, q[i], pd);
            if ln.pinned(i, speed) {
                return None;
            }
            // C = v cos ψ − q ψ̇ (or v cos ψ): its partials by a difference (exact: it is linear)
            let ds_dpsid =
                (ln.transport(c, q[i], pd + h) - ln.transport(c, q[i], pd - h)) / (2.0 * h);
            let ds_dqi =
                (ln.transport(c, q[i] + h, pd) - ln.transport(c, q[i] - h, pd)) / (2.0 * h);
            let ds_dpsi = -ln.v * s;
            let w = &self.stencils[usize::from(speed < 0.0)][i];
            let slope: f64 = w.iter().map(|&(j, wj)| wj * q[j]).sum();
            Some((
                ln.v * c + slope * ds_dpsi,
                (ln.l - ln.x[i]) + slope * ds_dpsid,
                speed,
                slope * ds_dqi,
                w,
            ))
        };
        fn entries(
            i: usize,
            (_, _, speed, diag, w): QRow<'_>,
        ) -> impl Iterator<Item = (usize, f64)> + '_ {
            w.iter().filter_map(move |&(j, wj)| {
                let mut d = wj * speed;
                if j == i {
                    d += diag;
                }
                (d != 0.0).then_some((j, d))
            })
        }
        // the moment M(ψ, ψ̇, q, q̇) of (4.57): direct partials by central differences of its
        // part beyond the stiffness integral (linear in q and q̇, smooth in ψ, ψ̇), interior q_j
        // from the stiffness integral
        let stiff: f64 = (0..=n).map(|i| ln.stiffness_weight(i) * q[i]).sum();
        let (qe, qde) = ([q[0], q[n]], [qd[0], qd[n]]);
        let mom = |st: f64, ps: f64, pdv: f64, qe: [f64; 2], qde: [f64; 2]| {
            ln.moment_from_stiff(st, libm::sin(ps), libm::cos(ps), pdv, qe, qde)
        };
        let hp = 1e-6;
        let dm_dpsi =
            (mom(stiff, psi + hp, pd, qe, qde) - mom(stiff, psi - hp, pd, qe, qde)) / (2.0 * hp);
        let hv = 1e-6 * (1.0 + pd.abs());
        let dm_dpd =
            (mom(stiff, psi, pd + hv, qe, qde) - mom(stiff, psi, pd - hv, qe, qde)) / (2.0 * hv);
        let hq = 1e-6;
        let mut edge = [0.0; 2];
        let mut edge_dot = [0.0; 2];
        for (k, j) in [0, n].into_iter().enumerate() {
            let dst = ln.stiffness_weight(j) * hq;
            let (mut up, mut down) = (qe, qe);
            up[k] += hq;
            down[k] -= hq;
            edge[k] = (mom(stiff + dst, psi, pd, up, qde) - mom(stiff - dst, psi, pd, down, qde))
                / (2.0 * hq);
            let (mut up, mut down) = (qde, qde);
            up[k] += hq;
            down[k] -= hq;
            edge_dot[k] =
                (mom(stiff, psi, pd, qe, up) - mom(stiff, psi, pd, qe, down)) / (2.0 * hq);
        }
        // ∂M/∂(ψ, ψ̇, q_0..q_n) including the edges' q̇ (chain rule through the q rows 0 and n)
        let mut g = vec![0.0; n + 3];
        g[0] = dm_dpsi;
        g[1] = dm_dpd;
        g[3..n + 2].copy_from_slice(&self.stiff[1..n]);
        g[2] += edge[0];
        g[2 + n] += edge[1];
        for (k, r) in [0, n].into_iter().enumerate() {
            if let Some(rw) = row(r) {
                g[0] += edge_dot[k] * rw.0;
                g[1] += edge_dot[k] * rw.1;
                for (j, d) in entries(r, rw) {
                    g[2 + j] += edge_dot[k] * d;
                }
            }
        }
        let t = &self.cfg.tyre;
        let ja = t.inertia_kgm2;
        g[0] += t.torsional_stiffness_nm_per_rad;
        g[1] += t.torsional_damping_nms_per_rad;
        out.clear();
        out.push(1, 1.0);
        out.end_row();
        for (j, gj) in g.iter().enumerate() {
            out.push(j, -gj / ja);
        }
        out.end_row();
        for i in 0..=n {
            if let Some(rw) = row(i) {
                out.push(0, rw.0);
                out.push(1, rw.1);
                for (j, d) in entries(i, rw) {
                    out.push(2 + j, d);
                }
            }
            out.end_row();
        }
        Ok(true)
    }

    /// The contact line's right-hand side (4.5), (4.20), (4.57) in Taylor jets
    /// ([`ContactLine::rhs_of`]): exact, the same stencils as [`Self::rhs`].
    fn directional_derivatives(
        &self,
        x: &[f64],
        u: &[f64],
        d2: &mut [f64],
        d3: &mut [f64],
    ) -> Result<bool, EvalError> {
        self.domain(x)?;
        let n = self.line.n;
        let j = Jet3::line(x, u);
        let mut qd = vec![Jet3::cst(0.0); n + 1];
        let (_, psi_ddot) = self
            .line
            .rhs_of(j[0], j[1], &j[2..], &mut qd, Jet3::cst(0.0));
        let out = std::iter::once(j[1])
            .chain(std::iter::once(psi_ddot))
            .chain(qd);
        Jet3::write_derivatives(out, d2, d3);
        Ok(true)
    }

    fn jvp(&self, x: &[f64], v: &[f64], out: &mut [f64]) -> Result<(), EvalError> {
        let mut j = SparseJacobian::default();
        self.sparse_jacobian(x, &mut j)?;
        j.mul(v, out);
        Ok(())
    }

    /// Pure rolling is odd in the whole state: the transport speed C = v cos ψ − q ψ̇ of (4.5)
    /// and the inflow condition are even, the slopes, q̇ and the moment (4.57) odd; so S = −I.
    fn symmetry(&self) -> Option<Vec<f64>> {
        Some(vec![-1.0; self.dim()])
    }

    /// [`Self::state_scale`] with the n + 1 nodes' q each scaled by √((n + 1)/21): their part of
    /// a branch's arclength is then the mean square of q(x) over the patch, weighted as the
    /// nodes of mesh 20 weigh it, at every mesh (with the plain node scale it grew as √n, and
    /// the Fig 5.23 row's branch took 185, 250 and 383 points at mesh 20, 40 and 100; now
    /// about 185 at each).
    fn arclength_scale(&self) -> Vec<f64> {
        let nodes = (self.line.n + 1) as f64;
        let mut s = self.state_scale();
        let w = (nodes / (ARCLENGTH_REFERENCE_MESH + 1) as f64).sqrt();
        s.iter_mut().skip(2).for_each(|v| *v *= w);
        s
    }

    /// ψ ~ 0.1 rad, ψ̇ ~ 2π·2 Hz·0.1 rad, q ~ a/2 (the cycles of Fig 4.15).
    fn state_scale(&self) -> Vec<f64> {
        let a = self.cfg.tyre.half_contact_m;
        let mut s = vec![0.5 * a; self.dim()];
        s[0] = 0.1;
        s[1] = 1.0;
        s
    }
}

impl Family for TyreFamily {
    fn param_names(&self) -> &'static [&'static str] {
        &NAMES
    }

    fn param(&self, i: usize) -> f64 {
        let t = &self.cfg.tyre;
        match i {
            param::V => t.speed_m_per_s,
            param::L => t.caster_m,
            param::B => t.damping_ns_per_m2,
            param::KT => t.torsional_stiffness_nm_per_rad,
            param::BT => t.torsional_damping_nms_per_rad,
            _ => f64::NAN,
        }
    }

    fn set_param(&mut self, i: usize, value: f64) -> Result<(), EvalError> {
        self.check(i, value)?;
        let mut cfg = self.cfg;
        let t = &mut cfg.tyre;
        match i {
            param::V => t.speed_m_per_s = value,
            param::L => t.caster_m = value,
            param::B => t.damping_ns_per_m2 = value,
            param::KT => t.torsional_stiffness_nm_per_rad = value,
            _ => t.torsional_damping_nms_per_rad = value,
        }
        *self = TyreFamily::new(&cfg)?;
        Ok(())
    }

    fn param_scale(&self, i: usize) -> f64 {
        let t = &self.cfg.tyre;
        match i {
            param::V => t.speed_m_per_s.abs().max(0.1),
            param::L => t.half_contact_m,
            _ => self.param(i).abs().max(1e-3),
        }
    }
}

/// Branch settings for the tyre in parameter `param` over `range`: a tighter integrator than the
/// rigid wheel's (rtol 1e-8: the folds of the Fig 5.23 row move by ≤ 2e-5 m/s from rtol 1e-9's,
/// against 1e-3 between meshes 40 and 100) and start and corrector tolerances of the shots'
/// accuracy. The shots run on the dominant subspace (Newton–Picard, [`super::dominant`]) on
/// frozen steps ([`super::flow::StepSchedule`]), so Newton converges to rounding and the branch
/// never stalls on the integrator's jitter (it did at mesh 100 near A_ψ ≈ 0.6 rad before).
pub fn branch_settings(param: usize, range: (f64, f64)) -> super::BranchSettings {
    let mut s = super::BranchSettings::new(param, range);
    s.flow = super::FlowSettings {
        rtol: 1e-8,
        atol: 1e-11,
        tangent_rtol: super::flow::TANGENT_RTOL,
        max_steps: 200_000,
        variational: super::dominant::Variational::Auto,
    };
    s.start_tol = 1e-5;
    // the corrector's tolerance (scaled): the parameter to ~1e-6 m/s. (Before the steps were
    // frozen, a shot's residual had a floor of ~1e-6 and at 1e-6 the rig's branches stalled.)
    s.arclength.newton.tol = 1e-5;
    s.max_points = 100;
    s
}

/// The longest continuation step of [`long_branch_settings`] (scaled; the branches' default is
/// 0.08): the tyre's pure-rolling branches are flat in the parameter and grow in A_ψ, and at the
/// default step 40 points reach only A_ψ ≈ 0.2 rad.
pub const LONG_BRANCH_H_MAX: f64 = 0.5;
/// A_ψ beyond which [`long_branch_settings`] end a branch [rad] (the contact line's geometry holds
/// to |ψ| < π/2).
pub const LONG_BRANCH_AMPLITUDE_MAX_RAD: f64 = 1.0;

/// [`branch_settings`] for following a branch through its folds to large orbits: steps up to
/// [`LONG_BRANCH_H_MAX`], at most `max_points` points, A_ψ ≤ [`LONG_BRANCH_AMPLITUDE_MAX_RAD`].
/// The CLI's `cycles --continue`, the page's orbit branches and the chart senses' branch scans
/// use it.
pub fn long_branch_settings(
    param: usize,
    range: (f64, f64),
    max_points: usize,
) -> super::BranchSettings {
    let mut s = branch_settings(param, range);
    s.max_points = max_points.clamp(1, 5000);
    s.arclength.h_max = LONG_BRANCH_H_MAX;
    s.amplitude_max = Some((0, LONG_BRANCH_AMPLITUDE_MAX_RAD));
    s
}
