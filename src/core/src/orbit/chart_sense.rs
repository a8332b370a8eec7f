//! The sense of the Hopf boundaries of a whole (V, L) chart of the elastic tyre (issue 10; seed
//! sec. 5.3.1 infers a subcritical boundary from the experiment, sec. 5.3.5 leaves the analysis
//! open): the linear theory's D-subdivision curves (4.50)–(4.51) are traced first
//! ([`crate::stability::boundary`]); points spread evenly along their Hopf curves are converted
//! to a dimensional tyre (Table 4.1's a, k, ω_n), the Hopf point of the semi-discretised contact
//! line is refined next to each (a short scan across the curve), and its sense is read from the
//! first orbit of the branch born there ([`super::criticality`]). Natively the points run on all
//! cores, in wasm one after the other ([`crate::parallel`]).

use super::bistable::{Polygon, equilibrium_stable, stack_columns};
use super::branch::{BranchEnd, BranchEvent};
use super::criticality::{Sense, SenseSummary};
use super::field::Family;
use super::find_hopf_points;
use super::hopf::{HopfPoint, branch_from_hopf};
use super::intervals::{merge_intervals, stable_runs};
use super::sense_error::SenseError;
use super::tyre::{TyreFamily, equilibrium, long_branch_settings, param};
use super::tyre_sense::tyre_criticality;
use crate::continuation::SolveError;
use crate::model::presets::TABLE_4_1;
use crate::model::{ModelParams, TyreDimensional};
use crate::sim::tyre::TyreSimConfig;
use crate::stability::boundary::{BoundaryKind, BoundarySpec, boundaries};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

/// What to compute.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChartSenseSpec {
    /// The chart's parameters other than V, L (a tyre model: string, steer or brush).
    pub base: ModelParams,
    /// V window.
    pub v_range: (f64, f64),
    /// L window.
    pub l_range: (f64, f64),
    /// Points along the Hopf curves, spread by arclength (1–400).
    pub points: usize,
    /// Mesh intervals of the contact line (20–400).
    pub mesh: usize,
    /// Half contact length a [m] of the dimensional tyre (Table 4.1: 0.0395).
    pub half_contact_m: f64,
    /// Lateral stiffness k [N/m²] (Table 4.1: 62600).
    pub stiffness_n_per_m2: f64,
    /// ω_n [rad/s] (Table 4.1: 4π).
    pub omega_n_rad_per_s: f64,
    /// Also follow each point's branch ([`SensePoint::branch`]: folds, stable cycles and the
    /// bistable intervals, from which [`bistable_zones`] draws the zones).
    pub folds: bool,
    /// Also check each sense by the branch's orbit at A_ψ ≈ 0.04 rad (the second, independent
    /// method; about two thirds of a point's work at mesh 40). The CLI checks; the page draws l₁'s
    /// sense alone (the validation table and the CLI cross-check it).
    pub check_orbit: bool,
}

impl ChartSenseSpec {
    /// `points` points over the window with Table 4.1's tyre and mesh 100.
    pub fn new(base: ModelParams, v_range: (f64, f64), l_range: (f64, f64), points: usize) -> Self {
        ChartSenseSpec {
            base,
            v_range,
            l_range,
            points,
            mesh: 100,
            half_contact_m: TABLE_4_1.half_contact_m,
            stiffness_n_per_m2: TABLE_4_1.stiffness_n_per_m2,
            omega_n_rad_per_s: TABLE_4_1.omega_n_rad_per_s,
            folds: false,
            check_orbit: true,
        }
    }
}

