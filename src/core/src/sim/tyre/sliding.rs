//! Partial sliding of the contact line (sec. 4.9): parabolic pressure (4.90), the required lateral
//! force (4.92), the sliding velocity (4.93), the damped string (4.94) with the sliding force (4.95).
//!
//! After each rolling sub-step (every node advanced by (4.5)) the stick/slip state is updated:
//! a node whose required force exceeds the static limit, |p_req| > p_cr, starts sliding with
//! p_slide = sign(p_req) p_d. The sliding zones are then solved as tridiagonal systems of
//! `b(q − q*)/h = p_slide − k(q − σ²q″) − b(v sin ψ + (l − x) ψ̇)` — that is b v_Py = p_slide − p_req
//! from (4.92)–(4.94) — implicitly in the stiff diffusion kσ²/b (coupled), or with b/h → 0, the
//! instant relaxation of the seed's fast/slow split. Neighbouring sticking nodes hold their values
//! (continuity); a zone reaching R or L uses q′(−a) = q(−a)/σ or q′(a) = −q(a)/σ.
#![allow(clippy::needless_range_loop)] // mesh stencils read best with the node index

use super::config::{Friction, SlidingMethod};
use super::contact::ContactLine;

/// Stick/slip state of the nodes.
#[derive(Clone, Debug)]
pub struct SlipState {
    friction: Friction,
    /// Static limit p_cr(x_i) [N/m] (4.90).
    pub p_cr: Vec<f64>,
    /// Sliding force magnitude p_d(x_i) [N/m] (4.90).
    pub p_d: Vec<f64>,
    /// Direction of the sliding force (+1, −1), 0 while sticking.
    pub dir: Vec<f64>,
    /// Sliding velocity v_Py (4.93) of the last sub-step [m/s] (the jump rate for the split).
    pub v_py: Vec<f64>,
    /// Heat: ∫ p_d |v_Py| dx of the last sub-step [W].
    pub heat_w: f64,
    // Scratch for the tridiagonal solves.
    diag: Vec<f64>,
    rhs: Vec<f64>,
    lo: Vec<f64>,
    up: Vec<f64>,
    c: Vec<f64>,
    d: Vec<f64>,
    q_star: Vec<f64>,
}

impl SlipState {
    /// All nodes sticking.
    pub fn new(line: &ContactLine, friction: Friction) -> Self {
        let n = line.n + 1;
        let base = 3.0 * friction.normal_load_n / (4.0 * line.a);
        let shape: Vec<f64> = line
            .x
            .iter()
            .map(|x| (1.0 - (x / line.a).powi(2)).max(0.0))
            .collect();
        SlipState {
            friction,
            p_cr: shape
                .iter()
                .map(|s| friction.mu_static * base * s)
                .collect(),
            p_d: shape
                .iter()
                .map(|s| friction.mu_dynamic * base * s)
                .collect(),
            dir: vec![0.0; n],
            v_py: vec![0.0; n],
            heat_w: 0.0,
            diag: vec![0.0; n],
            rhs: vec![0.0; n],
            lo: vec![0.0; n],
            up: vec![0.0; n],
            c: vec![0.0; n],
            d: vec![0.0; n],
            q_star: vec![0.0; n],
        }
    }

    /// Whether node i slid in the last sub-step.
    pub fn sliding(&self, i: usize) -> bool {
        self.dir[i] != 0.0
    }

    /// Required force (4.92) at node i if it sticks, p_req = k(q − σ²q″) + b(v sin ψ + (l − x)ψ̇) [N/m].
    pub fn required_force(line: &ContactLine, q: &[f64], s: f64, psi_dot: f64, i: usize) -> f64 {
        line.k * (q[i] - line.sigma * line.sigma * line.curvature(q, i))
            + line.b * line.rolling_rate(s, psi_dot, i)
    }

    /// b∫(l − x) v_Py dx: the damping moment of the sliding points beyond rolling [N m]
    /// (coupled method only; the split's jumps carry no moment).
    pub fn slip_moment_nm(&self, line: &ContactLine) -> f64 {
        if self.friction.method == SlidingMethod::Split {
            return 0.0;
        }
        (0..=line.n)
            .map(|i| line.w[i] * (line.l - line.x[i]) * self.v_py[i])
            .sum::<f64>()
            * line.b
    }

    /// Updates stick/slip after a rolling sub-step of length h that left `q` (= q*).
    pub fn update(&mut self, line: &ContactLine, q: &mut [f64], psi: f64, psi_dot: f64, h: f64) {
        self.update_with(line, q, psi, psi_dot, h, true);
    }

