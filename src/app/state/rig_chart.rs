//! The rig's chart settings (sec. 5.3, Figs 5.9–5.10): part of the persisted state.

use crate::stability::plane::DimensionalPlane;
use serde::{Deserialize, Serialize};

/// The rig's chart in the dimensional (v, l) plane (sec. 5.3, Figs 5.9–5.10): every row of caster
/// length l has the rig's own J_A(l) (5.1), ω_n(l) and ζ(l) (4.76)–(4.78).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigChart {
    /// The added yaw inertia J_A+ [kg m²] (Fig 5.10: 0 and 3.17).
    pub extra_inertia_kgm2: f64,
    /// Towing speed window [m/s].
    pub v_m_per_s: (f64, f64),
    /// Caster length window [m].
    pub l_m: (f64, f64),
}

impl RigChart {
    /// Largest J_A+ offered [kg m²].
    pub const MAX_EXTRA_INERTIA_KGM2: f64 = 10.0;

    /// The window of Figs 5.9–5.10 (0–4 m/s, 0–0.3 m) with added inertia J_A+.
    pub fn fig_5_10(extra_inertia_kgm2: f64) -> Self {
        RigChart {
            extra_inertia_kgm2,
            v_m_per_s: (0.0, 4.0),
            l_m: (0.0, 0.3),
        }
    }

    /// The plane charted: the Table 5.4 rig, string with steering.
    pub fn plane(&self) -> DimensionalPlane {
        DimensionalPlane::rig(self.extra_inertia_kgm2)
    }

    /// Whether a link's values can be used (the belt's 0–5 m/s, the rig's −0.02–0.36 m, 0 ≤ J_A+ ≤ 10).
    pub fn is_usable(&self) -> bool {
        let (v, l) = (self.v_m_per_s, self.l_m);
        self.extra_inertia_kgm2.is_finite()
            && (0.0..=Self::MAX_EXTRA_INERTIA_KGM2).contains(&self.extra_inertia_kgm2)
            && v.0 >= 0.0
            && v.1 > v.0
            && v.1 <= 20.0
            && l.0 >= -0.1
            && l.1 > l.0
            && l.1 <= 1.0
    }
}
