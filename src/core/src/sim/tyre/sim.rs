//! [`TyreSim`]: the caster with an elastic tyre, pure rolling (4.20) or partially sliding (sec. 4.9),
//! stepped by SSP-RK3 (Shu–Osher) with CFL-limited sub-steps inside a fixed macro step.
#![allow(clippy::needless_range_loop)] // mesh stencils read best with the node index

use super::config::TyreSimConfig;
use super::contact::ContactLine;
use super::sliding::SlipState;
use crate::sim::{Divergence, SimError, Status};

/// Courant number of the sub-steps (SSP-RK3 with the third-order upwind stencil is stable to ≈ 1.6).
const COURANT: f64 = 0.8;
/// Most sub-steps in one macro step before the run is stopped.
const MAX_SUBSTEPS: usize = 20_000;
/// |dq/dx| beyond which the contact line counts as near-vertical (the seed's solver stops there, case E).
pub const SLOPE_LIMIT: f64 = 20.0;
/// Thresholds of a settled (stationary) state: |ψ̇| [rad/s], |ψ̈| [rad/s²], max |q̇| [m/s].
const SETTLED: (f64, f64, f64) = (1e-7, 1e-6, 1e-8);

/// A running simulation of the caster with an elastic tyre.
#[derive(Clone, Debug)]
pub struct TyreSim {
    cfg: TyreSimConfig,
    line: ContactLine,
    slip: Option<SlipState>,
    t: f64,
    psi: f64,
    psi_dot: f64,
    q: Vec<f64>,
    q_dot: Vec<f64>,
    psi_ddot: f64,
    tyre_moment_nm: f64,
    status: Status,
    steps: u64,
    substeps: u64,
    /// Work of the tyre moment on the caster, −∫Mψ̇ dt [J].
    work_tyre_j: f64,
    /// Work of the shimmy damper, −∫b_t ψ̇² dt [J].
    work_damper_j: f64,
    /// Heat of sliding ∫∫ p_d |v_Py| dx dt [J].
    heat_j: f64,
    energy0_j: f64,
    // RK3 stage buffers.
    q1: Vec<f64>,
    q2: Vec<f64>,
    k: Vec<f64>,
}

impl TyreSim {
    /// Starts from q(x, 0) = 0, ψ(0), ψ̇(0) of the configuration; rejects invalid parameters.
    pub fn new(cfg: TyreSimConfig) -> Result<Self, SimError> {
        cfg.validate()?;
        let line = ContactLine::new(&cfg);
        let n = line.n + 1;
        let slip = cfg.friction.map(|f| SlipState::new(&line, f));
        let mut sim = TyreSim {
            cfg,
            line,
            slip,
            t: 0.0,
            psi: cfg.psi0_rad,
            psi_dot: cfg.psi_dot0_rad_per_s,
            q: vec![0.0; n],
            q_dot: vec![0.0; n],
            psi_ddot: 0.0,
            tyre_moment_nm: 0.0,
            status: Status::Running,
            steps: 0,
            substeps: 0,
            work_tyre_j: 0.0,
            work_damper_j: 0.0,
            heat_j: 0.0,
            energy0_j: 0.0,
            q1: vec![0.0; n],
            q2: vec![0.0; n],
            k: vec![0.0; n],
        };
        sim.refresh();
        sim.energy0_j = sim.mechanical_energy_j();
        Ok(sim)
    }

    /// A new run at other parameters (e.g. the next speed of a sweep) that starts from this run's
    /// end state: ψ, ψ̇ and the contact line q carried over, the stick/slip state fresh (all
    /// sticking), time, step counts and the work and heat accounts from zero. The mesh (`mesh`, a)
    /// must be the same; `tyre` and the friction are validated as by [`Self::new`].
    pub fn restart_at(&self, cfg: TyreSimConfig) -> Result<Self, SimError> {
        if cfg.mesh != self.cfg.mesh || cfg.tyre.half_contact_m != self.cfg.tyre.half_contact_m {
            return Err(SimError(format!(
                "a restart keeps the mesh: {} intervals on a = {} m, not {} on {} m",
                self.cfg.mesh, self.cfg.tyre.half_contact_m, cfg.mesh, cfg.tyre.half_contact_m
            )));
        }
        TyreSim::from_state(cfg, self.psi, self.psi_dot, &self.q)
    }

