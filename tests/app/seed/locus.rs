//! The rig's root loci against the seed's modal tests (Figs 5.15 and 5.17).

use crate::common::locus::*;

/// Fig 5.17 (l = 0.3 m, J_A+ = 3.17): the root near the natural frequency crosses Re λ = 0 for
/// speeds in the upper island (v ≈ 0.3–0.7 m/s), with f/f_n close to 1. Fig 5.15 (l = 0.03 m,
/// J_A+ = 0): two pairs with small negative real parts at 0.3–0.4 m/s (the double-Hopf region).
#[test]
fn the_rig_loci_show_the_seeds_modal_tests() {
    let job = run_job(&rig_state(3.17, 0.5, 0.3));
    let unstable: Vec<_> = job
        .locus
        .points
        .iter()
        .filter(|p| p.roots.first().is_some_and(|r| r.re > 0.0))
        .collect();
    assert!(!unstable.is_empty(), "no unstable speed at l = 0.3 m");
    for p in &unstable {
        let r = p.roots[0];
        println!(
            "Fig 5.17: v = {:.3} m/s Re = {:.4} f/f_n = {:.3}",
            p.x, r.re, r.f_over_fn
        );
        assert!((0.25..=0.8).contains(&p.x), "unstable at v = {} m/s", p.x);
        assert!(
            (0.8..=1.2).contains(&r.f_over_fn),
            "f/f_n = {}",
            r.f_over_fn
        );
    }
    let job = run_job(&rig_state(0.0, 0.5, 0.03));
    let near: Vec<_> = job
        .locus
        .points
        .iter()
        .filter(|p| (0.3..=0.4).contains(&p.x))
        .collect();
    assert!(!near.is_empty());
    for p in &near {
        let pairs: Vec<_> = p.roots.iter().filter(|r| r.im > 0.0).take(2).collect();
        println!(
            "Fig 5.15: v = {:.3} m/s {:?}",
            p.x,
            pairs
                .iter()
                .map(|r| (r.re, r.f_over_fn))
                .collect::<Vec<_>>()
        );
        assert_eq!(pairs.len(), 2);
        assert!(
            pairs.iter().all(|r| r.re < 0.0 && r.re > -0.5),
            "{pairs:?} at v = {}",
            p.x
        );
    }
}