    /// [`Self::update`]; `one_sweep` false grows the split's edge zones by the pass loop alone (the
    /// reference the one-sweep growth must reproduce, see the tests).
    fn update_with(
        &mut self,
        line: &ContactLine,
        q: &mut [f64],
        psi: f64,
        psi_dot: f64,
        h: f64,
        one_sweep: bool,
    ) {
        let s = libm::sin(psi);
        let n = line.n;
        self.q_star.copy_from_slice(q);
        let coupled = self.friction.method == SlidingMethod::Coupled;
        if !coupled {
            self.dir.iter_mut().for_each(|d| *d = 0.0);
        }
        // Onset: sticking nodes beyond the static limit.
        let onset = self.onset(line, q, s, psi_dot);
        if one_sweep && !coupled && self.only_edge_zones(n) {
            // With no interior zone the passes below would grow the two edge zones independently,
            // a node per pass: grow each in one sweep instead (same zones, same values). With an
            // interior zone the order of growth matters, so the passes keep it.
            self.grow_from_rear(line, q, s, psi_dot);
            self.grow_from_front(line, q, s, psi_dot);
        }
        let mut changed = onset || self.dir.iter().any(|d| *d != 0.0);
        // Each pass can grow a zone by a node at either end; n + 2 passes always finish.
        for _ in 0..(n + 2) {
            if !changed {
                break;
            }
            self.solve(line, q, s, psi_dot, h, coupled);
            changed = false;
            if coupled {
                // A sliding node whose solved velocity would reverse sticks again.
                for i in 0..=n {
                    if self.dir[i] != 0.0 && (q[i] - self.q_star[i]) * self.dir[i] > 0.0 {
                        self.dir[i] = 0.0;
                        q[i] = self.q_star[i];
                        changed = true;
                    }
                }
            }
            // a solve changes p_req only next to the zones it moved
            changed |= self.onset_beside_zones(line, q, s, psi_dot);
        }
        self.heat_w = 0.0;
        for i in 0..=n {
            self.v_py[i] = if self.dir[i] != 0.0 {
                (q[i] - self.q_star[i]) / h
            } else {
                0.0
            };
            self.heat_w += line.w[i] * self.p_d[i] * self.v_py[i].abs();
        }
    }

    /// Whether every sliding node belongs to the run at R or the run at L.
    fn only_edge_zones(&self, n: usize) -> bool {
        let rear = self.dir.iter().take_while(|d| **d != 0.0).count();
        let front = self.dir.iter().rev().take_while(|d| **d != 0.0).count();
        rear + front > n || self.dir[rear..=n - front].iter().all(|d| *d == 0.0)
    }

    /// Marks sticking nodes with |p_req| > p_cr as sliding; true if any.
    fn onset(&mut self, line: &ContactLine, q: &[f64], s: f64, psi_dot: f64) -> bool {
        let mut any = false;
        for i in 0..=line.n {
            if self.dir[i] == 0.0 {
                let p = Self::required_force(line, q, s, psi_dot, i);
                if p.abs() > self.p_cr[i] {
                    self.dir[i] = if p >= 0.0 { 1.0 } else { -1.0 };
                    any = true;
                }
            }
        }
        any
    }

    /// [`Self::onset`] for the sticking nodes next to a sliding one only.
    fn onset_beside_zones(&mut self, line: &ContactLine, q: &[f64], s: f64, psi_dot: f64) -> bool {
        let n = line.n;
        let mut any = false;
        for i in 0..=n {
            if self.dir[i] != 0.0 {
                continue;
            }
            let beside = (i > 0 && self.dir[i - 1] != 0.0) || (i < n && self.dir[i + 1] != 0.0);
            if beside {
                let p = Self::required_force(line, q, s, psi_dot, i);
                if p.abs() > self.p_cr[i] {
                    self.dir[i] = if p >= 0.0 { 1.0 } else { -1.0 };
                    any = true;
                }
            }
        }
        any
    }

