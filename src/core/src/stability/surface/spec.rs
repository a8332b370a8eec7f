//! What a set of boundary surfaces is computed over: a model, the (V, L) window, a third
//! parameter p (ζ, Σ, K, B or κ) from A to B in n slices, and how each slice is traced; checked
//! into a typed [`SurfaceError`] before any work.

use super::error::SurfaceError;
use super::rig::RigSurfaceSpec;
use super::third::ThirdParam;
use crate::model::params::RIGID_L_MIN;
use crate::model::{ModelKind, ModelParams};
use crate::stability::boundary::BoundarySpec;
use serde::{Deserialize, Serialize};

/// Most slices of one computation (a finer stack costs more than the page's budget and adds
/// nothing a 3-D view shows).
pub const MAX_SLICES: usize = 201;

/// Columns scanned for saddle-node lines on a scanned slice (they may run along the rows: the
/// undamped brush's L_SN = −1/3, (4.48)).
pub const SN_COLUMNS: usize = 4;

/// Most count cells per side of a slice.
pub const MAX_COUNT_CELLS: usize = 64;

/// The boundary surfaces to compute: the D-subdivision curves (4.50) of the (V, L) slices at
/// p = A, …, B (n slices, equally spaced, both ends included), stitched into triangle meshes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurfaceSpec {
    /// The model and its other parameters (V, L and the third one are set per slice point).
    pub base: ModelParams,
    /// The third axis.
    pub third: ThirdParam,
    /// Its range (A, B).
    pub range: (f64, f64),
    /// Slices n, 2..=[`MAX_SLICES`].
    pub slices: usize,
    /// V window.
    pub v_range: (f64, f64),
    /// L window.
    pub l_range: (f64, f64),
    /// Largest ω traced (8π, as the charts).
    pub omega_max: f64,
    /// Rows scanned for seeds on a fully seeded slice (32, as the charts).
    pub seed_rows: usize,
    /// Every this many slices (and at the first and last) the rows are scanned for new curves;
    /// the slices between are traced from the previous slice's curves alone (1: scan every slice).
    pub reseed_every: usize,
    /// Count cells per slice (n_V, n_L) for the regions' unstable-root counts; (0, 0): none.
    pub count_cells: (usize, usize),
    /// The rig's parameter surfaces (Fig 5.8), if any.
    #[serde(default)]
    pub rig: Option<RigSurfaceSpec>,
}

impl SurfaceSpec {
    /// Defaults: ω_max = 8π, 32 seed rows, a full scan every 4th slice, 20 × 20 count cells, no
    /// rig.
    pub fn new(
        base: ModelParams,
        third: ThirdParam,
        range: (f64, f64),
        slices: usize,
        v_range: (f64, f64),
        l_range: (f64, f64),
    ) -> Self {
        SurfaceSpec {
            base,
            third,
            range,
            slices,
            v_range,
            l_range,
            omega_max: 8.0 * std::f64::consts::PI,
            seed_rows: 32,
            reseed_every: 4,
            count_cells: (20, 20),
            rig: None,
        }
    }

    /// Fig 4.5: the brush tyre's surfaces over V 0–0.3, L 0–5, ζ 0–0.1 in 41 slices.
    pub fn fig_4_5() -> Self {
        SurfaceSpec::new(
            ModelParams::new(ModelKind::Brush),
            ThirdParam::Zeta,
            (0.0, 0.1),
            41,
            (0.0, 0.3),
            (0.0, 5.0),
        )
    }

    /// Fig 5.8: the steer model at the rig's Σ, K, B (Table 5.4) over V 0–8, L 0–8, ζ 0–0.1 in
    /// 41 slices, with the rig's parameter surfaces for the added inertias `extra_inertia_kgm2`
    /// (J_A+ = 0, 0.25, 1, 3 kg m² in the figure).
    pub fn fig_5_8(extra_inertia_kgm2: &[f64]) -> Self {
        let rig = RigSurfaceSpec::fig_5_9(extra_inertia_kgm2);
        SurfaceSpec {
            rig: Some(rig.clone()),
            ..SurfaceSpec::new(
                rig.base(),
                ThirdParam::Zeta,
                (0.0, 0.1),
                41,
                (0.0, 8.0),
                (0.0, 8.0),
            )
        }
    }

