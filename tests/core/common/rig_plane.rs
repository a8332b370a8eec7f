use shimmy_core::model::TyreDimensional;
use shimmy_core::model::presets::{Presets, Rig};

/// The belt's slowest speed, 0.5 km/h (sec. 5.1).
pub(crate) const V_MIN_M_PER_S: f64 = Rig::BELT_MIN_M_PER_S;

pub(crate) fn extra_inertia(t: &TyreDimensional) -> f64 {
    let rig = Presets::get().rig;
    rig.extra_inertia_kgm2(t)
}

/// The linear theory's Hopf crossings of the rig's row l = `caster_m` (J_A+ = `extra_inertia_kgm2`)
/// over `range` [m/s], ascending: the exact row crossings of the characteristic roots.
pub(crate) fn row_hopf_speeds(
    extra_inertia_kgm2: f64,
    caster_m: f64,
    range: (f64, f64),
) -> Vec<f64> {
    shimmy_core::stability::plane::DimensionalPlane::rig(extra_inertia_kgm2)
        .row_crossings(caster_m, range)
        .expect("the row's crossings")
        .iter()
        .filter(|c| c.kind == shimmy_core::stability::boundary::BoundaryKind::Hopf)
        .map(|c| c.speed_m_per_s)
        .collect()
}

/// The parameter values of a branch's folds, in order.
pub(crate) fn fold_values(events: &[shimmy_core::orbit::BranchEvent]) -> Vec<f64> {
    events
        .iter()
        .filter_map(|e| match e {
            shimmy_core::orbit::BranchEvent::Fold { value, .. } => Some(*value),
            _ => None,
        })
        .collect()
}
