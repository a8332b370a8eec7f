//! The chart's CSV export: its header and one line per cell.

use crate::common::charts::*;
use shimmy_core::model::ModelKind;
use shimmy_core::stability::chart::{StabilityChart, count_at};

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
