//! Stitching two neighbouring slices' D-subdivision curves into strips of triangles.
//!
//! Each point of the later slice's curves is matched to the nearest point of the earlier
//! slice's curves of the same kind (distance in the window scaled to the unit square, with ω
//! scaled by ω_max, so that two Hopf curves crossing at a double-Hopf point keep their own
//! partners), if one lies within [`MATCH`]. Consecutive matched points of a curve whose partners
//! lie on one curve and advance along it one way form a run; each run is zipped to the stretch
//! of its partner curve that it covers (the shorter diagonal first, so each triangle joins
//! nearby points). A curve that splits gives one run per part, two curves that merge one run per
//! partner; a closed curve matched around the whole of a closed partner closes its tube. A closed
//! curve with no partner at all (an island born or dying between the slices) is capped by a
//! triangulation of its own polygon ([`cap`]); an open curve without a partner leaves the
//! surface's edge open there. Every vertex stays a point of a traced curve.

use crate::stability::boundary::BoundaryKind;
use std::collections::BTreeSet;

/// Largest scaled distance between matched points of neighbouring slices.
pub const MATCH: f64 = 0.06;

/// Largest jump of a run's partner position between consecutive points [segments of the
/// partner]: beyond it the nearest point has moved to another part of the partner.
const JUMP: f64 = 8.0;

/// Largest backward step of a run's partner position [segments]: beyond it the run turns.
const BACKTRACK: f64 = 0.5;

/// A slice's curve as the stitcher sees it.
#[derive(Clone, Debug, PartialEq)]
pub struct SliceCurve {
    /// Hopf or saddle-node.
    pub kind: BoundaryKind,
    /// Whether it is a closed loop (its last point joins its first).
    pub closed: bool,
    /// Its points scaled: ((V − V_min)/ΔV, (L − L_min)/ΔL, ω/ω_max).
    pub at: Vec<[f64; 3]>,
    /// Their vertex indices in the mesh of `kind`.
    pub vertex: Vec<u32>,
}

/// Where a point's partner lies: curve, position along it (segment + fraction), distance.
#[derive(Clone, Copy, Debug)]
struct Partner {
    curve: usize,
    s: f64,
}

fn dist2(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

fn dist_xy(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Cells of the bucket grid per side of the unit window.
const GRID: usize = 32;

/// The earlier slice's segments in buckets of the unit window, for nearest-point queries.
struct Buckets<'a> {
    curves: &'a [SliceCurve],
    cells: Vec<Vec<(usize, usize)>>,
}

fn cell_of(x: f64) -> usize {
    ((x * GRID as f64).floor().max(0.0) as usize).min(GRID - 1)
}

impl<'a> Buckets<'a> {
    fn new(curves: &'a [SliceCurve]) -> Self {
        let mut cells = vec![Vec::new(); GRID * GRID];
        for (ci, c) in curves.iter().enumerate() {
            for si in 0..segments(c) {
                let (p, q) = (c.at[si], c.at[(si + 1) % c.at.len()]);
                let (x0, x1) = (cell_of(p[0].min(q[0])), cell_of(p[0].max(q[0])));
                let (y0, y1) = (cell_of(p[1].min(q[1])), cell_of(p[1].max(q[1])));
                for y in y0..=y1 {
                    for x in x0..=x1 {
                        cells[y * GRID + x].push((ci, si));
                    }
                }
            }
            if c.at.len() == 1 {
                let p = c.at[0];
                cells[cell_of(p[1]) * GRID + cell_of(p[0])].push((ci, 0));
            }
        }
        Buckets { curves, cells }
    }

    /// The nearest point of a curve of `kind` within [`MATCH`] of `x`.
    fn nearest(&self, kind: BoundaryKind, x: &[f64; 3]) -> Option<Partner> {
        let r = (MATCH * GRID as f64).ceil() as isize;
        let (cx, cy) = (cell_of(x[0]) as isize, cell_of(x[1]) as isize);
        let mut best: Option<(f64, Partner)> = None;
        for y in (cy - r).max(0)..=(cy + r).min(GRID as isize - 1) {
            for xx in (cx - r).max(0)..=(cx + r).min(GRID as isize - 1) {
                for &(ci, si) in &self.cells[y as usize * GRID + xx as usize] {
                    let c = &self.curves[ci];
                    if c.kind != kind {
                        continue;
                    }
                    let (d2, t) = if c.at.len() == 1 {
                        (dist2(&c.at[0], x), 0.0)
                    } else {
                        seg_nearest(&c.at[si], &c.at[(si + 1) % c.at.len()], x)
                    };
                    if d2 < MATCH * MATCH && best.is_none_or(|b| d2 < b.0) {
                        best = Some((
                            d2,
                            Partner {
                                curve: ci,
                                s: si as f64 + t,
                            },
                        ));
                    }
                }
            }
        }
        best.map(|b| b.1)
    }
}

/// Segments of a curve (a closed one has one more, back to its start).
fn segments(c: &SliceCurve) -> usize {
    if c.at.len() < 2 {
        0
    } else if c.closed {
        c.at.len()
    } else {
        c.at.len() - 1
    }
}

/// Squared distance from `x` to the segment p–q and the nearest point's fraction along it.
fn seg_nearest(p: &[f64; 3], q: &[f64; 3], x: &[f64; 3]) -> (f64, f64) {
    let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    let len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let t = if len2 > 0.0 {
        (((x[0] - p[0]) * d[0] + (x[1] - p[1]) * d[1] + (x[2] - p[2]) * d[2]) / len2)
            .clamp(0.0, 1.0)
    } else {
        0.0
    };
    let y = [p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]];
    (dist2(&y, x), t)
}

