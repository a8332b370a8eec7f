//! Stability charts in a dimensional (v [m/s], l [m]) plane (sec. 5.3, Figs 3.4, 5.9, 5.10).
//!
//! A dimensional set of parameters is a surface in the dimensionless parameter space: ω_n, ζ and
//! the other dimensionless numbers change with the caster length l (the rig's J_A(l) of (5.1), S(L)
//! in ω_n of (4.76), ζ of (4.77), the trolley's J_0(l) of (3.20)). Along a row of fixed l, however,
//! they are all fixed and V ∝ v (4.78), (3.20): a row of the dimensional chart is a row of the
//! dimensionless one at L(l), with its own parameters. Counts and boundary crossings therefore come
//! from the same exact machinery ([`count_at`], [`row_crossings_below`]) row by row.

use super::boundary::BoundaryKind;
use super::count::count_at;
use super::crossings::row_crossings_below;
use crate::model::presets::Rig;
use crate::model::{ModelKind, ModelParams, ParamError, TrolleyDimensional, TyreDimensional};
use serde::{Deserialize, Serialize};

/// Largest dimensionless frequency followed by [`DimensionalPlane::row_crossings`], as for the
/// (V, L) boundaries (8π).
const OMEGA_MAX: f64 = 8.0 * std::f64::consts::PI;

/// A dimensional parameter set whose (v, l) plane is charted.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum DimensionalPlane {
    /// The Table 3.1 trolley (rigid wheel), ω_n = l √(k_l/J_0(l)) (3.21).
    Trolley(TrolleyDimensional),
    /// A tyre with a fixed yaw inertia J_A (Tables 4.1–4.2).
    Tyre {
        /// Its parameters (speed and caster are the chart's axes).
        tyre: TyreDimensional,
        /// Brush, string or string with steering.
        kind: ModelKind,
    },
    /// The rig of Table 5.4 with J_A(l) = 0.1561 + 2.539 (0.036 + l)² + J_A+ (5.1).
    Rig {
        /// Table 5.4.
        rig: Rig,
        /// The added inertia J_A+ [kg m²] (0 and 3.17 in Fig 5.10, 0…3 in Fig 5.9).
        extra_inertia_kgm2: f64,
        /// The model charted (the seed: string with steering, B = 260).
        kind: ModelKind,
    },
}

/// Where a row of the plane meets a stability boundary.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct PlaneCrossing {
    /// Towing speed [m/s].
    pub speed_m_per_s: f64,
    /// Caster length [m].
    pub caster_m: f64,
    /// Hopf (a pair ±iω crosses) or saddle-node (λ = 0).
    pub kind: BoundaryKind,
    /// Vibration frequency relative to the row's ω_n (ωV for the tyres, ω for the rigid wheel);
    /// 0 on a saddle-node boundary.
    pub frequency_ratio: f64,
    /// The row's natural angular frequency ω_n(l) [rad/s].
    pub omega_n_rad_per_s: f64,
    /// Change of the unstable count as v increases through the crossing.
    pub delta_unstable: i32,
}

impl DimensionalPlane {
    /// The rig of Table 5.4 (string with steering) with added inertia J_A+.
    pub fn rig(extra_inertia_kgm2: f64) -> Self {
        DimensionalPlane::Rig {
            rig: crate::model::presets::Presets::get().rig,
            extra_inertia_kgm2,
            kind: ModelKind::Steer,
        }
    }

    /// The model of the dimensionless points.
    pub fn kind(&self) -> ModelKind {
        match self {
            DimensionalPlane::Trolley(_) => ModelKind::Rigid,
            DimensionalPlane::Tyre { kind, .. } | DimensionalPlane::Rig { kind, .. } => *kind,
        }
    }

    /// The tyre at (v, l), `None` for the trolley.
    pub fn tyre_at(&self, speed_m_per_s: f64, caster_m: f64) -> Option<TyreDimensional> {
        match *self {
            DimensionalPlane::Trolley(_) => None,
            DimensionalPlane::Tyre { tyre, .. } => Some(TyreDimensional {
                speed_m_per_s,
                caster_m,
                ..tyre
            }),
            DimensionalPlane::Rig {
                rig,
                extra_inertia_kgm2,
                ..
            } => Some(rig.tyre(speed_m_per_s, caster_m, extra_inertia_kgm2)),
        }
    }

