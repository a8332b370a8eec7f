//! The boundary surfaces' settings (issue 22, Figs 4.5 and 5.8): part of the persisted state and
//! of links (`surf`, `surfp`, `surffrom`, `surfto`, `surfn`, `surfrig`).

use crate::model::ModelKind;
use crate::stability::surface::ThirdParam;
use serde::{Deserialize, Serialize};

/// What the 3-D view of the boundary surfaces shows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurfaceSettings {
    /// The view is on (beside the chart, in the root locus's place).
    pub on: bool,
    /// The third axis besides V and L.
    pub third: ThirdParam,
    /// Its range, first slice.
    pub from: f64,
    /// Its range, last slice.
    pub to: f64,
    /// Slices (each a traced (V, L) chart of boundaries).
    pub slices: usize,
    /// The rig's parameter surfaces for J_A+ = 0, 0.25, 1, 3 kg m² (Fig 5.8; string with steering).
    pub rig: bool,
    /// Surfaces coloured by the vibration frequency ω (else by kind).
    pub color_by_omega: bool,
}

impl Default for SurfaceSettings {
    /// Off; ζ from 0 to 0.1 in 41 slices (Fig 4.5's axis).
    fn default() -> Self {
        SurfaceSettings {
            on: false,
            third: ThirdParam::Zeta,
            from: 0.0,
            to: 0.1,
            slices: 41,
            rig: false,
            color_by_omega: true,
        }
    }
}

impl SurfaceSettings {
    /// Most slices the page computes (the core allows more: a link asking for them is refused
    /// with a notice, so the page never starts a minute-long job by accident).
    pub const MAX_SLICES: usize = 101;

    /// The added inertias of Fig 5.8's parameter surfaces [kg m²].
    pub const RIG_EXTRA_INERTIAS_KGM2: [f64; 4] = [0.0, 0.25, 1.0, 3.0];

    /// Whether the settings can be used for `kind`; why not.
    pub fn check(&self, kind: ModelKind) -> Result<(), String> {
        if !self.third.is_read_by(kind) {
            return Err(format!(
                "the {} has no parameter {}",
                kind.label(),
                self.third.name()
            ));
        }
        if !(self.from.is_finite() && self.to.is_finite() && self.to > self.from) {
            return Err(format!(
                "the range {} … {} of {} is empty or not finite",
                self.from,
                self.to,
                self.third.name()
            ));
        }
        if !(2..=Self::MAX_SLICES).contains(&self.slices) {
            return Err(format!(
                "{} slices: the page computes 2–{}",
                self.slices,
                Self::MAX_SLICES
            ));
        }
        if self.rig && kind != ModelKind::Steer {
            return Err("the rig's parameter surfaces belong to the string with steering".into());
        }
        Ok(())
    }

    /// The window of the third axis.
    pub fn range(&self) -> (f64, f64) {
        (self.from, self.to)
    }
}
