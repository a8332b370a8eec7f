//! The rig's row of Fig 5.23 in pure rolling (issue 10; seed sec. 5.3.5 leaves the tyre's
//! bifurcation analysis open): l = 0.300 m, J_A+ = 3.17 kg m² (Table 5.4, (5.1)), v over
//! 0.2–0.9 m/s, the contact line at mesh 20 (the page's fast mesh). The stepped Hopf-branches job
//! finds the row's two Hopf speeds on the linear theory's boundary, follows the branch born at the
//! lower one through its folds back to the upper one (which is then not started again), and the
//! orbits it reports at a linearly stable speed are checked by the independent time simulation:
//! the large stable orbit attracts, the unstable one between it and straight rolling parts two
//! starts just inside and just outside — a bistable interval below the lower Hopf speed.

use shimmy_core::orbit::hopf_branches::HopfBranches;
use shimmy_core::orbit::tyre::{TyreFamily, long_branch_settings, param};
use shimmy_core::orbit::tyre_cycles::{hopf_branches, rig_pure_rolling};
use shimmy_core::orbit::{BranchEnd, BranchPoint};
use shimmy_core::sim::Status;
use shimmy_core::sim::tyre::{TyreSim, TyreSimConfig};

const MESH: usize = 20;
const L_M: f64 = 0.3;
const JA_PLUS: f64 = 3.17;

fn row_config(v: f64) -> TyreSimConfig {
    rig_pure_rolling(v, L_M, JA_PLUS, MESH)
}

/// The page's job on the row (its settings: 400 points, h_max 0.5, A_ψ ≤ 1 rad), run to the end.
fn row_job() -> HopfBranches<TyreFamily> {
    let bs = long_branch_settings(param::V, (0.2, 0.9), 400);
    let mut job = hopf_branches(&row_config(0.2), bs).expect("the rig's family");
    let mut steps = 0;
    while job.step() {
        steps += 1;
        assert!(steps < 2000, "the job is bounded");
    }
    job
}

/// The branch's orbits of one stability crossing speed `v`, interpolated to the nearer point.
fn orbit_at(points: &[BranchPoint], v: f64, stable: bool) -> Option<&BranchPoint> {
    points
        .windows(2)
        .filter(|w| w[0].stable == stable && w[1].stable == stable)
        .find(|w| (w[0].params[param::V] - v) * (w[1].params[param::V] - v) <= 0.0)
        .map(|w| {
            if (w[0].params[param::V] - v).abs() < (w[1].params[param::V] - v).abs() {
                &w[0]
            } else {
                &w[1]
            }
        })
}

/// A_ψ over the last `tail_s` of a run of `t_s` from the orbit's state scaled by `c` (its own v).
fn settle_from(p: &BranchPoint, c: f64, t_s: f64, tail_s: f64) -> f64 {
    let x: Vec<f64> = p.x0.iter().map(|q| q * c).collect();
    let cfg = row_config(p.params[param::V]);
    let mut sim = TyreSim::from_state(cfg, x[0], x[1], &x[2..]).expect("a start");
    let st = sim.advance(t_s - tail_s, || true);
    assert!(matches!(st, Status::Running), "{st:?}");
    let mut a = 0.0f64;
    let end = sim.t() + tail_s;
    while sim.t() < end {
        assert!(matches!(sim.step(), Status::Running));
        a = a.max(sim.psi_rad().abs());
    }
    a
}

/// The branch and the linear theory against the simulation; also the seed's Fig 5.23 (b) range
/// 0.44–0.75 m/s for the Hopf speeds (to 0.01 m/s; `seed::sweep_fig_5_23` asserts it alone).
#[test]
fn one_branch_joins_the_rows_hopf_points_and_its_bistable_orbits_hold_in_simulation() {
    let job = row_job();
    // the Hopf speeds of the meshed field on the linear theory's row (the seed: unstable for
    // about 0.44–0.75 m/s), within the mesh error at 20 intervals (0.5 %)
    let linear = crate::common::rig_plane::row_hopf_speeds(JA_PLUS, L_M, (0.2, 0.9));
    let hopf: Vec<f64> = job.hopf_points().iter().map(|h| h.value).collect();
    eprintln!("Hopf speeds: meshed {hopf:?}, linear {linear:?}");
    assert_eq!(hopf.len(), 2);
    assert_eq!(linear.len(), 2);
    for (m, l) in hopf.iter().zip(&linear) {
        assert!((m - l).abs() <= 5e-3 * l, "{m} vs {l}");
    }
    assert!((hopf[0] - 0.44).abs() < 0.01 && (hopf[1] - 0.75).abs() < 0.01);
    // one branch: born at the lower Hopf point, ended at the upper one, which is not run again
    assert_eq!(job.branches().len(), 1, "{:?}", job.notes());
    assert_eq!(job.joined(), &hopf[1..]);
    let b = &job.branches()[0];
    assert_eq!(b.end, Some(BranchEnd::Equilibrium { value: hopf[1] }));
    let folds = crate::common::rig_plane::fold_values(&b.events);
    eprintln!("{} points, folds at v = {folds:?}", b.points.len());
    // supercritical at the lower Hopf speed (the first orbits stable, on the unstable side), a
    // fold above it, then the turn back below it: the lowest fold is where the large cycle ends
    assert!(b.points[1].stable && b.points[1].params[param::V] > hopf[0]);
    assert!(folds.len() >= 2, "{folds:?}");
    assert!(folds[0] > hopf[0] && folds[0] < hopf[0] + 0.05, "{folds:?}");
    let lowest = folds.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(lowest < hopf[0] - 0.05, "{folds:?}");

    // at a linearly stable speed between the lowest fold and the lower Hopf speed: a large stable
    // orbit and an unstable one under it
    let v = 0.5 * (lowest + hopf[0]);
    let stable = orbit_at(&b.points, v, true).expect("a stable orbit at v");
    let unstable = orbit_at(&b.points, v, false).expect("an unstable orbit at v");
    let (a_s, a_u) = (stable.amplitude[0], unstable.amplitude[0]);
    eprintln!(
        "v = {v:.4}: stable orbit at {:.4} A_ψ {a_s:.4}, unstable at {:.4} A_ψ {a_u:.4}",
        stable.params[param::V],
        unstable.params[param::V]
    );
    assert!(a_s > a_u && a_u > 0.1, "{a_s} {a_u}");
    // the simulation: the stable orbit's neighbours come back to it, the unstable one's part
    let back = settle_from(stable, 1.05, 60.0, 5.0);
    let inside = settle_from(unstable, 0.95, 60.0, 5.0);
    let outside = settle_from(unstable, 1.05, 60.0, 5.0);
    eprintln!(
        "from 1.05 × stable: {back:.4}; 0.95 × unstable: {inside:.5}; 1.05 × unstable: {outside:.4}"
    );
    assert!((back - a_s).abs() <= 0.01 * a_s, "{back} vs {a_s}");
    assert!(inside < 0.1 * a_u, "inside decays: {inside}");
    assert!(
        (outside - a_s).abs() <= 0.02 * a_s,
        "outside grows to the stable orbit: {outside}"
    );
}