    /// Starts from the state (ψ, ψ̇, the contact line's nodes q), e.g. a point of a periodic orbit
    /// (the orbit layer's state [ψ, ψ̇, q…], [`crate::orbit::tyre`]) scaled a little, so that a run
    /// starts just inside or just outside an unstable cycle. The stick/slip state starts fresh.
    pub fn from_state(
        cfg: TyreSimConfig,
        psi_rad: f64,
        psi_dot_rad_per_s: f64,
        q_m: &[f64],
    ) -> Result<Self, SimError> {
        let mut sim = TyreSim::new(TyreSimConfig {
            psi0_rad: psi_rad,
            psi_dot0_rad_per_s: psi_dot_rad_per_s,
            ..cfg
        })?;
        if q_m.len() != sim.q.len() || !q_m.iter().all(|x| x.is_finite()) {
            return Err(SimError(format!(
                "a start state needs {} finite node values of q, got {}",
                sim.q.len(),
                q_m.len()
            )));
        }
        sim.q.copy_from_slice(q_m);
        sim.refresh();
        sim.energy0_j = sim.mechanical_energy_j();
        Ok(sim)
    }

    /// Recomputes q̇, ψ̈ and the moment at the current state.
    fn refresh(&mut self) {
        let slip_m = self
            .slip
            .as_ref()
            .map_or(0.0, |s| s.slip_moment_nm(&self.line));
        let m = self
            .line
            .rhs(self.psi, self.psi_dot, &self.q, &mut self.q_dot, slip_m);
        self.psi_ddot = m.psi_ddot;
        self.tyre_moment_nm = m.tyre_nm;
    }

    /// The configuration it runs.
    pub fn config(&self) -> &TyreSimConfig {
        &self.cfg
    }
    /// The mesh and parameters.
    pub fn line(&self) -> &ContactLine {
        &self.line
    }
    /// Time [s].
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Caster angle ψ [rad].
    pub fn psi_rad(&self) -> f64 {
        self.psi
    }
    /// ψ̇ [rad/s].
    pub fn psi_dot_rad_per_s(&self) -> f64 {
        self.psi_dot
    }
    /// ψ̈ [rad/s²].
    pub fn psi_ddot_rad_per_s2(&self) -> f64 {
        self.psi_ddot
    }
    /// Tyre moment about the king pin (4.57) [N m].
    pub fn tyre_moment_nm(&self) -> f64 {
        self.tyre_moment_nm
    }
    /// q on the nodes [m].
    pub fn deformation_m(&self) -> &[f64] {
        &self.q
    }
    /// q(x) including the tails (4.28) [m].
    pub fn deformation_at_m(&self, x_m: f64) -> f64 {
        self.line.deformation_at(&self.q, x_m)
    }
    /// Whether node i slid in the last sub-step (always false for pure rolling).
    pub fn sliding(&self, i: usize) -> bool {
        self.slip.as_ref().is_some_and(|s| s.sliding(i))
    }
    /// Fraction of the nodes sliding.
    pub fn sliding_fraction(&self) -> f64 {
        let n = self.q.len();
        (0..n).filter(|&i| self.sliding(i)).count() as f64 / n as f64
    }
    /// Sliding velocity v_Py (4.93) on the nodes, zeros for pure rolling [m/s].
    pub fn slip_velocity_m_per_s(&self, i: usize) -> f64 {
        self.slip.as_ref().map_or(0.0, |s| s.v_py[i])
    }
    /// Power dissipated by sliding, ∫ p_d |v_Py| dx [W] (0 for pure rolling).
    pub fn sliding_power_w(&self) -> f64 {
        self.slip.as_ref().map_or(0.0, |s| s.heat_w)
    }
    /// Heat of sliding so far [J].
    pub fn sliding_heat_j(&self) -> f64 {
        self.heat_j
    }
    /// Lateral force density on the nodes, k(q − σ²q″) + b dq/dt [N/m] (4.92).
    pub fn force_density_n_per_m(&self) -> Vec<f64> {
        let s = libm::sin(self.psi);
        (0..self.q.len())
            .map(|i| {
                SlipState::required_force(&self.line, &self.q, s, self.psi_dot, i)
                    + self.line.b * self.slip_velocity_m_per_s(i)
            })
            .collect()
    }
    /// Static limit p_cr at node i (4.90), `None` for pure rolling.
    pub fn static_limit_n_per_m(&self, i: usize) -> Option<f64> {
        self.slip.as_ref().map(|s| s.p_cr[i])
    }
    /// Status after the last step.
    pub fn status(&self) -> &Status {
        &self.status
    }
    /// Macro steps and CFL sub-steps taken.
    pub fn step_counts(&self) -> (u64, u64) {
        (self.steps, self.substeps)
    }

    /// ½J_Aψ̇² + ½k_tψ² + the string's elastic energy [J].
    pub fn mechanical_energy_j(&self) -> f64 {
        0.5 * self.line.inertia * self.psi_dot * self.psi_dot
            + 0.5 * self.line.kt * self.psi * self.psi
            + self.line.elastic_energy_j(&self.q)
    }

