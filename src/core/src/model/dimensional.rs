//! Dimensional parameter sets and their conversion to the dimensionless points of [`ModelParams`].

use super::params::{ModelKind, ModelParams, ParamError};
use serde::{Deserialize, Serialize};

/// The rigid towed wheel of ch. 3 in SI units (Table 3.1 notation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct TrolleyDimensional {
    /// Towing speed v [m/s].
    pub speed_m_per_s: f64,
    /// Caster length l [m].
    pub caster_m: f64,
    /// Distance of the caster's centre of gravity from the king pin l_c [m].
    pub caster_cg_m: f64,
    /// Caster mass m_c [kg].
    pub caster_mass_kg: f64,
    /// Wheel mass m_w [kg].
    pub wheel_mass_kg: f64,
    /// Caster yaw inertia J_cz [kg m²].
    pub caster_jz_kgm2: f64,
    /// Wheel spin inertia J_wy [kg m²].
    pub wheel_jy_kgm2: f64,
    /// Wheel yaw inertia J_wz [kg m²].
    pub wheel_jz_kgm2: f64,
    /// Wheel radius R [m].
    pub wheel_radius_m: f64,
    /// Lateral stiffness of the king-pin support k_l [N/m].
    pub lateral_stiffness_n_per_m: f64,
    /// Lateral damping of the king-pin support b_l [N s/m].
    pub lateral_damping_ns_per_m: f64,
}

impl TrolleyDimensional {
    /// J_0 = J_wz + J_cz + m_c (l − l_c)² (3.20).
    pub fn j0_kgm2(&self) -> f64 {
        let d = self.caster_m - self.caster_cg_m;
        self.wheel_jz_kgm2 + self.caster_jz_kgm2 + self.caster_mass_kg * d * d
    }

    /// ω_n = l √(k_l/J_0) [rad/s] (3.21).
    pub fn omega_n_rad_per_s(&self) -> f64 {
        self.caster_m.abs() * (self.lateral_stiffness_n_per_m / self.j0_kgm2()).sqrt()
    }

    /// The dimensionless point (3.20)–(3.22): L = l/l_c, V = v/(ω_n l_c), ζ = b_l ω_n/(2 k_l), κ, χ.
    pub fn to_params(&self) -> Result<ModelParams, ParamError> {
        let j0 = self.j0_kgm2();
        let wn = self.omega_n_rad_per_s();
        let l = self.caster_m;
        let lc = self.caster_cg_m;
        let p = ModelParams {
            kind: ModelKind::Rigid,
            v: self.speed_m_per_s / (wn * lc),
            l: l / lc,
            zeta: self.lateral_damping_ns_per_m * wn / (2.0 * self.lateral_stiffness_n_per_m),
            kappa: self.caster_mass_kg * lc * (l - lc) / j0,
            chi: ((self.caster_mass_kg + self.wheel_mass_kg) * l * l
                + self.wheel_jy_kgm2 * l * l / (self.wheel_radius_m * self.wheel_radius_m))
                / j0,
            ..ModelParams::new(ModelKind::Rigid)
        };
        p.validate()?;
        Ok(p)
    }
}

/// An elastic tyre on a caster in SI units (Tables 4.1, 4.2, 5.4 notation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct TyreDimensional {
    /// Towing speed v [m/s].
    pub speed_m_per_s: f64,
    /// Caster length l [m] (king pin to contact centre; negative: pushed).
    pub caster_m: f64,
    /// Half contact length a [m].
    pub half_contact_m: f64,
    /// Lateral tyre stiffness per unit length k [N/m²].
    pub stiffness_n_per_m2: f64,
    /// Lateral tyre damping per unit length b [N s/m²].
    pub damping_ns_per_m2: f64,
    /// Relaxation length σ [m] (0 for the brush tyre).
    pub relaxation_m: f64,
    /// Yaw inertia about the king pin J_A [kg m²].
    pub inertia_kgm2: f64,
    /// Steering spring k_t [N m/rad].
    pub torsional_stiffness_nm_per_rad: f64,
    /// Shimmy damper b_t [N m s/rad].
    pub torsional_damping_nms_per_rad: f64,
}

impl TyreDimensional {
    fn s(&self, kind: ModelKind) -> f64 {
        let a = self.half_contact_m;
        let l = self.caster_m / a;
        let sg = if matches!(kind, ModelKind::Brush) {
            0.0
        } else {
            self.relaxation_m / a
        };
        l * l + 1.0 / 3.0 + sg * (l * l + 1.0 + sg)
    }

