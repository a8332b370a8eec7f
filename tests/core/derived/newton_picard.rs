//! Newton–Picard shooting (issue 21: `orbit::dominant`) against the dense shooting it replaces
//! for the tyre, and the frozen step schedule (`orbit::flow::StepSchedule`) that lets both
//! converge. Independent checks, not the program's own numbers: the two methods solve the same
//! equations by different linear algebra (the whole monodromy matrix against its dominant
//! subspace), so they must find the same orbit and the same dominant multipliers; on the row of
//! Fig 5.23 the branch's Hopf speeds must be the linear theory's row crossings (a third method,
//! the characteristic roots), its folds those of the dense branch.

use crate::common::rig_plane::{fold_values, row_hopf_speeds};
use nalgebra::DVector;
use shimmy_core::orbit::FlowSettings;
use shimmy_core::orbit::dominant::{DominantSettings, MapJacobian, Variational};
use shimmy_core::orbit::field::VectorField;
use shimmy_core::orbit::shooting::{Closure, Shooter, shooting_system};
use shimmy_core::orbit::tyre::{TyreFamily, long_branch_settings, param};
use shimmy_core::orbit::tyre_cycles::{hopf_branches, rig_pure_rolling, simulated_start};
use shimmy_core::stability::C64;

const NP: Variational = Variational::Dominant(DominantSettings {
    min_basis: 6,
    max_basis: 48,
    grow_above: 0.02,
    warm_up: 2,
});

/// The large stable orbit of the Fig 5.23 row (l = 0.3 m, J_A+ = 3.17 kg m²) at v = 0.6 m/s, where
/// straight rolling is linearly unstable: the field and the simulation's settled start.
fn row_orbit_start(mesh: usize) -> (TyreFamily, Vec<f64>, f64) {
    let cfg = rig_pure_rolling(0.6, 0.3, 3.17, mesh);
    let f = TyreFamily::new(&cfg).expect("the rig's field");
    let (x0, period) = simulated_start(&cfg, 30.0)
        .expect("a simulation")
        .expect("it settles on a cycle");
    (f, x0, period)
}

fn sorted(mu: &[C64]) -> Vec<C64> {
    let mut m = mu.to_vec();
    m.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    m
}

/// Newton on the shooting system with `shooter` from (x0, T) for `iterations` steps: the
/// solution, the residual norms and the last shot's return-map Jacobian.
fn newton_on(
    f: &TyreFamily,
    shooter: &mut Shooter,
    x0: &[f64],
    period: f64,
    normal: &[f64],
    flow: &FlowSettings,
    iterations: usize,
) -> (DVector<f64>, Vec<f64>, MapJacobian) {
    let n = f.dim();
    let closure = Closure::Half(vec![-1.0; n]);
    let mut u = DVector::zeros(n + 1);
    u.rows_mut(0, n).copy_from_slice(x0);
    u[n] = period;
    let mut history = Vec::new();
    let mut map = None;
    for _ in 0..iterations {
        let (r, j, shot, _) =
            shooting_system(f, &u, &[], x0, normal, &closure, shooter, flow).expect("a shot");
        history.push(r.norm());
        map = shot.map;
        u -= j.lu().solve(&r).expect("a Newton step");
    }
    (u, history, map.expect("a Jacobian"))
}

/// Mesh 20, the two methods on one discrete return map (the same frozen steps, rtol 1e-10): the
/// same orbit (x0 to 1e-10 of its scale, T to 1e-12 s) and the same three dominant multipliers
/// to 1e-8 (measured: 1e-10). (Each on the steps its own first shot chose, they differ by the
/// integration error, ≈ 1e-8 in x0 and 1e-6 in the multipliers.)
#[test]
fn newton_picard_finds_the_dense_orbit_and_its_dominant_multipliers_mesh_20() {
    let (f, x0, period) = row_orbit_start(20);
    let n = f.dim();
    let mut normal = vec![0.0; n];
    f.rhs(&x0, &mut normal).expect("f");
    let flow = FlowSettings {
        rtol: 1e-10,
        atol: 1e-13,
        ..FlowSettings::default()
    };
    let mut dense = Shooter::new(Variational::Full, n);
    let (ud, hd, md) = newton_on(&f, &mut dense, &x0, period, &normal, &flow, 7);
    let mut np = Shooter::new(NP, n);
    np.freeze_steps(dense.frozen_steps().expect("recorded").clone());
    let (un, hn, mn) = newton_on(&f, &mut np, &x0, period, &normal, &flow, 8);
    eprintln!("dense |r| {hd:?}\nNP    |r| {hn:?}");
    let sc = f.state_scale();
    for i in 0..n {
        let d = (ud[i] - un[i]).abs() / sc[i];
        assert!(d < 1e-10, "x0[{i}] differs by {d:.3e} of its scale");
    }
    assert!((ud[n] - un[n]).abs() < 1e-12, "T {} vs {}", ud[n], un[n]);
    let closure = Closure::Half(vec![-1.0; n]);
    let mu_d = sorted(&closure.multipliers(&md).expect("dense multipliers"));
    let mu_n = sorted(&closure.multipliers(&mn).expect("NP multipliers"));
    assert_eq!(mu_d.len(), n);
    assert!(mu_n.len() < n / 2, "{}", mu_n.len());
    eprintln!("dense {:?}\nnp    {:?}", &mu_d[..4], &mu_n[..4]);
    // 1 (trivial), then the two caster modes; below them |μ| < 1e-3
    assert!(mu_d[3].norm() < 1e-3, "{:?}", &mu_d[..4]);
    for k in 0..3 {
        let d = (mu_d[k] - mu_n[k]).norm();
        assert!(
            d < 1e-8,
            "multiplier {k}: {} vs {} ({d:.3e})",
            mu_d[k],
            mu_n[k]
        );
    }
    // the trivial multiplier: 1 to the variational equations' accuracy (tangent_rtol 1e-3)
    assert!(
        (mu_d[0] - C64::new(1.0, 0.0)).norm() < 1e-4,
        "trivial {}",
        mu_d[0]
    );
}

