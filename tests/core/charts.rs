//! Stability charts: the fast row method against exact per-cell counts, and the seed's boundaries.

use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::asymptote::v_cr;
use shimmy_core::stability::chart::{ChartSpec, StabilityChart, count_at};
use shimmy_core::stability::crossings::row_crossings;

fn spec(kind: ModelKind, zeta: f64, v: (f64, f64), l: (f64, f64), n: usize) -> ChartSpec {
    let base = ModelParams {
        zeta,
        sigma: 2.0,
        k: 2.0,
        b: 4.0,
        ..ModelParams::new(kind)
    };
    ChartSpec {
        base,
        v_range: v,
        l_range: l,
        n_v: n,
        n_l: n,
    }
}

#[test]
fn chart_counts_change_exactly_at_the_d_subdivision_crossings() {
    let cases = [
        spec(ModelKind::Rigid, 0.1, (0.0, 25.0), (0.1, 20.0), 30),
        spec(ModelKind::Brush, 0.02, (0.0, 0.6), (-1.0, 5.0), 30),
        spec(ModelKind::String, 0.02, (0.0, 0.5), (0.0, 6.0), 30),
        spec(ModelKind::String, 0.08, (0.0, 2.0), (-1.0, 1.0), 30),
        spec(ModelKind::Steer, 0.02, (0.0, 0.5), (0.0, 6.0), 30),
    ];
    for s in cases {
        let chart = StabilityChart::new(&s).unwrap().compute_all();
        assert!(chart.is_complete());
        let mut changes = 0;
        for (i, &l) in chart.l_axis.iter().enumerate() {
            let row = &chart.unstable[i];
            let v = &chart.v_axis;
            let c = row_crossings(&s.base.at(v[0], l), v[0], v[v.len() - 1]).unwrap();
            for j in 1..v.len() {
                let jump: i32 = c
                    .iter()
                    .filter(|x| x.v > v[j - 1] && x.v <= v[j])
                    .map(|x| x.delta_unstable)
                    .sum();
                let (a, b) = (row[j - 1].unwrap(), row[j].unwrap());
                assert_eq!(
                    i32::from(b) - i32::from(a),
                    jump,
                    "{} L={l} between V={} and V={}: {c:?}",
                    s.base.kind,
                    v[j - 1],
                    v[j]
                );
                changes += usize::from(jump != 0);
            }
        }
        assert!(changes > 0, "{}: the chart has boundaries", s.base.kind);
    }
}

#[test]
fn rigid_row_crossing_is_the_routh_hurwitz_l_cr() {
    // along L = 1.5 with ζ = 0.1, κ = 0.203 the boundary L_cr(V) = 1.5 is crossed twice
    let p = ModelParams {
        zeta: 0.1,
        l: 1.5,
        ..ModelParams::new(ModelKind::Rigid)
    };
    let c = row_crossings(&p, 0.01, 25.0).unwrap();
    assert_eq!(c.len(), 2, "{c:?}");
    for x in &c {
        let r = shimmy_core::stability::rigid::Rigid {
            v: x.v,
            zeta: 0.1,
            kappa: 0.203,
            chi: 5.67,
        };
        assert!(
            (r.l_cr() - 1.5).abs() < 1e-8,
            "L_cr({}) = {}",
            x.v,
            r.l_cr()
        );
        assert!((x.omega - r.hopf_omega().unwrap()).abs() < 1e-8);
    }
    assert_eq!((c[0].delta_unstable, c[1].delta_unstable), (2, -2));
}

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

#[test]
fn brush_asymptotes_from_the_limit_equation_are_exactly_1_over_2j_pi() {
    for j in 1..=3 {
        let target = 1.0 / (2.0 * j as f64 * std::f64::consts::PI);
        let a = v_cr(
            ModelKind::Brush,
            0.0,
            0.0,
            (0.7 * target, 1.3 * target),
            (1.0, 30.0),
        )
        .unwrap();
        assert!((a.v_cr - target).abs() < 1e-9, "j = {j}: {a:?}");
        assert!((a.omega - 2.0 * j as f64 * std::f64::consts::PI).abs() < 1e-6);
    }
}

#[test]
fn csv_export_has_one_line_per_cell_with_the_counts() {
    let s = spec(ModelKind::String, 0.02, (0.0, 0.5), (0.0, 6.0), 6);
    let chart = StabilityChart::new(&s).unwrap().compute_all();
    let csv = chart.to_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "V,L,unstable");
    assert_eq!(lines.len(), 1 + 36);
    let f: Vec<&str> = lines[1 + 6 + 2].split(',').collect();
    let (v, l, n): (f64, f64, u16) = (
        f[0].parse().unwrap(),
        f[1].parse().unwrap(),
        f[2].parse().unwrap(),
    );
    assert_eq!((v, l), (chart.v_axis[2], chart.l_axis[1]));
    assert_eq!(Some(n), count_at(&s.base, v, l));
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
