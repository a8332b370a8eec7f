//! The seed's statements about the charts (chapter 4): the brush's undamped islands around
//! V = 1/(2jπ) and its boundary at L = 1, the string's L = 1 + Σ at large V and V_cr(Σ) → 1/π,
//! and sec. 4.6.3's loss of stable area when the damping moves into the shimmy damper.

use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::asymptote::v_cr;
use shimmy_core::stability::chart::{ChartSpec, StabilityChart, count_at};
use shimmy_core::stability::crossings::row_crossings;

#[test]
fn brush_undamped_hopf_asymptotes_are_v_1_over_2j_pi() {
    // ζ = 0 brush tyre (Fig 4.4): at large L the Hopf boundaries approach V_cr = 1/(2jπ) (4.53)
    let p = ModelParams {
        zeta: 0.0,
        l: 200.0,
        ..ModelParams::new(ModelKind::Brush)
    };
    let c = row_crossings(&p, 0.03, 0.5).unwrap();
    let vs: Vec<f64> = c.iter().filter(|x| x.omega > 0.0).map(|x| x.v).collect();
    // an unstable island brackets each asymptote, and narrows as L grows
    let far = ModelParams { l: 2000.0, ..p };
    let vs_far: Vec<f64> = row_crossings(&far, 0.03, 0.5)
        .unwrap()
        .iter()
        .filter(|x| x.omega > 0.0)
        .map(|x| x.v)
        .collect();
    for j in 1..=5 {
        let target = 1.0 / (2.0 * j as f64 * std::f64::consts::PI);
        let bracket = |vs: &[f64]| {
            let below = vs
                .iter()
                .copied()
                .filter(|&v| v < target)
                .fold(f64::NEG_INFINITY, f64::max);
            let above = vs
                .iter()
                .copied()
                .filter(|&v| v > target)
                .fold(f64::INFINITY, f64::min);
            above - below
        };
        let (near_w, far_w) = (bracket(&vs), bracket(&vs_far));
        assert!(
            near_w < 0.08 * target,
            "j = {j}: island width {near_w} around {target}; {vs:?}"
        );
        assert!(
            far_w < 0.5 * near_w,
            "j = {j}: width {far_w} at L = 2000 vs {near_w} at L = 200"
        );
    }
}

#[test]
fn brush_undamped_boundary_at_l_equals_1() {
    // with ζ = 0 the delay terms vanish at L = 1: D = V²λ² + 1, roots ±i/V for every V (a boundary line)
    let base = ModelParams {
        zeta: 0.0,
        ..ModelParams::new(ModelKind::Brush)
    };
    for v in [0.1, 0.3, 0.7] {
        let d = shimmy_core::stability::char_fn(&base.at(v, 1.0)).unwrap();
        assert!(
            d.eval(shimmy_core::stability::C64::new(0.0, 1.0 / v))
                .norm()
                < 1e-12
        );
        assert_ne!(
            count_at(&base, v, 0.98),
            count_at(&base, v, 1.02),
            "V = {v}: L = 1 separates domains"
        );
    }
}

#[test]
fn string_large_speed_boundary_is_l_1_plus_sigma() {
    // at large V the stretched-string chart changes stability at L = 1 + Σ (Figs 4.7, 4.8)
    for sigma in [1.0, 2.0, 4.0] {
        let base = ModelParams {
            zeta: 0.0,
            sigma,
            ..ModelParams::new(ModelKind::String)
        };
        let at = |l: f64| count_at(&base, 5.0, l).unwrap();
        assert_ne!(
            at(1.0 + sigma - 0.02),
            at(1.0 + sigma + 0.02),
            "Σ = {sigma}"
        );
    }
}

#[test]
fn string_large_caster_asymptote_tends_to_one_over_pi() {
    // Fig 4.9: V_cr(Σ) of the island at large L grows with Σ towards 1/π
    let vcr = |sigma: f64| v_cr(ModelKind::String, 0.0, sigma, (0.16, 0.4), (1.0, 8.0)).unwrap();
    let pi = std::f64::consts::PI;
    let mut prev = 0.0;
    for sigma in [0.5, 1.0, 2.0, 4.0, 10.0, 50.0, 1000.0, 1e5] {
        let a = vcr(sigma);
        assert!(a.residual < 1e-12, "Σ = {sigma}: the boundaries touch");
        assert!(
            a.v_cr > prev && a.v_cr < 1.0 / pi + 1e-9,
            "Σ = {sigma}: V_cr = {}",
            a.v_cr
        );
        prev = a.v_cr;
    }
    assert!((prev - 1.0 / pi).abs() < 1e-5, "V_cr(1e5) = {prev}");
    // and it is the limit of the island that the row crossings find at finite L (Σ = 2)
    let a2 = vcr(2.0);
    let p = ModelParams {
        zeta: 0.0,
        sigma: 2.0,
        l: 4000.0,
        ..ModelParams::new(ModelKind::String)
    };
    let c = row_crossings(&p, 0.2, 0.4).unwrap();
    assert_eq!(c.len(), 2);
    assert!(
        c[0].v < a2.v_cr && a2.v_cr < c[1].v,
        "{c:?} around {}",
        a2.v_cr
    );
}

/// Sec. 4.6.3 and Fig 4.13 (Σ = 2, ζ = 0.08, the figure's window V ≤ 5, |L| ≤ 5): "large stable
/// parameter regions are lost if most of the damping is concentrated in the shimmy damper and not
/// in the tyre" — at fixed ζ, raising B (4.78) moves the damping from the tyre into the damper. The
/// seed shows it in pictures only; asserted here as its direction: the stable share of the chart
/// falls from B = 0 to B = 20 (by more than 5 %, relatively) and from B = 10 to B = 20.
#[test]
fn shimmy_damper_at_fixed_damping_ratio_loses_stable_area() {
    let stable_share = |b: f64| {
        let base = ModelParams {
            zeta: 0.08,
            sigma: 2.0,
            k: 1.0,
            b,
            ..ModelParams::new(ModelKind::Steer)
        };
        let c = StabilityChart::new(&ChartSpec {
            base,
            v_range: (0.01, 5.0),
            l_range: (-5.0, 5.0),
            n_v: 40,
            n_l: 40,
        })
        .unwrap()
        .compute_all();
        let cells: Vec<Option<u16>> = c.unstable.iter().flatten().copied().collect();
        cells.iter().filter(|n| **n == Some(0)).count() as f64 / cells.len() as f64
    };
    let (s0, s10, s20) = (stable_share(0.0), stable_share(10.0), stable_share(20.0));
    assert!(s20 < 0.95 * s0, "B = 0: {s0:.3}, B = 20: {s20:.3}");
    assert!(s20 < s10, "B = 10: {s10:.3}, B = 20: {s20:.3}");
}