/// One point of a Hopf boundary with its sense.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct SensePoint {
    /// V of the linear boundary point.
    #[serde(rename = "V")]
    pub v: f64,
    /// L of the linear boundary point.
    #[serde(rename = "L")]
    pub l: f64,
    /// Its dimensionless frequency ω.
    pub omega: f64,
    /// Index of its curve among the chart's boundary curves.
    pub curve: usize,
    /// The semi-discretised field's Hopf point in the scanned coordinate (V or L).
    pub hopf_value: Option<f64>,
    /// Which coordinate was scanned (the one across the curve).
    pub scanned: Scanned,
    /// The sense, if the branch could be started.
    pub sense: Option<Sense>,
    /// A_ψ of the branch's first orbit [rad].
    pub amplitude_psi_rad: Option<f64>,
    /// Whether that orbit is stable.
    pub stable: Option<bool>,
    /// l₁, its error, the branch's sense and whether they agree.
    #[serde(flatten)]
    pub summary: Option<SenseSummary>,
    /// The branch born here (with [`ChartSenseSpec::folds`]).
    pub branch: Option<BranchMark>,
    /// Why there is no sense here.
    #[cfg_attr(feature = "schemars", schemars(with = "Option<String>"))]
    pub error: Option<SenseError>,
}

impl SensePoint {
    /// A point on a linear boundary (its V, L, frequency ω and curve; the coordinate scanned
    /// across the curve) before its sense is computed.
    pub fn unsensed(v: f64, l: f64, omega: f64, curve: usize, scanned: Scanned) -> Self {
        SensePoint {
            v,
            l,
            omega,
            curve,
            hopf_value: None,
            scanned,
            sense: None,
            amplitude_psi_rad: None,
            stable: None,
            summary: None,
            branch: None,
            error: None,
        }
    }
}

/// The chart coordinate scanned across a boundary curve at a sense point: V where the curve runs
/// more along L, else L (dimensional planes: v).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub enum Scanned {
    /// The speed (V, or v in a dimensional plane).
    V,
    /// The caster length (L).
    L,
}

/// One orbit of a [`BranchMark`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct BranchOrbit {
    /// The scanned coordinate (chart units).
    pub value: f64,
    /// A_ψ [rad].
    pub amplitude_psi_rad: f64,
    /// Orbitally stable.
    pub stable: bool,
    /// A point on it (the field's state [ψ, ψ̇, q…], SI), e.g. to start a simulation there.
    #[serde(skip)]
    pub x0: Vec<f64>,
}

/// The branch born at a boundary point, followed along the scanned coordinate (chart units).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct BranchMark {
    /// The folds met (values of the scanned coordinate).
    pub folds: Vec<f64>,
    /// Where the branch's orbits are stable: intervals of the scanned coordinate.
    pub stable_cycles: Vec<(f64, f64)>,
    /// Where, within those, the equilibrium is linearly stable too: the bistable intervals
    /// (straight rolling and a stable shimmy cycle both attract).
    pub bistable: Vec<(f64, f64)>,
    /// The branch's orbits in order.
    pub orbits: Vec<BranchOrbit>,
    /// A_ψ of the branch's last orbit [rad].
    pub last_amplitude_psi_rad: f64,
    /// How the branch ended (or that the point bound was reached).
    #[cfg_attr(feature = "schemars", schemars(with = "String"))]
    pub end: MarkEnd,
}

/// How a [`BranchMark`]'s branch ended.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum MarkEnd {
    /// Stopped where it was (not yet ended).
    #[default]
    Stopped,
    /// The branch could not be started from its Hopf point.
    NotStarted(SolveError),
    /// It ended by itself.
    Ended(BranchEnd),
    /// How it ended, in words: as a worker reported it ([`MarkEnd::reported`]).
    Reported(String),
}

impl MarkEnd {
    /// The same end as a worker's message carries it: in words (stopped stays stopped).
    pub fn reported(&self) -> MarkEnd {
        match self {
            MarkEnd::Stopped => MarkEnd::Stopped,
            e => MarkEnd::Reported(e.to_string()),
        }
    }
}

impl fmt::Display for MarkEnd {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MarkEnd::Stopped => f.write_str("stopped"),
            MarkEnd::NotStarted(e) => write!(f, "the branch could not be started: {e}"),
            MarkEnd::Ended(e) => e.fmt(f),
            MarkEnd::Reported(why) => f.write_str(why),
        }
    }
}

/// As its sentence (the CLI's JSON).
impl Serialize for MarkEnd {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// From its sentence: "stopped", or [`MarkEnd::Reported`] (a worker's message).
impl<'de> Deserialize<'de> for MarkEnd {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let why = String::deserialize(d)?;
        Ok(if why == MarkEnd::Stopped.to_string() {
            MarkEnd::Stopped
        } else {
            MarkEnd::Reported(why)
        })
    }
}

