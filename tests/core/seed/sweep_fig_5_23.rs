//! Fig 5.23 (sec. 5.3.5): micro-shimmy of the rig at l = 0.300 m, J_A+ = 3.17 kg m², with sliding
//! (F_z = 180 N, µs = 1.5, µd = 1.0). The seed's numbers: straight rolling linearly unstable for
//! about 0.44–0.75 m/s; the stable branch stays small (≲ 0.02 rad) over 0.25–0.6 m/s; heating
//! observed at 0.25–0.6 m/s; the stable branch reaches below 0.44 m/s (bistable), with an unstable
//! branch between it and straight rolling (the dashed line of panel (c)).
//!
//! What the model does not reproduce is documented in the README (nonlinear section): the stable
//! branch ends between 0.35 and 0.40 m/s, not at 0.25 m/s.

use shimmy_core::model::ModelKind;
use shimmy_core::model::presets::Presets;
use shimmy_core::sim::sweep::{Direction, SweepJob, SweepPoint, SweepSpec};
use shimmy_core::sim::tyre::{Friction, TyreSimConfig};
use shimmy_core::stability::boundary::BoundaryKind;
use shimmy_core::stability::plane::DimensionalPlane;

const L: f64 = 0.300;
const JA_PLUS: f64 = 3.17;

fn base() -> TyreSimConfig {
    let t = Presets::get().rig.tyre(0.3, L, JA_PLUS);
    TyreSimConfig {
        friction: Some(Friction::rig()),
        psi_dot0_rad_per_s: -0.1,
        ..TyreSimConfig::new(t)
    }
}

#[test]
fn the_rigs_friction_is_the_seeds() {
    let f = Friction::rig();
    assert_eq!(
        (f.normal_load_n, f.mu_static, f.mu_dynamic),
        (180.0, 1.5, 1.0)
    );
}

/// Panel (b): Re λ > 0 for about 0.44–0.75 m/s. The linear code's Hopf crossings of the row.
#[test]
fn straight_rolling_is_linearly_unstable_for_about_0_44_to_0_75() {
    let c = DimensionalPlane::rig(JA_PLUS)
        .row_crossings(L, (0.1, 1.5))
        .expect("row crossings");
    let hopf: Vec<_> = c.iter().filter(|c| c.kind == BoundaryKind::Hopf).collect();
    assert_eq!(hopf.len(), 2, "{c:?}");
    let (lo, hi) = (hopf[0].speed_m_per_s, hopf[1].speed_m_per_s);
    eprintln!("Hopf speeds at l = {L} m: {lo:.4}, {hi:.4} m/s");
    assert!((lo - 0.44).abs() <= 0.05, "lower Hopf speed {lo}");
    assert!((hi - 0.75).abs() <= 0.05, "upper Hopf speed {hi}");
    assert_eq!((hopf[0].delta_unstable, hopf[1].delta_unstable), (2, -2));
}

/// Panel (b)'s shaded speeds as the page's sweep plan gets them: the row's count at its first
/// speed, then its changes at the crossings: one interval, about 0.44–0.75 m/s, whose ends are
/// the two Hopf speeds above; none on a row past both (l = 0.6 m is linearly stable here, the
/// count 0 at 0.2 m/s and no crossing changing it to a positive one would be an interval).
#[test]
fn the_rows_linearly_unstable_speeds_are_one_interval_about_0_44_to_0_75() {
    let plane = DimensionalPlane::rig(JA_PLUS);
    let got = plane.unstable_intervals(L, (0.1, 1.5)).expect("intervals");
    assert_eq!(got.len(), 1, "{got:?}");
    let (lo, hi) = got[0];
    assert!(
        (lo - 0.44).abs() <= 0.05 && (hi - 0.75).abs() <= 0.05,
        "{got:?}"
    );
    let hopf: Vec<f64> = plane
        .row_crossings(L, (0.1, 1.5))
        .expect("row crossings")
        .iter()
        .filter(|c| c.kind == BoundaryKind::Hopf)
        .map(|c| c.speed_m_per_s)
        .collect();
    assert_eq!(hopf, vec![lo, hi]);
    // the count inside is the one the intervals say
    assert!(plane.count_at(0.5 * (lo + hi), L).is_some_and(|n| n > 0));
    assert_eq!(plane.count_at(0.5 * lo, L), Some(0));
}

