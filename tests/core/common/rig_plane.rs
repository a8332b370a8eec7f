use shimmy_core::model::TyreDimensional;
use shimmy_core::model::presets::{Presets, Rig};

/// The belt's slowest speed, 0.5 km/h (sec. 5.1).
pub(crate) const V_MIN_M_PER_S: f64 = Rig::BELT_MIN_M_PER_S;

pub(crate) fn extra_inertia(t: &TyreDimensional) -> f64 {
    let rig = Presets::get().rig;
    rig.extra_inertia_kgm2(t)
}
