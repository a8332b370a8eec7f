//! The periodic-orbit layer on test problems with known solutions (independent derivations, not
//! seed numbers): the Hopf normal form in polar form ṙ = r(μ + a r² − r⁴), θ̇ = 1 (+ a decoupled
//! stable direction ż = −z), whose cycles are r² = (a ± √(a² + 4μ))/2 with period 2π, Floquet
//! multiplier exp(2π r dṙ/dr / r) and folds on μ = −a²/4, ending at the Bautin point a = 0.

use shimmy_core::continuation::EvalError;
use shimmy_core::orbit::fold::{FoldSpan, fold_curve, refine_fold};
use shimmy_core::orbit::shooting::Closure;
use shimmy_core::orbit::{
    Branch, BranchEnd, BranchEvent, BranchSettings, Family, FlowSettings, VectorField,
    branch_from_hopf, find_hopf_points, solve_orbit,
};

#[derive(Clone, Copy, Debug)]
struct NormalForm {
    mu: f64,
    a: f64,
    /// Declare the field's oddness (f(−x) = −f(x)), so that the layer shoots over half periods.
    symmetric: bool,
}

impl VectorField for NormalForm {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, x: &[f64], out: &mut [f64]) -> Result<(), EvalError> {
        let r2 = x[0] * x[0] + x[1] * x[1];
        let g = self.mu + self.a * r2 - r2 * r2;
        out[0] = g * x[0] - x[1];
        out[1] = x[0] + g * x[1];
        out[2] = -x[2];
        Ok(())
    }
    fn symmetry(&self) -> Option<Vec<f64>> {
        self.symmetric.then(|| vec![-1.0; 3])
    }
}

/// The closure the layer should pick for the normal form's (symmetric) cycles.
fn expected_closure(symmetric: bool) -> Closure {
    if symmetric {
        Closure::Half(vec![-1.0; 3])
    } else {
        Closure::Full
    }
}

impl Family for NormalForm {
    fn param_names(&self) -> &'static [&'static str] {
        &["mu", "a"]
    }
    fn param(&self, i: usize) -> f64 {
        if i == 0 { self.mu } else { self.a }
    }
    fn set_param(&mut self, i: usize, v: f64) -> Result<(), EvalError> {
        if i == 0 {
            self.mu = v
        } else {
            self.a = v
        }
        Ok(())
    }
    fn param_scale(&self, _i: usize) -> f64 {
        0.1
    }
}

const EQ: [f64; 3] = [0.0; 3];

#[test]
fn shooting_finds_the_circle_its_period_and_multipliers() {
    shooting_finds_the_circle_its_period_and_multipliers_with(false);
    shooting_finds_the_circle_its_period_and_multipliers_with(true);
}

/// One run: the whole period shot, or (`symmetric`) half of it.
fn shooting_finds_the_circle_its_period_and_multipliers_with(symmetric: bool) {
    // supercritical (a = −1): r² = (−1 + √(1 + 4μ))/2
    let f = NormalForm {
        mu: 0.2,
        a: -1.0,
        symmetric,
    };
    let r2 = (-1.0 + (1.0f64 + 0.8).sqrt()) / 2.0;
    let o = solve_orbit(
        &f,
        &[r2.sqrt() * 1.1, 0.05, 0.1],
        6.0,
        &FlowSettings::default(),
        &Default::default(),
    )
    .unwrap();
    assert_eq!(o.closure, expected_closure(symmetric));
    let r = (o.x0[0].powi(2) + o.x0[1].powi(2)).sqrt();
    assert!((r - r2.sqrt()).abs() < 1e-6, "r = {r}, exact {}", r2.sqrt());
    assert!(
        (o.period_s - 2.0 * std::f64::consts::PI).abs() < 1e-6,
        "T = {}",
        o.period_s
    );
    // radial multiplier exp(T · d(rg)/dr) with d(rg)/dr = g + r g' = 2 a r² − 4 r⁴ at g = 0
    let a = -1.0;
    let exact = (2.0 * std::f64::consts::PI * (2.0 * a * r2 - 4.0 * r2 * r2)).exp();
    let mut m: Vec<f64> = o.nontrivial_multipliers().iter().map(|m| m.re).collect();
    m.sort_by(f64::total_cmp);
    let z = (-2.0 * std::f64::consts::PI).exp();
    assert!(
        (m[0] - z.min(exact)).abs() < 1e-5 && (m[1] - z.max(exact)).abs() < 1e-5,
        "{m:?} vs {exact}, {z}"
    );
    assert!(o.stable());
}

#[test]
fn branch_from_the_hopf_point_follows_the_square_root_law() {
    branch_from_the_hopf_point_follows_the_square_root_law_with(false);
    branch_from_the_hopf_point_follows_the_square_root_law_with(true);
}