fn at(points: &[SweepPoint], d: Direction, v: f64) -> &SweepPoint {
    points
        .iter()
        .find(|p| p.direction == d && (p.v_m_per_s - v).abs() < 1e-9)
        .unwrap_or_else(|| panic!("no {d:?} point at {v}"))
}

/// Panels (b)–(d) by the brute-force sweep (6 speeds, up and down, mesh 100, sliding).
#[test]
fn the_sweep_shows_small_shimmy_hysteresis_and_heating_where_the_seed_says() {
    let mut spec = SweepSpec::new(base(), ModelKind::Steer, (0.3, 0.8), 6);
    spec.bisect = false;
    let r = SweepJob::new(&spec).expect("spec").run();
    for p in &r.points {
        eprintln!(
            "{:?} v = {:.2}: {} A = {:.3e} rad f = {:?} Hz P = {:.4} W",
            p.direction,
            p.v_m_per_s,
            p.outcome,
            p.amplitude_psi_rad,
            p.frequency_hz,
            p.mean_sliding_power_w
        );
    }
    let stable: Vec<f64> = r
        .linear
        .iter()
        .filter(|(_, s)| *s == Some(true))
        .map(|x| x.0)
        .collect();
    // the small starts decay where straight rolling is linearly stable, grow where it is not
    for (v, s) in &r.linear {
        let up = at(&r.points, Direction::Up, *v);
        match s {
            // decayed, or (after a cycle at the previous speed) decaying within the time bound
            Some(true) => assert!(
                up.outcome == "decayed"
                    || (up.outcome == "unsettled" && up.amplitude_psi_rad < 1e-3),
                "up sweep at {v}: {up:?}"
            ),
            _ => assert!(up.amplitude_psi_rad > 1e-3, "up sweep at {v}: {up:?}"),
        }
    }
    assert_eq!(stable, [0.3, 0.4, 0.8], "{:?}", r.linear);
    // the stable branch stays small (≲ 0.02 rad) over 0.25–0.6 m/s
    for p in r.points.iter().filter(|p| p.v_m_per_s <= 0.6 + 1e-9) {
        assert!(p.amplitude_psi_rad <= 0.02, "{p:?}");
    }
    // bistable below the lower Hopf speed: the down sweep keeps a cycle at 0.4 m/s where the up sweep
    // (from straight rolling) decayed
    let down = at(&r.points, Direction::Down, 0.4);
    assert!(
        down.outcome == "cycle" && down.amplitude_psi_rad > 5e-3,
        "{down:?}"
    );
    // heating: the largest mean sliding power lies within 0.25–0.6 m/s
    let hot = r
        .points
        .iter()
        .max_by(|a, b| a.mean_sliding_power_w.total_cmp(&b.mean_sliding_power_w))
        .expect("points");
    assert!(
        (0.25..=0.6).contains(&hot.v_m_per_s),
        "largest sliding power at {hot:?}"
    );
    assert!(hot.mean_sliding_power_w > 0.1, "{hot:?}");
}

/// Panel (c)'s dashed branch at 0.4 m/s: the edge of straight rolling's basin lies between rest
/// and the stable cycle.
#[test]
fn the_unstable_branch_lies_between_straight_rolling_and_the_stable_cycle() {
    let mut spec = SweepSpec::new(base(), ModelKind::Steer, (0.4, 0.4), 1);
    spec.bisect_rel_tol = 0.05;
    let r = SweepJob::new(&spec).expect("spec").run();
    assert_eq!(r.unstable.len(), 1, "{:?}", r.notes);
    let e = &r.unstable[0];
    eprintln!("{e:?}");
    assert!(e.kick_decays_rad_per_s < e.kick_grows_rad_per_s);
    assert!(e.kick_grows_rad_per_s / e.kick_decays_rad_per_s - 1.0 <= 0.05);
    assert!(
        e.amplitude_psi_rad > 0.0 && e.amplitude_psi_rad < e.cycle_amplitude_psi_rad,
        "{e:?}"
    );
    assert!(e.cycle_amplitude_psi_rad <= 0.02, "{e:?}");
}