    /// Energy balance of the caster: ½J_Aψ̇² + ½k_tψ² now − at t = 0 − (work of the tyre moment
    /// + work of the damper). Zero up to the integration error [J].
    pub fn caster_energy_residual_j(&self) -> f64 {
        let caster =
            |psi: f64, w: f64| 0.5 * self.line.inertia * w * w + 0.5 * self.line.kt * psi * psi;
        caster(self.psi, self.psi_dot)
            - caster(self.cfg.psi0_rad, self.cfg.psi_dot0_rad_per_s)
            - self.work_tyre_j
            - self.work_damper_j
    }

    /// Largest kick accepted [rad/s].
    pub const MAX_KICK_RAD_PER_S: f64 = 100.0;

    /// Adds an angular-speed impulse Δψ̇ ("kick") [rad/s]. A settled run starts running again; a
    /// diverged run stays stopped until it is rebuilt (reset), and a non-finite or larger than
    /// [`Self::MAX_KICK_RAD_PER_S`] kick is refused: both are errors, nothing is changed.
    pub fn kick(&mut self, delta_psi_dot_rad_per_s: f64) -> Result<(), SimError> {
        if let Status::Diverged { reason, t } = &self.status {
            return Err(SimError(format!(
                "the run diverged at t = {t:.4} s ({reason}): reset it before kicking"
            )));
        }
        if !(delta_psi_dot_rad_per_s.is_finite()
            && delta_psi_dot_rad_per_s.abs() <= Self::MAX_KICK_RAD_PER_S)
        {
            return Err(SimError(format!(
                "kick Δ(dψ/dt) = {delta_psi_dot_rad_per_s} rad/s: must be finite with |Δ(dψ/dt)| ≤ {} rad/s",
                Self::MAX_KICK_RAD_PER_S
            )));
        }
        self.status = Status::Running;
        self.psi_dot += delta_psi_dot_rad_per_s;
        self.refresh();
        Ok(())
    }

    /// One macro step of `config().dt_s`. Once diverged, does nothing and repeats the reason.
    pub fn step(&mut self) -> Status {
        if matches!(self.status, Status::Diverged { .. }) {
            return self.status.clone();
        }
        let dt = self.cfg.dt_s;
        let c = libm::cos(self.psi);
        let fastest = self
            .q
            .iter()
            .map(|&q| self.line.transport(c, q, self.psi_dot).abs())
            .fold(self.line.v, f64::max);
        let sub = (dt * fastest / (COURANT * self.line.dx)).ceil().max(1.0);
        if sub.is_nan() || sub > MAX_SUBSTEPS as f64 {
            return self.diverge(Divergence::TooManySubsteps {
                speed_m_per_s: fastest,
                max: MAX_SUBSTEPS,
            });
        }
        let n_sub = sub as usize;
        let h = dt / sub;
        let w0 = self.psi_dot;
        let m0 = self.tyre_moment_nm;
        for _ in 0..n_sub {
            self.substep(h);
        }
        self.steps += 1;
        self.t = self.steps as f64 * dt;
        // Trapezoidal work accounts over the macro step.
        self.work_tyre_j -= 0.5 * dt * (m0 * w0 + self.tyre_moment_nm * self.psi_dot);
        self.work_damper_j -= 0.5 * dt * self.line.bt * (w0 * w0 + self.psi_dot * self.psi_dot);
        self.status = self.check();
        self.status.clone()
    }

    /// The fewest equal sub-steps over `duration_s` that keep the Courant number of
    /// [`Self::step`] at the current state (the fastest transport speed of the nodes, or v);
    /// `None` if that is not finite or beyond the sub-step bound.
    pub fn substeps_for(&self, duration_s: f64) -> Option<usize> {
        let c = libm::cos(self.psi);
        let fastest = self
            .q
            .iter()
            .map(|&q| self.line.transport(c, q, self.psi_dot).abs())
            .fold(self.line.v, f64::max);
        let sub = (duration_s * fastest / (COURANT * self.line.dx))
            .ceil()
            .max(1.0);
        (sub.is_finite() && sub <= (MAX_SUBSTEPS * 100) as f64).then_some(sub as usize)
    }

    /// Advances by `duration_s` in exactly `substeps` equal RK3 sub-steps (each with its stick/slip
    /// update), whatever the state: a fixed map of the start state, smooth where the stick/slip
    /// pattern does not change, for shooting through the simulation ([`crate::orbit`]'s sliding
    /// orbits, which freeze the count per corrector). The caller keeps the Courant number (see
    /// [`Self::substeps_for`]). Time advances by `duration_s`; the macro-step count and the work
    /// accounts do not. Returns the status (divergence checked once, at the end).
    pub fn advance_in(&mut self, duration_s: f64, substeps: usize) -> Status {
        if matches!(self.status, Status::Diverged { .. }) {
            return self.status.clone();
        }
        if !(duration_s.is_finite() && duration_s > 0.0) || substeps == 0 {
            return self.diverge(Divergence::NonFinite { after: None });
        }
        let h = duration_s / substeps as f64;
        for _ in 0..substeps {
            self.substep(h);
        }
        self.t += duration_s;
        self.status = self.check();
        self.status.clone()
    }

