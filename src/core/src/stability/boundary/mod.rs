//! D-subdivision boundaries in the (V, L) plane (seed eqs 4.50–4.51, Figs 4.4, 4.8, 4.10):
//! curves where D(iω; V, L) = 0 for some ω > 0 (Hopf) or D(0; V, L) = 0 (saddle-node), traced by
//! pseudo-arclength continuation (the one predictor–corrector of [`crate::continuation`], shared
//! with the periodic orbits of `orbit`) from the row crossings of [`crate::stability::crossings`], and
//! their double-Hopf intersections.

use super::charfn::{CharFnInV, char_fn_unchecked};
use super::crossings::row_crossings_below;
use super::quasi::C64;
use crate::continuation::{
    Arclength, ArclengthSettings, BranchProblem, ClosureTest, Curve, EvalError, LegSettings,
    Located, NewtonSettings, Progress, SolveError, Tracer, TwoWay,
};
use crate::model::{ModelParams, ParamError};
use nalgebra::{DMatrix, DVector, Matrix3, Vector2, Vector3};
use serde::{Deserialize, Serialize};
use std::convert::Infallible;
use trace::{trace_hopf, trace_sn};

mod correct;
mod double_hopf;
mod trace;
pub use correct::correct_on_row;
use correct::correct_seed;
use double_hopf::double_hopf_points;

/// Kind of a boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum BoundaryKind {
    /// A pair ±iω crosses (ω > 0).
    Hopf,
    /// A real root crosses at λ = 0.
    SaddleNode,
}

/// One point of a boundary curve.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoundaryPoint {
    /// V.
    #[serde(rename = "V")]
    pub v: f64,
    /// L.
    #[serde(rename = "L")]
    pub l: f64,
    /// Dimensionless frequency ω (0 on saddle-node lines).
    pub omega: f64,
}

/// A traced curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoundaryCurve {
    /// Hopf or saddle-node.
    pub kind: BoundaryKind,
    /// Its points, in order.
    pub points: Vec<BoundaryPoint>,
}

/// A double-Hopf point: two pairs ±iω1, ±iω2 at once.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DoubleHopf {
    /// V.
    #[serde(rename = "V")]
    pub v: f64,
    /// L.
    #[serde(rename = "L")]
    pub l: f64,
    /// Lower frequency.
    pub omega1: f64,
    /// Higher frequency.
    pub omega2: f64,
}

/// Boundaries of one window.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Boundaries {
    /// The curves.
    pub curves: Vec<BoundaryCurve>,
    /// Their double-Hopf points.
    pub double_hopf: Vec<DoubleHopf>,
}

/// What to trace.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoundarySpec {
    /// Parameters other than V, L.
    pub base: ModelParams,
    /// V window.
    pub v_range: (f64, f64),
    /// L window.
    pub l_range: (f64, f64),
    /// Largest ω traced (default 8π).
    pub omega_max: f64,
    /// Rows of L scanned for seeds.
    pub seed_rows: usize,
    /// Columns of V scanned for saddle-node seeds (D(0; V, L) changing sign along L): the lines
    /// that run along the rows (L_SN = −1/3 of the undamped brush, (4.48)) no row meets. None by
    /// default.
    pub sn_columns: usize,
}

impl BoundarySpec {
    /// Default: 8π and 32 seed rows.
    pub fn new(base: ModelParams, v_range: (f64, f64), l_range: (f64, f64)) -> Self {
        BoundarySpec {
            base,
            v_range,
            l_range,
            omega_max: 8.0 * std::f64::consts::PI,
            seed_rows: 32,
            sn_columns: 0,
        }
    }
}

/// Physical frequency relative to ω_n at a boundary point: ωV for the tyre models (T = vt/(2a)),
/// ω for the rigid wheel (time in 1/ω_n). Dimensional f = this · ω_n/(2π).
pub fn frequency_ratio(base: &ModelParams, pt: &BoundaryPoint) -> f64 {
    if base.kind.is_tyre() {
        pt.omega * pt.v
    } else {
        pt.omega
    }
}

struct Problem<'a> {
    spec: &'a BoundarySpec,
    dv: f64,
    dl: f64,
}

