//! The rig's stability chart in the dimensional (v, l) plane (sec. 5.3, Figs 5.9–5.10, Table 5.5).

use crate::common::rig_plane::*;
use shimmy_core::model::ModelKind;
use shimmy_core::model::presets::Presets;
use shimmy_core::stability::boundary::BoundaryKind;
use shimmy_core::stability::chart::count_at;
use shimmy_core::stability::plane::DimensionalPlane;

/// Table 5.5 / sec. 5.3.2: M1 and M2 lie in the theoretically stable domain, S1–S4 in the unstable
/// one; the plane's count at each point is the count of the preset's own dimensionless point.
#[test]
fn table_5_5_points_are_stable_or_unstable_as_the_seed_says() {
    for t in &Presets::get().rig_points {
        let plane = DimensionalPlane::rig(extra_inertia(&t.tyre));
        let n = plane
            .count_at(t.tyre.speed_m_per_s, t.tyre.caster_m)
            .unwrap_or_else(|| panic!("{} has no count", t.name));
        let p = t.tyre.to_params(ModelKind::Steer).unwrap();
        assert_eq!(Some(n), count_at(&p, p.v, p.l), "{}", t.name);
        match t.name.as_str() {
            "M1" | "M2" => assert_eq!(n, 0, "{} should be linearly stable", t.name),
            s if s.starts_with('S') => assert!(n >= 2, "{} should shimmy, count {n}", t.name),
            _ => {}
        }
    }
}

/// Table 5.4's dimensionless numbers: Σ = 3.29, K = 0, B = 260.
#[test]
fn the_rig_plane_has_table_5_4_dimensionless_numbers_on_every_row() {
    let plane = DimensionalPlane::rig(3.17);
    for l in [0.02, 0.1, 0.3] {
        let p = plane.params_at(1.0, l).unwrap();
        assert!((p.sigma - 3.29).abs() < 0.005, "Σ = {}", p.sigma);
        assert_eq!(p.k, 0.0);
        assert!((p.b - 260.0).abs() < 1.0, "B = {}", p.b);
        assert!((p.l - l / 0.0395).abs() < 1e-12);
    }
}

/// Fig 5.9: with J_A+ = 0 there is no unstable island above the lower boundary in the realisable
/// window (v ≥ 0.5 km/h, l ≤ 0.3 m); adding J_A+ = 3.17 kg m² brings the upper island into it.
#[test]
fn added_inertia_brings_the_upper_island_into_the_rig_window() {
    let upper = |extra: f64| {
        let plane = DimensionalPlane::rig(extra);
        let mut unstable = 0;
        for i in 0..20 {
            let l = 0.2 + 0.005 * i as f64;
            for j in 0..40 {
                let v = V_MIN_M_PER_S + 0.05 * j as f64;
                if plane.count_at(v, l).unwrap_or(0) > 0 {
                    unstable += 1;
                }
            }
        }
        unstable
    };
    assert_eq!(upper(0.0), 0);
    assert!(upper(3.17) > 20, "upper island cells: {}", upper(3.17));
    let plane = DimensionalPlane::rig(3.17);
    assert_eq!(plane.count_at(0.5, 0.27), Some(2));
    assert_eq!(plane.count_at(0.5, 0.18), Some(0));
}

/// Point Q (sec. 5.3.4, Fig 5.18: quasi-periodic vibration measured at l = 0.015 m, v = 0.28 m/s,
/// J_A+ = 0) lies just on the stable side of the theory's lower Hopf boundary, whose frequency is
/// near the seed's f1 ≈ 0.23 f_n (theory here ≈ 0.17 f_n).
#[test]
fn point_q_is_next_to_the_low_frequency_hopf_boundary() {
    let q = Presets::get().tyre("Q").unwrap();
    assert_eq!(q.source, "Fig 5.18");
    let (v, l) = (q.tyre.speed_m_per_s, q.tyre.caster_m);
    let plane = DimensionalPlane::rig(extra_inertia(&q.tyre));
    assert_eq!(extra_inertia(&q.tyre), 0.0);
    assert_eq!(plane.count_at(v, l), Some(0));
    let first = plane.row_crossings(l, (0.0, 4.0)).unwrap()[0];
    assert_eq!(first.kind, BoundaryKind::Hopf);
    assert!(
        first.speed_m_per_s > v && first.speed_m_per_s < 1.06 * v,
        "{first:?}"
    );
    assert!(
        first.frequency_ratio > 0.15 && first.frequency_ratio < 0.23,
        "{first:?}"
    );
}

/// Table 5.5's points are typed as the seed prints them: M1–M4 measured, S1–S4 their
/// simulations with sliding; Q measured (Fig 5.18), Q21 simulated (Figs 5.19–5.21); A–K are
/// Table 4.2's and not the rig's.
#[test]
fn preset_kinds_are_the_seeds() {
    use shimmy_core::model::presets::PresetKind;
    let ps = Presets::get();
    for p in &ps.rig_points {
        let want = match p.name.as_str() {
            "Q" => PresetKind::QuasiPeriodicMeasured,
            "Q21" => PresetKind::QuasiPeriodicSimulated,
            n if n.starts_with('M') => PresetKind::Measured,
            n if n.starts_with('S') => PresetKind::Simulated,
            n => panic!("unexpected rig point {n}"),
        };
        assert_eq!(p.kind, want, "{}", p.name);
        assert!(p.is_rig() && p.kind.slides() == (want != PresetKind::Measured));
        assert_eq!(p.source, p.kind.source());
    }
    assert_eq!(ps.rig_points.len(), 10);
    assert!(
        ps.table_4_2
            .iter()
            .all(|p| !p.is_rig() && p.source == "Table 4.2")
    );
}
