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

/// The rows the crossings were scanned on: row k at caster length `first_m + k · step_m`, k < `count`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RowGrid {
    /// Caster length of the first row [m].
    pub first_m: f64,
    /// Spacing of the rows [m].
    pub step_m: f64,
    /// Number of rows.
    pub count: usize,
}

impl RowGrid {
    /// The cell-centred rows of [`super::plane::DimensionalPlane::crossings`] over `l_range`.
    pub fn centred(l_range: (f64, f64), count: usize) -> Self {
        let step_m = (l_range.1 - l_range.0) / count.max(1) as f64;
        RowGrid {
            first_m: l_range.0 + 0.5 * step_m,
            step_m,
            count,
        }
    }

    /// The index of the row at caster length `l`.
    fn index(&self, l: f64) -> i64 {
        if self.step_m > 0.0 && self.step_m.is_finite() {
            ((l - self.first_m) / self.step_m).round() as i64
        } else {
            0
        }
    }
}

/// Joins `crossings` (of the rows of `grid`, any order) into lines; `v_span_m_per_s` is the chart
/// window's width in v, the scale of a joint's cost. Only neighbouring rows are joined (a row
/// without crossings between two with some ends the lines there); tips are capped inside the
/// window, not on its first and last rows (where a curve leaves the window).
pub fn crossing_lines(
    crossings: &[PlaneCrossing],
    v_span_m_per_s: f64,
    grid: RowGrid,
) -> Vec<CrossingLine> {
    let rows = rows_of(crossings);
    let span = if v_span_m_per_s > 0.0 && v_span_m_per_s.is_finite() {
        v_span_m_per_s
    } else {
        1.0
    };
    let last = grid.count as i64 - 1;
    let mut lines: Vec<CrossingLine> = Vec::new();
    let mut caps: Vec<CrossingLine> = Vec::new();
    // for each crossing of the previous row, the line it ends
    let mut open: Vec<usize> = Vec::new();
    let mut prev: &[PlaneCrossing] = &[];
    let mut prev_index = i64::MIN;
    for row in &rows {
        let index = grid.index(row[0].caster_m);
        if prev_index != i64::MIN && index != prev_index + 1 {
            // a gap: the previous row's lines end there (capped where two edges meet)
            caps.extend(tip_caps(prev, &vec![false; prev.len()], prev_index == last));
            prev = &[];
            open.clear();
        }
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
        if !prev.is_empty() {
            caps.extend(tip_caps(prev, &taken, false));
        }
        // crossings that start a line: the lower tip of a tongue, unless on the window's first row
        let linked: Vec<bool> = next_line.iter().map(|&k| k != usize::MAX).collect();
        caps.extend(tip_caps(row, &linked, index <= 0));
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
        prev_index = index;
    }
    // the last row's ends: tips, unless it is the window's last row
    caps.extend(tip_caps(prev, &vec![false; prev.len()], prev_index >= last));
    lines.extend(caps);
    lines
}

fn point(c: &PlaneCrossing) -> [f64; 3] {
    [c.speed_m_per_s, c.caster_m, c.frequency_ratio]
}

/// Caps between neighbours of one row that both have no partner (`linked` false) across the
/// neighbouring row, of one kind and opposite signs: the two edges of a tongue's tip. None on the
/// window's edge (`edge`), where the curves leave the window.
fn tip_caps(row: &[PlaneCrossing], linked: &[bool], edge: bool) -> Vec<CrossingLine> {
    if edge {
        return Vec::new();
    }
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
