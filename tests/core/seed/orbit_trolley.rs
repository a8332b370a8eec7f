//! The rigid wheel's nonlinear theory against the seed (ch. 3), under the reading k_l = 100 N/m
//! and the χ-consistent J_wy (the seed prints neither; docs/physics/nonlinear.md correction 2). Each number
//! asserted is the seed's; the tolerances say how close this reading comes.

use shimmy_core::orbit::bistable::equilibrium_stable;
use shimmy_core::orbit::branches_job::BranchesJob;
use shimmy_core::orbit::fold::{FoldSpan, FoldTracer, refine_fold};
use shimmy_core::orbit::fold_chart::{FoldChartJob, FoldChartSpec};
use shimmy_core::orbit::rigid::{RigidFamily, param};
use shimmy_core::orbit::trolley::{EQUILIBRIUM, hopf_report, trolley};
use shimmy_core::orbit::{
    BranchEnd, BranchEvent, BranchSettings, Family, FlowSettings, branch_from_hopf,
    find_hopf_points,
};
use shimmy_core::sim::Status;
use shimmy_core::sim::rigid::RigidSim;
use shimmy_core::stability::rigid::Rigid;

/// Fig 3.10 / point B (v = 3 m/s, l = 0.1 m, b_l = 0.5 N s/m): a stable orbit at 3.40 Hz and an
/// unstable one inside it; a start just inside the unstable orbit decays, one just outside ends
/// on the stable orbit.
#[test]
fn point_b_has_the_stable_3_40_hz_orbit_and_an_unstable_one_inside() {
    let t = trolley(3.0, 0.1, 0.5, 100.0);
    let mut job = BranchesJob::new(t, param::L, 0.001, 0.3, 600).unwrap();
    while job.step() {}
    let cycles = job.cycles_here();
    assert_eq!(
        cycles.len(),
        2,
        "{:?}",
        cycles.iter().map(|c| c.1).collect::<Vec<_>>()
    );
    let (uo, u) = &cycles[0];
    let (_, s) = &cycles[1];
    assert!(s.stable && !u.stable);
    assert!(
        (s.frequency_hz - 3.40).abs() < 0.01,
        "stable f = {} Hz (seed 3.40)",
        s.frequency_hz
    );
    assert!(u.amplitude_psi_rad < s.amplitude_psi_rad && u.amplitude_q_m < s.amplitude_q_m);
    assert!(s.floquet_max_abs < 1.0 && u.floquet_max_abs > 1.0);
    // starts on the unstable orbit's point, scaled towards / away from the equilibrium
    let run = |scale: f64| {
        let y0 = [uo.x0[0] * scale, uo.x0[1] * scale, uo.x0[2] * scale];
        let mut sim = RigidSim::new(t, y0, 2e-4).unwrap();
        let mut late = 0.0f64;
        let st = sim.run_until(15.0, |tt, y| {
            if tt > 12.0 {
                late = late.max(y[0].abs());
            }
        });
        assert_eq!(st, Status::Running);
        late
    };
    let inside = run(0.97);
    let outside = run(1.03);
    assert!(inside < 1e-3, "just inside: |ψ| late {inside}");
    assert!(
        (outside - s.amplitude_psi_rad).abs() < 0.01,
        "just outside: {outside} vs the stable orbit's {}",
        s.amplitude_psi_rad
    );
}