/// A run: consecutive points `j` of a later curve (indices, in order) and their partners'
/// positions on one earlier curve, unwrapped (monotone in `dir`).
struct Run {
    partner: usize,
    points: Vec<usize>,
    s: Vec<f64>,
}

/// The change of position from `s0` to `s1` along curve `c`, the short way round a loop.
fn ds(c: &SliceCurve, s0: f64, s1: f64) -> f64 {
    let mut d = s1 - s0;
    if c.closed {
        let n = c.at.len() as f64;
        if d > 0.5 * n {
            d -= n;
        } else if d < -0.5 * n {
            d += n;
        }
    }
    d
}

/// Splits the later curve's matched points into runs (see the module docs).
fn runs(earlier: &[SliceCurve], b: &SliceCurve, partners: &[Option<Partner>]) -> (Vec<Run>, usize) {
    let n = b.at.len();
    let linked = |j0: usize, j1: usize| match (partners[j0], partners[j1]) {
        (Some(p0), Some(p1)) => {
            p0.curve == p1.curve && ds(&earlier[p0.curve], p0.s, p1.s).abs() <= JUMP
        }
        _ => false,
    };
    // the order to walk: a loop from just after a break, if it has one
    let start = if b.closed {
        (0..n).find(|&j| !linked((j + n - 1) % n, j)).unwrap_or(0)
    } else {
        0
    };
    let order: Vec<usize> = (0..n).map(|k| (start + k) % n).collect();
    let mut out: Vec<Run> = Vec::new();
    let mut cur: Option<(Run, f64)> = None;
    for (k, &j) in order.iter().enumerate() {
        let Some(p) = partners[j] else {
            if let Some((r, _)) = cur.take() {
                out.push(r);
            }
            continue;
        };
        let extend = match &mut cur {
            Some((r, dir)) if k > 0 && linked(order[k - 1], j) => {
                let last = r.s[r.s.len() - 1];
                let d = ds(&earlier[p.curve], last_mod(&earlier[p.curve], last), p.s);
                if *dir == 0.0 && d.abs() > 1e-9 {
                    *dir = d.signum();
                }
                if *dir != 0.0 && d * *dir < -BACKTRACK {
                    false
                } else {
                    r.points.push(j);
                    r.s.push(last + d);
                    true
                }
            }
            _ => false,
        };
        if !extend {
            if let Some((r, _)) = cur.take() {
                out.push(r);
            }
            cur = Some((
                Run {
                    partner: p.curve,
                    points: vec![j],
                    s: vec![p.s],
                },
                0.0,
            ));
        }
    }
    if let Some((r, _)) = cur.take() {
        out.push(r);
    }
    // a loop walked from its start whose last run continues into its first: one run
    if b.closed && out.len() >= 2 && linked(order[n - 1], order[0]) {
        let first = out.remove(0);
        let last = out.len() - 1;
        let r = &mut out[last];
        let mut s_end = r.s[r.s.len() - 1];
        let c = &earlier[r.partner];
        for (j, s) in first.points.into_iter().zip(first.s) {
            s_end += ds(c, last_mod(c, s_end), s);
            r.points.push(j);
            r.s.push(s_end);
        }
    }
    (out, start)
}