impl Problem<'_> {
    fn d(&self, v: f64, l: f64, w: f64) -> (C64, C64, C64, C64, f64) {
        // D, ∂D/∂V, ∂D/∂L, ∂D/∂ω at λ = iω, and a magnitude scale of D's terms
        let p = self.spec.base.at(v, l);
        let lam = C64::new(0.0, w);
        let q = char_fn_unchecked(&p);
        let (d, d_lam) = q.eval_with_derivative(lam);
        let cv = CharFnInV::new(&p);
        let d_v = cv.d2.eval(lam) * (2.0 * v) + cv.d1.eval(lam);
        let h = 1e-6 * (1.0 + l.abs());
        let d_l = (char_fn_unchecked(&p.at(v, l + h)).eval(lam)
            - char_fn_unchecked(&p.at(v, l - h)).eval(lam))
            / (2.0 * h);
        let scale = q.p.iter().enumerate().fold(0.0, |s, (k, c)| {
            s + c.abs() * w.abs().max(1.0).powi(k as i32)
        }) + q.q.iter().map(|c| c.abs()).sum::<f64>()
            + q.r1.abs()
            + q.r2.abs();
        (d, d_v, d_l, d_lam * C64::new(0.0, 1.0), scale.max(1e-300))
    }

    /// Where the scaled segment a → b first meets an edge of the window: (t ∈ [0, 1], index of
    /// the fixed coordinate (0 = V, 1 = L), its scaled value there).
    fn first_edge(
        &self,
        a: (f64, f64),
        b: (f64, f64),
        scale: (f64, f64),
    ) -> Option<(f64, usize, f64)> {
        let (v0, v1) = self.spec.v_range;
        let (l0, l1) = self.spec.l_range;
        let edges = [
            (0usize, v0.max(1e-9 * v1) / scale.0),
            (0, v1 / scale.0),
            (1, l0 / scale.1),
            (1, l1 / scale.1),
        ];
        let (pa, pb) = ([a.0, a.1], [b.0, b.1]);
        let mut best: Option<(f64, usize, f64)> = None;
        for (k, e) in edges {
            let d = pb[k] - pa[k];
            if d != 0.0 {
                let t = (e - pa[k]) / d;
                if (0.0..=1.0).contains(&t) && best.is_none_or(|x| t < x.0) {
                    best = Some((t, k, e));
                }
            }
        }
        best
    }

    fn inside(&self, v: f64, l: f64) -> bool {
        let (v0, v1) = self.spec.v_range;
        let (l0, l1) = self.spec.l_range;
        v > v0.max(1e-9) && v <= v1 && l >= l0 && l <= l1
    }
}

/// Traces every Hopf and saddle-node boundary in the window and finds their double-Hopf points.
pub fn boundaries(spec: &BoundarySpec) -> Result<Boundaries, ParamError> {
    boundaries_from(spec, &[])
}

