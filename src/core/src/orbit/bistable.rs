//! The bistable region of a two-parameter chart (seed Fig 3.8: "stable stationary rolling +
//! unstable limit cycle + stable limit cycle"): where the equilibrium is linearly stable and a
//! stable periodic orbit exists. Its edges are the fold curves of cycles and the Hopf boundary;
//! each column of the window is cut at their crossings, each piece is classified once (linear
//! stability from the Jacobian's eigenvalues, a stable cycle by simulation from large initial
//! states: attractors are found by simulation, the piece has one answer throughout), and the
//! bistable pieces of neighbouring columns are stacked into polygons.

use super::census::{crossing_guess, crossing_section};
use super::field::Family;
use super::flow::FlowSettings;
use super::hopf::jacobian_matrix;
use super::shooting::solve_orbit_on;
use crate::continuation::EvalError;
use crate::continuation::NewtonSettings;
use serde::Serialize;

/// A polygon in the (p1, p2) plane, counter-clockwise-ish: the lower edge left to right, then the
/// upper edge right to left.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct Polygon(pub Vec<[f64; 2]>);

impl Polygon {
    /// Its area (shoelace).
    pub fn area(&self) -> f64 {
        let p = &self.0;
        let n = p.len();
        (0..n)
            .map(|i| {
                let (a, b) = (p[i], p[(i + 1) % n]);
                a[0] * b[1] - b[0] * a[1]
            })
            .sum::<f64>()
            .abs()
            * 0.5
    }

    /// Whether (x, y) is inside (even–odd rule).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let p = &self.0;
        let n = p.len();
        let mut inside = false;
        for i in 0..n {
            let (a, b) = (p[i], p[(i + n - 1) % n]);
            if (a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0] {
                inside = !inside;
            }
        }
        inside
    }
}

/// Whether the equilibrium `eq` of `f` is linearly stable (every eigenvalue of J in Re < 0).
pub fn equilibrium_stable<F: Family>(f: &F, eq: &[f64]) -> Result<bool, EvalError> {
    let j = jacobian_matrix(f, eq)?;
    let schur = nalgebra::Schur::try_new(j, 1e-14, 20_000)
        .ok_or_else(|| EvalError("eigenvalues of the Jacobian did not converge".into()))?;
    Ok(schur.complex_eigenvalues().iter().all(|l| l.re < 0.0))
}

/// Whether a stable periodic orbit of size above `floor` (scaled) exists near where a simulation
/// from one of `starts` ends after `t_s`: the last cycle of the simulation refined by Newton and
/// checked by its Floquet multipliers (a slow transient near a fold is not taken for a cycle).
pub fn stable_cycle_found<F: Family>(
    f: &F,
    eq: &[f64],
    starts: &[Vec<f64>],
    t_s: f64,
    floor: f64,
    flow: &FlowSettings,
) -> bool {
    let sc = f.state_scale();
    starts.iter().any(|x0| {
        let Some((x, per, _)) = crossing_guess(f, eq, x0, t_s, flow) else {
            return false;
        };
        let ns = NewtonSettings {
            max_iterations: 10,
            tol: 1e-8,
            damped: true,
        };
        match solve_orbit_on(f, &x, per, &crossing_section(eq), flow, &ns) {
            Ok(o) => {
                let size =
                    o.x0.iter()
                        .zip(eq)
                        .zip(&sc)
                        .fold(0.0f64, |m, ((a, b), s)| m.max(((a - b) / s).abs()));
                o.stable() && size > floor
            }
            Err(_) => false,
        }
    })
}

/// Crossings of the polyline `pts` (points (p1, p2)) with the column p1 = `x`: the p2 values.
pub fn column_crossings(pts: &[[f64; 2]], x: f64) -> Vec<f64> {
    pts.windows(2)
        .filter_map(|w| {
            let (a, b) = (w[0], w[1]);
            if (a[0] - x) * (b[0] - x) <= 0.0 && a[0] != b[0] {
                let t = (x - a[0]) / (b[0] - a[0]);
                Some(a[1] + t * (b[1] - a[1]))
            } else {
                None
            }
        })
        .collect()
}

