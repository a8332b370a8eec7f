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

/// One q row of the Jacobian: ∂/∂ψ, ∂/∂ψ̇ and the (node, ∂/∂q_node) entries.
type Row = (f64, f64, Vec<(usize, f64)>);

/// The tyre's pure-rolling field at one parameter point.
#[derive(Clone, Debug)]
pub struct TyreFamily {
    cfg: TyreSimConfig,
    line: ContactLine,
    /// ∂M/∂q_j of (4.57) at interior nodes: the stiffness integral k ∫(l − x) q dx, independent
    /// of the state (measured once from the moment itself).
    stiff: Vec<f64>,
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
        Ok(TyreFamily { cfg, line, stiff })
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
        self.domain(x)?;
        let ln = &self.line;
        let n = ln.n;
        let (psi, pd) = (x[0], x[1]);
        let q = &x[2..];
        let (s, c) = (libm::sin(psi), libm::cos(psi));
        let mut qd = vec![0.0; n + 1];
        ln.rhs(psi, pd, q, &mut qd, 0.0);
        // the q rows: (∂/∂ψ, ∂/∂ψ̇, [(j, ∂/∂q_j)])
        let mut unit = vec![0.0; n + 1];
        let mut rows: Vec<Row> = Vec::with_capacity(n + 1);
        let h = 1e-7;
        for i in 0..=n {
            let speed = ln.transport(c, q[i], pd);
            if ln.pinned(i, speed) {
                rows.push((0.0, 0.0, Vec::new()));
                continue;
            }
            // C = v cos ψ − q ψ̇ (or v cos ψ): its partials by a difference (exact: it is linear)
            let ds_dpsid =
                (ln.transport(c, q[i], pd + h) - ln.transport(c, q[i], pd - h)) / (2.0 * h);
            let ds_dqi =
                (ln.transport(c, q[i] + h, pd) - ln.transport(c, q[i] - h, pd)) / (2.0 * h);
            let ds_dpsi = -ln.v * s;
            let slope = ln.slope(q, i, speed);
            let mut cols: Vec<(usize, f64)> = Vec::with_capacity(8);
            let lo = i.saturating_sub(2);
            let hi = (i + 2).min(n);
            let mut cand: Vec<usize> = (lo..=hi).collect();
            for e in [0, 1, n - 1, n] {
                if !cand.contains(&e) {
                    cand.push(e);
                }
            }
            for j in cand {
                unit[j] = 1.0;
                let mut d = ln.slope(&unit, i, speed) * speed;
                unit[j] = 0.0;
                if j == i {
                    d += slope * ds_dqi;
                }
                if d != 0.0 {
                    cols.push((j, d));
                }
            }
            cols.sort_by_key(|e| e.0);
            rows.push((
                ln.v * c + slope * ds_dpsi,
                (ln.l - ln.x[i]) + slope * ds_dpsid,
                cols,
            ));
        }
        // the moment M(ψ, ψ̇, q, q̇) of (4.57): direct partials by central differences (it is
        // linear in q and q̇, smooth in ψ, ψ̇), interior q_j from the stiffness integral
        let mom = |ps: f64, pdv: f64, qq: &[f64], qdd: &[f64]| {
            ln.moment(libm::sin(ps), libm::cos(ps), pdv, qq, qdd)
        };
        let hp = 1e-6;
        let dm_dpsi = (mom(psi + hp, pd, q, &qd) - mom(psi - hp, pd, q, &qd)) / (2.0 * hp);
        let hv = 1e-6 * (1.0 + pd.abs());
        let dm_dpd = (mom(psi, pd + hv, q, &qd) - mom(psi, pd - hv, q, &qd)) / (2.0 * hv);
        let mut qq = q.to_vec();
        let mut qdd = qd.clone();
        let hq = 1e-6;
        let mut edge = [0.0; 2];
        let mut edge_dot = [0.0; 2];
        for (k, j) in [0, n].into_iter().enumerate() {
            qq[j] = q[j] + hq;
            let a = mom(psi, pd, &qq, &qd);
            qq[j] = q[j] - hq;
            let b = mom(psi, pd, &qq, &qd);
            qq[j] = q[j];
            edge[k] = (a - b) / (2.0 * hq);
            qdd[j] = qd[j] + hq;
            let a = mom(psi, pd, q, &qdd);
            qdd[j] = qd[j] - hq;
            let b = mom(psi, pd, q, &qdd);
            qdd[j] = qd[j];
            edge_dot[k] = (a - b) / (2.0 * hq);
        }
        // ∂M/∂(ψ, ψ̇, q_0..q_n) including the edges' q̇ (chain rule through the q rows 0 and n)
        let mut g = vec![0.0; n + 3];
        g[0] = dm_dpsi;
        g[1] = dm_dpd;
        g[3..n + 2].copy_from_slice(&self.stiff[1..n]);
        g[2] += edge[0];
        g[2 + n] += edge[1];
        for (k, r) in [0, n].into_iter().enumerate() {
            let (a, b, cols) = &rows[r];
            g[0] += edge_dot[k] * a;
            g[1] += edge_dot[k] * b;
            for &(j, d) in cols {
                g[2 + j] += edge_dot[k] * d;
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
        for (a, b, cols) in rows {
            out.push(0, a);
            out.push(1, b);
            for (j, d) in cols {
                out.push(2 + j, d);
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

/// Branch settings for the tyre in parameter `param` over `range`: a tighter integrator (shots of
/// n ≈ 100 components carry more integration noise than the rigid wheel's three) and start and
/// corrector tolerances above that noise.
pub fn branch_settings(param: usize, range: (f64, f64)) -> super::BranchSettings {
    let mut s = super::BranchSettings::new(param, range);
    s.flow = super::FlowSettings {
        rtol: 1e-9,
        atol: 1e-12,
        tangent_rtol: super::flow::TANGENT_RTOL,
        max_steps: 200_000,
    };
    s.start_tol = 1e-5;
    // the corrector's tolerance above that noise as well: at 1e-6 the rig's branches (mesh 40,
    // l = 0.3 m) stall past their first fold, where the residual floor of a shot is ~1e-6 and the
    // step falls to 1e-5 after seconds of retries; at 1e-5 they pass it (the fold moves by 4e-6 m/s)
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