/// The sense at `points` points of the chart's Hopf boundaries (each point computed alone: a
/// failure is reported at its point and the others are kept); an error if the chart's
/// parameters or the spec are out of range. [`sense_marks`] then [`sense_at`] for each point.
pub fn chart_senses(spec: &ChartSenseSpec) -> Result<Vec<SensePoint>, SenseError> {
    let mut work = sense_marks(spec)?;
    crate::parallel::for_each_mut(&mut work, |pt| {
        if let Err(e) = sense_at(spec, pt) {
            pt.error = Some(e);
        }
    });
    Ok(work)
}

/// The points along the linear theory's Hopf curves (4.50)–(4.51) whose sense [`sense_at`]
/// computes, `points` of them spread evenly by scaled arclength, in order along each curve
/// (cheap: the linear boundaries only). An error if the spec is out of range.
pub fn sense_marks(spec: &ChartSenseSpec) -> Result<Vec<SensePoint>, SenseError> {
    let ok = |x: f64, hi: f64| x.is_finite() && x > 0.0 && x <= hi;
    let valid = spec.base.kind.is_tyre()
        && (1..=400).contains(&spec.points)
        && (20..=400).contains(&spec.mesh)
        && ok(spec.half_contact_m, 1.0)
        && ok(spec.stiffness_n_per_m2, 1e9)
        && ok(spec.omega_n_rad_per_s, 1e4);
    if !valid {
        return Err(SenseError::Spec {
            study: "chart senses",
            needs: "a tyre model, 1–400 points, mesh 20–400, 0 < a ≤ 1 m, 0 < k ≤ 1e9 N/m², 0 < ω_n ≤ 1e4 rad/s",
            got: format!(
                "{:?}, {} points, mesh {}, a {}, k {}, ω_n {}",
                spec.base.kind,
                spec.points,
                spec.mesh,
                spec.half_contact_m,
                spec.stiffness_n_per_m2,
                spec.omega_n_rad_per_s
            ),
        });
    }
    let b = boundaries(&BoundarySpec::new(spec.base, spec.v_range, spec.l_range))?;
    let (dv, dl) = (
        (spec.v_range.1 - spec.v_range.0).abs().max(1e-12),
        (spec.l_range.1 - spec.l_range.0).abs().max(1e-12),
    );
    // the Hopf curves' points with their scaled arclength, and where `points` evenly spaced
    // marks fall
    let mut marks: Vec<(usize, usize)> = Vec::new();
    let hopf: Vec<(usize, &[crate::stability::boundary::BoundaryPoint])> = b
        .curves
        .iter()
        .enumerate()
        .filter(|(_, c)| c.kind == BoundaryKind::Hopf && c.points.len() >= 2)
        .map(|(i, c)| (i, c.points.as_slice()))
        .collect();
    let seg = |p: &crate::stability::boundary::BoundaryPoint,
               q: &crate::stability::boundary::BoundaryPoint| {
        (((q.v - p.v) / dv).powi(2) + ((q.l - p.l) / dl).powi(2)).sqrt()
    };
    let total: f64 = hopf
        .iter()
        .map(|(_, pts)| pts.windows(2).map(|w| seg(&w[0], &w[1])).sum::<f64>())
        .sum();
    if total > 0.0 {
        let step = total / spec.points as f64;
        let mut next = 0.5 * step;
        let mut s = 0.0;
        for (ci, pts) in &hopf {
            for (k, w) in pts.windows(2).enumerate() {
                s += seg(&w[0], &w[1]);
                while next <= s && marks.len() < spec.points {
                    marks.push((*ci, k + 1));
                    next += step;
                }
            }
        }
    }
    Ok(marks
        .iter()
        .map(|&(ci, k)| {
            let pts = &b.curves[ci].points;
            let p = pts[k];
            let prev = pts[k - 1];
            let next = pts.get(k + 1).copied().unwrap_or(p);
            // scan across the curve: along V where the curve runs more in L, else along L
            let steep = ((next.l - prev.l) / dl).abs() > ((next.v - prev.v) / dv).abs();
            let scanned = if steep { Scanned::V } else { Scanned::L };
            SensePoint::unsensed(p.v, p.l, p.omega, ci, scanned)
        })
        .collect())
}

