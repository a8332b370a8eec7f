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

/// The rig chart's boundary lines (J_A+ = 3.17, Fig 5.10, 150 rows over 0–0.3 m) by a second route:
/// midway between two joined rows a fresh row's crossing of the same kind lies where the line's
/// segment puts it (within half the segment's step in v, and 5 mm/s), and the thin tongue at
/// v ≈ 0.07–0.15 m/s is closed by caps at both its tips (the dots of this tongue were the issue's
/// "thick jagged band").
#[test]
fn the_rig_charts_crossing_lines_follow_unscanned_rows() {
    use shimmy_core::stability::crossing_lines::{RowGrid, crossing_lines};
    let plane = DimensionalPlane::rig(3.17);
    let (v, l) = ((0.0, 4.0), (0.0, 0.3));
    let xs = plane.crossings(v, l, 150);
    let lines = crossing_lines(&xs, v.1 - v.0, RowGrid::centred(l, 150));
    // joints only between neighbouring rows (rows without crossings lie between the flat boundary
    // at l ≈ 0.163 m and the upper island, whose tip was once joined across them)
    let step = (l.1 - l.0) / 150.0;
    for c in &lines {
        for w in c.points.windows(2) {
            assert!(
                (w[1][1] - w[0][1]).abs() <= 1.01 * step,
                "a joint from {:?} to {:?}",
                w[0],
                w[1]
            );
        }
    }
    let joined: usize = lines.iter().map(|c| c.points.len()).sum();
    let caps: Vec<_> = lines
        .iter()
        .filter(|c| c.points.len() == 2 && c.points[0][1] == c.points[1][1])
        .collect();
    assert_eq!(
        joined,
        xs.len() + 2 * caps.len(),
        "every crossing on one line"
    );
    let in_tongue = |c: &&&shimmy_core::stability::crossing_lines::CrossingLine| {
        c.points.iter().all(|p| p[0] > 0.06 && p[0] < 0.16)
    };
    let tips: Vec<f64> = caps
        .iter()
        .filter(in_tongue)
        .map(|c| c.points[0][1])
        .collect();
    assert!(
        tips.iter().any(|&l| l < 0.02) && tips.iter().any(|&l| l > 0.12),
        "the tongue's tips: caps at l = {tips:?}"
    );
    // the upper island's lower tip (l ≈ 0.2 m, v ≈ 0.4 m/s) is capped, its top (the window's
    // edge) is not
    assert!(
        caps.iter().any(|c| c.points[0][1] > 0.19
            && c.points[0][1] < 0.215
            && c.points[0][0] > 0.3
            && c.points[0][0] < 0.6),
        "the upper island's tip: caps {:?}",
        caps.iter().map(|c| c.points[0]).collect::<Vec<_>>()
    );
    assert!(
        caps.iter().all(|c| c.points[0][1] < 0.299),
        "no cap on the window's last row"
    );
    let mut checked = 0;
    for line in lines.iter().filter(|c| c.points.len() > 2) {
        for w in line.points.windows(2).step_by(7) {
            let (a, b) = (w[0], w[1]);
            let lm = 0.5 * (a[1] + b[1]);
            let want = 0.5 * (a[0] + b[0]);
            let fresh = plane.row_crossings(lm, v).unwrap();
            let best = fresh
                .iter()
                .filter(|c| c.kind == line.kind)
                .map(|c| (c.speed_m_per_s - want).abs())
                .fold(f64::INFINITY, f64::min);
            let tol = 0.5 * (a[0] - b[0]).abs() + 5e-3;
            assert!(
                best <= tol,
                "at l = {lm}: line's v {want}, nearest crossing off by {best} (tol {tol})"
            );
            checked += 1;
        }
    }
    assert!(checked > 30, "{checked} segments checked");
}