    /// Row j of a sliding zone, `diag q_j − left q_{j−1} − right q_{j+1} = rhs`: the discrete
    /// b(q − q*)/h + k(q − σ²q″) = p_slide − b(v sin ψ + (l − x)ψ̇), with the no-kink ghosts at R and L.
    fn row(
        &self,
        line: &ContactLine,
        j: usize,
        s: f64,
        psi_dot: f64,
        inertia: f64,
        off: f64,
    ) -> (f64, f64, f64, f64) {
        let mut diag = inertia + line.k + 2.0 * off;
        let rhs = self.dir[j] * self.p_d[j] - line.b * line.rolling_rate(s, psi_dot, j)
            + inertia * self.q_star[j];
        let (mut left, mut right) = (off, off);
        if line.sigma > 0.0 && j == 0 {
            // q′(−a) = q(−a)/σ: ghost q_{−1} = q_1 − 2dx q_0/σ.
            diag += 2.0 * off * line.dx / line.sigma;
            (left, right) = (0.0, 2.0 * off);
        }
        if line.sigma > 0.0 && j == line.n {
            // q′(a) = −q(a)/σ: ghost q_{n+1} = q_{n−1} − 2dx q_n/σ.
            diag += 2.0 * off * line.dx / line.sigma;
            (left, right) = (2.0 * off, 0.0);
        }
        (diag, left, right, rhs)
    }

    /// The split's zone at R grown in one sweep. Relaxing a zone pushes its sticking neighbour over
    /// the static limit, so [`Self::update`]'s passes would grow it a node per tridiagonal solve;
    /// here the zone [0, e] is forward-eliminated (q_r = d_r + c_r q_{r+1}), the value at its end with
    /// the neighbour held is d_e + c_e q_{e+1}, and each node added costs O(1); one back substitution
    /// at the end. The zone and the values are those the passes reach.
    fn grow_from_rear(&mut self, line: &ContactLine, q: &mut [f64], s: f64, psi_dot: f64) {
        let n = line.n;
        if self.dir[0] == 0.0 || line.sigma <= 0.0 {
            return;
        }
        let off = line.k * line.sigma * line.sigma / (line.dx * line.dx);
        let (mut c_prev, mut d_prev) = (0.0, 0.0);
        let mut r = 0;
        loop {
            let (diag, left, right, rhs) = self.row(line, r, s, psi_dot, 0.0, off);
            let lo = if r == 0 { 0.0 } else { left };
            let denom = diag - lo * c_prev;
            self.c[r] = if r < n { right / denom } else { 0.0 };
            self.d[r] = (rhs + lo * d_prev) / denom;
            (c_prev, d_prev) = (self.c[r], self.d[r]);
            if r == n {
                break;
            }
            if self.dir[r + 1] == 0.0 {
                // would the sticking neighbour hold, with this zone relaxed?
                let saved = q[r];
                q[r] = self.d[r] + self.c[r] * q[r + 1];
                let p = Self::required_force(line, q, s, psi_dot, r + 1);
                q[r] = saved;
                if p.abs() <= self.p_cr[r + 1] {
                    break;
                }
                self.dir[r + 1] = if p >= 0.0 { 1.0 } else { -1.0 };
            }
            r += 1;
        }
        let mut next = if r < n { q[r + 1] } else { 0.0 };
        for j in (0..=r).rev() {
            next = self.d[j] + self.c[j] * next;
            q[j] = next;
        }
    }

    /// The mirror of [`Self::grow_from_rear`] for the zone at L, eliminated from x = a
    /// (q_r = d_r + c_r q_{r−1}).
    fn grow_from_front(&mut self, line: &ContactLine, q: &mut [f64], s: f64, psi_dot: f64) {
        let n = line.n;
        if self.dir[n] == 0.0 || line.sigma <= 0.0 {
            return;
        }
        let off = line.k * line.sigma * line.sigma / (line.dx * line.dx);
        let (mut c_next, mut d_next) = (0.0, 0.0);
        let mut r = n;
        loop {
            let (diag, left, right, rhs) = self.row(line, r, s, psi_dot, 0.0, off);
            let up = if r == n { 0.0 } else { right };
            let denom = diag - up * c_next;
            self.c[r] = if r > 0 { left / denom } else { 0.0 };
            self.d[r] = (rhs + up * d_next) / denom;
            (c_next, d_next) = (self.c[r], self.d[r]);
            if r == 0 {
                break;
            }
            if self.dir[r - 1] == 0.0 {
                let saved = q[r];
                q[r] = self.d[r] + self.c[r] * q[r - 1];
                let p = Self::required_force(line, q, s, psi_dot, r - 1);
                q[r] = saved;
                if p.abs() <= self.p_cr[r - 1] {
                    break;
                }
                self.dir[r - 1] = if p >= 0.0 { 1.0 } else { -1.0 };
            }
            r -= 1;
        }
        let mut prev = if r > 0 { q[r - 1] } else { 0.0 };
        for j in r..=n {
            prev = self.d[j] + self.c[j] * prev;
            q[j] = prev;
        }
    }