/// An unwrapped position brought back onto a loop's range.
fn last_mod(c: &SliceCurve, s: f64) -> f64 {
    if c.closed {
        s.rem_euclid(c.at.len() as f64)
    } else {
        s
    }
}

/// Zips two point sequences (vertex, scaled point) into triangles, the shorter diagonal first.
fn zip(p: &[(u32, [f64; 3])], q: &[(u32, [f64; 3])], out: &mut Vec<[u32; 3]>) {
    if p.is_empty() || q.is_empty() {
        return;
    }
    let (mut i, mut j) = (0, 0);
    while i + 1 < p.len() || j + 1 < q.len() {
        let advance_p = if i + 1 >= p.len() {
            false
        } else if j + 1 >= q.len() {
            true
        } else {
            dist_xy(&p[i + 1].1, &q[j].1) <= dist_xy(&p[i].1, &q[j + 1].1)
        };
        let t = if advance_p {
            i += 1;
            [p[i - 1].0, p[i].0, q[j].0]
        } else {
            j += 1;
            [p[i].0, q[j].0, q[j - 1].0]
        };
        if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
            out.push(t);
        }
    }
}

/// The vertices of curve `c` from position index `i0` to `i1` (unwrapped, stepping by `dir`).
fn stretch(c: &SliceCurve, i0: i64, i1: i64) -> Vec<(u32, [f64; 3])> {
    let n = c.at.len() as i64;
    let step = if i1 >= i0 { 1 } else { -1 };
    let count = (i1 - i0).abs() + 1;
    (0..count.min(2 * n + 1))
        .map(|k| {
            let i = i0 + k * step;
            let i = if c.closed {
                i.rem_euclid(n)
            } else {
                i.clamp(0, n - 1)
            } as usize;
            (c.vertex[i], c.at[i])
        })
        .collect()
}

/// Largest share of a curve's points in a gap between two runs that is filled.
const MAX_GAP_SHARE: f64 = 0.6;

/// A run's sense along its partner: +1, −1, or 0 where it does not move.
fn sense(r: &Run) -> i64 {
    let d = r.s[r.s.len() - 1] - r.s[0];
    if d > 1e-9 {
        1
    } else if d < -1e-9 {
        -1
    } else {
        0
    }
}

/// Joins the stretches between consecutive runs of a later curve: where its points found no
/// partner within [`MATCH`] (the tip of an island that shrinks or grows faster than the slices
/// step, its surface nearly parallel to the slices) or its partners jump, the later points
/// between two runs are zipped to the earlier curve's points between the runs' ends: along one
/// partner where both runs go the same way, or from the end of one open partner to the start of
/// the next where their ends meet (two curves that merge).
fn fill_gaps(
    earlier: &[SliceCurve],
    b: &SliceCurve,
    rs: &[Run],
    start: usize,
    tris: &mut Vec<[u32; 3]>,
) {
    let n = b.at.len();
    let m = rs.len();
    let pos = |j: usize| (j + n - start) % n;
    let mut gaps: Vec<(usize, usize)> = (1..m).map(|i| (i - 1, i)).collect();
    if b.closed && m >= 1 {
        gaps.push((m - 1, 0));
    }
    for (i1, i2) in gaps {
        let (r1, r2) = (&rs[i1], &rs[i2]);
        let k_e = pos(r1.points[r1.points.len() - 1]);
        let mut k_s = pos(r2.points[0]);
        if i2 <= i1 {
            k_s += n;
        }
        if k_s <= k_e || (k_s - k_e - 1) as f64 > MAX_GAP_SHARE * n as f64 {
            continue;
        }
        let q: Vec<(u32, [f64; 3])> = (k_e..=k_s)
            .map(|k| {
                let j = (start + k) % n;
                (b.vertex[j], b.at[j])
            })
            .collect();
        let (d1, d2) = (sense(r1), sense(r2));
        let (a1, a2) = (&earlier[r1.partner], &earlier[r2.partner]);
        let i_b = last_mod(a1, r1.s[r1.s.len() - 1]).round() as i64;
        let i_c = last_mod(a2, r2.s[0]).round() as i64;
        let p = if r1.partner == r2.partner {
            let d = if d1 != 0 { d1 } else { d2 };
            if d == 0 || d1 * d2 < 0 {
                continue;
            }
            let na = a1.at.len() as i64;
            let steps = if a1.closed {
                (d * (i_c - i_b)).rem_euclid(na)
            } else {
                d * (i_c - i_b)
            };
            if steps < 0 || steps as f64 > MAX_GAP_SHARE * na as f64 {
                continue;
            }
            stretch(a1, i_b, i_b + d * steps)
        } else {
            if a1.closed || a2.closed || d1 == 0 || d2 == 0 {
                continue;
            }
            let end1 = if d1 > 0 { a1.at.len() as i64 - 1 } else { 0 };
            let start2 = if d2 > 0 { 0 } else { a2.at.len() as i64 - 1 };
            let meet = dist_xy(&a1.at[end1 as usize], &a2.at[start2 as usize]);
            let share = ((end1 - i_b).abs() + (i_c - start2).abs()) as f64;
            if meet > 3.0 * MATCH || share > MAX_GAP_SHARE * (a1.at.len() + a2.at.len()) as f64 {
                continue;
            }
            let mut p = stretch(a1, i_b, end1);
            p.extend(stretch(a2, start2, i_c));
            p
        };
        zip(&p, &q, tris);
    }
}

