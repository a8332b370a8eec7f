//! The (v, l) chart of Fig 3.8 at one b_l ([`FoldChart`]: the Hopf boundary with its sense (3.34),
//! the fold curves of cycles, the bistable region) and its window ([`FoldChartSpec`]).

use crate::continuation::EvalError;
use crate::orbit::bistable::Polygon;
use crate::orbit::fold::FoldCurve;
use crate::orbit::rigid::RigidFamily;
use crate::orbit::trolley::trolley;
use serde::Serialize;

/// A point of the Hopf boundary in (v, l).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct HopfMark {
    /// v [m/s].
    pub v_m_per_s: f64,
    /// l [m].
    pub l_m: f64,
    /// Hopf frequency [Hz].
    pub frequency_hz: f64,
    /// Δ > 0 (3.34): subcritical.
    pub subcritical: Option<bool>,
}

/// The (v, l) chart of Fig 3.8 at one b_l.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FoldChart {
    /// The Hopf boundary, column by column.
    pub hopf: Vec<HopfMark>,
    /// Fold curves of cycles.
    pub folds: Vec<FoldCurve>,
    /// The bistable region(s).
    pub bistable: Vec<Polygon>,
    /// What failed on the way (the rest was kept).
    pub notes: Vec<String>,
}

/// The window and resolution of a fold chart ([`super::FoldChartJob`]).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FoldChartSpec {
    /// b_l [N s/m].
    pub bl_ns_per_m: f64,
    /// k_l [N/m].
    pub kl_n_per_m: f64,
    /// v window [m/s].
    pub v_m_per_s: (f64, f64),
    /// l window [m].
    pub l_m: (f64, f64),
    /// Columns for the Hopf boundary and the region.
    pub columns: usize,
    /// Columns of v where cycles are looked for to seed the fold curves.
    pub seed_columns: usize,
}

impl FoldChartSpec {
    /// Fig 3.8's window (v 0–8 m/s, l 0–0.1 m) at b_l.
    pub fn fig_3_8(bl_ns_per_m: f64) -> Self {
        FoldChartSpec {
            bl_ns_per_m,
            kl_n_per_m: 100.0,
            v_m_per_s: (0.05, 8.0),
            l_m: (0.001, 0.1),
            columns: 40,
            seed_columns: 4,
        }
    }

    /// The window and resolution checked, then the rigid wheel at the window's corner.
    /// Checks the window and the trolley's b_l, k_l (the accepted ranges in the error), and gives
    /// the trolley's family.
    pub fn validate(&self) -> Result<RigidFamily, EvalError> {
        let (v0, v1) = self.v_m_per_s;
        let (l0, l1) = self.l_m;
        let ok = [v0, v1, l0, l1, self.bl_ns_per_m, self.kl_n_per_m]
            .iter()
            .all(|x| x.is_finite())
            && v0 > 0.0
            && v1 > v0
            && v1 <= 100.0
            && l0 > 0.0
            && l1 > l0
            && l1 <= 2.0
            && (2..=400).contains(&self.columns)
            && (1..=32).contains(&self.seed_columns);
        if ok {
            RigidFamily::new(trolley(v0, l0, self.bl_ns_per_m, self.kl_n_per_m))
        } else {
            Err(EvalError(format!(
                "fold chart window v {:?} m/s, l {:?} m with {} columns, {} seed columns: need 0 < v_min < v_max ≤ 100, 0 < l_min < l_max ≤ 2, 2–400 columns, 1–32 seed columns",
                self.v_m_per_s, self.l_m, self.columns, self.seed_columns
            )))
        }
    }
}

/// A_ψ [rad] at which the fold chart's seed branches stop (75°: the folds of Figs 3.7–3.10 lie
/// below 1.3 rad; beyond, each shot costs up to ten times the integrator steps).
pub const SEED_AMPLITUDE_MAX_RAD: f64 = 1.35;
