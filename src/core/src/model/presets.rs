//! The seed's parameter sets, read from `assets/presets.json` (the one source of truth, compiled in).

use super::dimensional::{TrolleyDimensional, TyreDimensional};
use super::params::ModelKind;
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The tyre of Table 4.1 (the string of secs 4.6–4.8, every Table 4.2 point's): half contact
/// length a [m], lateral stiffness k [N/m²] and ω_n [rad/s] (4π: f_n = 2 Hz).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Table41 {
    /// a [m].
    pub half_contact_m: f64,
    /// k [N/m²].
    pub stiffness_n_per_m2: f64,
    /// ω_n [rad/s].
    pub omega_n_rad_per_s: f64,
}

/// Table 4.1's values (the Table 4.2 points of `assets/presets.json` carry the same a and k:
/// tests/core/seed/linear.rs).
pub const TABLE_4_1: Table41 = Table41 {
    half_contact_m: 0.0395,
    stiffness_n_per_m2: 62600.0,
    omega_n_rad_per_s: 4.0 * std::f64::consts::PI,
};

const PRESETS_JSON: &str = include_str!("../../../../assets/presets.json");

/// What a tyre preset is: a point of Table 4.2's simulations, or one of the rig's (ch. 5),
/// measured or simulated. Stored with each rig point in `assets/presets.json` (`"kind"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PresetKind {
    /// Table 4.2's points A–K (the string tyre of Table 4.1, sec. 4.8).
    Table42,
    /// A shimmy measured on the rig (Table 5.5: M1–M4).
    Measured,
    /// The seed's simulation of a measured point with partial sliding (Table 5.5: S1–S4).
    Simulated,
    /// The quasi-periodic vibration measured on the rig (sec. 5.3.4, Fig 5.18: Q).
    QuasiPeriodicMeasured,
    /// The seed's simulated quasi-periodic vibration (Figs 5.19–5.21: Q21).
    QuasiPeriodicSimulated,
}

impl PresetKind {
    /// Where the point is printed.
    pub fn source(self) -> &'static str {
        match self {
            PresetKind::Table42 => "Table 4.2",
            PresetKind::Measured | PresetKind::Simulated => "Table 5.5",
            PresetKind::QuasiPeriodicMeasured => "Fig 5.18",
            PresetKind::QuasiPeriodicSimulated => "Figs 5.19-5.21",
        }
    }

    /// A point of the Table 5.4 rig.
    pub fn is_rig(self) -> bool {
        self != PresetKind::Table42
    }

    /// A rig point the seed runs (or the rig showed) with partial sliding: F_z = 180 N,
    /// µs = 1.5, µd = 1.0 and a −0.1 rad/s kick (Table 5.5, sec. 5.3.4); the measured shimmies
    /// M1–M4 are shown in pure rolling.
    pub fn slides(self) -> bool {
        matches!(
            self,
            PresetKind::Simulated
                | PresetKind::QuasiPeriodicMeasured
                | PresetKind::QuasiPeriodicSimulated
        )
    }
}

/// A named dimensional tyre point (Table 4.2 points A–K, rig points M1–M4, S1–S4, Q, Q21).
#[derive(Clone, Debug, PartialEq)]
pub struct TyrePreset {
    /// Point name as printed in the seed.
    pub name: String,
    /// What it is.
    pub kind: PresetKind,
    /// Where it comes from (`kind.source()`).
    pub source: &'static str,
    /// Its dimensional parameters.
    pub tyre: TyreDimensional,
}

impl TyrePreset {
    /// True for the rig's points (Table 5.5, Fig 5.18's Q): the Table 5.4 rig, whose king pin has
    /// its own stiffness k_t and damping b_t.
    pub fn is_rig(&self) -> bool {
        self.kind.is_rig()
    }

    /// The model a preset carries: the rig's points need the string with steering spring and
    /// damper (4.76)–(4.84), or the king pin's k_t, b_t would be dropped; Table 4.2's points are
    /// read by any tyre model (None).
    pub fn model(&self) -> Option<ModelKind> {
        self.is_rig().then_some(ModelKind::Steer)
    }
}

#[derive(Deserialize)]
struct NamedTyre {
    name: String,
    #[serde(flatten)]
    tyre: TyreDimensional,
}

/// The experimental rig of ch. 5 (Table 5.4) with J_A(l) of (5.1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rig {
    /// a [m].
    pub half_contact_m: f64,
    /// k [N/m²].
    pub stiffness_n_per_m2: f64,
    /// b [N s/m²].
    pub damping_ns_per_m2: f64,
    /// σ [m].
    pub relaxation_m: f64,
    /// k_t [N m/rad].
    pub torsional_stiffness_nm_per_rad: f64,
    /// b_t [N m s/rad].
    pub torsional_damping_nms_per_rad: f64,
    /// Constant of (5.1) [kg m²].
    pub inertia_base_kgm2: f64,
    /// Slope of (5.1) [kg].
    pub inertia_slope_kg: f64,
    /// Offset of (5.1) [m].
    pub inertia_offset_m: f64,
}