/// The triangles joining the curves of an earlier slice to those of the next, with the caps of
/// the islands that die or are born between them (see the module docs).
pub fn stitch(earlier: &[SliceCurve], later: &[SliceCurve]) -> Vec<(BoundaryKind, [u32; 3])> {
    let buckets = Buckets::new(earlier);
    let mut out = Vec::new();
    let mut touched = vec![false; earlier.len()];
    let mut ends: Vec<RunEnds> = Vec::new();
    for (bi, b) in later.iter().enumerate() {
        let partners: Vec<Option<Partner>> =
            b.at.iter().map(|x| buckets.nearest(b.kind, x)).collect();
        if partners.iter().all(Option::is_none) {
            if b.closed {
                out.extend(cap(b).into_iter().map(|t| (b.kind, t)));
            }
            continue;
        }
        let mut tris = Vec::new();
        let (rs, start) = runs(earlier, b, &partners);
        let mut whole = false;
        for r in &rs {
            let a = &earlier[r.partner];
            touched[r.partner] = true;
            let q: Vec<(u32, [f64; 3])> =
                r.points.iter().map(|&j| (b.vertex[j], b.at[j])).collect();
            let (s0, s1) = (r.s[0], r.s[r.s.len() - 1]);
            let n_a = a.at.len() as f64;
            let whole_loop =
                b.closed && a.closed && r.points.len() == b.at.len() && (s1 - s0).abs() > 0.5 * n_a;
            if whole_loop {
                // around the whole loop: both sequences closed back to their starts
                whole = true;
                let dir = if s1 >= s0 { 1 } else { -1 };
                let i0 = s0.round() as i64;
                let p = stretch(a, i0, i0 + dir * a.at.len() as i64);
                let mut q = q;
                q.push(q[0]);
                zip(&p, &q, &mut tris);
            } else {
                let (i0, i1) = (s0.round() as i64, s1.round() as i64);
                zip(&stretch(a, i0, i1), &q, &mut tris);
                ends.push(RunEnds {
                    later: bi,
                    earlier: r.partner,
                    j: (r.points[0], r.points[r.points.len() - 1]),
                    i: (i0, i1),
                });
            }
        }
        if !whole {
            fill_gaps(earlier, b, &rs, start, &mut tris);
        }
        out.extend(tris.into_iter().map(|t| (b.kind, t)));
    }
    let mut used: BTreeSet<u32> = out.iter().flat_map(|(_, t)| *t).collect();
    for e in &ends {
        fans(earlier, later, e, &mut used, &mut out);
    }
    // the earlier slice's islands that no later point found: they die here
    for (a, _) in earlier
        .iter()
        .zip(&touched)
        .filter(|(a, t)| !**t && a.closed)
    {
        let near_any = a.at.iter().any(|x| {
            later
                .iter()
                .filter(|c| c.kind == a.kind)
                .flat_map(|c| c.at.iter())
                .any(|y| dist2(x, y) < MATCH * MATCH)
        });
        if !near_any {
            out.extend(cap(a).into_iter().map(|t| (a.kind, t)));
        }
    }
    out
}

/// Largest scaled distance of a fan's points from the point they fan to.
const FAN: f64 = 4.0 * MATCH;

/// A run's ends: the later curve and its first and last point, the earlier curve and the
/// positions (unwrapped indices) the run's stretch of it starts and ends at.
struct RunEnds {
    later: usize,
    earlier: usize,
    j: (usize, usize),
    i: (i64, i64),
}

