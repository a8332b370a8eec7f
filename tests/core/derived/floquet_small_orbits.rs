//! Floquet multipliers of the small orbits at a Hopf point (issue 18, item 2). Independent facts,
//! not the program's own numbers: an orbit of amplitude A born at a Hopf point is, to first
//! order, the linearisation's critical oscillation, so its monodromy matrix tends to exp(T J)
//! with J the equilibrium's Jacobian (the linear part of (3.40)): the trivial and the critical
//! multiplier are 1 + O(A²), and the others are exp(T λ_k) for the equilibrium's other
//! eigenvalues λ_k, all inside the unit circle where the equilibrium's other modes are damped.
//! Checked on the branches that start there ([`branch_from_hopf`]) for orbits with A_ψ ≤ 1e-3
//! rad: the tyre's semi-discretised contact line (4.5), (4.20) at Table 4.2 point B (string,
//! tails at the rim speed, as `shimmy cycles --model string --preset B --tails rim --continue v`
//! builds it) at mesh 30 and 100, and the rigid wheel (3.19) at a Hopf point in l.

use shimmy_core::model::presets::Presets;
use shimmy_core::orbit::branch::BranchPoint;
use shimmy_core::orbit::hopf::jacobian_matrix;
use shimmy_core::orbit::rigid::{RigidFamily, param as rparam};
use shimmy_core::orbit::shooting::floquet_multipliers;
use shimmy_core::orbit::trolley::{EQUILIBRIUM, trolley};
use shimmy_core::orbit::tyre::{TyreFamily, equilibrium, long_branch_settings, param};
use shimmy_core::orbit::{BranchSettings, Family, branch_from_hopf, find_hopf_points};
use shimmy_core::sim::tyre::{ContactModel, TailTransport, TyreSimConfig};
use shimmy_core::stability::C64;

/// A_ψ bound of the orbits checked [rad].
const SMALL: f64 = 1e-3;
/// The tolerance of every check.
const TOL: f64 = 1e-3;

/// Checks one branch point of `f`'s family against the equilibrium `eq`'s Jacobian at the
/// point's parameter `p`; returns the largest |μ| of the nontrivial multipliers.
fn check_point<F: Family>(f: &F, eq: &[f64], p: usize, pt: &BranchPoint, what: &str) -> f64 {
    let g = f.with_param(p, pt.params[p]).unwrap();
    let j = jacobian_matrix(&g, eq).unwrap();
    let lam = floquet_multipliers(&j).expect("eigenvalues of J"); // eigenvalues of any matrix
    let expected: Vec<C64> = lam.iter().map(|l| (l * pt.period_s).exp()).collect();
    let one = C64::new(1.0, 0.0);
    // the trivial multiplier is already removed: the nontrivial one nearest 1 is the critical one
    let mut mu = pt.multipliers.clone();
    // all n − 1 (dense shooting), or the dominant subspace's (Newton–Picard): then every
    // exp(T λ_k) that matters (|·| ≥ 0.05) must be among them
    assert!(
        mu.len() == f.dim() - 1 || mu.len() + 1 < f.dim(),
        "{what}: {} nontrivial multipliers for n = {}",
        mu.len(),
        f.dim()
    );
    for e in expected.iter().filter(|e| e.norm() >= 0.05) {
        let d = mu
            .iter()
            .map(|m| (m - e).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            d <= TOL,
            "{what}: exp(T λ) = {e} is {d:.3e} from every multiplier {mu:?} (A_ψ = {:.3e})",
            pt.amplitude[0]
        );
    }
    let ic = (0..mu.len())
        .min_by(|&a, &b| (mu[a] - one).norm().total_cmp(&(mu[b] - one).norm()))
        .unwrap();
    let crit = mu.remove(ic);
    assert!(
        (crit - one).norm() <= TOL,
        "{what}: the critical multiplier {crit} is not within {TOL} of 1 (A_ψ = {:.3e})",
        pt.amplitude[0]
    );
    for m in &mu {
        let d = expected
            .iter()
            .map(|e| (m - e).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            d <= TOL,
            "{what}: multiplier {m} is {d:.3e} from every exp(T λ_k) (A_ψ = {:.3e}, T = {} s)",
            pt.amplitude[0],
            pt.period_s
        );
    }
    let max = pt.multipliers.iter().fold(0.0f64, |a, m| a.max(m.norm()));
    assert!(
        max <= 1.0 + TOL,
        "{what}: max |μ| = {max} above 1 + {TOL} (A_ψ = {:.3e})",
        pt.amplitude[0]
    );
    assert!(
        (pt.floquet_max_abs - max).abs() <= 1e-12,
        "{what}: the point's floquet_max_abs is its multipliers' largest modulus"
    );
    max
}

