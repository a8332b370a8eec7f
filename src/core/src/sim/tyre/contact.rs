//! The contact line on a fixed mesh over the patch [−a, a] and the equations of pure rolling:
//! the kinematic PDE (4.5) for q(x, t), its boundary condition (4.29)/(4.30) or (4.26), and the
//! caster's equation (4.20) with the tyre moment written out as in (4.57).
//!
//! (4.5) is transport at speed `C = v cos ψ − q ψ̇` towards −x with a source `v sin ψ + (l − x) ψ̇`.
//! q′ is taken upwind in the local direction of C with a third-order upwind-biased stencil (second
//! order, purely upstream, at the outflow edge), so the method of lines has little numerical
//! diffusion; the inflow edge gets the no-kink condition q′ = ∓q/σ (string) or q = 0 (brush).
//! sin, cos and exp come from `libm`, so native and wasm runs give the same bits.
#![allow(clippy::needless_range_loop)] // mesh stencils read best with the node index

use super::config::{ContactModel, Reversal, TailTransport, TyreSimConfig};
use crate::num::Real;

/// Geometry, parameters and mesh of one simulation (immutable while it runs).
#[derive(Clone, Debug)]
pub struct ContactLine {
    /// Speed v [m/s].
    pub v: f64,
    /// Caster l [m].
    pub l: f64,
    /// Half contact length a [m].
    pub a: f64,
    /// Stiffness k [N/m²].
    pub k: f64,
    /// Damping b [N s/m²].
    pub b: f64,
    /// Relaxation length σ [m] (0 for the brush).
    pub sigma: f64,
    /// J_A [kg m²].
    pub inertia: f64,
    /// k_t [N m/rad].
    pub kt: f64,
    /// b_t [N m s/rad].
    pub bt: f64,
    /// Brush or string.
    pub contact: ContactModel,
    /// Tail ẋ option.
    pub tails: TailTransport,
    /// Transport-reversal option.
    pub reversal: Reversal,
    /// Intervals.
    pub n: usize,
    /// Mesh spacing [m].
    pub dx: f64,
    /// Node positions x_i = −a + i dx [m].
    pub x: Vec<f64>,
    /// Composite Simpson weights on the nodes [m].
    pub w: Vec<f64>,
    /// e^{−dx/σ}: one mesh step into a tail.
    tail_decay: f64,
}

/// The right-hand side's outputs besides q̇.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Moments {
    /// Tyre moment about the king pin, M_R + M_P + M_L of (4.57) [N m].
    pub tyre_nm: f64,
    /// ψ̈ of (4.20) [rad/s²].
    pub psi_ddot: f64,
}

impl ContactLine {
    /// Builds the mesh for a validated configuration.
    pub fn new(cfg: &TyreSimConfig) -> Self {
        let t = &cfg.tyre;
        let n = cfg.mesh;
        let a = t.half_contact_m;
        let dx = 2.0 * a / n as f64;
        let x: Vec<f64> = (0..=n).map(|i| -a + i as f64 * dx).collect();
        let w = (0..=n)
            .map(|i| {
                let f = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                f * dx / 3.0
            })
            .collect();
        let sigma = match cfg.contact {
            ContactModel::Brush => 0.0,
            ContactModel::String => t.relaxation_m,
        };
        ContactLine {
            v: t.speed_m_per_s,
            l: t.caster_m,
            a,
            k: t.stiffness_n_per_m2,
            b: t.damping_ns_per_m2,
            sigma,
            inertia: t.inertia_kgm2,
            kt: t.torsional_stiffness_nm_per_rad,
            bt: t.torsional_damping_nms_per_rad,
            contact: cfg.contact,
            tails: cfg.tails,
            reversal: cfg.reversal,
            n,
            dx,
            x,
            w,
            tail_decay: if sigma > 0.0 {
                libm::exp(-dx / sigma)
            } else {
                0.0
            },
        }
    }

