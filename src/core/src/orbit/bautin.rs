//! Generalised-Hopf (Bautin) points of the tyre's (V, L) chart (issue 18): where the first
//! Lyapunov coefficient l₁ changes sign along a Hopf curve, so the boundary turns from sub- to
//! supercritical (the counterpart of the rigid wheel's degenerate Hopf point at ζ_cr, Fig 3.5,
//! and of the point where Fig 3.8's fold curve meets the Hopf curve). Between two neighbouring
//! sense points of one curve with decided, opposite senses, the curve's polyline (the linear
//! theory's D-subdivision curve, [`crate::stability::boundary`]) is bisected on the sign of l₁
//! of the meshed contact line's Hopf point next to it: one l₁ per [`BautinSearch::step`]. On the
//! rig's (v, l) plane ([`super::plane_sense`]) the sense points are a row's crossings, and the
//! bracket is the straight segment between two neighbouring rows' points.

use super::chart_sense::{ChartSenseSpec, Scanned, SensePoint, chart_scan, hopf_near};
use super::criticality::Sense;
use super::normal_form::normal_form;
use super::plane_sense::{PlaneSenseSpec, plane_scan};
use super::sense_error::{BracketFailure, SenseError};
use crate::stability::boundary::{BoundaryPoint, BoundarySpec, boundaries};
use serde::{Deserialize, Serialize};

/// Bisections of one bracket (it shrinks to 1/2¹² of the marks' spacing).
const BISECTIONS: usize = 12;

/// A Bautin point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct BautinPoint {
    /// V on the linear boundary.
    #[serde(rename = "V")]
    pub v: f64,
    /// L on the linear boundary.
    #[serde(rename = "L")]
    pub l: f64,
    /// Index of its curve among the chart's boundary curves.
    pub curve: usize,
    /// The meshed field's Hopf point there in the scanned coordinate (chart units).
    pub hopf_value: Option<f64>,
    /// The last bracket's l₁ values (opposite signs).
    pub l1_bracket: [f64; 2],
    /// The last bracket's ends on the linear boundary, [[V, L], [V, L]].
    pub bracket: [[f64; 2]; 2],
}

/// One bracket being bisected: positions s along `path` (a fractional vertex index).
#[derive(Clone, Debug)]
struct Bracket {
    curve: usize,
    scanned: Scanned,
    path: Vec<BoundaryPoint>,
    s: [f64; 2],
    l1: [f64; 2],
    hopf_value: Option<f64>,
    left: usize,
}

/// Where the sense points lie.
#[derive(Clone, Copy, Debug)]
enum Target {
    /// A dimensionless (V, L) chart.
    Chart(ChartSenseSpec),
    /// A dimensional (v, l) plane (the rig's).
    Plane(PlaneSenseSpec),
}

impl Target {
    /// l₁ of the meshed contact line's Hopf point next to `p` and that Hopf point.
    fn l1_near(
        &self,
        p: &BoundaryPoint,
        curve: usize,
        scanned: Scanned,
    ) -> Result<(f64, f64), SenseError> {
        let pt = SensePoint::unsensed(p.v, p.l, p.omega, curve, scanned);
        let (cfg, scan) = match self {
            Target::Chart(spec) => chart_scan(spec, &pt)?,
            Target::Plane(spec) => plane_scan(spec, &pt)?,
        };
        let (f, eq, h) = hopf_near(&cfg, &scan)?;
        let nf = normal_form(&f, &eq, &h, 0)?;
        Ok((nf.l1, h.value / scan.scale))
    }
}

/// The Bautin points of a chart's sense points, one l₁ evaluation per step (a page can spread it
/// over frames; [`bautin_points`] runs it to the end).
pub struct BautinSearch {
    target: Target,
    queue: Vec<Bracket>,
    /// The points found so far.
    pub found: Vec<BautinPoint>,
    /// Brackets that could not be bisected, with the reason.
    pub failed: Vec<BracketFailure>,
}