/// Fills in the sense of one point of [`sense_marks`] (and its fold with
/// [`ChartSenseSpec::folds`]): the dimensional tyre of Table 4.1's a, k, ω_n at the point,
/// the meshed contact line's Hopf point within ±3 % across the curve, the sense from its first
/// orbit. About 0.2 s at mesh 40 and 0.15–0.3 s at mesh 100 natively; a fold costs a branch.
pub fn sense_at(spec: &ChartSenseSpec, pt: &mut SensePoint) -> Result<(), SenseError> {
    let (cfg, scan) = chart_scan(spec, pt)?;
    sense_of(&cfg, &scan, pt)
}

/// The dimensional tyre at a point of [`sense_marks`] and how to scan across its curve.
pub(crate) fn chart_scan(
    spec: &ChartSenseSpec,
    pt: &SensePoint,
) -> Result<(TyreSimConfig, Scan), SenseError> {
    let (a, wn) = (spec.half_contact_m, spec.omega_n_rad_per_s);
    let p = spec.base.at(pt.v, pt.l);
    let t = TyreDimensional::from_params(&p, a, spec.stiffness_n_per_m2, wn)?;
    let cfg = TyreSimConfig {
        mesh: spec.mesh,
        ..TyreSimConfig::new(t)
    };
    // the dimensional coordinate across the curve, its chart scale and the chart's window in it
    let (pi, here, scale, window) = if pt.scanned == Scanned::V {
        (param::V, t.speed_m_per_s, 2.0 * a * wn, spec.v_range)
    } else {
        (param::L, t.caster_m, a, spec.l_range)
    };
    let scan = Scan {
        param: pi,
        here,
        scale,
        window: (
            window.0.min(window.1) * scale,
            window.0.max(window.1) * scale,
        ),
        folds: spec.folds,
        check_orbit: spec.check_orbit,
    };
    Ok((cfg, scan))
}

/// Where and how [`sense_of`] looks for a Hopf point: the dimensional parameter `param` of
/// [`TyreFamily`] around `here`, `scale` per chart unit, the chart's `window` (dimensional).
#[derive(Clone, Debug)]
pub(crate) struct Scan {
    pub param: usize,
    pub here: f64,
    pub scale: f64,
    pub window: (f64, f64),
    pub folds: bool,
    pub check_orbit: bool,
}

/// The meshed field's Hopf point within ±3 % of `scan.here`, its sense, and with `scan.folds` the
/// fold of a subcritical branch (shared by the (V, L) chart and the dimensional planes).
pub(crate) fn sense_of(
    cfg: &TyreSimConfig,
    scan: &Scan,
    pt: &mut SensePoint,
) -> Result<(), SenseError> {
    let (f, eq, h) = hopf_near(cfg, scan)?;
    let (here, scale) = (scan.here, scan.scale);
    let half = 0.03 * here.abs().max(0.05 * scale);
    pt.hopf_value = Some(h.value / scale);
    let (c, _) = tyre_criticality(cfg, &h, (here - half, here + half), scan.check_orbit)?;
    pt.sense = Some(c.sense);
    let sum = c.summary();
    pt.amplitude_psi_rad = sum.branch_amplitude_psi_rad;
    pt.stable = sum.branch_orbit_stable;
    pt.summary = Some(sum);
    if scan.folds {
        let mut b = BranchScan::start(f, eq, &h, scan.clone());
        while b.step() {}
        pt.branch = Some(b.finish());
    }
    Ok(())
}

