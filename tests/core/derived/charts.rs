//! Stability charts: the fast row method against exact per-cell counts, and the seed's boundaries.

use crate::common::charts::*;
use shimmy_core::model::{ModelKind, ModelParams};
use shimmy_core::stability::asymptote::v_cr;
use shimmy_core::stability::chart::StabilityChart;
use shimmy_core::stability::crossings::row_crossings;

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
