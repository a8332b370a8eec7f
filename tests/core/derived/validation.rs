//! The validation table at its CI size (issue 18): every nonlinear number computed by two
//! independent methods, and the two agreeing —
//! - the sense of each Hopf point: l₁ of the normal form (Taylor jets) = the side of the
//!   branch's check orbit (shooting) = what simulations on both sides do (RK4 / RK3 at a fixed
//!   step, not the shooting's adaptive integrator);
//! - a stable orbit's amplitude and frequency: shooting = the settled simulation (1e-3);
//! - its leading Floquet multiplier: the monodromy matrix's = the per-period decay of a
//!   simulation started along its eigenvector (5 % of 1 − |μ|);
//! - a fold of cycles: continuation = where a quasi-static down-sweep of simulations loses the
//!   shimmy, and the Hopf point = where the up-sweep finds it (one sweep step).
//!
//! Nothing here compares the program with a number it produced before: both sides are computed
//! in the run. The seed's own numbers sit beside them: the rigid B3.8 caster at k_l = 200 N/m
//! (issue 18, item 3) has its large stable shimmy of A_ψ = 1.377 rad, and Fig 3.5's two senses
//! both occur among the rigid Hopf points.

use shimmy_core::orbit::validation::{Quantity, Row, STAGES, Size, run};

fn table() -> Vec<Row> {
    let mut stages = Vec::new();
    let rows = run(Size::Small, &mut |s| stages.push(s.to_string())).expect("the table runs");
    assert_eq!(
        stages,
        STAGES.map(String::from).to_vec(),
        "every stage reported, in order"
    );
    rows
}

fn of<'a>(rows: &'a [Row], model: &str, q: Quantity) -> Vec<&'a Row> {
    rows.iter()
        .filter(|r| r.model == model && r.quantity == q)
        .collect()
}

#[test]
fn every_nonlinear_number_agrees_with_a_second_method() {
    let rows = table();
    let bad: Vec<String> = rows
        .iter()
        .filter(|r| !r.agree)
        .map(|r| format!("{} {} {}: {}", r.model, r.point, r.quantity.name(), r.note))
        .collect();
    assert!(bad.is_empty(), "disagreements:\n{}", bad.join("\n"));

    // each model has every kind of check, at three points or more (folds: the rigid wheel at
    // the CI size; the tyre's rig fold is in the full table)
    for model in ["rigid", "tyre"] {
        for q in [
            Quantity::Sense,
            Quantity::Amplitude,
            Quantity::Frequency,
            Quantity::Floquet,
        ] {
            let n = of(&rows, model, q).len();
            assert!(n >= 3, "{model} {}: {n} rows", q.name());
        }
    }
    assert!(of(&rows, "rigid", Quantity::Fold).len() >= 3);
    assert!(of(&rows, "rigid", Quantity::HopfEdge).len() >= 3);

    // both senses occur, in both models (Fig 3.5's ζ_cr for the rigid wheel; Table 4.2 A's
    // row has a supercritical lower and a subcritical upper Hopf point)
    for model in ["rigid", "tyre"] {
        let senses: Vec<f64> = of(&rows, model, Quantity::Sense)
            .iter()
            .filter_map(|r| r.value_a)
            .collect();
        assert!(senses.contains(&1.0), "{model}: no subcritical point");
        assert!(senses.contains(&-1.0), "{model}: no supercritical point");
    }

    // the attractor issue 18 found missing: B3.8 at k_l = 200 N/m shimmies stably at 1.377 rad
    let big = of(&rows, "rigid", Quantity::Amplitude)
        .into_iter()
        .find(|r| r.point.contains("k_l=200"))
        .expect("the k_l = 200 N/m caster's orbit");
    let a = big.value_a.expect("computed");
    assert!((a - 1.377).abs() < 2e-3, "A_psi = {a}");

    // a Floquet comparison is not vacuous: its multiplier is a stable one, not at 1 or 0
    for r in rows.iter().filter(|r| r.quantity == Quantity::Floquet) {
        let mu = r.value_a.expect("computed");
        assert!((0.3..0.999).contains(&mu), "{}: |mu| = {mu}", r.point);
        assert!(r.tolerance < 0.05, "{}: tolerance {}", r.point, r.tolerance);
    }
}