/// Fig 3.6 (b_l = 0, Table 3.1; the seed does not give its speed, v = 5 m/s here as in Fig 3.7a):
/// the unstable branch follows the Hopf approximation (3.38)–(3.41) up to A_ψ ≈ 0.15 rad and never
/// exceeds ≈ 0.22 rad.
#[test]
fn undamped_branch_follows_the_hopf_estimate_and_stays_below_0_22_rad() {
    let f = RigidFamily::new(trolley(5.0, 0.05, 0.0, 100.0)).unwrap();
    let hs = find_hopf_points(&f, &EQUILIBRIUM, param::L, (0.005, 0.3), 60).unwrap();
    assert_eq!(hs.len(), 1);
    let mut b = branch_from_hopf(
        &f,
        &EQUILIBRIUM,
        &hs[0],
        0.01,
        BranchSettings::new(param::L, (0.005, 0.3)),
    )
    .unwrap();
    b.run();
    assert!(
        matches!(b.end, Some(BranchEnd::Window { .. })),
        "{:?}",
        b.end
    );
    let mut max_amp = 0.0f64;
    let mut compared = 0;
    for p in &b.points[1..] {
        assert!(
            !p.stable,
            "b_l = 0: every cycle is unstable (subcritical, (3.42))"
        );
        max_amp = max_amp.max(p.amplitude[0]);
        if p.amplitude[0] <= 0.15 {
            let d = trolley(5.0, p.params[param::L], 0.0, 100.0)
                .to_params()
                .unwrap();
            let th = Rigid::of(&d).hopf_amplitudes(d.l).map(|a| a.1).unwrap();
            assert!(
                (p.amplitude[0] - th).abs() < 0.03 * th + 1e-4,
                "l = {}: {} vs Hopf {th}",
                p.params[param::L],
                p.amplitude[0]
            );
            compared += 1;
        }
    }
    assert!(compared > 5);
    assert!(
        max_amp < 0.22 && max_amp > 0.2,
        "largest A_ψ = {max_amp} (seed: does not grow above 0.22)"
    );
}

/// Fig 3.7a (v = 5 m/s): the isola is born at b_l ≈ 0.269 N s/m: the fold curve of cycles in
/// (l, b_l) turns at its smallest b_l there.
#[test]
fn isola_is_born_near_b_l_0_269() {
    let f = RigidFamily::new(trolley(5.0, 0.05, 0.28, 100.0)).unwrap();
    let hs = find_hopf_points(&f, &EQUILIBRIUM, param::L, (0.005, 0.3), 60).unwrap();
    let mut b = branch_from_hopf(
        &f,
        &EQUILIBRIUM,
        &hs[0],
        0.01,
        BranchSettings::new(param::L, (0.001, 0.3)),
    )
    .unwrap();
    b.run();
    let e = b
        .events
        .iter()
        .find(|e| matches!(e, BranchEvent::Fold { .. }))
        .expect("b_l = 0.28: the Hopf branch folds");
    let fp = refine_fold(&b, e).unwrap();
    let span = FoldSpan::new((param::L, param::BL), (0.001, 0.3), (0.0, 1.0), 200);
    let mut tr =
        FoldTracer::new(b.field(), &EQUILIBRIUM, &fp, span, FlowSettings::default()).unwrap();
    while tr.step() {}
    let c = tr.curve();
    let b_min = c
        .points
        .iter()
        .map(|p| p.params[param::BL])
        .fold(f64::INFINITY, f64::min);
    assert!(
        (b_min - 0.269).abs() < 0.005,
        "isola birth at b_l = {b_min} (seed 0.269)"
    );
}

/// Fig 3.7a: at b_l = 0.35 the isola lies over the linearly stable range (v = 5 m/s).
#[test]
fn isola_at_b_l_0_35_lies_over_the_linearly_stable_range() {
    let t = trolley(5.0, 0.12, 0.35, 100.0);
    let f = RigidFamily::new(t).unwrap();
    let l_hopf = find_hopf_points(&f, &EQUILIBRIUM, param::L, (0.005, 0.3), 60).unwrap()[0].value;
    // under this reading the isola reaches l ≈ 0.94 m before it folds back
    let mut job = BranchesJob::new(t, param::L, 0.001, 1.5, 1000).unwrap();
    while job.step() {}
    let isola = job
        .branches()
        .iter()
        .find(|b| b.end == Some(BranchEnd::Closed))
        .expect("a closed branch of cycles through l = 0.12 m");
    assert_eq!(isola.events.len(), 2, "two folds: {:?}", isola.events);
    let l_min = isola
        .points
        .iter()
        .map(|p| p.params[param::L])
        .fold(f64::INFINITY, f64::min);
    assert!(
        l_min > l_hopf,
        "isola from l = {l_min} m; Hopf at {l_hopf} m"
    );
    assert!(equilibrium_stable(&f.with_param(param::L, l_min).unwrap(), &EQUILIBRIUM).unwrap());
}

