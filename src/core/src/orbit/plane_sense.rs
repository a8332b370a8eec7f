//! The sense of the Hopf boundaries of a dimensional (v, l) chart (issue 10): the rig of Table 5.4
//! with J_A(l) of (5.1) (sec. 5.3, Figs 5.9–5.10; sec. 5.3.1 infers a subcritical boundary from
//! the experiment), or a tyre of fixed J_A. The linear boundaries are the exact crossings of the
//! chart's rows ([`DimensionalPlane::crossings`]); at points spread over them the meshed contact
//! line's Hopf point is refined along v and its sense read from the first orbit, as for the
//! dimensionless chart ([`super::chart_sense`], whose [`SensePoint`] and
//! [`super::chart_sense::bistable_zones`] serve both, here in (v [m/s], l [m])).

use super::chart_sense::{BranchScan, Scan, Scanned, SensePoint, hopf_near, sense_of};
use super::sense_error::SenseError;
use super::tyre::param;
use crate::sim::tyre::TyreSimConfig;
use crate::stability::boundary::BoundaryKind;
use crate::stability::plane::DimensionalPlane;
use serde::{Deserialize, Serialize};

/// What to compute.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaneSenseSpec {
    /// The plane (a tyre or the rig; not the trolley).
    pub plane: DimensionalPlane,
    /// v window [m/s].
    pub v_range_m_per_s: (f64, f64),
    /// l window [m].
    pub l_range_m: (f64, f64),
    /// Rows of the window whose exact crossings are the linear boundaries (2–400).
    pub rows: usize,
    /// Points taken from those crossings (1–400).
    pub points: usize,
    /// Mesh intervals of the contact line (20–400).
    pub mesh: usize,
    /// Also follow each subcritical point's branch to its fold.
    pub folds: bool,
    /// Also check each sense by the branch's orbit ([`super::chart_sense::ChartSenseSpec::check_orbit`]).
    pub check_orbit: bool,
}

impl PlaneSenseSpec {
    /// `points` points over the window, 60 rows, mesh 100, no folds.
    pub fn new(
        plane: DimensionalPlane,
        v_range_m_per_s: (f64, f64),
        l_range_m: (f64, f64),
        points: usize,
    ) -> Self {
        PlaneSenseSpec {
            plane,
            v_range_m_per_s,
            l_range_m,
            rows: 60,
            points,
            mesh: 100,
            folds: false,
            check_orbit: true,
        }
    }

    fn check(&self) -> Result<(), SenseError> {
        let (v0, v1) = self.v_range_m_per_s;
        let (l0, l1) = self.l_range_m;
        let window = [v0, v1, l0, l1].iter().all(|x| x.is_finite())
            && 0.0 <= v0
            && v0 < v1
            && v1 <= 100.0
            && l0 < l1
            && l0.abs().max(l1.abs()) <= 10.0;
        if !self.plane.kind().is_tyre()
            || !window
            || !(2..=400).contains(&self.rows)
            || !(1..=400).contains(&self.points)
            || !(20..=400).contains(&self.mesh)
        {
            return Err(SenseError::Spec {
                study: "plane senses",
                needs: "a tyre or the rig, 0 ≤ v_min < v_max ≤ 100 m/s, l_min < l_max within ±10 m, 2–400 rows, 1–400 points, mesh 20–400",
                got: format!(
                    "{:?}, v {v0}..{v1}, l {l0}..{l1}, {} rows, {} points, mesh {}",
                    self.plane.kind(),
                    self.rows,
                    self.points,
                    self.mesh
                ),
            });
        }
        Ok(())
    }
}

/// The points whose sense [`plane_sense_at`] computes: the Hopf crossings of the window's rows,
/// numbered per row by v (the k-th crossing of each row is curve k), every s-th of them in order
/// of curve and l so that about `points` remain. Cheap (the linear crossings only).
pub fn plane_sense_marks(spec: &PlaneSenseSpec) -> Result<Vec<SensePoint>, SenseError> {
    spec.check()?;
    let mut rows: Vec<(f64, Vec<(f64, f64)>)> = Vec::new();
    for c in spec
        .plane
        .crossings(spec.v_range_m_per_s, spec.l_range_m, spec.rows)
    {
        if c.kind != BoundaryKind::Hopf {
            continue;
        }
        match rows.iter_mut().find(|(l, _)| *l == c.caster_m) {
            Some((_, r)) => r.push((c.speed_m_per_s, c.frequency_ratio)),
            None => rows.push((c.caster_m, vec![(c.speed_m_per_s, c.frequency_ratio)])),
        }
    }
    let mut all: Vec<SensePoint> = Vec::new();
    for (l, r) in &mut rows {
        r.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (k, &(v, ratio)) in r.iter().enumerate() {
            all.push(SensePoint::unsensed(v, *l, ratio, k, Scanned::V));
        }
    }
    all.sort_by(|a, b| a.curve.cmp(&b.curve).then(a.l.total_cmp(&b.l)));
    let stride = all.len().div_ceil(spec.points).max(1);
    Ok(all.into_iter().step_by(stride).collect())
}

/// Fills in the sense of one point of [`plane_sense_marks`] (and its fold with
/// [`PlaneSenseSpec::folds`]): the plane's tyre at (v, l), the meshed contact line's Hopf point
/// in v within ±3 %, the sense from its first orbit.
pub fn plane_sense_at(spec: &PlaneSenseSpec, pt: &mut SensePoint) -> Result<(), SenseError> {
    let (cfg, scan) = plane_scan(spec, pt)?;
    sense_of(&cfg, &scan, pt)
}

/// The plane's tyre at a point of [`plane_sense_marks`] and the scan along v.
pub(crate) fn plane_scan(
    spec: &PlaneSenseSpec,
    pt: &SensePoint,
) -> Result<(TyreSimConfig, Scan), SenseError> {
    let tyre = spec
        .plane
        .tyre_at(pt.v, pt.l)
        .ok_or(SenseError::NoContactLine)?;
    let cfg = TyreSimConfig {
        mesh: spec.mesh,
        ..TyreSimConfig::new(tyre)
    };
    let scan = Scan {
        param: param::V,
        here: pt.v,
        scale: 1.0,
        window: spec.v_range_m_per_s,
        folds: spec.folds,
        check_orbit: spec.check_orbit,
    };
    Ok((cfg, scan))
}

/// [`plane_sense_marks`], then [`plane_sense_at`] for each (natively on all cores); a point's
/// failure is kept at the point.
pub fn plane_senses(spec: &PlaneSenseSpec) -> Result<Vec<SensePoint>, SenseError> {
    let mut work = plane_sense_marks(spec)?;
    crate::parallel::for_each_mut(&mut work, |pt| {
        if let Err(e) = plane_sense_at(spec, pt) {
            pt.error = Some(e);
        }
    });
    Ok(work)
}

impl BranchScan {
    /// The branch of a point of a dimensional plane's marks (its Hopf point found again along v,
    /// the branch started), as [`BranchScan::at_chart_point`] for the dimensionless chart.
    pub fn at_plane_point(spec: &PlaneSenseSpec, pt: &SensePoint) -> Result<Self, SenseError> {
        let (cfg, scan) = plane_scan(spec, pt)?;
        let (f, eq, h) = hopf_near(&cfg, &scan)?;
        Ok(Self::start(f, eq, &h, scan))
    }
}