/// On frozen steps a shot is a smooth map of (x0, T), so Newton on it converges to rounding,
/// dense and Newton–Picard alike, within five steps from the simulation's start (mesh 40, the
/// row's large orbit; on adaptive steps the residual stalled at ≈ 1e-7, the integrator's jitter,
/// and the mesh-100 branch with it).
#[test]
fn newton_on_frozen_steps_converges_to_rounding_mesh_40() {
    let (f, x0, period) = row_orbit_start(40);
    let n = f.dim();
    let mut normal = vec![0.0; n];
    f.rhs(&x0, &mut normal).expect("f");
    let flow = FlowSettings {
        rtol: 1e-9,
        atol: 1e-12,
        ..FlowSettings::default()
    };
    for variational in [Variational::Full, NP] {
        let mut shooter = Shooter::new(variational, n);
        let (_, history, _) = newton_on(&f, &mut shooter, &x0, period, &normal, &flow, 7);
        eprintln!("{variational:?}: |r| {history:?}");
        assert!(history[0] > 1e-4, "the start is off the orbit: {history:?}");
        let last = history[5..].iter().fold(0.0f64, |m, r| m.max(*r));
        assert!(last < 1e-12, "{variational:?}: |r| {history:?}");
    }
}

/// The row's branch (mesh 20) with Newton–Picard against the dense one: both Hopf speeds within
/// 0.2 % of the linear theory's row crossings, the same five folds to 2e-5 m/s, and a fold count
/// the seed's picture needs (turning twice below the upper Hopf speed).
#[test]
fn newton_picard_row_branch_has_the_dense_branchs_folds_mesh_20() {
    let run = |variational| {
        let mut s = long_branch_settings(param::V, (0.2, 0.9), 400);
        s.flow.variational = variational;
        let job = hopf_branches(&rig_pure_rolling(0.2, 0.3, 3.17, 20), s).expect("job");
        let (branches, notes) = job.run();
        assert!(notes.is_empty(), "{notes:?}");
        assert_eq!(branches.len(), 1, "one branch joins the two Hopf points");
        let b = &branches[0];
        let folds = fold_values(&b.events);
        let ends = (
            b.points[0].params[param::V],
            match &b.end {
                Some(shimmy_core::orbit::BranchEnd::Equilibrium { value }) => *value,
                e => panic!("the branch ends at the other Hopf point, not {e:?}"),
            },
        );
        (folds, ends)
    };
    let (fd, _) = run(Variational::Full);
    let (fnp, (v_lo, v_hi)) = run(NP);
    eprintln!("dense folds {fd:?}\nNP folds    {fnp:?}");
    assert_eq!(fd.len(), 5, "{fd:?}");
    assert_eq!(fnp.len(), fd.len(), "{fnp:?} vs {fd:?}");
    for (a, b) in fd.iter().zip(&fnp) {
        assert!((a - b).abs() < 2e-5, "fold {a} vs {b}");
    }
    let linear = row_hopf_speeds(3.17, 0.3, (0.2, 0.9));
    assert_eq!(linear.len(), 2, "{linear:?}");
    for (mesh, lin) in [(v_lo, linear[0]), (v_hi, linear[1])] {
        assert!(
            (mesh - lin).abs() < 2e-3 * lin,
            "Hopf {mesh} vs linear {lin}"
        );
    }
}

/// The stall of issue 21: at mesh 100 the row's branch used to stop on the large stable orbit
/// (A_ψ ≈ 0.6 rad, step down to 8e-6) from both ends. Now it runs from the lower Hopf speed
/// through its five folds to the upper one, both within 1e-4 of the linear theory's row
/// crossings (the mesh error at 100 intervals: 5e-5).
#[test]
fn row_branch_at_mesh_100_joins_the_hopf_points_without_stalling() {
    let s = long_branch_settings(param::V, (0.2, 0.9), 400);
    let job = hopf_branches(&rig_pure_rolling(0.2, 0.3, 3.17, 100), s).expect("job");
    let (branches, notes) = job.run();
    assert!(notes.is_empty(), "{notes:?}");
    assert_eq!(branches.len(), 1, "one branch");
    let b = &branches[0];
    assert_eq!(fold_values(&b.events).len(), 5, "{:?}", b.events);
    let hi = match &b.end {
        Some(shimmy_core::orbit::BranchEnd::Equilibrium { value }) => *value,
        e => panic!("the branch ends at the upper Hopf point, not {e:?}"),
    };
    let lo = b.points[0].params[param::V];
    let top = b.points.iter().fold(0.0f64, |m, p| m.max(p.amplitude[0]));
    assert!(top > 0.59, "the large orbits are reached: A_ψ up to {top}");
    let linear = row_hopf_speeds(3.17, 0.3, (0.2, 0.9));
    for (mesh, lin) in [(lo, linear[0]), (hi, linear[1])] {
        assert!(
            (mesh - lin).abs() < 1e-4 * lin,
            "Hopf {mesh} vs linear {lin}"
        );
    }
    assert!(b.points.len() < 300, "{} points", b.points.len());
}
