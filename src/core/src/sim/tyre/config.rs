//! What a tyre simulation needs besides the physical parameters: the contact-line model, the
//! modelling options the seed leaves open (docs/physics/nonlinear.md sec. 2), friction (sec. 4.9) and the mesh.

use crate::model::TyreDimensional;
use crate::sim::SimError;

/// Which tyre model holds the contact line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ContactModel {
    /// Brush tyre: `q(a, t) = 0` and no deformation outside the patch (4.26).
    Brush,
    /// Stretched string: exponential tails (4.28) and no kink at the leading point L (4.29)/(4.30).
    String,
}

/// The longitudinal speed ẋ of the string points in the tails, used in the tail damping terms of
/// (4.57). Linearised all give ẋ = −v; the seed only states ẋ for the stationary solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum TailTransport {
    /// (a) the rim speed `ẋ = −v cos ψ`, as in (4.6).
    Rim,
    /// (b) (4.4) with the tail's own q: `ẋ = −v cos ψ + q(x, t) ψ̇`.
    TailLocal,
    /// (c) (4.4) with the edge value: `ẋ = −v cos ψ + q(±a, t) ψ̇`. The default: (4.57) carries ẋ
    /// as one factor with q(±a, t) and q̇(±a, t), and the edge is where (4.4) defines it. It is also
    /// the reading under which the pushed tyre of Table 4.2 point I settles on a periodic motion
    /// below π/2, as Fig 4.16 shows (with (a), (b) or (d) it runs into ψ = π/2 within 2.5 s).
    Edge,
    /// (d) `ẋ = −v`.
    Straight,
}

/// What to do when the transport speed `C = v cos ψ − q ψ̇` of (4.5) changes sign (large-amplitude
/// shimmy: |q ψ̇| > v cos ψ), which makes (4.30) an inflow condition on an outflow edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Reversal {
    /// (a) upwind in the local direction of C: the no-kink condition (string) or q = 0 (brush) at
    /// whichever edge is inflow, nothing at an outflow edge. The default: it keeps (4.5).
    InflowEdge,
    /// (b) transport every point at the rim speed `v cos ψ` (contradicts (4.5) when q ψ̇ ≠ 0).
    RimSpeed,
}

/// How partially sliding points are integrated (sec. 4.9).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SlidingMethod {
    /// The seed's fast/slow split: ψ, ψ̇ frozen, the sliding zone relaxes instantly to the shape
    /// where its required force (4.92) equals the sliding force (4.95) and v_Py = 0.
    Split,
    /// Fully coupled: the sliding points follow the damped string (4.94) in time (implicit in the
    /// stiff diffusion k σ²/b), with ψ moving on. The reference for the split's error.
    Coupled,
}

/// Coulomb friction with a parabolic normal pressure (4.90).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Friction {
    /// Normal load F_z [N].
    pub normal_load_n: f64,
    /// Static coefficient µ_s.
    pub mu_static: f64,
    /// Dynamic (sliding) coefficient µ_d.
    pub mu_dynamic: f64,
    /// Split or coupled integration of the sliding zone.
    pub method: SlidingMethod,
}

impl Friction {
    /// Sec. 4.9's example at point A: F_z = 200 N, µs = 1.0, µd = 0.7 (Fig 4.17).
    pub fn fig_4_17() -> Self {
        Friction {
            normal_load_n: 200.0,
            mu_static: 1.0,
            mu_dynamic: 0.7,
            method: SlidingMethod::Split,
        }
    }

    /// The rig of sec. 5.3.2: F_z = 180 N, µs = 1.5, µd = 1.0 (Table 5.3).
    pub fn rig() -> Self {
        Friction {
            normal_load_n: 180.0,
            mu_static: 1.5,
            mu_dynamic: 1.0,
            method: SlidingMethod::Split,
        }
    }
}

/// Everything a [`super::TyreSim`] is built from.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TyreSimConfig {
    /// Physical parameters (SI).
    pub tyre: TyreDimensional,
    /// Brush or string.
    pub contact: ContactModel,
    /// Tail ẋ option.
    pub tails: TailTransport,
    /// Transport-reversal option.
    pub reversal: Reversal,
    /// Partial sliding; `None` for pure rolling (4.20).
    pub friction: Option<Friction>,
    /// Number of mesh intervals on [−a, a] (nodes = mesh + 1). The seed used 100.
    pub mesh: usize,
    /// Macro step [s]: the step of [`super::TyreSim::step`]; CFL sub-steps are taken inside it.
    pub dt_s: f64,
    /// Initial caster angle ψ(0) [rad].
    pub psi0_rad: f64,
    /// Initial angular speed ψ̇(0) [rad/s] (the seed: −2 in sec. 4.8, −0.1 in ch. 5).
    pub psi_dot0_rad_per_s: f64,
}

/// Largest accepted mesh.
pub const MAX_MESH: usize = 4000;