/// Follows `b` while its orbits are small and checks each with A_ψ ≤ [`SMALL`]; returns how many.
fn check_small_orbits<F: Family>(
    f: &F,
    eq: &[f64],
    p: usize,
    mut b: shimmy_core::orbit::Branch<F>,
    what: &str,
) -> usize {
    while b.points.len() < 40 && b.points.last().is_none_or(|q| q.amplitude[0] <= SMALL) {
        if !b.step() {
            break;
        }
    }
    let mut checked = 0;
    for pt in b.points.iter().filter(|q| q.amplitude[0] <= SMALL) {
        let max = check_point(f, eq, p, pt, what);
        eprintln!(
            "{what}: A_ψ = {:.3e}, p = {:.8}, T = {:.6} s, max |μ| = {max:.9}",
            pt.amplitude[0], pt.params[p], pt.period_s
        );
        checked += 1;
    }
    checked
}

fn tyre_b(mesh: usize) -> TyreSimConfig {
    let mut cfg = TyreSimConfig::new(Presets::get().tyre("B").expect("preset B").tyre);
    cfg.contact = ContactModel::String;
    cfg.tails = TailTransport::Rim;
    cfg.mesh = mesh;
    cfg
}

/// The tyre's branch in v at point B from its Hopf point (v_H ≈ 0.3704 m/s at mesh 100), as
/// `cycles --continue v --from 0.36 --to 0.40` starts it (A_ψ ≈ 2e-4 first).
fn tyre_branch_small_orbits(mesh: usize) {
    let f = TyreFamily::new(&tyre_b(mesh)).unwrap();
    let eq = equilibrium(f.mesh());
    let range = (0.36, 0.40);
    let hs = find_hopf_points(&f, &eq, param::V, range, 40).unwrap();
    assert_eq!(
        hs.len(),
        1,
        "one Hopf point in v over {range:?} at mesh {mesh}"
    );
    let b = branch_from_hopf(
        &f,
        &eq,
        &hs[0],
        0.02,
        long_branch_settings(param::V, range, 40),
    )
    .unwrap();
    let what = format!("tyre B, mesh {mesh}");
    let n = check_small_orbits(&f, &eq, param::V, b, &what);
    assert!(n >= 3, "{what}: {n} orbits with A_ψ ≤ {SMALL} checked");
}

#[test]
fn tyre_small_orbits_have_the_linearisations_multipliers_mesh_30() {
    tyre_branch_small_orbits(30);
}

#[test]
fn tyre_small_orbits_have_the_linearisations_multipliers_mesh_100() {
    tyre_branch_small_orbits(100);
}

/// The rigid wheel (3.19) of Table 3.1 at v = 5 m/s, b_l = 0.28 N s/m: its Hopf point in l
/// (Fig 3.7a's isola), the branch started at orbits of A_ψ ≈ 1e-4 rad.
#[test]
fn rigid_small_orbits_have_the_linearisations_multipliers() {
    let f = RigidFamily::new(trolley(5.0, 0.05, 0.28, 100.0)).unwrap();
    let hs = find_hopf_points(&f, &EQUILIBRIUM, rparam::L, (0.005, 0.3), 60).unwrap();
    assert!(!hs.is_empty(), "a Hopf point in l");
    // short steps, so that several orbits stay below A_ψ = 1e-3 rad
    let mut s = BranchSettings::new(rparam::L, (0.001, 0.3));
    s.arclength.h_start = 1e-4;
    s.arclength.h_max = 2e-4;
    let b = branch_from_hopf(&f, &EQUILIBRIUM, &hs[0], 1e-4, s).unwrap();
    let n = check_small_orbits(&f, &EQUILIBRIUM, rparam::L, b, "rigid wheel");
    assert!(n >= 3, "rigid wheel: {n} orbits with A_ψ ≤ {SMALL} checked");
}
