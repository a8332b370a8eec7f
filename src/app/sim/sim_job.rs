//! The live simulation behind the page: a [`TyreSim`] for the operating point (Table 4.1 tyre with
//! the chart's V, L, ζ, Σ, K, B), or for the rigid wheel its cubic form (3.23) ([`RigidLive`]), advanced under a per-frame wall-clock budget, decoupled from the
//! frame rate (fixed macro steps, as many per frame as the speed asks and the budget allows).

use crate::app::sim::rigid_live::RigidLive;
use crate::app::state::explorer_state::{ExplorerState, SimSettings};
use crate::model::{ModelParams, TyreDimensional};
use crate::sim::Status;
use crate::sim::trace::Trace;
use crate::sim::tyre::{ContactModel, Friction, SlidingMethod, TyreSim, TyreSimConfig};
use web_time::{Duration, Instant};

/// Samples kept for the plots (at 200 Hz: 20 s).
const KEEP_SAMPLES: usize = 4000;
/// Samples of the ground track drawn (3 s at 200 Hz).
const TRACK_SAMPLES: usize = 600;
/// Macro steps per sample (1 ms steps → 200 Hz).
const SAMPLE_EVERY: u64 = 5;

/// The running simulation and what the plots show.
pub struct SimJob {
    key: Option<(ModelParams, SimSettings)>,
    sim: Option<TyreSim>,
    rigid: Option<RigidLive>,
    /// Samples of the recent past.
    pub trace: Trace,
    /// Advancing with the frames.
    pub playing: bool,
    /// Why there is no simulation (rigid model, rejected parameters).
    pub error: Option<String>,
    /// The last step's status.
    pub status: Status,
    /// Simulated seconds per wall second achieved over the last frame.
    pub achieved_speed: f64,
    /// Simulated time the frames have asked for so far [s].
    clock_s: f64,
    /// (t, ψ, q(−a)) of recent samples: the rear point's track on the ground.
    track: std::collections::VecDeque<[f64; 3]>,
    /// The spectrum of a_t and the trace length it was computed for.
    spectrum: std::cell::RefCell<(usize, f64, crate::sim::spectrum::Spectrum)>,
}

impl Default for SimJob {
    fn default() -> Self {
        SimJob {
            key: None,
            sim: None,
            rigid: None,
            trace: Trace::default(),
            playing: false,
            error: None,
            status: Status::Running,
            achieved_speed: 0.0,
            track: Default::default(),
            spectrum: Default::default(),
            clock_s: 0.0,
        }
    }
}

/// The simulation configuration for a state: the dimensional tyre of the operating point.
pub fn config_for(state: &ExplorerState) -> Result<TyreSimConfig, String> {
    let p = &state.params;
    if !p.kind.is_tyre() {
        return Err(
            "The live contact-line simulation needs a tyre model (brush, string or string with \
                    steering): the rigid wheel has a single contact point."
                .into(),
        );
    }
    let (a, k, wn) = (
        state.sim.half_contact_m,
        state.sim.stiffness_n_per_m2,
        state.sim.omega_n_rad_per_s,
    );
    let ok = |x: f64, hi: f64| x.is_finite() && x > 0.0 && x <= hi;
    if !(ok(wn, 1e4) && ok(a, 1.0) && ok(k, 1e9)) {
        return Err(format!(
            "Simulation: need 0 < ω_n ≤ 1e4 rad/s, 0 < a ≤ 1 m, 0 < k ≤ 1e9 N/m² (got {wn}, {a}, {k})"
        ));
    }
    let tyre = TyreDimensional::from_params(p, a, k, wn).map_err(|e| format!("Simulation: {e}"))?;
    let s = &state.sim;
    let mut cfg = TyreSimConfig::new(tyre);
    cfg.contact = if p.kind == crate::model::ModelKind::Brush {
        ContactModel::Brush
    } else {
        ContactModel::String
    };
    cfg.mesh = s.mesh;
    cfg.psi_dot0_rad_per_s = s.kick_rad_per_s;
    cfg.friction = s.sliding.then_some(Friction {
        normal_load_n: s.normal_load_n,
        mu_static: s.mu_static,
        mu_dynamic: s.mu_dynamic,
        method: if s.coupled {
            SlidingMethod::Coupled
        } else {
            SlidingMethod::Split
        },
    });
    cfg.validate().map_err(|e| format!("Simulation: {e}"))?;
    Ok(cfg)
}

impl SimJob {
    /// Restarts the simulation if the parameters it depends on changed.
    pub fn sync(&mut self, state: &ExplorerState) {
        let key = (state.params, state.sim.physics_key());
        if self.key.as_ref() == Some(&key) {
            return;
        }
        self.key = Some(key);
        self.reset(state);
    }