/// One run: the whole period shot, or (`symmetric`) half of it.
fn branch_from_the_hopf_point_follows_the_square_root_law_with(symmetric: bool) {
    let f = NormalForm {
        mu: -0.1,
        a: -1.0,
        symmetric,
    };
    let hs = find_hopf_points(&f, &EQ, 0, (-0.1, 0.3), 40).unwrap();
    assert_eq!(hs.len(), 1);
    assert!(hs[0].value.abs() < 1e-9, "Hopf at μ = {}", hs[0].value);
    assert!((hs[0].omega_rad_per_s - 1.0).abs() < 1e-9);
    let mut b =
        branch_from_hopf(&f, &EQ, &hs[0], 0.01, BranchSettings::new(0, (-0.1, 0.3))).unwrap();
    assert_eq!(*b.curve().closure(), expected_closure(symmetric));
    b.run();
    assert!(
        matches!(b.end, Some(BranchEnd::Window { .. })),
        "{:?}",
        b.end
    );
    for p in &b.points[1..] {
        let mu = p.params[0];
        let exact = ((-1.0 + (1.0 + 4.0 * mu).sqrt()) / 2.0).sqrt();
        assert!(
            (p.amplitude[0] - exact).abs() < 2e-4 * (1.0 + exact),
            "μ = {mu}: {} vs {exact}",
            p.amplitude[0]
        );
        assert!(p.stable, "supercritical cycles are stable (μ = {mu})");
    }
    assert!(b.events.is_empty(), "{:?}", b.events);
}

#[test]
fn subcritical_branch_folds_at_minus_a_squared_over_four() {
    subcritical_branch_folds_at_minus_a_squared_over_four_with(false);
    subcritical_branch_folds_at_minus_a_squared_over_four_with(true);
}

/// One run: the whole period shot, or (`symmetric`) half of it.
fn subcritical_branch_folds_at_minus_a_squared_over_four_with(symmetric: bool) {
    // a = 1: unstable cycles from μ = 0 towards μ < 0, fold at μ = −1/4, stable beyond
    let f = NormalForm {
        mu: 0.1,
        a: 1.0,
        symmetric,
    };
    let hs = find_hopf_points(&f, &EQ, 0, (-0.5, 0.3), 40).unwrap();
    let mut b: Branch<NormalForm> =
        branch_from_hopf(&f, &EQ, &hs[0], 0.01, BranchSettings::new(0, (-0.5, 0.5))).unwrap();
    b.run();
    let folds: Vec<&BranchEvent> = b
        .events
        .iter()
        .filter(|e| matches!(e, BranchEvent::Fold { .. }))
        .collect();
    assert_eq!(folds.len(), 1, "{:?}", b.events);
    let BranchEvent::Fold { value, .. } = *folds[0] else {
        unreachable!()
    };
    assert!((value + 0.25).abs() < 2e-3, "estimate {value}");
    let fp = refine_fold(&b, folds[0]).unwrap();
    assert!(
        (fp.params[0] + 0.25).abs() < 1e-6,
        "refined {}",
        fp.params[0]
    );
    let r2 = fp.x0[0].powi(2) + fp.x0[1].powi(2);
    assert!((r2 - 0.5).abs() < 1e-5, "r² at the fold {r2}");
    // unstable before the fold, stable after
    let after = match folds[0] {
        BranchEvent::Fold { after, .. } => *after,
        _ => 0,
    };
    assert!(!b.points[1].stable && b.points[after + 2].stable);
}

#[test]
fn the_fold_curve_is_mu_equal_minus_a_squared_over_four_and_ends_at_the_bautin_point() {
    the_fold_curve_is_mu_equal_minus_a_squared_over_four_and_ends_at_the_bautin_point_with(false);
    the_fold_curve_is_mu_equal_minus_a_squared_over_four_and_ends_at_the_bautin_point_with(true);
}

/// One run: the whole period shot, or (`symmetric`) half of it.
fn the_fold_curve_is_mu_equal_minus_a_squared_over_four_and_ends_at_the_bautin_point_with(
    symmetric: bool,
) {
    let f = NormalForm {
        mu: 0.1,
        a: 1.0,
        symmetric,
    };
    let hs = find_hopf_points(&f, &EQ, 0, (-0.5, 0.3), 40).unwrap();
    let mut b =
        branch_from_hopf(&f, &EQ, &hs[0], 0.01, BranchSettings::new(0, (-0.5, 0.5))).unwrap();
    b.run();
    let fp = refine_fold(&b, &b.events[0]).unwrap();
    let span = FoldSpan::new((0, 1), (-2.0, 0.5), (-0.5, 2.0), 200);
    let c = fold_curve(&f, &EQ, &fp, span, FlowSettings::default()).unwrap();
    assert!(c.points.len() > 10);
    for p in &c.points {
        let (mu, a) = (p.params[0], p.params[1]);
        assert!((mu + a * a / 4.0).abs() < 1e-5, "(μ, a) = ({mu}, {a})");
    }
    assert_eq!(c.bautin.len(), 1, "{}", c.end);
    assert!(
        c.bautin[0].params[1].abs() < 0.05,
        "Bautin point near a = 0: {:?}",
        c.bautin[0].params
    );
}