    /// One RK3 sub-step of length h with its stick/slip update (sec. 4.9) and the rates after it.
    fn substep(&mut self, h: f64) {
        self.rk3(h);
        if let Some(slip) = self.slip.as_mut() {
            slip.update(&self.line, &mut self.q, self.psi, self.psi_dot, h);
            self.heat_j += slip.heat_w * h;
        }
        self.refresh();
        self.substeps += 1;
    }

    /// The state's time derivative: (ψ̇, ψ̈, q̇ on the nodes), as the last sub-step left it.
    pub fn state_rate(&self) -> (f64, f64, &[f64]) {
        (self.psi_dot, self.psi_ddot, &self.q_dot)
    }

    /// Steps until t ≥ `t_end` or `keep_going()` says stop (checked after every step); returns the
    /// last status. The app passes a wall-clock budget, the CLI `|| true`.
    pub fn advance(&mut self, t_end: f64, mut keep_going: impl FnMut() -> bool) -> Status {
        while self.t + 0.5 * self.cfg.dt_s < t_end {
            let s = self.step();
            if matches!(s, Status::Diverged { .. }) || !keep_going() {
                return s;
            }
        }
        self.status.clone()
    }

    fn diverge(&mut self, reason: Divergence) -> Status {
        self.status = Status::Diverged { reason, t: self.t };
        self.status.clone()
    }

    /// Divergence and settling tests after a macro step.
    fn check(&mut self) -> Status {
        let finite = self.psi.is_finite()
            && self.psi_dot.is_finite()
            && self.psi_ddot.is_finite()
            && self.q.iter().all(|q| q.is_finite());
        if !finite {
            return self.diverge(Divergence::NonFinite { after: None });
        }
        if self.psi.abs() >= std::f64::consts::FRAC_PI_2 {
            return self.diverge(Divergence::TyreCasterAngle { psi_rad: self.psi });
        }
        let (slope, at) = self.line.steepest(&self.q);
        if slope > SLOPE_LIMIT {
            return self.diverge(Divergence::NearVerticalContactLine { slope, at_m: at });
        }
        let qdot_max = self.q_dot.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if self.psi_dot.abs() < SETTLED.0 && self.psi_ddot.abs() < SETTLED.1 && qdot_max < SETTLED.2
        {
            return Status::Settled { t: self.t };
        }
        Status::Running
    }

    /// One SSP-RK3 sub-step of length h on (ψ, ψ̇, q): pure rolling (4.5) + (4.20).
    fn rk3(&mut self, h: f64) {
        let n = self.q.len();
        let slip_m = self
            .slip
            .as_ref()
            .map_or(0.0, |s| s.slip_moment_nm(&self.line));
        let (p0, w0) = (self.psi, self.psi_dot);
        // Stage 1: y1 = y + h f(y) (f(y) is current in q_dot, psi_ddot).
        for i in 0..n {
            self.q1[i] = self.q[i] + h * self.q_dot[i];
        }
        let (p1, w1) = (p0 + h * w0, w0 + h * self.psi_ddot);
        let m1 = self.line.rhs(p1, w1, &self.q1, &mut self.k, slip_m);
        // Stage 2: y2 = ¾y + ¼(y1 + h f(y1)).
        for i in 0..n {
            self.q2[i] = 0.75 * self.q[i] + 0.25 * (self.q1[i] + h * self.k[i]);
        }
        let (p2, w2) = (
            0.75 * p0 + 0.25 * (p1 + h * w1),
            0.75 * w0 + 0.25 * (w1 + h * m1.psi_ddot),
        );
        let m2 = self.line.rhs(p2, w2, &self.q2, &mut self.k, slip_m);
        // Stage 3: y = ⅓y + ⅔(y2 + h f(y2)).
        for i in 0..n {
            self.q[i] = self.q[i] / 3.0 + 2.0 / 3.0 * (self.q2[i] + h * self.k[i]);
        }
        self.psi = p0 / 3.0 + 2.0 / 3.0 * (p2 + h * w2);
        self.psi_dot = w0 / 3.0 + 2.0 / 3.0 * (w2 + h * m2.psi_ddot);
        // The brush's inflow edge holds q = 0 (4.26).
        let c = libm::cos(self.psi);
        for i in [0, n - 1] {
            if self
                .line
                .pinned(i, self.line.transport(c, self.q[i], self.psi_dot))
            {
                self.q[i] = 0.0;
            }
        }
    }
}