    /// Transport speed C at node i (4.5): points move towards −x when C > 0.
    pub fn transport(&self, cos_psi: f64, q: f64, psi_dot: f64) -> f64 {
        self.transport_of(cos_psi, q, psi_dot)
    }

    /// [`Self::transport`] over any [`Real`].
    fn transport_of<T: Real>(&self, cos_psi: T, q: T, psi_dot: T) -> T {
        match self.reversal {
            Reversal::InflowEdge => T::cst(self.v) * cos_psi - q * psi_dot,
            Reversal::RimSpeed => T::cst(self.v) * cos_psi,
        }
    }

    /// q at node j, extended one or two nodes beyond the patch: the tail (4.28) for the string,
    /// linear extrapolation for the brush (used only on the inflow side).
    fn ghost<T: Real>(&self, q: &[T], j: isize) -> T {
        let n = self.n as isize;
        if (0..=n).contains(&j) {
            return q[j as usize];
        }
        let (edge, inner, steps) = if j > n {
            (q[self.n], q[self.n - 1], j - n)
        } else {
            (q[0], q[1], -j)
        };
        match self.contact {
            ContactModel::String => {
                let decay = T::cst(self.tail_decay);
                if steps == 1 {
                    edge * decay
                } else {
                    edge * decay * decay
                }
            }
            ContactModel::Brush => edge + T::cst(steps as f64) * (edge - inner),
        }
    }

    /// Whether node i is the brush's inflow edge, held at q = 0 (4.26).
    pub fn pinned(&self, i: usize, speed: f64) -> bool {
        self.contact == ContactModel::Brush
            && ((i == self.n && speed >= 0.0) || (i == 0 && speed < 0.0))
    }

    /// Upwind q′ at node i for transport speed `speed` (see the module docs).
    pub fn slope(&self, q: &[f64], i: usize, speed: f64) -> f64 {
        self.slope_of(q, i, speed)
    }

    /// [`Self::slope`] over any [`Real`] (the stencil is chosen by the sign of `speed`'s value).
    fn slope_of<T: Real>(&self, q: &[T], i: usize, speed: f64) -> T {
        let (n, dx) = (self.n, self.dx);
        let g = |j: isize| self.ghost(q, j);
        let k = T::cst;
        let ii = i as isize;
        if speed >= 0.0 {
            // Upstream is +x; L is the inflow edge.
            if i == n {
                return match self.contact {
                    ContactModel::String => -q[n] / k(self.sigma),
                    ContactModel::Brush => (q[n] - q[n - 1]) / k(dx),
                };
            }
            if i == 0 {
                return (k(-3.0) * q[0] + k(4.0) * q[1] - q[2]) / k(2.0 * dx);
            }
            (k(-2.0) * g(ii - 1) - k(3.0) * g(ii) + k(6.0) * g(ii + 1) - g(ii + 2)) / k(6.0 * dx)
        } else {
            // Reversed: upstream is −x; R is the inflow edge.
            if i == 0 {
                return match self.contact {
                    ContactModel::String => q[0] / k(self.sigma),
                    ContactModel::Brush => (q[1] - q[0]) / k(dx),
                };
            }
            if i == n {
                return (k(3.0) * q[n] - k(4.0) * q[n - 1] + q[n - 2]) / k(2.0 * dx);
            }
            (k(2.0) * g(ii + 1) + k(3.0) * g(ii) - k(6.0) * g(ii - 1) + g(ii - 2)) / k(6.0 * dx)
        }
    }

    /// q″ at node i by central differences, the tails (4.28) beyond the patch: at an edge with a
    /// kink this is the kink's concentrated force spread over one cell.
    pub fn curvature(&self, q: &[f64], i: usize) -> f64 {
        let ii = i as isize;
        (self.ghost(q, ii - 1) - 2.0 * q[i] + self.ghost(q, ii + 1)) / (self.dx * self.dx)
    }

