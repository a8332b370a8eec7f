//! Generalised-Hopf (Bautin) points of the tyre's (V, L) chart (issue 18): where the first
//! Lyapunov coefficient l₁ changes sign along a Hopf curve, so the boundary turns from sub- to
//! supercritical (the counterpart of the rigid wheel's degenerate Hopf point at ζ_cr, Fig 3.5,
//! and of the point where Fig 3.8's fold curve meets the Hopf curve). Between two neighbouring
//! sense points of one curve with decided, opposite senses, the curve's polyline (the linear
//! theory's D-subdivision curve, [`crate::stability::boundary`]) is bisected on the sign of l₁
//! of the meshed contact line's Hopf point next to it: one l₁ per [`BautinSearch::step`].

use super::chart_sense::{ChartSenseSpec, SensePoint, chart_scan, hopf_near};
use super::criticality::Sense;
use super::normal_form::normal_form;
use crate::stability::boundary::{BoundaryPoint, BoundarySpec, boundaries};
use serde::Serialize;

/// Bisections of one bracket (it shrinks to 1/2¹² of the marks' spacing).
const BISECTIONS: usize = 12;

/// A Bautin point.
#[derive(Clone, Debug, PartialEq, Serialize)]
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

/// One bracket being bisected: positions along the curve's polyline (fractional vertex index).
#[derive(Clone, Debug)]
struct Bracket {
    curve: usize,
    scanned: &'static str,
    s: [f64; 2],
    l1: [f64; 2],
    hopf_value: Option<f64>,
    left: usize,
}

/// The Bautin points of a chart's sense points, one l₁ evaluation per step (a page can spread it
/// over frames; [`bautin_points`] runs it to the end).
pub struct BautinSearch {
    spec: ChartSenseSpec,
    curves: Vec<Vec<BoundaryPoint>>,
    queue: Vec<Bracket>,
    /// The points found so far.
    pub found: Vec<BautinPoint>,
    /// Brackets that could not be bisected, with the reason.
    pub failed: Vec<String>,
}

impl BautinSearch {
    /// The brackets between neighbouring points of one curve whose decided senses differ.
    pub fn new(spec: &ChartSenseSpec, pts: &[SensePoint]) -> Result<Self, String> {
        let b = boundaries(&BoundarySpec::new(spec.base, spec.v_range, spec.l_range))
            .map_err(|e| e.to_string())?;
        let curves: Vec<Vec<BoundaryPoint>> = b.curves.into_iter().map(|c| c.points).collect();
        let decided = |p: &SensePoint| {
            matches!(p.sense, Some(Sense::Subcritical | Sense::Supercritical))
                && p.summary.is_some()
        };
        let mut queue = Vec::new();
        let mut prev: Option<&SensePoint> = None;
        for p in pts.iter().filter(|p| decided(p)) {
            if let Some(a) = prev
                && a.curve == p.curve
                && a.sense != p.sense
                && let Some(c) = curves.get(p.curve)
            {
                let (sa, sb) = (nearest_vertex(c, a), nearest_vertex(c, p));
                let l1 = |q: &SensePoint| q.summary.as_ref().map_or(f64::NAN, |s| s.l1);
                queue.push(Bracket {
                    curve: p.curve,
                    scanned: a.scanned,
                    s: [sa, sb],
                    l1: [l1(a), l1(p)],
                    hopf_value: None,
                    left: BISECTIONS,
                });
            }
            prev = Some(p);
        }
        Ok(BautinSearch {
            spec: *spec,
            curves,
            queue,
            found: Vec::new(),
            failed: Vec::new(),
        })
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
        let curve = &self.curves[br.curve];
        if br.left == 0 || (br.s[1] - br.s[0]).abs() < 1e-9 {
            let (a, b) = (at(curve, br.s[0]), at(curve, br.s[1]));
            let (w0, w1) = (br.l1[0].abs(), br.l1[1].abs());
            // the zero of the secant through the bracket's l₁ values
            let t = if w0 + w1 > 0.0 { w0 / (w0 + w1) } else { 0.5 };
            let m = at(curve, br.s[0] + t * (br.s[1] - br.s[0]));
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
        let p = at(curve, mid);
        match l1_near(&self.spec, &p, br.curve, br.scanned) {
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
            Err(e) => self.failed.push(format!(
                "the Bautin bracket on curve {} near V = {:.4}, L = {:.4}: {e}",
                br.curve, p.v, p.l
            )),
        }
        true
    }
}

/// Runs a [`BautinSearch`] over the sense points to its end.
pub fn bautin_points(
    spec: &ChartSenseSpec,
    pts: &[SensePoint],
) -> Result<(Vec<BautinPoint>, Vec<String>), String> {
    let mut s = BautinSearch::new(spec, pts)?;
    // bounded: every step bisects a bracket (BISECTIONS + 1 steps each) or drops it
    let bound = (BISECTIONS + 2) * s.remaining() + 1;
    for _ in 0..bound {
        if !s.step() {
            break;
        }
    }
    Ok((s.found, s.failed))
}

/// l₁ of the meshed contact line's Hopf point next to the chart point `p` and that Hopf point.
fn l1_near(
    spec: &ChartSenseSpec,
    p: &BoundaryPoint,
    curve: usize,
    scanned: &'static str,
) -> Result<(f64, f64), String> {
    let pt = SensePoint {
        v: p.v,
        l: p.l,
        omega: p.omega,
        curve,
        hopf_value: None,
        scanned,
        sense: None,
        amplitude_psi_rad: None,
        stable: None,
        summary: None,
        branch: None,
        error: None,
    };
    let (cfg, scan) = chart_scan(spec, &pt)?;
    let (f, eq, h) = hopf_near(&cfg, &scan)?;
    let nf = normal_form(&f, &eq, &h, 0).map_err(|e| e.to_string())?;
    Ok((nf.l1, h.value / scan.scale))
}

/// The fractional vertex index of the curve's vertex nearest to `p` (in window-scaled units the
/// sense marks sit on vertices).
fn nearest_vertex(c: &[BoundaryPoint], p: &SensePoint) -> f64 {
    (0..c.len())
        .min_by(|&i, &j| {
            let d = |k: usize| (c[k].v - p.v).powi(2) + (c[k].l - p.l).powi(2);
            d(i).total_cmp(&d(j))
        })
        .unwrap_or(0) as f64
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
