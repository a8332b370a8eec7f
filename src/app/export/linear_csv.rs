//! The linear views' data: the root locus (one row per root kept at each point) and the chart's
//! Hopf senses (one row per sensed boundary point, then the Bautin points and the bistable zones'
//! vertices).

use super::csv_table::{CsvTable, num, opt};
use crate::orbit::bautin::BautinPoint;
use crate::orbit::bistable::Polygon;
use crate::orbit::chart_sense::SensePoint;
use crate::orbit::criticality::Sense;
use crate::stability::locus::RootLocus;

/// The columns of [`locus_table`]: the speed (`x`: V, or v [m/s] on the rig chart), the root's rank
/// (0 rightmost), its real and imaginary parts (dimensionless λ), f/f_n, and the unstable count.
pub const LOCUS_HEADER: [&str; 6] = [
    "x",
    "rank",
    "re_lambda",
    "im_lambda",
    "f_over_fn",
    "unstable",
];

/// Every root of every point computed.
pub fn locus_table(l: &RootLocus) -> CsvTable {
    let mut t = CsvTable::new(&LOCUS_HEADER);
    for p in &l.points {
        for (k, r) in p.roots.iter().enumerate() {
            t.push(vec![
                num(p.x),
                k.to_string(),
                num(r.re),
                num(r.im),
                num(r.f_over_fn),
                p.unstable.to_string(),
            ]);
        }
    }
    t
}

/// The columns of [`senses_table`]: (x, y) are the chart's coordinates (V, L; on the rig chart
/// v [m/s], l [m]); `part` is the boundary curve, or the zone.
pub const SENSES_HEADER: [&str; 9] = [
    "series",
    "part",
    "x",
    "y",
    "omega",
    "sense",
    "l1",
    "l1_error",
    "amplitude_psi_rad",
];

/// The sensed points, the Bautin points and the bistable zones.
pub fn senses_table(points: &[SensePoint], bautin: &[BautinPoint], zones: &[Polygon]) -> CsvTable {
    let mut t = CsvTable::new(&SENSES_HEADER);
    for p in points {
        let sense = match p.sense {
            Some(Sense::Supercritical) => "supercritical",
            Some(Sense::Subcritical) => "subcritical",
            Some(Sense::Undecided) => "undecided",
            None => "",
        };
        t.push(vec![
            "hopf".into(),
            p.curve.to_string(),
            num(p.v),
            num(p.l),
            num(p.omega),
            sense.into(),
            opt(p.summary.as_ref().map(|s| s.l1)),
            opt(p.summary.as_ref().map(|s| s.l1_error)),
            opt(p.amplitude_psi_rad),
        ]);
    }
    for b in bautin {
        t.push(vec![
            "bautin".into(),
            b.curve.to_string(),
            num(b.v),
            num(b.l),
        ]);
    }
    for (k, z) in zones.iter().enumerate() {
        for v in &z.0 {
            t.push(vec!["bistable".into(), k.to_string(), num(v[0]), num(v[1])]);
        }
    }
    t
}