/// The meshed field at `cfg`, its straight rolling, and its Hopf point nearest `scan.here`
/// within ±3 % (six samples of the scanned parameter).
pub(crate) fn hopf_near(
    cfg: &TyreSimConfig,
    scan: &Scan,
) -> Result<(TyreFamily, Vec<f64>, HopfPoint), SenseError> {
    let f = TyreFamily::new(cfg)?;
    let eq = equilibrium(f.mesh());
    let (pi, here, scale) = (scan.param, scan.here, scan.scale);
    let half = 0.03 * here.abs().max(0.05 * scale);
    let hs = find_hopf_points(&f, &eq, pi, (here - half, here + half), 6)?;
    let h = hs
        .into_iter()
        .min_by(|x, y| (x.value - here).abs().total_cmp(&(y.value - here).abs()))
        .ok_or(SenseError::NoHopfNear { mesh: cfg.mesh })?;
    Ok((f, eq, h))
}

/// Points of the branch followed from each boundary point.
const BRANCH_MAX_POINTS: usize = 60;
/// Samples of the equilibrium's stability across each stable-cycle interval (then bisected).
const EQUILIBRIUM_SAMPLES: usize = 48;

/// The branch born at a Hopf point followed one continuation point per [`Self::step`]
/// ([`BRANCH_MAX_POINTS`] points at most, A_ψ ≤ [`super::tyre::LONG_BRANCH_AMPLITUDE_MAX_RAD`], the chart's window
/// widened by half its width), so that a page can spread it over frames; [`Self::finish`] reads
/// off its folds, where its orbits are stable, and where the meshed field's equilibrium is stable
/// as well (sampled, and each change of stability bisected to 1e-6 of the interval).
pub struct BranchScan {
    f: TyreFamily,
    eq: Vec<f64>,
    scan: Scan,
    branch: Option<super::Branch<TyreFamily>>,
    mark: BranchMark,
}

impl BranchScan {
    /// Starts the branch at `h` (its two small orbits: about one sense point's work).
    pub(crate) fn start(f: TyreFamily, eq: Vec<f64>, h: &HopfPoint, scan: Scan) -> Self {
        let w = scan.window.1 - scan.window.0;
        let bs = long_branch_settings(
            scan.param,
            (scan.window.0 - 0.5 * w, scan.window.1 + 0.5 * w),
            BRANCH_MAX_POINTS,
        );
        let mut mark = BranchMark::default();
        let branch = match branch_from_hopf(&f, &eq, h, 0.02, bs) {
            Ok(b) => Some(b),
            Err(e) => {
                mark.end = MarkEnd::NotStarted(e);
                None
            }
        };
        BranchScan {
            f,
            eq,
            scan,
            branch,
            mark,
        }
    }

    /// The branch of a point of [`sense_marks`] (its Hopf point found again, the branch started).
    pub fn at_chart_point(spec: &ChartSenseSpec, pt: &SensePoint) -> Result<Self, SenseError> {
        let (cfg, scan) = chart_scan(spec, pt)?;
        let (f, eq, h) = hopf_near(&cfg, &scan)?;
        Ok(Self::start(f, eq, &h, scan))
    }

    /// One more point of the branch; false once it has ended (or could not start).
    pub fn step(&mut self) -> bool {
        self.branch.as_mut().is_some_and(|b| b.step())
    }

    /// Points computed so far.
    pub fn points(&self) -> usize {
        self.branch.as_ref().map_or(0, |b| b.points.len())
    }

    /// What the branch shows (call once it has ended, or to stop it where it is).
    pub fn finish(self) -> BranchMark {
        let BranchScan {
            f,
            eq,
            scan,
            branch,
            mut mark,
        } = self;
        let Some(b) = branch else {
            return mark;
        };
        let k = scan.scale;
        mark.end = b.end.clone().map_or(MarkEnd::Stopped, MarkEnd::Ended);
        mark.folds = b
            .events
            .iter()
            .filter_map(|e| match *e {
                BranchEvent::Fold { value, .. } => Some(value / k),
                _ => None,
            })
            .collect();
        mark.last_amplitude_psi_rad = b
            .points
            .last()
            .and_then(|p| p.amplitude.first().copied())
            .unwrap_or(0.0);
        mark.orbits = b
            .points
            .iter()
            .map(|p| BranchOrbit {
                value: p.params[scan.param] / k,
                amplitude_psi_rad: p.amplitude.first().copied().unwrap_or(0.0),
                stable: p.stable,
                x0: p.x0.clone(),
            })
            .collect();
        let mut cycles: Vec<(f64, f64)> = Vec::new();
        for w in b.points.windows(2) {
            if w[0].stable && w[1].stable {
                let (x, y) = (w[0].params[scan.param], w[1].params[scan.param]);
                cycles.push((x.min(y), x.max(y)));
            }
        }
        let cycles = merge_intervals(cycles);
        let stable_eq = |x: f64| {
            f.with_param(scan.param, x)
                .and_then(|g| equilibrium_stable(&g, &eq))
                .unwrap_or(false)
        };
        for &(lo, hi) in &cycles {
            mark.bistable.extend(
                stable_runs(lo, hi, EQUILIBRIUM_SAMPLES, &stable_eq)
                    .into_iter()
                    .map(|(a, b)| (a / k, b / k)),
            );
        }
        mark.stable_cycles = cycles.into_iter().map(|(a, b)| (a / k, b / k)).collect();
        mark
    }
}