/// [`boundaries`] through given seeds first: approximate boundary points (a neighbouring slice's
/// curves when a third parameter changes, `stability::surface`), each corrected onto the exact
/// curve at `spec`'s parameters ([`correct_on_row`], or along a column of fixed V where the curve
/// runs along the row) and traced unless it lies on a curve already traced; then the
/// `spec.seed_rows` row scans (none with 0) for the curves the seeds missed. A seed that does not
/// converge inside the window and 0 < ω ≤ ω_max is dropped.
pub fn boundaries_from(
    spec: &BoundarySpec,
    seeds: &[BoundaryPoint],
) -> Result<Boundaries, ParamError> {
    let (v0, v1) = spec.v_range;
    let (l0, l1) = spec.l_range;
    spec.base.at(v1, l1).validate()?;
    let pb = Problem {
        spec,
        dv: v1 - v0,
        dl: l1 - l0,
    };
    let mut curves: Vec<BoundaryCurve> = Vec::new();
    for approx in seeds {
        let Some(seed) = correct_seed(&pb, approx) else {
            continue;
        };
        if curves.iter().any(|cv| near_curve(&pb, cv, &seed)) {
            continue;
        }
        let curve = if seed.omega == 0.0 {
            trace_sn(&pb, seed)
        } else {
            trace_hopf(&pb, seed)
        };
        if curve.points.len() >= 2 {
            curves.push(curve);
        }
    }
    let v_start = v0 + 1e-3 * (v1 - v0);
    for r in 0..spec.seed_rows {
        let l = l0 + (r as f64 + 0.5) * (l1 - l0) / spec.seed_rows as f64;
        let p = spec.base.at(v_start, l);
        if p.validate().is_err() {
            continue;
        }
        let Ok(cross) = row_crossings_below(&p, v_start, v1, spec.omega_max) else {
            continue;
        };
        for c in cross {
            let seed = BoundaryPoint {
                v: c.v,
                l,
                omega: c.omega,
            };
            if curves.iter().any(|cv| near_curve(&pb, cv, &seed)) {
                continue;
            }
            let curve = if c.omega == 0.0 {
                trace_sn(&pb, seed)
            } else {
                trace_hopf(&pb, seed)
            };
            if curve.points.len() >= 2 {
                curves.push(curve);
            }
        }
    }
    for seed in sn_column_seeds(&pb) {
        if curves.iter().any(|cv| near_curve(&pb, cv, &seed)) {
            continue;
        }
        let curve = trace_sn(&pb, seed);
        if curve.points.len() >= 2 {
            curves.push(curve);
        }
    }
    let double_hopf = double_hopf_points(&pb, &curves);
    Ok(Boundaries {
        curves,
        double_hopf,
    })
}

/// Samples of D(0) along each scanned column.
const COLUMN_SAMPLES: usize = 64;

/// Saddle-node seeds from `spec.sn_columns` columns of fixed V: where D(0; V, L) changes sign
/// between neighbouring samples of L, corrected onto D(0) = 0 ([`correct_seed`]).
fn sn_column_seeds(pb: &Problem<'_>) -> Vec<BoundaryPoint> {
    let spec = pb.spec;
    let n = spec.sn_columns;
    let (v0, l0) = (spec.v_range.0, spec.l_range.0);
    let mut out = Vec::new();
    for c in 0..n {
        let v = v0 + (c as f64 + 0.5) * pb.dv / n as f64;
        let d0 = |l: f64| pb.d(v, l, 0.0).0.re;
        let mut prev: Option<(f64, f64)> = None;
        for k in 0..=COLUMN_SAMPLES {
            let l = l0 + pb.dl * k as f64 / COLUMN_SAMPLES as f64;
            let d = d0(l);
            if let Some((lp, dp)) = prev
                && d.is_finite()
                && dp.is_finite()
                && (d > 0.0) != (dp > 0.0)
            {
                let approx = BoundaryPoint {
                    v,
                    l: lp + (l - lp) * dp / (dp - d),
                    omega: 0.0,
                };
                out.extend(correct_seed(pb, &approx));
            }
            prev = Some((l, d));
        }
    }
    out
}

fn near_curve(pb: &Problem<'_>, c: &BoundaryCurve, p: &BoundaryPoint) -> bool {
    let kind = if p.omega == 0.0 {
        BoundaryKind::SaddleNode
    } else {
        BoundaryKind::Hopf
    };
    c.kind == kind
        && c.points.windows(2).any(|w| {
            let (a, b) = (w[0], w[1]);
            seg_dist(pb, &a, &b, p) < 4e-3
                && (kind == BoundaryKind::SaddleNode
                    || (p.omega - 0.5 * (a.omega + b.omega)).abs() < 0.05 * p.omega.max(1.0))
        })
}

fn seg_dist(pb: &Problem<'_>, a: &BoundaryPoint, b: &BoundaryPoint, p: &BoundaryPoint) -> f64 {
    let (ax, ay) = (a.v / pb.dv, a.l / pb.dl);
    let (bx, by) = (b.v / pb.dv, b.l / pb.dl);
    let (px, py) = (p.v / pb.dv, p.l / pb.dl);
    let (dx, dy) = (bx - ax, by - ay);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((px - ax) * dx + (py - ay) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((ax + t * dx - px).powi(2) + (ay + t * dy - py).powi(2)).sqrt()
}