    /// The rolling source of (4.4)/(4.5): dq/dt of a sticking point, v sin ψ + (l − x) ψ̇ [m/s].
    pub fn rolling_rate(&self, sin_psi: f64, psi_dot: f64, i: usize) -> f64 {
        self.rolling_rate_of(sin_psi, psi_dot, i)
    }

    fn rolling_rate_of<T: Real>(&self, sin_psi: T, psi_dot: T, i: usize) -> T {
        T::cst(self.v) * sin_psi + T::cst(self.l - self.x[i]) * psi_dot
    }

    /// q̇ on the nodes by (4.5) with the inflow condition, and ψ̈ by (4.20)/(4.57).
    /// `slip_moment_nm` is b∫(l − x) v_Py dx of sliding points (coupled sliding), else 0.
    pub fn rhs(
        &self,
        psi: f64,
        psi_dot: f64,
        q: &[f64],
        q_dot: &mut [f64],
        slip_moment_nm: f64,
    ) -> Moments {
        let (tyre_nm, psi_ddot) = self.rhs_of(psi, psi_dot, q, q_dot, slip_moment_nm);
        Moments { tyre_nm, psi_ddot }
    }

    /// [`Self::rhs`] over any [`Real`]: (tyre moment, ψ̈), q̇ into `q_dot`. In `f64` the same
    /// operations as ever (so the same bits); in [`crate::num::Jet3`] it gives the field's exact
    /// directional derivatives for the Hopf normal form. The upwind stencils and the brush's
    /// pinned edge are chosen by the value of the transport speed.
    pub fn rhs_of<T: Real>(
        &self,
        psi: T,
        psi_dot: T,
        q: &[T],
        q_dot: &mut [T],
        slip_moment_nm: T,
    ) -> (T, T) {
        let (s, c) = (psi.sin(), psi.cos());
        for i in 0..=self.n {
            let speed = self.transport_of(c, q[i], psi_dot);
            q_dot[i] = if self.pinned(i, speed.value()) {
                T::cst(0.0)
            } else {
                self.rolling_rate_of(s, psi_dot, i) + self.slope_of(q, i, speed.value()) * speed
            };
        }
        let tyre_nm = self.moment_of(s, c, psi_dot, q, q_dot) + slip_moment_nm;
        let psi_ddot =
            (T::cst(-self.kt) * psi - T::cst(self.bt) * psi_dot - tyre_nm) / T::cst(self.inertia);
        (tyre_nm, psi_ddot)
    }

    /// M_R + M_P + M_L of (4.57) (brush: M_P only) [N m].
    pub fn moment(&self, s: f64, c: f64, psi_dot: f64, q: &[f64], q_dot: &[f64]) -> f64 {
        self.moment_of(s, c, psi_dot, q, q_dot)
    }

    /// [`Self::moment`] over any [`Real`].
    fn moment_of<T: Real>(&self, s: T, c: T, psi_dot: T, q: &[T], q_dot: &[T]) -> T {
        let r = T::cst;
        // summed from −0.0 as `Iterator::sum` of f64 does, so the f64 bits are unchanged
        let mut stiff = r(-0.0);
        for i in 0..=self.n {
            stiff = stiff + r(self.w[i] * (self.l - self.x[i])) * q[i];
        }
        self.moment_from_stiff_of(
            stiff,
            s,
            c,
            psi_dot,
            [q[0], q[self.n]],
            [q_dot[0], q_dot[self.n]],
        )
    }

    /// The weight of q_i in the stiffness integral ∫(l − x) q dx of (4.57) (quadrature).
    pub fn stiffness_weight(&self, i: usize) -> f64 {
        self.w[i] * (self.l - self.x[i])
    }

