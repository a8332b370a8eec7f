//! Fig 3.8's fold chart and the rigid wheel's bifurcation diagram as tables: the Hopf boundary's
//! marks with their sense, the fold curves of cycles with their Bautin points, the bistable
//! polygons' vertices (`part` numbers each polygon, vertices in order); the diagram's branches
//! with stability and folds.

use super::csv_table::{CsvTable, num, opt};
use crate::orbit::branch_curve::BranchCurve;
use crate::orbit::fold_chart::FoldChart;

/// The columns of [`fold_chart_table`].
pub const FOLD_CHART_HEADER: [&str; 6] = [
    "series",
    "part",
    "v_m_per_s",
    "l_m",
    "frequency_hz",
    "subcritical",
];

/// Every mark, fold point, Bautin point and polygon vertex of the chart.
pub fn fold_chart_table(c: &FoldChart) -> CsvTable {
    let mut t = CsvTable::new(&FOLD_CHART_HEADER);
    for h in &c.hopf {
        t.push(vec![
            "hopf".into(),
            "0".into(),
            num(h.v_m_per_s),
            num(h.l_m),
            num(h.frequency_hz),
            h.subcritical.map_or_else(String::new, |s| s.to_string()),
        ]);
    }
    for (k, f) in c.folds.iter().enumerate() {
        for (series, points) in [("fold", &f.points), ("bautin", &f.bautin)] {
            for p in points {
                t.push(vec![
                    series.into(),
                    k.to_string(),
                    opt(p.params.first().copied()),
                    opt(p.params.get(1).copied()),
                    num(1.0 / p.period_s),
                ]);
            }
        }
    }
    for (k, poly) in c.bistable.iter().enumerate() {
        for v in &poly.0 {
            t.push(vec!["bistable".into(), k.to_string(), num(v[0]), num(v[1])]);
        }
    }
    t
}

/// The columns of [`diagram_table`].
pub const DIAGRAM_HEADER: [&str; 6] = [
    "branch",
    "parameter",
    "amplitude_psi_rad",
    "frequency_hz",
    "stable",
    "fold",
];

/// Each branch's points against the diagram's parameter (params index `param`).
pub fn diagram_table(curves: &[BranchCurve], param: usize) -> CsvTable {
    let mut t = CsvTable::new(&DIAGRAM_HEADER);
    for (k, c) in curves.iter().enumerate() {
        for (i, p) in c.points.iter().enumerate() {
            t.push(vec![
                k.to_string(),
                opt(p.params.get(param).copied()),
                opt(p.amplitude.first().copied()),
                num(1.0 / p.period_s),
                p.stable.to_string(),
                super::sweep_csv::fold_after(c, i).to_string(),
            ]);
        }
    }
    t
}