/// Bistable intervals of p2 on the column p1 = `x`, given the edge curves' crossings `cuts`;
/// `classify(p2)` says whether a point is bistable.
pub fn column_intervals(
    mut cuts: Vec<f64>,
    window: (f64, f64),
    mut classify: impl FnMut(f64) -> bool,
) -> Vec<(f64, f64)> {
    cuts.retain(|c| c.is_finite() && *c > window.0 && *c < window.1);
    cuts.push(window.0);
    cuts.push(window.1);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|a, b| (*a - *b).abs() < 1e-12 * (1.0 + b.abs()));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for w in cuts.windows(2) {
        if classify(0.5 * (w[0] + w[1])) {
            match out.last_mut() {
                Some(last) if (last.1 - w[0]).abs() < 1e-12 => last.1 = w[1],
                _ => out.push((w[0], w[1])),
            }
        }
    }
    out
}

/// A chain's lower and upper edges.
type Edges = (Vec<[f64; 2]>, Vec<[f64; 2]>);

/// Stacks the intervals of consecutive columns `xs` into polygons. An interval continues the
/// chain of the one interval of the previous column it overlaps when that overlap is one-to-one;
/// where the region forks or merges, each overlapping pair is joined by a quadrilateral of its
/// own and new chains start, so the polygons together cover the region.
pub fn stack_columns(xs: &[f64], cols: &[Vec<(f64, f64)>]) -> Vec<Polygon> {
    let overlaps = |a: (f64, f64), b: (f64, f64)| a.1.min(b.1) > a.0.max(b.0);
    let close = |lo: Vec<[f64; 2]>, hi: Vec<[f64; 2]>| {
        let mut pts = lo;
        pts.extend(hi.into_iter().rev());
        Polygon(pts)
    };
    let mut out: Vec<Polygon> = Vec::new();
    // open chains: (lower edge, upper edge), one per interval of the previous column
    let mut open: Vec<Edges> = Vec::new();
    for (j, ivs) in cols.iter().enumerate() {
        let mut next: Vec<Edges> = ivs
            .iter()
            .map(|iv| (vec![[xs[j], iv.0]], vec![[xs[j], iv.1]]))
            .collect();
        if j > 0 {
            let prev = &cols[j - 1];
            let mut taken = vec![false; open.len()];
            for (i, iv) in ivs.iter().enumerate() {
                let back: Vec<usize> = (0..prev.len())
                    .filter(|&k| overlaps(prev[k], *iv))
                    .collect();
                for &k in &back {
                    let fwd = ivs.iter().filter(|b| overlaps(prev[k], **b)).count();
                    if back.len() == 1 && fwd == 1 && !taken[k] {
                        // one-to-one: the chain goes on
                        taken[k] = true;
                        let (mut lo, mut hi) = std::mem::take(&mut open[k]);
                        lo.push([xs[j], iv.0]);
                        hi.push([xs[j], iv.1]);
                        next[i] = (lo, hi);
                    } else {
                        out.push(Polygon(vec![
                            [xs[j - 1], prev[k].0],
                            [xs[j], iv.0],
                            [xs[j], iv.1],
                            [xs[j - 1], prev[k].1],
                        ]));
                    }
                }
            }
            for (k, (lo, hi)) in open.drain(..).enumerate() {
                if !taken[k] && !lo.is_empty() {
                    out.push(close(lo, hi));
                }
            }
        }
        open = next;
    }
    for (lo, hi) in open {
        out.push(close(lo, hi));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two columns of one interval each make a quadrilateral of the right area.
    #[test]
    fn stacked_columns_make_a_trapezoid() {
        let p = stack_columns(&[0.0, 1.0], &[vec![(0.0, 1.0)], vec![(0.0, 2.0)]]);
        assert_eq!(p.len(), 1);
        assert!((p[0].area() - 1.5).abs() < 1e-12);
        assert!(p[0].contains(0.5, 1.2) && !p[0].contains(0.5, 1.8));
    }

    #[test]
    fn intervals_merge_across_a_cut_that_changes_nothing() {
        let iv = column_intervals(vec![1.0, 2.0], (0.0, 3.0), |y| y > 1.0);
        assert_eq!(iv, vec![(1.0, 3.0)]);
    }
}
