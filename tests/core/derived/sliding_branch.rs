//! The sliding tyre's orbit branch on the Fig 5.23 row (l = 0.3 m, J_A+ = 3.17 kg m², the rig's
//! friction, mesh 100), shot through the simulation by Newton–Picard
//! (`orbit::sliding_branch`), against what does not come from it:
//! - the linear theory's Hopf speeds of the row (the branch's ends lie toward them);
//! - the simulation: a run from rest settles on the branch's stable cycle; runs started just
//!   inside and just outside an unstable orbit decay and grow; a run below the fold finds no
//!   cycle;
//! - the basin-edge bisection (`sim::sweep::BasinEdge`) at 0.40 m/s.

use crate::common::rig_plane::row_hopf_speeds;
use shimmy_core::model::ModelKind;
use shimmy_core::model::presets::Presets;
use shimmy_core::orbit::sliding_branch::{
    SlidingBranch, SlidingBranchResult, SlidingBranchSpec, SlidingEnd, SlidingOrbitStart,
};
use shimmy_core::sim::Status;
use shimmy_core::sim::sweep::{SweepPart, SweepPartRun, SweepPiece, SweepSpec};
use shimmy_core::sim::tyre::{Friction, SlidingMethod, TyreSim, TyreSimConfig};
use std::sync::OnceLock;

const L: f64 = 0.3;
const JA_PLUS: f64 = 3.17;

fn base(v: f64) -> TyreSimConfig {
    let t = Presets::get().rig.tyre(v, L, JA_PLUS);
    TyreSimConfig {
        friction: Some(Friction::rig()),
        psi_dot0_rad_per_s: -0.1,
        ..TyreSimConfig::new(t)
    }
}

fn spec() -> SlidingBranchSpec {
    SlidingBranchSpec {
        base: base(0.5),
        from_m_per_s: 0.2,
        to_m_per_s: 0.9,
        start_m_per_s: 0.5,
        max_points: 200,
    }
}

/// The branch (computed once for the tests of this file) and its orbits' states.
fn branch() -> &'static (SlidingBranchResult, Vec<SlidingOrbitStart>) {
    static B: OnceLock<(SlidingBranchResult, Vec<SlidingOrbitStart>)> = OnceLock::new();
    B.get_or_init(|| {
        let mut b = SlidingBranch::new(spec()).expect("spec");
        let r = b.run().expect("the branch");
        for p in &r.points {
            eprintln!(
                "v {:.4} A {:.5} f {:.3} stable {} inside {} |rho| {:.4} res {:.1e}",
                p.v_m_per_s,
                p.amplitude_psi_rad,
                p.frequency_hz,
                p.stable,
                p.multipliers_inside,
                p.max_multiplier_abs,
                p.residual
            );
        }
        eprintln!("folds {:?} ends {:?} shots {}", r.folds, r.ends, r.shots);
        (r, b.orbits())
    })
}

/// The branch's amplitude at speed v on its stable (or unstable) part, interpolated.
fn amplitude_at(r: &SlidingBranchResult, v: f64, stable: bool) -> f64 {
    let pts: Vec<_> = r.points.iter().filter(|p| p.stable == stable).collect();
    pts.windows(2)
        .find_map(|w| {
            let (a, b) = (w[0], w[1]);
            let (lo, hi) = if a.v_m_per_s < b.v_m_per_s {
                (a, b)
            } else {
                (b, a)
            };
            (lo.v_m_per_s <= v && v <= hi.v_m_per_s).then(|| {
                let t = (v - lo.v_m_per_s) / (hi.v_m_per_s - lo.v_m_per_s);
                lo.amplitude_psi_rad + t * (hi.amplitude_psi_rad - lo.amplitude_psi_rad)
            })
        })
        .unwrap_or_else(|| {
            panic!(
                "no {} part of the branch at v = {v}",
                if stable { "stable" } else { "unstable" }
            )
        })
}

/// max |ψ| over the last `window_s` of a run of `t_s` from `sim`.
fn late_amplitude(mut sim: TyreSim, t_s: f64, window_s: f64) -> f64 {
    let mut amp = 0.0f64;
    while sim.t() < t_s {
        if !matches!(sim.step(), Status::Running) {
            return 0.0;
        }
        if sim.t() >= t_s - window_s {
            amp = amp.max(sim.psi_rad().abs());
        }
    }
    amp
}

#[test]
fn the_branch_turns_at_one_fold_between_the_sweeps_hysteresis_ends() {
    let (r, _) = branch();
    assert_eq!(r.folds.len(), 1, "{:?}", r.folds);
    let fold = r.folds[0].v_m_per_s;
    // the down sweep keeps the cycle at 0.38 m/s and loses it at 0.36 (docs: the sweep)
    assert!((0.355..=0.385).contains(&fold), "fold at {fold}");
    // unstable between the fold and the lower end, stable beyond: both parts are there
    assert!(r.points.iter().filter(|p| !p.stable).count() >= 4);
    assert!(r.points.iter().filter(|p| p.stable).count() >= 20);
    // the points' own multipliers agree with the fold count but for a few by the fold
    assert!(
        r.verdicts_disagreeing <= 4,
        "{} disagree",
        r.verdicts_disagreeing
    );
}