/// Fig 3.5 and (3.36): ζ_cr = 0.117 at V = 8, κ = 0.203, χ = 5.67; ζ_cr^est = 0.132.
#[test]
fn critical_damping_of_fig_3_5() {
    let r = hopf_report(8.0, 3.0, 0.05, 0.203, 5.67);
    assert!((r.zeta_cr.unwrap() - 0.117).abs() < 5e-4, "{:?}", r.zeta_cr);
    assert!((r.zeta_cr_est - 0.132).abs() < 5e-4);
    assert_eq!(r.sense, Some("subcritical"));
    assert_eq!(
        hopf_report(8.0, 3.0, 0.125, 0.203, 5.67).sense,
        Some("supercritical")
    );
}

/// Fig 3.8 (b_l = 0.5): the bistable region is bordered by the fold curves and the Hopf boundary
/// and holds point B; the fold curve from the Hopf branch ends where Δ (3.34) changes sign along
/// the Hopf boundary (a generalized Hopf point: two independent computations meet).
#[test]
fn fig_3_8_bistable_region_holds_point_b_and_the_fold_ends_at_the_degenerate_hopf_point() {
    let spec = FoldChartSpec {
        l_m: (0.001, 0.12),
        columns: 24,
        ..FoldChartSpec::fig_3_8(0.5)
    };
    let chart = FoldChartJob::new(spec).unwrap().run();
    assert!(chart.notes.is_empty(), "{:?}", chart.notes);
    assert!(
        chart.bistable.iter().any(|p| p.contains(3.0, 0.1)),
        "point B is bistable"
    );
    // Δ's sign change along the Hopf boundary, from the closed form
    let sub = |v: f64| {
        let f = RigidFamily::new(trolley(v, 0.05, 0.5, 100.0)).unwrap();
        let l = find_hopf_points(&f, &EQUILIBRIUM, param::L, (0.005, 0.1), 40).unwrap()[0].value;
        Rigid::of(&trolley(v, l, 0.5, 100.0).to_params().unwrap())
            .delta()
            .unwrap()
            > 0.0
    };
    let (mut a, mut c) = (2.0, 6.0);
    assert!(sub(a) && !sub(c));
    for _ in 0..30 {
        let m = 0.5 * (a + c);
        if sub(m) { a = m } else { c = m }
    }
    let bautin: Vec<f64> = chart
        .folds
        .iter()
        .flat_map(|f| f.bautin.iter().map(|p| p.params[param::V]))
        .collect();
    assert!(!bautin.is_empty(), "a fold curve ends on the Hopf boundary");
    assert!(
        bautin.iter().any(|v| (v - a).abs() < 0.02 * a),
        "fold curve ends at v = {bautin:?}; Δ = 0 at v = {a}"
    );
}

/// Fig 3.8's section at l = 0.06 m: the stationary rolling is stable at every speed, yet an isola
/// of cycles with two folds (Fold 1 and 2) exists over a range of speeds.
#[test]
fn section_l_0_06_is_linearly_stable_with_an_isola_in_v() {
    let t = trolley(1.5, 0.06, 0.5, 100.0);
    let f = RigidFamily::new(t).unwrap();
    assert!(
        find_hopf_points(&f, &EQUILIBRIUM, param::V, (0.05, 8.0), 80)
            .unwrap()
            .is_empty()
    );
    let mut job = BranchesJob::new(t, param::V, 0.05, 8.0, 800).unwrap();
    while job.step() {}
    let isola = job
        .branches()
        .iter()
        .find(|b| b.end == Some(BranchEnd::Closed))
        .expect("a closed branch in v");
    assert_eq!(isola.events.len(), 2, "{:?}", isola.events);
    assert!(isola.points.iter().any(|p| p.stable) && isola.points.iter().any(|p| !p.stable));
}
