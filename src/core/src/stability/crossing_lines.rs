//! A dimensional chart's boundaries as lines (Figs 5.9–5.10): the row crossings of
//! [`super::plane::DimensionalPlane::row_crossings`] joined row to row into polylines, so that a
//! boundary is drawn at the rows' resolution as one thin line, and a thin tongue (the rig's at
//! v ≈ 0.05–0.15 m/s, J_A+ = 3.17 kg m²) as its two edges meeting at its tips, not as a band of dots.
//!
//! Along one boundary curve the kind and the sign of the count's change (as v increases) stay the
//! same from row to row; they change only where the curve turns back in l, at a tongue's tip.
//! So crossings of neighbouring rows are joined when they agree in kind and sign, nearest first
//! (in v relative to the window and in frequency); a crossing left over starts a line. Where two
//! lines start (or end) on the same row as neighbours of opposite signs, they are the two edges of
//! a tip, and a cap joins them.

use super::boundary::BoundaryKind;
use super::plane::PlaneCrossing;

/// Largest cost of a joint: |Δv|/(window's v span) + |Δ(f/f_n)|.
const MAX_JOIN_COST: f64 = 0.6;

/// One polyline of row crossings.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossingLine {
    /// Hopf or saddle-node.
    pub kind: BoundaryKind,
    /// (v [m/s], l [m], f/f_n) in row order; a cap has two points on one row.
    pub points: Vec<[f64; 3]>,
}

/// Joins `crossings` (of rows of fixed caster length, any order) into lines; `v_span_m_per_s` is the
/// chart window's width in v, the scale of a joint's cost.
pub fn crossing_lines(crossings: &[PlaneCrossing], v_span_m_per_s: f64) -> Vec<CrossingLine> {
    let rows = rows_of(crossings);
    let span = if v_span_m_per_s > 0.0 && v_span_m_per_s.is_finite() {
        v_span_m_per_s
    } else {
        1.0
    };
    let mut lines: Vec<CrossingLine> = Vec::new();
    let mut caps: Vec<CrossingLine> = Vec::new();
    // for each crossing of the previous row, the line it ends
    let mut open: Vec<usize> = Vec::new();
    let mut prev: &[PlaneCrossing] = &[];
    for row in &rows {
        let mut next_line = vec![usize::MAX; row.len()];
        let mut taken = vec![false; prev.len()];
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for (i, a) in prev.iter().enumerate() {
            for (j, b) in row.iter().enumerate() {
                if a.kind == b.kind && a.delta_unstable.signum() == b.delta_unstable.signum() {
                    let cost = (a.speed_m_per_s - b.speed_m_per_s).abs() / span
                        + (a.frequency_ratio - b.frequency_ratio).abs();
                    if cost <= MAX_JOIN_COST {
                        pairs.push((cost, i, j));
                    }
                }
            }
        }
        pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
        for (_, i, j) in pairs {
            if !taken[i] && next_line[j] == usize::MAX {
                taken[i] = true;
                next_line[j] = open[i];
                lines[open[i]].points.push(point(&row[j]));
            }
        }
        caps.extend(tip_caps(prev, &taken));
        if !prev.is_empty() {
            // on the first row every crossing starts a line at the window's edge: no tips there
            let linked: Vec<bool> = next_line.iter().map(|&k| k != usize::MAX).collect();
            caps.extend(tip_caps(row, &linked));
        }
        for (j, k) in next_line.iter_mut().enumerate() {
            if *k == usize::MAX {
                *k = lines.len();
                lines.push(CrossingLine {
                    kind: row[j].kind,
                    points: vec![point(&row[j])],
                });
            }
        }
        open = next_line;
        prev = row;
    }
    lines.extend(caps);
    lines
}

fn point(c: &PlaneCrossing) -> [f64; 3] {
    [c.speed_m_per_s, c.caster_m, c.frequency_ratio]
}

/// Caps between neighbours of one row that both have no partner (`linked` false) across the
/// neighbouring row, of one kind and opposite signs: the two edges of a tongue's tip.
fn tip_caps(row: &[PlaneCrossing], linked: &[bool]) -> Vec<CrossingLine> {
    row.windows(2)
        .enumerate()
        .filter(|(i, w)| {
            !linked[*i]
                && !linked[i + 1]
                && w[0].kind == w[1].kind
                && w[0].delta_unstable.signum() == -w[1].delta_unstable.signum()
        })
        .map(|(_, w)| CrossingLine {
            kind: w[0].kind,
            points: vec![point(&w[0]), point(&w[1])],
        })
        .collect()
}

/// The crossings grouped by row (equal caster length), rows ascending in l, each ascending in v.
fn rows_of(crossings: &[PlaneCrossing]) -> Vec<Vec<PlaneCrossing>> {
    let mut all: Vec<PlaneCrossing> = crossings
        .iter()
        .filter(|c| c.speed_m_per_s.is_finite() && c.caster_m.is_finite())
        .copied()
        .collect();
    all.sort_by(|a, b| {
        a.caster_m
            .total_cmp(&b.caster_m)
            .then(a.speed_m_per_s.total_cmp(&b.speed_m_per_s))
    });
    let mut rows: Vec<Vec<PlaneCrossing>> = Vec::new();
    for c in all {
        match rows.last_mut() {
            Some(r) if r[0].caster_m == c.caster_m => r.push(c),
            _ => rows.push(vec![c]),
        }
    }
    rows
}