    /// p of slice k.
    pub fn value(&self, k: usize) -> f64 {
        let (a, b) = self.range;
        if k + 1 >= self.slices {
            return b;
        }
        a + (b - a) * k as f64 / (self.slices - 1).max(1) as f64
    }

    /// Every slice's p.
    pub fn values(&self) -> Vec<f64> {
        (0..self.slices).map(|k| self.value(k)).collect()
    }

    /// The parameters at p (V, L as in `base`).
    pub fn params_at(&self, p: f64) -> ModelParams {
        self.third.with(&self.base, p)
    }

    /// The (V, L) boundary problem of the slice at p, with `seed_rows` row scans.
    pub fn boundary_spec(&self, p: f64, seed_rows: usize) -> BoundarySpec {
        BoundarySpec {
            seed_rows,
            sn_columns: if seed_rows > 0 { SN_COLUMNS } else { 0 },
            omega_max: self.omega_max,
            ..BoundarySpec::new(self.params_at(p), self.v_range, self.l_range)
        }
    }

    /// Whether slice k is scanned for new curves.
    pub fn is_reseeded(&self, k: usize) -> bool {
        k == 0 || k + 1 == self.slices || k.is_multiple_of(self.reseed_every.max(1))
    }

    /// Checks every input; the first problem as a typed error.
    pub fn validate(&self) -> Result<(), SurfaceError> {
        if !self.third.is_read_by(self.base.kind) {
            return Err(SurfaceError::NotAParameter {
                third: self.third,
                model: self.base.kind,
            });
        }
        if !(2..=MAX_SLICES).contains(&self.slices) {
            return Err(SurfaceError::Slices {
                n: self.slices,
                max: MAX_SLICES,
            });
        }
        for (name, (a, b)) in [
            (self.third.name(), self.range),
            ("V", self.v_range),
            ("L", self.l_range),
        ] {
            for value in [a, b] {
                if !value.is_finite() {
                    return Err(SurfaceError::NotFinite { name, value });
                }
            }
            if b <= a {
                return Err(SurfaceError::EmptyRange {
                    name,
                    from: a,
                    to: b,
                });
            }
        }
        if self.v_range.0 < 0.0 {
            return Err(SurfaceError::Setting {
                name: "V-min",
                value: self.v_range.0,
                bounds: "[0, V-max): the towing speed is not negative",
            });
        }
        let settings = [
            (
                "omega_max",
                self.omega_max,
                self.omega_max > 0.0 && self.omega_max <= 1e3,
                "(0, 1000]",
            ),
            (
                "seed_rows",
                self.seed_rows as f64,
                (1..=4000).contains(&self.seed_rows),
                "1..=4000",
            ),
            (
                "reseed_every",
                self.reseed_every as f64,
                (1..=MAX_SLICES).contains(&self.reseed_every),
                "1..=201",
            ),
            (
                "count cells along V",
                self.count_cells.0 as f64,
                self.count_cells.0 <= MAX_COUNT_CELLS,
                "0..=64",
            ),
            (
                "count cells along L",
                self.count_cells.1 as f64,
                self.count_cells.1 <= MAX_COUNT_CELLS
                    && (self.count_cells.1 == 0) == (self.count_cells.0 == 0),
                "0..=64 (0 with 0 along V)",
            ),
        ];
        for (name, value, ok, bounds) in settings {
            if !ok {
                return Err(SurfaceError::Setting {
                    name,
                    value,
                    bounds,
                });
            }
        }
        // every corner of the stack within the model's accepted ranges (a rigid wheel's window
        // may end at L = 0, where (3.23) is singular: its corner is checked just inside, as the
        // tracer and the count cells never evaluate L = 0 itself)
        let v_lo = self.v_range.0.max(1e-3 * self.v_range.1);
        let inside = |l: f64, into: f64| {
            if self.base.kind == ModelKind::Rigid && l.abs() < RIGID_L_MIN {
                into * RIGID_L_MIN
            } else {
                l
            }
        };
        let (l_lo, l_hi) = (inside(self.l_range.0, 1.0), inside(self.l_range.1, -1.0));
        for p in [self.range.0, self.range.1] {
            for (v, l) in [
                (v_lo, l_lo),
                (v_lo, l_hi),
                (self.v_range.1, l_lo),
                (self.v_range.1, l_hi),
            ] {
                self.params_at(p).at(v, l).check_ranges()?;
            }
        }
        if let Some(rig) = &self.rig {
            rig.check_against(&self.base, self.third)?;
        }
        Ok(())
    }
}