/// The points of `c` from index `from` stepping `step` (wrapping on a loop), while unused and
/// within [`FAN`] of `anchor`, with the start first.
fn fan_points(
    c: &SliceCurve,
    from: i64,
    step: i64,
    anchor: &[f64; 3],
    used: &BTreeSet<u32>,
) -> Vec<(u32, [f64; 3])> {
    let n = c.at.len() as i64;
    let at = |i: i64| -> Option<usize> {
        if c.closed {
            Some(i.rem_euclid(n) as usize)
        } else {
            (0..n).contains(&i).then_some(i as usize)
        }
    };
    let Some(i0) = at(from) else {
        return Vec::new();
    };
    let mut out = vec![(c.vertex[i0], c.at[i0])];
    for k in 1..n {
        let Some(i) = at(from + k * step) else { break };
        if used.contains(&c.vertex[i]) || dist_xy(&c.at[i], anchor) > FAN {
            break;
        }
        out.push((c.vertex[i], c.at[i]));
    }
    out
}

/// Past a run's ends, the points of either curve that no triangle uses yet (the earlier curve
/// reaching farther than the later, as where an island's end parts from the window's edge, or
/// the later reaching farther) fanned to the other curve's end point of the run.
fn fans(
    earlier: &[SliceCurve],
    later: &[SliceCurve],
    e: &RunEnds,
    used: &mut BTreeSet<u32>,
    out: &mut Vec<(BoundaryKind, [u32; 3])>,
) {
    let (a, b) = (&earlier[e.earlier], &later[e.later]);
    let d = (e.i.1 - e.i.0).signum();
    let na = a.at.len() as i64;
    let a_at = |i: i64| {
        let k = if a.closed {
            i.rem_euclid(na)
        } else {
            i.clamp(0, na - 1)
        } as usize;
        (a.vertex[k], a.at[k])
    };
    let b_at = |j: usize| (b.vertex[j], b.at[j]);
    // at the run's start (away from it) and at its end
    for (ia, step_a, jb, step_b) in [(e.i.0, -d, e.j.0, -1i64), (e.i.1, d, e.j.1, 1)] {
        let anchor_b = b_at(jb);
        let anchor_a = a_at(ia);
        if step_a != 0 {
            let p = fan_points(a, ia, step_a, &anchor_b.1, used);
            for w in p.windows(2) {
                out.push((b.kind, [w[0].0, w[1].0, anchor_b.0]));
                used.insert(w[1].0);
            }
        }
        let q = fan_points(b, jb as i64, step_b, &anchor_a.1, used);
        for w in q.windows(2) {
            out.push((b.kind, [w[0].0, w[1].0, anchor_a.0]));
            used.insert(w[1].0);
        }
    }
}

/// A closed curve's polygon triangulated by ear clipping in the (V, L) window (bounded: each
/// pass clips an ear or gives up, as for a polygon that crosses itself).
pub fn cap(c: &SliceCurve) -> Vec<[u32; 3]> {
    let mut idx: Vec<usize> = (0..c.at.len()).collect();
    let area: f64 = (0..idx.len())
        .map(|k| {
            let (p, q) = (c.at[k], c.at[(k + 1) % c.at.len()]);
            p[0] * q[1] - q[0] * p[1]
        })
        .sum();
    let sign = if area >= 0.0 { 1.0 } else { -1.0 };
    let cross = |a: &[f64; 3], b: &[f64; 3], d: &[f64; 3]| {
        (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0])
    };
    let mut out = Vec::new();
    let passes = idx.len() * idx.len();
    let mut k = 0usize;
    let mut since_clip = 0usize;
    for _ in 0..passes {
        let n = idx.len();
        if n < 3 || since_clip > n {
            break;
        }
        let (ia, ib, ic) = (idx[k % n], idx[(k + 1) % n], idx[(k + 2) % n]);
        let (a, b, d) = (&c.at[ia], &c.at[ib], &c.at[ic]);
        let convex = sign * cross(a, b, d) > 0.0;
        let empty = convex
            && idx.iter().all(|&m| {
                if m == ia || m == ib || m == ic {
                    return true;
                }
                let x = &c.at[m];
                !(sign * cross(a, b, x) > 0.0
                    && sign * cross(b, d, x) > 0.0
                    && sign * cross(d, a, x) > 0.0)
            });
        if empty {
            out.push([c.vertex[ia], c.vertex[ib], c.vertex[ic]]);
            idx.remove((k + 1) % n);
            since_clip = 0;
        } else {
            k += 1;
            since_clip += 1;
        }
    }
    out
}
