//! The rig's (v, l) plane by a second route: the counts along a row change exactly at the plane's
//! crossings, and a chart computed row by row equals the one computed at once.

use shimmy_core::model::ModelKind;
use shimmy_core::model::presets::Presets;
use shimmy_core::stability::boundary::BoundaryKind;
use shimmy_core::stability::chart::StabilityChart;
use shimmy_core::stability::plane::DimensionalPlane;

/// Along a row the count changes exactly at the plane's crossings, by their `delta_unstable`, and
/// the Hopf crossing at S3's caster (l = 0.04 m, J_A+ = 3.17) lies between M3 and S3.
#[test]
fn counts_change_at_the_row_crossings() {
    let plane = DimensionalPlane::rig(3.17);
    let l = 0.04;
    let xs = plane.row_crossings(l, (0.0, 1.0)).unwrap();
    assert!(!xs.is_empty());
    for x in &xs {
        assert_eq!(x.kind, BoundaryKind::Hopf);
        let before = plane.count_at(x.speed_m_per_s * (1.0 - 1e-4), l).unwrap() as i32;
        let after = plane.count_at(x.speed_m_per_s * (1.0 + 1e-4), l).unwrap() as i32;
        assert_eq!(
            after - before,
            x.delta_unstable,
            "at v = {}",
            x.speed_m_per_s
        );
        assert!(x.frequency_ratio > 0.3 && x.frequency_ratio < 1.2);
    }
    let last = xs.last().unwrap().speed_m_per_s;
    assert!(last > 0.186 && last < 0.25, "boundary at v = {last}");
    // ω_n of the row: (2ka³S)/J_A(l) with J_A(l) of (5.1)
    let t = Presets::get().rig.tyre(0.0, l, 3.17);
    assert_eq!(
        xs[0].omega_n_rad_per_s,
        t.omega_n_rad_per_s(ModelKind::Steer)
    );
}

/// A dimensional chart computed over several calls equals one computed at once, cell by cell equal
/// to the plane's counts, and its CSV says its axes are dimensional.
#[test]
fn a_dimensional_chart_refines_row_by_row() {
    let plane = DimensionalPlane::rig(0.0);
    let make = || StabilityChart::new_dimensional(plane, (0.0, 4.0), (0.0, 0.3), 12, 9).unwrap();
    let whole = make().compute_all();
    let mut parts = make();
    while !parts.is_complete() {
        parts.compute_rows(2);
    }
    assert_eq!(whole, parts);
    for (i, &l) in whole.l_axis.iter().enumerate() {
        for (j, &v) in whole.v_axis.iter().enumerate() {
            assert_eq!(whole.unstable[i][j], plane.count_at(v, l));
        }
    }
    assert!(whole.to_csv().starts_with("v_m_per_s,l_m,unstable\n"));
    assert!(
        StabilityChart::new_dimensional(plane, (1.0, 0.5), (0.0, 0.3), 4, 4).is_err(),
        "an empty speed range is rejected"
    );
}