    /// [`Self::moment`] given its stiffness integral Σ w_i (l − x_i) q_i: the rest of (4.57)
    /// depends only on ψ, ψ̇ and the edges' q (rear, front) and q̇ (so the moment's partials in
    /// ψ, ψ̇ and the edges cost O(1) each, not a pass over the mesh).
    pub fn moment_from_stiff(
        &self,
        stiff: f64,
        s: f64,
        c: f64,
        psi_dot: f64,
        q_edges: [f64; 2],
        q_dot_edges: [f64; 2],
    ) -> f64 {
        self.moment_from_stiff_of(stiff, s, c, psi_dot, q_edges, q_dot_edges)
    }

    fn moment_from_stiff_of<T: Real>(
        &self,
        stiff: T,
        s: T,
        c: T,
        psi_dot: T,
        [q_r, q_l]: [T; 2],
        [qd_r, qd_l]: [T; 2],
    ) -> T {
        let (a, l, v, k, b) = (self.a, self.l, self.v, self.k, self.b);
        let r = T::cst;
        let m_p = r(k) * stiff
            + r(b)
                * (r(2.0 * a * l * v) * s + r(2.0 * a * l * l + 2.0 * a.powi(3) / 3.0) * psi_dot);
        if self.contact == ContactModel::Brush {
            return m_p;
        }
        let sg = self.sigma;
        let (xdot_r, xdot_l) = match self.tails {
            TailTransport::Rim | TailTransport::TailLocal => (r(-v) * c, r(-v) * c),
            TailTransport::Edge => (r(-v) * c + q_r * psi_dot, r(-v) * c + q_l * psi_dot),
            TailTransport::Straight => (r(-v), r(-v)),
        };
        let mut m_r = r(sg * (l + a + sg)) * (r(k) * q_r + r(b) * (qd_r + q_r * xdot_r / r(sg)));
        let mut m_l = r(sg * (l - a - sg)) * (r(k) * q_l + r(b) * (qd_l - q_l * xdot_l / r(sg)));
        if self.tails == TailTransport::TailLocal {
            m_l = m_l - r(b) * q_l * q_l * psi_dot * r(l - a - sg / 2.0) / r(2.0);
            m_r = m_r + r(b) * q_r * q_r * psi_dot * r(l + a + sg / 2.0) / r(2.0);
        }
        m_r + m_p + m_l
    }

    /// q(x) anywhere: linear between nodes in the patch, the tails (4.28) outside (0 for the brush).
    pub fn deformation_at(&self, q: &[f64], x: f64) -> f64 {
        if x >= self.a {
            return if self.sigma > 0.0 {
                q[self.n] * libm::exp(-(x - self.a) / self.sigma)
            } else {
                0.0
            };
        }
        if x <= -self.a {
            return if self.sigma > 0.0 {
                q[0] * libm::exp((x + self.a) / self.sigma)
            } else {
                0.0
            };
        }
        let f = (x + self.a) / self.dx;
        let i = (f.floor() as usize).min(self.n - 1);
        let r = f - i as f64;
        q[i] * (1.0 - r) + q[i + 1] * r
    }

    /// Elastic energy of the string, ½k∫(q² + σ²q′²) dx over patch and tails [J] (brush: ½k∫q²).
    pub fn elastic_energy_j(&self, q: &[f64]) -> f64 {
        let mut e = 0.0;
        for i in 0..=self.n {
            e += self.w[i] * q[i] * q[i];
        }
        if self.sigma > 0.0 {
            let s2 = self.sigma * self.sigma;
            for i in 0..self.n {
                let d = (q[i + 1] - q[i]) / self.dx;
                e += self.dx * s2 * d * d;
            }
            e += self.sigma * (q[0] * q[0] + q[self.n] * q[self.n]);
        }
        0.5 * self.k * e
    }

    /// Largest |q′| in the patch (central differences) and where [m].
    pub fn steepest(&self, q: &[f64]) -> (f64, f64) {
        let mut best = (0.0f64, self.x[0]);
        for i in 0..self.n {
            let d = ((q[i + 1] - q[i]) / self.dx).abs();
            if d > best.0 || d.is_nan() {
                best = (d, 0.5 * (self.x[i] + self.x[i + 1]));
            }
        }
        best
    }
}
