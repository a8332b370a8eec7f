//! The nonlinear picture of the towed rigid wheel (seed sec. 3.3–3.4) for the shopping trolley
//! of Table 3.1 with the inferred k_l = 100 N/m and the χ-consistent J_wy (docs/physics/nonlinear.md
//! correction 2): all periodic orbits at a point, branches, and the (v, l) chart of Fig 3.8 —
//! the Hopf boundary with its sense, the fold curves of cycles and the bistable region — as a job
//! computed in small slices ([`FoldChartJob::step`]), so the page can spread it over frames.

use super::branch::Branch;
use super::census::{CensusSettings, Cycle, cycles_at};
use super::flow::FlowSettings;
use super::rigid::{RigidFamily, param};
use super::study::StudyFamily;
use crate::continuation::EvalError;
use crate::model::TrolleyDimensional;
use crate::model::presets::Presets;
use crate::stability::rigid::{Rigid, zeta_cr};
use serde::Serialize;

/// The equilibrium (straight rolling): ψ = β = q = 0.
pub const EQUILIBRIUM: [f64; 3] = [0.0; 3];

/// The trolley of Table 3.1 at (v, l, b_l, k_l), with the χ-consistent J_wy.
pub fn trolley(v_m_per_s: f64, l_m: f64, bl_ns_per_m: f64, kl_n_per_m: f64) -> TrolleyDimensional {
    let ps = Presets::get();
    TrolleyDimensional {
        speed_m_per_s: v_m_per_s,
        caster_m: l_m,
        lateral_damping_ns_per_m: bl_ns_per_m,
        lateral_stiffness_n_per_m: kl_n_per_m,
        wheel_jy_kgm2: ps.trolley_jwy_chi_consistent_kgm2,
        ..ps.trolley
    }
}

/// Initial states of the simulations that look for stable cycles: ψ0 = 1.0 and 1.4 rad (the
/// stable cycles of Figs 3.7–3.10 reach 1–1.5 rad).
pub fn simulation_starts() -> Vec<Vec<f64>> {
    vec![vec![1.0, 0.0, 0.0], vec![1.4, 0.0, 0.0]]
}

/// The rigid wheel in the orbit studies: straight rolling, the simulations from
/// [`simulation_starts`], the Hopf sense from Δ (3.34), cycles as [`CycleReport`].
impl StudyFamily for RigidFamily {
    type Report = CycleReport;

    fn equilibrium(&self) -> Vec<f64> {
        EQUILIBRIUM.to_vec()
    }

    fn simulation_starts(&self) -> Vec<Vec<f64>> {
        simulation_starts()
    }

    /// Δ > 0 (3.34): subcritical.
    fn hopf_subcritical(&self) -> Option<bool> {
        self.p
            .to_params()
            .ok()
            .and_then(|p| Rigid::of(&p).delta())
            .map(|d| d > 0.0)
    }

    fn report(&self, c: &Cycle) -> CycleReport {
        CycleReport::of(c)
    }
}

/// One orbit, as the CLI and the page report it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct CycleReport {
    /// 1/T [Hz].
    pub frequency_hz: f64,
    /// T [s].
    pub period_s: f64,
    /// max |ψ| [rad].
    pub amplitude_psi_rad: f64,
    /// max |q| [m].
    pub amplitude_q_m: f64,
    /// Orbitally stable.
    pub stable: bool,
    /// Largest nontrivial |μ|.
    pub floquet_max_abs: f64,
}

impl CycleReport {
    /// From a census cycle.
    pub fn of(c: &Cycle) -> Self {
        CycleReport {
            frequency_hz: 1.0 / c.orbit.period_s,
            period_s: c.orbit.period_s,
            amplitude_psi_rad: c.amplitude[0],
            amplitude_q_m: c.amplitude[2],
            stable: c.orbit.stable(),
            floquet_max_abs: c.orbit.floquet_max_abs(),
        }
    }
}

/// Every periodic orbit of the trolley at `t`: branches in l over (0.001, `l_max_m`) from the Hopf
/// point, and simulations from [`simulation_starts`] with their branches (module `census`).
pub fn cycles(
    t: &TrolleyDimensional,
    l_max_m: f64,
) -> Result<(Vec<Cycle>, Vec<Branch<RigidFamily>>), EvalError> {
    let f = RigidFamily::new(*t)?;
    let s = CensusSettings {
        param: param::L,
        range: (0.001, l_max_m.max(t.caster_m * 1.5)),
        hopf_samples: 60,
        starts: simulation_starts(),
        t_max_s: 40.0,
        max_points: 600,
        flow: FlowSettings::default(),
    };
    cycles_at(&f, &EQUILIBRIUM, &s)
}

/// The Hopf results of sec. 3.3 at a dimensionless point (ω_n = 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct HopfReport {
    /// L_cr(V) of (3.25).
    pub l_cr: f64,
    /// The Hopf frequency ω/ω_n (3.29).
    pub omega: Option<f64>,
    /// Poincaré–Lyapunov coefficient Δ (3.34).
    pub delta: Option<f64>,
    /// Δ in the seed's printed normalisation (3.35), the curve of Fig 3.5.
    pub delta_seed: Option<f64>,
    /// "subcritical" (Δ > 0: unstable cycles around the stable rolling) or "supercritical".
    pub sense: Option<&'static str>,
    /// ζ where Δ changes sign at this V, κ, χ (Fig 3.5), searched where the Hopf frequency exists.
    pub zeta_cr: Option<f64>,
    /// Its upper estimate (3.36).
    pub zeta_cr_est: f64,
    /// Hopf amplitude estimate A_ψ (3.41) at the given L, where a cycle exists on that side.
    pub amplitude_psi_rad: Option<f64>,
}

/// [`HopfReport`] at (V, L, ζ, κ, χ).
pub fn hopf_report(v: f64, l: f64, zeta: f64, kappa: f64, chi: f64) -> HopfReport {
    let r = Rigid {
        v,
        zeta,
        kappa,
        chi,
    };
    let delta = r.delta();
    HopfReport {
        l_cr: r.l_cr(),
        omega: r.hopf_omega(),
        delta,
        delta_seed: r.delta_seed(),
        sense: delta.map(|d| {
            if d > 0.0 {
                "subcritical"
            } else {
                "supercritical"
            }
        }),
        // ζ up to where the Hopf frequency (3.29) exists: 4ζ² + 2κVζ < 1
        zeta_cr: zeta_cr(
            v,
            kappa,
            chi,
            1e-6,
            0.999 * ((kappa * kappa * v * v + 4.0).sqrt() - kappa * v) / 4.0,
        ),
        zeta_cr_est: r.zeta_cr_est(),
        amplitude_psi_rad: r.hopf_amplitudes(l).map(|a| a.1),
    }
}