impl BautinSearch {
    /// The brackets between neighbouring points of one curve of a (V, L) chart whose decided
    /// senses differ, each along the curve's polyline between them.
    pub fn new(spec: &ChartSenseSpec, pts: &[SensePoint]) -> Result<Self, SenseError> {
        let b = boundaries(&BoundarySpec::new(spec.base, spec.v_range, spec.l_range))?;
        let queue = brackets(pts, |a, p| {
            let c = &b.curves.get(p.curve)?.points;
            let (sa, sb) = (nearest_vertex(c, a), nearest_vertex(c, p));
            let (lo, hi) = (sa.min(sb), sa.max(sb));
            let path: Vec<BoundaryPoint> = c[lo..=hi].to_vec();
            let s = if sa <= sb {
                [0.0, (hi - lo) as f64]
            } else {
                [(hi - lo) as f64, 0.0]
            };
            Some((path, s))
        });
        Ok(BautinSearch {
            target: Target::Chart(*spec),
            queue,
            found: Vec::new(),
            failed: Vec::new(),
        })
    }

    /// The brackets between neighbouring crossings of one boundary on the rig's (v, l) plane
    /// whose decided senses differ, each along the straight segment between them.
    /// Neighbours farther apart than three times the median neighbour spacing (in the window's
    /// scale) are not bracketed: "curve k" is the k-th crossing of each row, which jumps between
    /// boundaries where a row's number of crossings changes.
    pub fn for_plane(spec: &PlaneSenseSpec, pts: &[SensePoint]) -> Self {
        let (dv, dl) = (
            (spec.v_range_m_per_s.1 - spec.v_range_m_per_s.0)
                .abs()
                .max(1e-12),
            (spec.l_range_m.1 - spec.l_range_m.0).abs().max(1e-12),
        );
        let gap = |a: &SensePoint, b: &SensePoint| {
            (((a.v - b.v) / dv).powi(2) + ((a.l - b.l) / dl).powi(2)).sqrt()
        };
        let mut gaps: Vec<f64> = pts
            .windows(2)
            .filter(|w| w[0].curve == w[1].curve)
            .map(|w| gap(&w[0], &w[1]))
            .collect();
        gaps.sort_by(f64::total_cmp);
        let limit = 3.0 * gaps.get(gaps.len() / 2).copied().unwrap_or(f64::INFINITY);
        let queue = brackets(pts, |a, p| {
            let end = |q: &SensePoint| BoundaryPoint {
                v: q.v,
                l: q.l,
                omega: q.omega,
            };
            (gap(a, p) <= limit).then(|| (vec![end(a), end(p)], [0.0, 1.0]))
        });
        BautinSearch {
            target: Target::Plane(*spec),
            queue,
            found: Vec::new(),
            failed: Vec::new(),
        }
    }

    /// Brackets still to bisect.
    pub fn remaining(&self) -> usize {
        self.queue.len()
    }

    /// One l₁ evaluation (a bisection of the first bracket); false when nothing is left.
    pub fn step(&mut self) -> bool {
        let Some(mut br) = self.queue.pop() else {
            return false;
        };
        if br.left == 0 || (br.s[1] - br.s[0]).abs() < 1e-9 {
            let (a, b) = (at(&br.path, br.s[0]), at(&br.path, br.s[1]));
            let (w0, w1) = (br.l1[0].abs(), br.l1[1].abs());
            // the zero of the secant through the bracket's l₁ values
            let t = if w0 + w1 > 0.0 { w0 / (w0 + w1) } else { 0.5 };
            let m = at(&br.path, br.s[0] + t * (br.s[1] - br.s[0]));
            self.found.push(BautinPoint {
                v: m.v,
                l: m.l,
                curve: br.curve,
                hopf_value: br.hopf_value,
                l1_bracket: br.l1,
                bracket: [[a.v, a.l], [b.v, b.l]],
            });
            return !self.queue.is_empty();
        }
        let mid = 0.5 * (br.s[0] + br.s[1]);
        let p = at(&br.path, mid);
        match self.target.l1_near(&p, br.curve, br.scanned) {
            Ok((l1, hv)) => {
                if l1.signum() == br.l1[0].signum() {
                    br.s[0] = mid;
                    br.l1[0] = l1;
                } else {
                    br.s[1] = mid;
                    br.l1[1] = l1;
                }
                br.hopf_value = Some(hv);
                br.left -= 1;
                self.queue.push(br);
            }
            Err(error) => self.failed.push(BracketFailure {
                curve: br.curve,
                v: p.v,
                l: p.l,
                error,
            }),
        }
        true
    }
}