    /// Starts again from q = 0, ψ = 0, ψ̇ = kick.
    pub fn reset(&mut self, state: &ExplorerState) {
        self.trace = Trace::default();
        self.track.clear();
        self.clock_s = 0.0;
        self.status = Status::Running;
        self.rigid = None;
        if !state.params.kind.is_tyre() {
            self.sim = None;
            match RigidLive::new(&state.params, state.sim.kick_rad_per_s) {
                Ok(r) => {
                    self.trace.push_caster(
                        0.0,
                        [r.psi_rad(), r.psi_dot_rad_per_s(), r.psi_ddot_rad_per_s2()],
                        0.0,
                    );
                    self.rigid = Some(r);
                    self.error = None;
                }
                Err(e) => self.error = Some(e),
            }
            return;
        }
        self.install(
            config_for(state).and_then(|c| TyreSim::new(c).map_err(|e| format!("Simulation: {e}"))),
        );
    }

    /// Runs `made` from its first sample, or shows why there is none.
    fn install(&mut self, made: Result<TyreSim, String>) {
        match made {
            Ok(sim) => {
                self.trace.push(&sim);
                self.sim = Some(sim);
                self.error = None;
            }
            Err(e) => {
                self.sim = None;
                self.error = Some(e);
            }
        }
    }

    /// Starts again from the state x = [ψ, dψ/dt, q…] (a picked orbit's, at the settings' mesh;
    /// [`TyreSim::from_state`]); a state that does not fit the mesh leaves the error shown.
    pub fn reset_from_state(&mut self, state: &ExplorerState, x: &[f64]) {
        self.reset(state);
        if self.sim.is_none() {
            return;
        }
        let made = config_for(state).and_then(|c| match x {
            [psi, psi_dot, q @ ..] => TyreSim::from_state(c, *psi, *psi_dot, q)
                .map_err(|e| format!("Simulation from the orbit: {e}")),
            _ => Err("Simulation from the orbit: an empty state".to_string()),
        });
        self.trace = Trace::default();
        self.track.clear();
        self.install(made);
    }

    /// The tyre simulation, if one runs.
    pub fn sim(&self) -> Option<&TyreSim> {
        self.sim.as_ref()
    }

    /// The rigid-wheel motion, if that runs.
    pub fn rigid(&self) -> Option<&RigidLive> {
        self.rigid.as_ref()
    }

    /// Simulated time of whichever runs [s].
    pub fn time_s(&self) -> Option<f64> {
        self.sim
            .as_ref()
            .map(|s| s.t())
            .or_else(|| self.rigid.as_ref().map(|r| r.t_s()))
    }

    /// Adds a ψ̇ impulse; a diverged run stays stopped (the error says why) until Reset.
    pub fn kick(&mut self, delta_rad_per_s: f64) -> Result<(), String> {
        if let Some(sim) = self.sim.as_mut() {
            let r = sim.kick(delta_rad_per_s).map_err(|e| e.0);
            self.status = sim.status().clone();
            r?;
        }
        if let Some(r) = self.rigid.as_mut()
            && !matches!(self.status, Status::Diverged { .. })
        {
            r.kick(delta_rad_per_s);
        }
        Ok(())
    }

    /// Advances by `sim_s` simulated seconds, spending at most `budget` of wall time; returns the
    /// simulated time actually advanced.
    pub fn advance(&mut self, sim_s: f64, budget: Duration) -> f64 {
        let t0 = self.time_s().unwrap_or(0.0);
        self.advance_to(t0 + sim_s.clamp(0.0, 10.0), budget)
    }

    /// Advances to simulated time `target` [s] (or as far as `budget` allows); returns the
    /// simulated time actually advanced.
    fn advance_to(&mut self, target: f64, budget: Duration) -> f64 {
        if matches!(self.status, Status::Diverged { .. }) {
            return 0.0;
        }
        let engine: &mut dyn Engine = match (self.sim.as_mut(), self.rigid.as_mut()) {
            (Some(sim), _) => sim,
            (None, Some(r)) => r,
            (None, None) => return 0.0,
        };
        let start = Instant::now();
        let t0 = engine.time_s();
        while engine.time_s() + 0.5 * engine.dt_s() < target {
            self.status = engine.step();
            let diverged = matches!(self.status, Status::Diverged { .. });
            if engine.steps().is_multiple_of(SAMPLE_EVERY) || diverged {
                engine.sample(&mut self.trace, &mut self.track);
                if self.track.len() > TRACK_SAMPLES {
                    self.track.pop_front();
                }
            }
            if diverged {
                self.playing = false;
                break;
            }
            if start.elapsed() >= budget {
                break;
            }
        }
        self.trace.keep_last(KEEP_SAMPLES);
        engine.time_s() - t0
    }

    /// Largest |ψ| over the last `window_s` seconds of samples [rad].
    pub fn recent_amplitude_rad(&self, window_s: f64) -> f64 {
        let t_last = self.trace.t_s.last().copied().unwrap_or(0.0);
        self.trace
            .t_s
            .iter()
            .zip(&self.trace.psi_rad)
            .filter(|(t, _)| **t >= t_last - window_s)
            .fold(0.0f64, |m, (_, p)| m.max(p.abs()))
    }