    /// ω_n² = (2ka³S + k_t)/J_A (4.37), (4.63), (4.76) [rad/s]. The brush model (4.37) has S = L² + 1/3
    /// and ignores k_t, b_t; the plain string (4.63) ignores them too.
    pub fn omega_n_rad_per_s(&self, kind: ModelKind) -> f64 {
        let a3 = self.half_contact_m.powi(3);
        let kt = if matches!(kind, ModelKind::Steer) {
            self.torsional_stiffness_nm_per_rad
        } else {
            0.0
        };
        ((2.0 * self.stiffness_n_per_m2 * a3 * self.s(kind) + kt) / self.inertia_kgm2).sqrt()
    }

    /// The inverse of [`Self::to_params`] for a tyre of half contact length `a`, stiffness `k` and
    /// natural angular frequency `ω_n` (Table 4.1: 0.0395 m, 62600 N/m², 4π rad/s): l = La, σ = Σa,
    /// v = 2aω_nV, J_A = (2ka³S + k_t)/ω_n², b = ζω_nJ_A/(a³(S + B)), k_t = 2a³kK, b_t = 2a³bB.
    pub fn from_params(
        p: &ModelParams,
        half_contact_m: f64,
        stiffness_n_per_m2: f64,
        omega_n_rad_per_s: f64,
    ) -> Result<Self, ParamError> {
        p.validate()?;
        if !p.kind.is_tyre() {
            return Err(ParamError {
                name: "model",
                value: f64::NAN,
                reason: "the rigid wheel has no tyre".into(),
            });
        }
        let a = half_contact_m;
        let a3 = a.powi(3);
        let steer = matches!(p.kind, ModelKind::Steer);
        let mut t = TyreDimensional {
            speed_m_per_s: 2.0 * a * omega_n_rad_per_s * p.v,
            caster_m: p.l * a,
            half_contact_m: a,
            stiffness_n_per_m2,
            damping_ns_per_m2: 0.0,
            relaxation_m: if matches!(p.kind, ModelKind::Brush) {
                0.0
            } else {
                p.sigma * a
            },
            inertia_kgm2: 1.0,
            torsional_stiffness_nm_per_rad: 0.0,
            torsional_damping_nms_per_rad: 0.0,
        };
        let s = t.s(p.kind);
        let (k_cap, b_cap) = if steer { (p.k, p.b) } else { (0.0, 0.0) };
        t.torsional_stiffness_nm_per_rad = 2.0 * a3 * stiffness_n_per_m2 * k_cap;
        t.inertia_kgm2 = (2.0 * stiffness_n_per_m2 * a3 * s + t.torsional_stiffness_nm_per_rad)
            / (omega_n_rad_per_s * omega_n_rad_per_s);
        t.damping_ns_per_m2 = p.zeta * omega_n_rad_per_s * t.inertia_kgm2 / (a3 * (s + b_cap));
        t.torsional_damping_nms_per_rad = 2.0 * a3 * t.damping_ns_per_m2 * b_cap;
        Ok(t)
    }

    /// The dimensionless point: ζ = (2ba³S + b_t)/(2ω_n J_A), V = v/(2aω_n), L = l/a, Σ = σ/a,
    /// K = k_t/(2a³k), B = b_t/(2a³b) (4.76)–(4.78).
    pub fn to_params(&self, kind: ModelKind) -> Result<ModelParams, ParamError> {
        if kind == ModelKind::Rigid {
            return Err(ParamError {
                name: "model",
                value: f64::NAN,
                reason: "a tyre parameter set has no rigid-wheel form".into(),
            });
        }
        for (name, value) in [
            ("a", self.half_contact_m),
            ("k", self.stiffness_n_per_m2),
            ("J_A", self.inertia_kgm2),
        ] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(ParamError {
                    name,
                    value,
                    reason: "must be positive".into(),
                });
            }
        }
        let a = self.half_contact_m;
        let a3 = a.powi(3);
        let wn = self.omega_n_rad_per_s(kind);
        let steer = matches!(kind, ModelKind::Steer);
        let bt = if steer {
            self.torsional_damping_nms_per_rad
        } else {
            0.0
        };
        let p = ModelParams {
            kind,
            v: self.speed_m_per_s / (2.0 * a * wn),
            l: self.caster_m / a,
            zeta: (2.0 * self.damping_ns_per_m2 * a3 * self.s(kind) + bt)
                / (2.0 * wn * self.inertia_kgm2),
            sigma: self.relaxation_m / a,
            k: if steer {
                self.torsional_stiffness_nm_per_rad / (2.0 * a3 * self.stiffness_n_per_m2)
            } else {
                0.0
            },
            b: if steer && self.damping_ns_per_m2 > 0.0 {
                bt / (2.0 * a3 * self.damping_ns_per_m2)
            } else {
                0.0
            },
            ..ModelParams::new(kind)
        };
        p.validate()?;
        Ok(p)
    }
}