/// The brackets between neighbouring sense points of one curve with decided, different senses;
/// `path(a, b)` gives the path between them and the two ends' positions on it.
fn brackets(
    pts: &[SensePoint],
    path: impl Fn(&SensePoint, &SensePoint) -> Option<(Vec<BoundaryPoint>, [f64; 2])>,
) -> Vec<Bracket> {
    let decided = |p: &SensePoint| {
        matches!(p.sense, Some(Sense::Subcritical | Sense::Supercritical)) && p.summary.is_some()
    };
    let l1 = |q: &SensePoint| q.summary.as_ref().map_or(f64::NAN, |s| s.l1);
    let mut queue = Vec::new();
    let mut prev: Option<&SensePoint> = None;
    for p in pts.iter().filter(|p| decided(p)) {
        if let Some(a) = prev
            && a.curve == p.curve
            && a.sense != p.sense
            && let Some((path, s)) = path(a, p)
        {
            queue.push(Bracket {
                curve: p.curve,
                scanned: a.scanned,
                path,
                s,
                l1: [l1(a), l1(p)],
                hopf_value: None,
                left: BISECTIONS,
            });
        }
        prev = Some(p);
    }
    queue
}

/// Runs a [`BautinSearch`] to its end: the points found and the brackets that failed.
pub fn run_to_end(mut s: BautinSearch) -> (Vec<BautinPoint>, Vec<BracketFailure>) {
    // bounded: every step bisects a bracket (BISECTIONS + 1 steps each) or drops it
    let bound = (BISECTIONS + 2) * s.remaining() + 1;
    for _ in 0..bound {
        if !s.step() {
            break;
        }
    }
    (s.found, s.failed)
}

/// The Bautin points of a (V, L) chart's sense points.
pub fn bautin_points(
    spec: &ChartSenseSpec,
    pts: &[SensePoint],
) -> Result<(Vec<BautinPoint>, Vec<BracketFailure>), SenseError> {
    Ok(run_to_end(BautinSearch::new(spec, pts)?))
}

/// The index of the curve's vertex nearest to `p` (the sense marks sit on vertices).
fn nearest_vertex(c: &[BoundaryPoint], p: &SensePoint) -> usize {
    (0..c.len())
        .min_by(|&i, &j| {
            let d = |k: usize| (c[k].v - p.v).powi(2) + (c[k].l - p.l).powi(2);
            d(i).total_cmp(&d(j))
        })
        .unwrap_or(0)
}

/// The point at fractional vertex index `s` of the polyline (linear between vertices).
fn at(c: &[BoundaryPoint], s: f64) -> BoundaryPoint {
    if c.is_empty() {
        return BoundaryPoint {
            v: f64::NAN,
            l: f64::NAN,
            omega: f64::NAN,
        };
    }
    let last = c.len().saturating_sub(1);
    let s = s.clamp(0.0, last as f64);
    let i = (s.floor() as usize).min(last.saturating_sub(1));
    let t = s - i as f64;
    let (a, b) = (c[i], c[(i + 1).min(last)]);
    BoundaryPoint {
        v: a.v + t * (b.v - a.v),
        l: a.l + t * (b.l - a.l),
        omega: a.omega + t * (b.omega - a.omega),
    }
}