impl Rig {
    /// J_A(l) = 0.1561 + 2.539 (0.036 + l)² + J_A+ (5.1).
    pub fn inertia_kgm2(&self, caster_m: f64, extra_inertia_kgm2: f64) -> f64 {
        let d = self.inertia_offset_m + caster_m;
        self.inertia_base_kgm2 + self.inertia_slope_kg * d * d + extra_inertia_kgm2
    }

    /// The belt's slowest speed, 0.5 km/h (sec. 5.1; the dashed line of Fig 5.9).
    pub const BELT_MIN_M_PER_S: f64 = 0.5 / 3.6;

    /// The added inertia J_A+ of a rig point: its J_A less (5.1)'s J_A(l) without additions.
    pub fn extra_inertia_kgm2(&self, t: &TyreDimensional) -> f64 {
        t.inertia_kgm2 - self.inertia_kgm2(t.caster_m, 0.0)
    }

    /// The rig at speed v, caster l and added inertia J_A+.
    pub fn tyre(
        &self,
        speed_m_per_s: f64,
        caster_m: f64,
        extra_inertia_kgm2: f64,
    ) -> TyreDimensional {
        TyreDimensional {
            speed_m_per_s,
            caster_m,
            half_contact_m: self.half_contact_m,
            stiffness_n_per_m2: self.stiffness_n_per_m2,
            damping_ns_per_m2: self.damping_ns_per_m2,
            relaxation_m: self.relaxation_m,
            inertia_kgm2: self.inertia_kgm2(caster_m, extra_inertia_kgm2),
            torsional_stiffness_nm_per_rad: self.torsional_stiffness_nm_per_rad,
            torsional_damping_nms_per_rad: self.torsional_damping_nms_per_rad,
        }
    }
}

#[derive(Deserialize)]
struct RigPoint {
    name: String,
    kind: PresetKind,
    speed_m_per_s: f64,
    caster_m: f64,
    extra_inertia_kgm2: f64,
}

#[derive(Deserialize)]
struct RigJson {
    #[serde(flatten)]
    rig: Rig,
    points: Vec<RigPoint>,
}

#[derive(Deserialize)]
struct TrolleyJson {
    #[serde(flatten)]
    trolley: TrolleyDimensional,
    kappa_printed: f64,
    chi_printed: f64,
    wheel_jy_chi_consistent_kgm2: f64,
}

#[derive(Deserialize)]
struct PresetsJson {
    trolley: TrolleyJson,
    table_4_2: Vec<NamedTyre>,
    rig: RigJson,
}

/// All presets of the seed.
#[derive(Clone, Debug)]
pub struct Presets {
    /// Table 3.1 as printed (k_l = 100 N/m inferred, b_l = 0.2 N s/m).
    pub trolley: TrolleyDimensional,
    /// The printed dimensionless κ, χ of Table 3.1.
    pub trolley_kappa_chi: (f64, f64),
    /// J_wy that makes the dimensional set give the printed χ = 5.67.
    pub trolley_jwy_chi_consistent_kgm2: f64,
    /// Table 4.2 points A–K.
    pub table_4_2: Vec<TyrePreset>,
    /// The rig of Table 5.4.
    pub rig: Rig,
    /// Table 5.5 points M1–M4, S1–S4 and point Q of Fig 5.10(a).
    pub rig_points: Vec<TyrePreset>,
}

impl Presets {
    /// The parsed presets (parsed once; the JSON is part of the binary and checked by tests).
    pub fn get() -> &'static Presets {
        static P: OnceLock<Presets> = OnceLock::new();
        P.get_or_init(|| {
            Self::parse(PRESETS_JSON)
                .unwrap_or_else(|e| panic!("assets/presets.json is invalid: {e}"))
        })
    }

    fn parse(text: &str) -> Result<Presets, serde_json::Error> {
        let j: PresetsJson = serde_json::from_str(text)?;
        let rig = j.rig.rig;
        let rig_points = j
            .rig
            .points
            .into_iter()
            .map(|p| TyrePreset {
                source: p.kind.source(),
                kind: p.kind,
                name: p.name,
                tyre: rig.tyre(p.speed_m_per_s, p.caster_m, p.extra_inertia_kgm2),
            })
            .collect();
        Ok(Presets {
            trolley: j.trolley.trolley,
            trolley_kappa_chi: (j.trolley.kappa_printed, j.trolley.chi_printed),
            trolley_jwy_chi_consistent_kgm2: j.trolley.wheel_jy_chi_consistent_kgm2,
            table_4_2: j
                .table_4_2
                .into_iter()
                .map(|t| TyrePreset {
                    name: t.name,
                    kind: PresetKind::Table42,
                    source: PresetKind::Table42.source(),
                    tyre: t.tyre,
                })
                .collect(),
            rig,
            rig_points,
        })
    }

    /// A tyre preset by name (A–K, M1–M4, S1–S4).
    pub fn tyre(&self, name: &str) -> Option<&TyrePreset> {
        self.table_4_2
            .iter()
            .chain(self.rig_points.iter())
            .find(|p| p.name.eq_ignore_ascii_case(name))
    }
}