    /// The dimensionless point at (v, l): (3.20)–(3.22) for the trolley, (4.76)–(4.78) for a tyre.
    pub fn params_at(&self, speed_m_per_s: f64, caster_m: f64) -> Result<ModelParams, ParamError> {
        match self {
            DimensionalPlane::Trolley(t) => TrolleyDimensional {
                speed_m_per_s,
                caster_m,
                ..*t
            }
            .to_params(),
            _ => match self.tyre_at(speed_m_per_s, caster_m) {
                Some(t) => t.to_params(self.kind()),
                None => Err(ParamError {
                    name: "plane",
                    value: f64::NAN,
                    reason: "no tyre".into(),
                }),
            },
        }
    }

    /// ω_n at caster length l [rad/s] ((3.21) or (4.76)).
    pub fn omega_n_rad_per_s(&self, caster_m: f64) -> f64 {
        match self {
            DimensionalPlane::Trolley(t) => {
                TrolleyDimensional { caster_m, ..*t }.omega_n_rad_per_s()
            }
            _ => self
                .tyre_at(0.0, caster_m)
                .map_or(f64::NAN, |t| t.omega_n_rad_per_s(self.kind())),
        }
    }

    /// Exact unstable-root count at (v, l); `None` on a boundary or where the point is rejected.
    pub fn count_at(&self, speed_m_per_s: f64, caster_m: f64) -> Option<u16> {
        let p = self.params_at(speed_m_per_s, caster_m).ok()?;
        count_at(&p, p.v, p.l)
    }

    /// Exact counts along the row of caster length `caster_m`.
    pub fn row_counts(&self, caster_m: f64, speeds_m_per_s: &[f64]) -> Vec<Option<u16>> {
        speeds_m_per_s
            .iter()
            .map(|&v| self.count_at(v, caster_m))
            .collect()
    }

    /// Every boundary crossing of the row with v in (v_min, v_max], ascending in v.
    pub fn row_crossings(
        &self,
        caster_m: f64,
        (v_min, v_max): (f64, f64),
    ) -> Result<Vec<PlaneCrossing>, ParamError> {
        // V per unit v along the row (V ∝ v at fixed l)
        let unit = self.params_at(1.0, caster_m)?;
        let per_m_per_s = unit.v;
        let omega_n = self.omega_n_rad_per_s(caster_m);
        let tyre = unit.kind.is_tyre();
        Ok(
            row_crossings_below(&unit, v_min * per_m_per_s, v_max * per_m_per_s, OMEGA_MAX)?
                .into_iter()
                .map(|c| PlaneCrossing {
                    speed_m_per_s: c.v / per_m_per_s,
                    caster_m,
                    kind: if c.omega == 0.0 {
                        BoundaryKind::SaddleNode
                    } else {
                        BoundaryKind::Hopf
                    },
                    frequency_ratio: if tyre { c.omega * c.v } else { c.omega },
                    omega_n_rad_per_s: omega_n,
                    delta_unstable: c.delta_unstable,
                })
                .collect(),
        )
    }

    /// The intervals of v in `range` where the row's straight rolling at `caster_m` is linearly
    /// unstable (Fig 5.23b's shaded speeds), ascending: the exact count at the range's start, then
    /// its changes at the row's exact crossings ([`Self::row_crossings`]). An error in words if
    /// the row is rejected or its first speed lies on a boundary.
    pub fn unstable_intervals(
        &self,
        caster_m: f64,
        range: (f64, f64),
    ) -> Result<Vec<(f64, f64)>, String> {
        let crossings = self
            .row_crossings(caster_m, range)
            .map_err(|e| e.to_string())?;
        let mut count = self
            .count_at(range.0, caster_m)
            .map(i32::from)
            .ok_or("no exact count at the row's first speed")?;
        let mut out = Vec::new();
        let mut open = (count > 0).then_some(range.0);
        for c in crossings
            .iter()
            .filter(|c| matches!(c.kind, BoundaryKind::Hopf | BoundaryKind::SaddleNode))
        {
            count += c.delta_unstable;
            match (open, count > 0) {
                (None, true) => open = Some(c.speed_m_per_s),
                (Some(a), false) => {
                    out.push((a, c.speed_m_per_s));
                    open = None;
                }
                _ => {}
            }
        }
        if let Some(a) = open {
            out.push((a, range.1));
        }
        Ok(out)
    }

    /// The crossings of `rows` cell-centred rows of the window (rows the model rejects are skipped).
    pub fn crossings(
        &self,
        v_range: (f64, f64),
        l_range: (f64, f64),
        rows: usize,
    ) -> Vec<PlaneCrossing> {
        let h = (l_range.1 - l_range.0) / rows.max(1) as f64;
        (0..rows)
            .filter_map(|i| {
                self.row_crossings(l_range.0 + (i as f64 + 0.5) * h, v_range)
                    .ok()
            })
            .flatten()
            .collect()
    }
}