    /// The rear point's track on the ground in the current king-pin frame (world coordinates [m]):
    /// a point laid at time t_i has fallen behind by v(t − t_i). q is drawn `exaggeration` times.
    pub fn track_m(&self, exaggeration: f64) -> Vec<[f64; 2]> {
        let Some(sim) = self.sim.as_ref() else {
            return Vec::new();
        };
        let line = sim.line();
        let now = sim.t();
        self.track
            .iter()
            .map(|&[t, psi, q]| {
                let (s, c) = (libm::sin(psi), libm::cos(psi));
                let arm = line.l + line.a;
                let q = exaggeration * q;
                [-arm * c - q * s - line.v * (now - t), -arm * s + q * c]
            })
            .collect()
    }

    /// The rigid wheel's contact point's track on the ground in the frame towed with the king
    /// pin's mean path (world coordinates [m], x forward): a point laid at t_i, where the king pin
    /// was displaced by q_i and the caster turned by ψ_i, lies at (−l cos ψ_i − v(now − t_i),
    /// q_i − l sin ψ_i) — the wheel does not slip sideways (3.19). Empty for the tyre.
    pub fn rigid_track_m(&self) -> Vec<[f64; 2]> {
        let Some(r) = self.rigid.as_ref() else {
            return Vec::new();
        };
        let now = r.t_s();
        self.track
            .iter()
            .map(|&[t, psi, q]| {
                let (s, c) = (libm::sin(psi), libm::cos(psi));
                [
                    -r.caster_m * c - r.speed_m_per_s * (now - t),
                    q - r.caster_m * s,
                ]
            })
            .collect()
    }

    /// The amplitude spectrum of a_t = l_p ψ̈ over the last 10 s (recomputed only when new samples
    /// arrived).
    pub fn spectrum(&self) -> crate::sim::spectrum::Spectrum {
        let key = (
            self.trace.len(),
            self.trace.t_s.last().copied().unwrap_or(0.0),
        );
        let mut cache = self.spectrum.borrow_mut();
        if (cache.0, cache.1) != key {
            *cache = (key.0, key.1, spectrum_of(self));
        }
        cache.2.clone()
    }

    /// One frame while playing: `wall_dt_s` of wall time at the chosen speed.
    pub fn frame(&mut self, settings: &SimSettings, wall_dt_s: f64, budget: Duration) {
        if !self.playing {
            self.achieved_speed = 0.0;
            return;
        }
        let wall = wall_dt_s.clamp(0.0, 0.25);
        let t_now = self.time_s().unwrap_or(0.0);
        // The clock runs at the chosen speed; a frame that could not keep up drops the backlog.
        self.clock_s = self.clock_s.max(t_now - 0.1) + settings.speed.clamp(0.0, 100.0) * wall;
        let done = self.advance_to(self.clock_s, budget);
        let behind = self.clock_s - self.time_s().unwrap_or(0.0);
        if behind > 0.05 {
            self.clock_s -= behind - 0.05;
        }
        self.achieved_speed = if wall > 0.0 { done / wall } else { 0.0 };
    }
}

/// What [`SimJob`] steps: the tyre (4.20)/(4.5) or the rigid wheel's (3.23).
trait Engine {
    fn time_s(&self) -> f64;
    fn dt_s(&self) -> f64;
    fn steps(&self) -> u64;
    fn step(&mut self) -> Status;
    /// Appends the current state to the plots' samples and the ground track.
    fn sample(&self, trace: &mut Trace, track: &mut std::collections::VecDeque<[f64; 3]>);
}

impl Engine for TyreSim {
    fn time_s(&self) -> f64 {
        self.t()
    }
    fn dt_s(&self) -> f64 {
        self.config().dt_s
    }
    fn steps(&self) -> u64 {
        self.step_counts().0
    }
    fn step(&mut self) -> Status {
        TyreSim::step(self)
    }
    fn sample(&self, trace: &mut Trace, track: &mut std::collections::VecDeque<[f64; 3]>) {
        trace.push(self);
        track.push_back([self.t(), self.psi_rad(), self.deformation_m()[0]]);
    }
}

impl Engine for RigidLive {
    fn time_s(&self) -> f64 {
        self.t_s()
    }
    fn dt_s(&self) -> f64 {
        crate::app::sim::rigid_live::DT_S
    }
    fn steps(&self) -> u64 {
        self.steps
    }
    fn step(&mut self) -> Status {
        RigidLive::step(self)
    }
    fn sample(&self, trace: &mut Trace, track: &mut std::collections::VecDeque<[f64; 3]>) {
        track.push_back([self.t_s(), self.psi_rad(), self.q_m()]);
        trace.push_caster(
            self.t_s(),
            [
                self.psi_rad(),
                self.psi_dot_rad_per_s(),
                self.psi_ddot_rad_per_s2(),
            ],
            self.q_m().abs(),
        );
    }
}

/// The spectrum shown: a_t over the last 10 s of samples.
fn spectrum_of(job: &SimJob) -> crate::sim::spectrum::Spectrum {
    let tr = &job.trace;
    if tr.len() < 16 {
        return crate::sim::spectrum::Spectrum::default();
    }
    let from = tr.len().saturating_sub(2000);
    let at: Vec<f64> = tr.tangential_acceleration_m_per_s2()[from..].to_vec();
    crate::sim::spectrum::Spectrum::of(&at, tr.t_s[1] - tr.t_s[0])
}