/// The bistable zones of the chart (linearly stable, with a stable cycle; seed sec. 3.3 for the
/// rigid wheel, sec. 5.3.1 infers one for the tyre): the points' bistable intervals, grouped by
/// the line they lie on (the points scanned along V by their L, those scanned along L by their V),
/// stacked line by line into polygons ([`super::bistable::stack_columns`]). In chart coordinates
/// (V, L) or (v, l). A zone seen on one line only is a two-point polygon (a segment).
pub fn bistable_zones(points: &[SensePoint]) -> Vec<Polygon> {
    let mut out = Vec::new();
    for scanned in [Scanned::V, Scanned::L] {
        let mut lines: Vec<(f64, Vec<(f64, f64)>)> = Vec::new();
        for p in points.iter().filter(|p| p.scanned == scanned) {
            let Some(b) = &p.branch else { continue };
            let line = if scanned == Scanned::V { p.l } else { p.v };
            match lines.iter_mut().find(|(x, _)| *x == line) {
                Some((_, iv)) => iv.extend(b.bistable.iter().copied()),
                None => lines.push((line, b.bistable.clone())),
            }
        }
        lines.sort_by(|a, b| a.0.total_cmp(&b.0));
        let xs: Vec<f64> = lines.iter().map(|(x, _)| *x).collect();
        let cols: Vec<Vec<(f64, f64)>> = lines
            .into_iter()
            .map(|(_, iv)| merge_intervals(iv))
            .collect();
        let swap = |p: Polygon| {
            if scanned == Scanned::V {
                Polygon(p.0.into_iter().map(|[x, y]| [y, x]).collect())
            } else {
                p
            }
        };
        out.extend(stack_columns(&xs, &cols).into_iter().map(swap));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(l: f64, curve: usize, bistable: Vec<(f64, f64)>) -> SensePoint {
        SensePoint {
            v: 1.0,
            l,
            omega: 1.0,
            curve,
            hopf_value: Some(1.0),
            scanned: Scanned::V,
            sense: Some(Sense::Subcritical),
            amplitude_psi_rad: Some(0.01),
            stable: Some(false),
            summary: None,
            branch: Some(BranchMark {
                bistable,
                ..BranchMark::default()
            }),
            error: None,
        }
    }

    /// Points scanned along V on the lines L = 0, 1 with bistable V-intervals [1, 2] and [1, 3]
    /// make one trapezoid of area 1.5 in (V, L); a lone line makes a segment; lines without
    /// intervals make nothing.
    #[test]
    fn bistable_intervals_stack_into_zones_in_chart_coordinates() {
        let z = bistable_zones(&[
            point(0.0, 0, vec![(1.0, 2.0)]),
            point(1.0, 0, vec![(1.0, 3.0)]),
            point(2.0, 0, vec![]),
            point(5.0, 1, vec![(4.0, 4.5)]),
        ]);
        assert_eq!(z.len(), 2, "{z:?}");
        assert!((z[0].area() - 1.5).abs() < 1e-12, "{z:?}");
        assert!(z[0].contains(1.5, 0.5) && !z[0].contains(2.8, 0.2));
        assert_eq!(z[1].0, vec![[4.0, 5.0], [4.5, 5.0]]);
    }
}