impl TyreSimConfig {
    /// Defaults of sec. 4.8: string model, 100 intervals, ψ(0) = 0, ψ̇(0) = −2 rad/s, pure rolling.
    pub fn new(tyre: TyreDimensional) -> Self {
        TyreSimConfig {
            tyre,
            contact: if tyre.relaxation_m > 0.0 {
                ContactModel::String
            } else {
                ContactModel::Brush
            },
            tails: TailTransport::Edge,
            reversal: Reversal::InflowEdge,
            friction: None,
            mesh: 100,
            dt_s: 1e-3,
            psi0_rad: 0.0,
            psi_dot0_rad_per_s: -2.0,
        }
    }

    /// Rejects what the simulation cannot start from, naming the value.
    pub fn validate(&self) -> Result<(), SimError> {
        let t = &self.tyre;
        let finite = [
            ("v", t.speed_m_per_s),
            ("l", t.caster_m),
            ("a", t.half_contact_m),
            ("k", t.stiffness_n_per_m2),
            ("b", t.damping_ns_per_m2),
            ("σ", t.relaxation_m),
            ("J_A", t.inertia_kgm2),
            ("k_t", t.torsional_stiffness_nm_per_rad),
            ("b_t", t.torsional_damping_nms_per_rad),
            ("ψ(0)", self.psi0_rad),
            ("dψ/dt(0)", self.psi_dot0_rad_per_s),
            ("dt", self.dt_s),
        ];
        if let Some((n, v)) = finite.iter().find(|(_, v)| !v.is_finite()) {
            return Err(SimError(format!("{n} = {v}: must be a finite number")));
        }
        let need = |ok: bool, what: &str| {
            if ok {
                Ok(())
            } else {
                Err(SimError(what.to_string()))
            }
        };
        need(
            t.speed_m_per_s > 0.0 && t.speed_m_per_s <= 100.0,
            &format!(
                "towing speed v = {} m/s must be in (0, 100]",
                t.speed_m_per_s
            ),
        )?;
        need(
            t.half_contact_m > 0.0 && t.half_contact_m <= 1.0,
            &format!(
                "half contact length a = {} m must be in (0, 1]",
                t.half_contact_m
            ),
        )?;
        need(
            t.caster_m.abs() <= 100.0 * t.half_contact_m,
            &format!("caster length l = {} m is beyond ±100 a", t.caster_m),
        )?;
        need(
            t.stiffness_n_per_m2 > 0.0 && t.stiffness_n_per_m2 <= 1e9,
            &format!(
                "tyre stiffness k = {} N/m² must be in (0, 1e9]",
                t.stiffness_n_per_m2
            ),
        )?;
        need(
            t.damping_ns_per_m2 >= 0.0 && t.damping_ns_per_m2 <= 1e7,
            &format!(
                "tyre damping b = {} N s/m² must be in [0, 1e7]",
                t.damping_ns_per_m2
            ),
        )?;
        need(
            t.inertia_kgm2 > 0.0 && t.inertia_kgm2 <= 1e6,
            &format!("inertia J_A = {} kg m² must be in (0, 1e6]", t.inertia_kgm2),
        )?;
        need(
            t.torsional_stiffness_nm_per_rad.abs() <= 1e9
                && t.torsional_damping_nms_per_rad.abs() <= 1e9,
            "k_t, b_t must be within ±1e9",
        )?;
        if self.contact == ContactModel::String {
            need(
                t.relaxation_m > 0.0 && t.relaxation_m <= 100.0 * t.half_contact_m,
                &format!(
                    "relaxation length σ = {} m must be in (0, 100 a] for the string model",
                    t.relaxation_m
                ),
            )?;
        }
        need(
            (4..=MAX_MESH).contains(&self.mesh) && self.mesh.is_multiple_of(2),
            &format!(
                "mesh = {} intervals must be even and in [4, {MAX_MESH}]",
                self.mesh
            ),
        )?;
        need(
            self.dt_s > 0.0 && self.dt_s <= 0.01,
            &format!("macro step dt = {} s must be in (0, 0.01]", self.dt_s),
        )?;
        need(
            self.psi0_rad.abs() < 1.5 && self.psi_dot0_rad_per_s.abs() <= 100.0,
            "need |ψ(0)| < 1.5 rad and |dψ/dt(0)| ≤ 100 rad/s",
        )?;
        if let Some(f) = &self.friction {
            let ok = [f.normal_load_n, f.mu_static, f.mu_dynamic]
                .iter()
                .all(|x| x.is_finite() && *x > 0.0 && *x <= 1e6);
            need(ok, "F_z, µs, µd must be positive finite numbers")?;
            need(
                f.mu_dynamic <= f.mu_static,
                &format!(
                    "µd = {} must not exceed µs = {} (extended Coulomb friction, sec. 4.9)",
                    f.mu_dynamic, f.mu_static
                ),
            )?;
            need(
                f.method == SlidingMethod::Split || t.damping_ns_per_m2 > 0.0,
                "the coupled sliding integration (4.94) needs tyre damping b > 0",
            )?;
        }
        Ok(())
    }
}