    /// Solves every run of sliding nodes (Thomas algorithm), sticking neighbours held.
    fn solve(
        &mut self,
        line: &ContactLine,
        q: &mut [f64],
        s: f64,
        psi_dot: f64,
        h: f64,
        coupled: bool,
    ) {
        let n = line.n;
        let sg2 = line.sigma * line.sigma;
        let off = line.k * sg2 / (line.dx * line.dx);
        let inertia = if coupled { line.b / h } else { 0.0 };
        let mut i = 0;
        while i <= n {
            if self.dir[i] == 0.0 {
                i += 1;
                continue;
            }
            let start = i;
            while i <= n && self.dir[i] != 0.0 {
                i += 1;
            }
            let end = i - 1;
            // Rows start..=end: diag q_j − lo q_{j−1} − up q_{j+1} = rhs; neighbours outside the
            // run are sticking and go to the right-hand side.
            let m = end - start + 1;
            self.lo[..m].fill(0.0);
            self.up[..m].fill(0.0);
            for (r, j) in (start..=end).enumerate() {
                let (diag, left, right, rhs) = self.row(line, j, s, psi_dot, inertia, off);
                self.diag[r] = diag;
                self.rhs[r] = rhs;
                if j > start {
                    self.lo[r] = left;
                } else if j > 0 {
                    self.rhs[r] += left * q[j - 1];
                }
                if j < end {
                    self.up[r] = right;
                } else if j < n {
                    self.rhs[r] += right * q[j + 1];
                }
            }
            // Thomas algorithm: q_r = d_r + c_r q_{r+1}.
            let (lo, up) = (&self.lo[..m], &self.up[..m]);
            let (c, d) = (&mut self.c[..m], &mut self.d[..m]);
            for r in 0..m {
                let (c_prev, d_prev) = if r == 0 {
                    (0.0, 0.0)
                } else {
                    (c[r - 1], d[r - 1])
                };
                let denom = self.diag[r] - lo[r] * c_prev;
                c[r] = up[r] / denom;
                d[r] = (self.rhs[r] + lo[r] * d_prev) / denom;
            }
            let mut next = 0.0;
            for r in (0..m).rev() {
                next = d[r] + c[r] * next;
                q[start + r] = next;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets::Presets;
    use crate::sim::tyre::TyreSimConfig;

    /// The claim of [`SlipState::grow_from_rear`]: growing the split's edge zones in one sweep
    /// gives the zones and the values the pass loop (a node per tridiagonal solve) reaches.
    #[test]
    fn one_sweep_edge_zone_growth_equals_the_pass_loop() {
        let Some(a) = Presets::get().tyre("A") else {
            panic!("preset A")
        };
        let cfg = TyreSimConfig {
            friction: Some(Friction::fig_4_17()),
            ..TyreSimConfig::new(a.tyre)
        };
        let line = ContactLine::new(&cfg);
        let n = line.n;
        let mut grown_cases = 0;
        for (psi, psi_dot, amp) in [
            (0.0, 3.0, 0.0),
            (0.05, -4.0, 0.002),
            (-0.1, 6.0, -0.004),
            (0.2, 1.5, 0.01),
        ] {
            // a smooth deformation, largest towards the rear edge
            let q0: Vec<f64> = line
                .x
                .iter()
                .map(|x| amp * (1.0 - x / line.a) * 0.5)
                .collect();
            let mut fresh = SlipState::new(&line, Friction::fig_4_17());
            let onset = {
                let mut probe = fresh.clone();
                probe.onset(&line, &q0, libm::sin(psi), psi_dot);
                (
                    probe.dir.iter().filter(|d| **d != 0.0).count(),
                    probe.only_edge_zones(n),
                )
            };
            let (mut q1, mut q2) = (q0.clone(), q0.clone());
            let mut passes = fresh.clone();
            fresh.update_with(&line, &mut q1, psi, psi_dot, 1e-4, true);
            passes.update_with(&line, &mut q2, psi, psi_dot, 1e-4, false);
            assert_eq!(fresh.dir, passes.dir, "zones at ψ = {psi}, ψ̇ = {psi_dot}");
            for (i, (x, y)) in q1.iter().zip(&q2).enumerate() {
                assert!(
                    (x - y).abs() <= 1e-12 * (1.0 + y.abs()) * 1e-3,
                    "node {i}: sweep {x} vs passes {y}"
                );
            }
            let slid = fresh.dir.iter().filter(|d| **d != 0.0).count();
            if onset.1 && slid > onset.0 {
                grown_cases += 1;
            }
        }
        // the comparison covers zones that actually grew beyond their onset
        assert!(grown_cases >= 2, "only {grown_cases} cases grew a zone");
    }
}