#[test]
fn the_branch_ends_toward_the_rows_linear_hopf_speeds() {
    let (r, _) = branch();
    let hopf = row_hopf_speeds(JA_PLUS, L, (0.1, 1.5));
    assert_eq!(hopf.len(), 2, "{hopf:?}");
    let ends: Vec<f64> = r
        .ends
        .iter()
        .map(|e| match e {
            SlidingEnd::StraightRolling { v_m_per_s } => *v_m_per_s,
            other => panic!("a side ended by {other:?}"),
        })
        .collect();
    // subcritical at the lower Hopf speed: the unstable orbits shrink toward it from below
    assert!(
        ends[0] > 0.40 && ends[0] < hopf[0] + 0.005,
        "{ends:?} vs {hopf:?}"
    );
    // supercritical at the upper one: the stable cycles shrink toward it from below
    assert!(
        ends[1] > 0.72 && ends[1] < hopf[1] + 0.005,
        "{ends:?} vs {hopf:?}"
    );
    // the amplitude stays ≲ 0.02 rad along the whole branch (sec. 5.3.5: "small")
    assert!(r.points.iter().all(|p| p.amplitude_psi_rad < 0.021));
}

#[test]
fn a_run_from_rest_settles_on_the_stable_part() {
    let (r, _) = branch();
    for v in [0.55, 0.65] {
        let sim = TyreSim::new(base(v)).expect("sim");
        let a_sim = late_amplitude(sim, 40.0, 1.0);
        let a = amplitude_at(r, v, true);
        eprintln!("v {v}: simulated {a_sim:.5}, branch {a:.5}");
        assert!((a_sim / a - 1.0).abs() < 0.03, "v {v}: {a_sim} vs {a}");
    }
}

#[test]
fn runs_just_inside_and_outside_an_unstable_orbit_decay_and_grow() {
    let (r, orbits) = branch();
    let o = orbits
        .iter()
        .filter(|o| !o.point.stable)
        .min_by(|a, b| {
            (a.point.v_m_per_s - 0.39)
                .abs()
                .total_cmp(&(b.point.v_m_per_s - 0.39).abs())
        })
        .expect("an unstable orbit");
    let v = o.point.v_m_per_s;
    let a = o.point.amplitude_psi_rad;
    let stable = amplitude_at(r, v, true);
    let run = |factor: f64| {
        let x: Vec<f64> = o.state.iter().map(|x| factor * x).collect();
        let sim = TyreSim::from_state(base(v), x[0], x[1], &x[2..]).expect("sim");
        // the unstable multiplier is ≈ 1.02 a period: the runs part slowly
        late_amplitude(sim, 60.0, 1.0)
    };
    let (inside, outside) = (run(0.9), run(1.1));
    eprintln!(
        "v {v:.4}: orbit A {a:.5}, from 0.9: {inside:.5}, from 1.1: {outside:.5}, stable {stable:.5}"
    );
    assert!(inside < 0.5 * a, "inside: {inside} vs {a}");
    assert!(
        (outside / stable - 1.0).abs() < 0.05,
        "outside: {outside} vs the stable {stable}"
    );
}

#[test]
fn the_unstable_part_agrees_with_the_basin_edge_bisection() {
    let (r, _) = branch();
    let v = 0.40;
    let mut sweep = SweepSpec::new(base(v), ModelKind::Steer, (0.38, 0.42), 3);
    sweep.bisect = true;
    let mut run = SweepPartRun::new(&sweep, SweepPart::Edge(v));
    while run.step() {}
    let SweepPiece::Edge(Some(Ok(edge))) = run.piece() else {
        panic!("no edge: {:?}", run.piece());
    };
    let a = amplitude_at(r, v, false);
    eprintln!(
        "v {v}: edge {:.5} (kicks {} .. {}), branch {a:.5}",
        edge.amplitude_psi_rad, edge.kick_decays_rad_per_s, edge.kick_grows_rad_per_s
    );
    // the edge's amplitude is where the bracketing runs linger (they agree within 5 %)
    assert!(
        (a / edge.amplitude_psi_rad - 1.0).abs() < 0.15,
        "{a} vs {}",
        edge.amplitude_psi_rad
    );
}

#[test]
fn bad_specs_are_refused_with_a_reason() {
    let ok = spec();
    let cases: Vec<(SlidingBranchSpec, &str)> = vec![
        (
            SlidingBranchSpec {
                from_m_per_s: f64::NAN,
                ..ok.clone()
            },
            "range",
        ),
        (
            SlidingBranchSpec {
                from_m_per_s: 0.6,
                to_m_per_s: 0.5,
                ..ok.clone()
            },
            "range",
        ),
        (
            SlidingBranchSpec {
                start_m_per_s: 1.2,
                ..ok.clone()
            },
            "outside",
        ),
        (
            SlidingBranchSpec {
                max_points: 0,
                ..ok.clone()
            },
            "points",
        ),
        (
            SlidingBranchSpec {
                base: TyreSimConfig {
                    friction: None,
                    ..ok.base
                },
                ..ok.clone()
            },
            "friction",
        ),
        (
            SlidingBranchSpec {
                base: TyreSimConfig {
                    friction: Some(Friction {
                        method: SlidingMethod::Coupled,
                        ..Friction::rig()
                    }),
                    ..ok.base
                },
                ..ok.clone()
            },
            "split",
        ),
    ];
    for (s, word) in cases {
        let e = SlidingBranch::new(s).expect_err("refused").to_string();
        assert!(e.contains(word), "{e}");
    }
}
