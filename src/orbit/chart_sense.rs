//! The sense of the Hopf boundaries of a whole (V, L) chart of the elastic tyre (issue 10; seed
//! sec. 5.3.1 infers a subcritical boundary from the experiment, sec. 5.3.5 leaves the analysis
//! open): the linear theory's D-subdivision curves (4.50)–(4.51) are traced first
//! ([`crate::stability::boundary`]); points spread evenly along their Hopf curves are converted
//! to a dimensional tyre (Table 4.1's a, k, ω_n), the Hopf point of the semi-discretised contact
//! line is refined next to each (a short scan across the curve), and its sense is read from the
//! first orbit of the branch born there ([`super::criticality`]). Natively the points run on all
//! cores, in wasm one after the other ([`crate::parallel`]).

use super::criticality::{Sense, criticality};
use super::find_hopf_points;
use super::tyre::{TyreFamily, branch_settings, equilibrium, param};
use crate::model::{ModelParams, TyreDimensional};
use crate::sim::tyre::TyreSimConfig;
use crate::stability::boundary::{BoundaryKind, BoundarySpec, boundaries};
use serde::Serialize;

/// What to compute.
#[derive(Clone, Copy, Debug, PartialEq)]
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
            half_contact_m: 0.0395,
            stiffness_n_per_m2: 62600.0,
            omega_n_rad_per_s: 4.0 * std::f64::consts::PI,
        }
    }
}

/// One point of a Hopf boundary with its sense.
#[derive(Clone, Debug, PartialEq, Serialize)]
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
    /// Which coordinate was scanned ("V" or "L": the one across the curve).
    pub scanned: &'static str,
    /// The sense, if the branch could be started.
    pub sense: Option<Sense>,
    /// A_ψ of the branch's first orbit [rad].
    pub amplitude_psi_rad: Option<f64>,
    /// Whether that orbit is stable.
    pub stable: Option<bool>,
    /// Why there is no sense here.
    pub error: Option<String>,
}

/// The sense at `points` points of the chart's Hopf boundaries (each point computed alone: a
/// failure is reported at its point and the others are kept); an error if the chart's
/// parameters or the spec are out of range.
pub fn chart_senses(spec: &ChartSenseSpec) -> Result<Vec<SensePoint>, String> {
    let ok = |x: f64, hi: f64| x.is_finite() && x > 0.0 && x <= hi;
    let valid = spec.base.kind.is_tyre()
        && (1..=400).contains(&spec.points)
        && (20..=400).contains(&spec.mesh)
        && ok(spec.half_contact_m, 1.0)
        && ok(spec.stiffness_n_per_m2, 1e9)
        && ok(spec.omega_n_rad_per_s, 1e4);
    if !valid {
        return Err(format!(
            "chart senses: need a tyre model, 1–400 points, mesh 20–400, 0 < a ≤ 1 m, 0 < k ≤ 1e9 N/m², 0 < ω_n ≤ 1e4 rad/s (got {:?}, {} points, mesh {}, a {}, k {}, ω_n {})",
            spec.base.kind,
            spec.points,
            spec.mesh,
            spec.half_contact_m,
            spec.stiffness_n_per_m2,
            spec.omega_n_rad_per_s
        ));
    }
    let b = boundaries(&BoundarySpec::new(spec.base, spec.v_range, spec.l_range))
        .map_err(|e| e.to_string())?;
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
    let mut work: Vec<SensePoint> = marks
        .iter()
        .map(|&(ci, k)| {
            let pts = &b.curves[ci].points;
            let p = pts[k];
            let prev = pts[k - 1];
            let next = pts.get(k + 1).copied().unwrap_or(p);
            // scan across the curve: along V where the curve runs more in L, else along L
            let steep = ((next.l - prev.l) / dl).abs() > ((next.v - prev.v) / dv).abs();
            SensePoint {
                v: p.v,
                l: p.l,
                omega: p.omega,
                curve: ci,
                hopf_value: None,
                scanned: if steep { "V" } else { "L" },
                sense: None,
                amplitude_psi_rad: None,
                stable: None,
                error: None,
            }
        })
        .collect();
    crate::parallel::for_each_mut(&mut work, |pt| {
        if let Err(e) = sense_at(spec, pt) {
            pt.error = Some(e);
        }
    });
    Ok(work)
}

/// Fills in the sense of one boundary point.
fn sense_at(spec: &ChartSenseSpec, pt: &mut SensePoint) -> Result<(), String> {
    let (a, wn) = (spec.half_contact_m, spec.omega_n_rad_per_s);
    let p = spec.base.at(pt.v, pt.l);
    let t = TyreDimensional::from_params(&p, a, spec.stiffness_n_per_m2, wn)
        .map_err(|e| e.to_string())?;
    let cfg = TyreSimConfig {
        mesh: spec.mesh,
        ..TyreSimConfig::new(t)
    };
    let f = TyreFamily::new(&cfg).map_err(|e| e.0)?;
    let eq = equilibrium(f.mesh());
    // the dimensional coordinate across the curve, and ±3 % of it around the linear point
    let (pi, here, scale) = if pt.scanned == "V" {
        (param::V, t.speed_m_per_s, 2.0 * a * wn)
    } else {
        (param::L, t.caster_m, a)
    };
    let half = 0.03 * here.abs().max(0.05 * scale);
    let hs = find_hopf_points(&f, &eq, pi, (here - half, here + half), 6).map_err(|e| e.0)?;
    let h = hs
        .iter()
        .min_by(|x, y| (x.value - here).abs().total_cmp(&(y.value - here).abs()))
        .ok_or_else(|| {
            format!(
                "no Hopf point of the mesh-{} contact line within ±3 % of the linear boundary",
                spec.mesh
            )
        })?;
    pt.hopf_value = Some(h.value / scale);
    let c = criticality(
        &f,
        &eq,
        h,
        0.02,
        branch_settings(pi, (here - half, here + half)),
    )
    .map_err(|e| e.to_string())?;
    pt.sense = Some(c.sense);
    pt.amplitude_psi_rad = c.first.amplitude.first().copied();
    pt.stable = Some(c.first.stable);
    Ok(())
}
