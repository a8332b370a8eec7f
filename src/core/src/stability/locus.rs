//! Root loci: the rightmost characteristic roots along a line of one parameter, in particular the
//! rig's roots against the belt speed at a fixed caster length (the modal tests of Figs 5.15–5.17,
//! sec. 5.3.3). One point is one pseudospectral eigenvalue problem ([`spectrum`]); a [`RootLocus`]
//! computes its points one at a time ([`RootLocus::step`]), so that the page can spread the work
//! over frames and the command line can run it to the end. Both use [`locus_point`].

use super::plane::DimensionalPlane;
use super::spectrum::{Region, Root, SpectrumError, spectrum};
use crate::model::{ModelParams, ParamError};
use serde::{Deserialize, Serialize};
use std::fmt;

/// One root of a locus point: λ and its frequency relative to ω_n.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocusRoot {
    /// Re λ (dimensionless time of the model).
    pub re: f64,
    /// Im λ ≥ 0.
    pub im: f64,
    /// ω/ω_n = f/f_n: Im λ · V for the tyre models (time scaled by the contact patch's passage,
    /// (4.78)), Im λ for the rigid wheel (time scaled by ω_n).
    pub f_over_fn: f64,
}

/// The rightmost roots at one point of a locus.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocusPoint {
    /// The value of the varied parameter (a belt speed [m/s] on the rig's line).
    pub x: f64,
    /// The dimensionless point.
    pub params: ModelParams,
    /// Unstable roots by the argument principle.
    pub unstable: usize,
    /// The rightmost roots with Im λ ≥ 0, rightmost first (at most the number asked for).
    pub roots: Vec<LocusRoot>,
}

/// Why a locus point could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum LocusError {
    /// The point's parameters are rejected.
    Params(ParamError),
    /// The spectrum failed.
    Spectrum(SpectrumError),
}

impl fmt::Display for LocusError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LocusError::Params(e) => write!(f, "invalid parameter: {e}"),
            LocusError::Spectrum(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for LocusError {}

/// ω/ω_n of a root at the point `p`: Im λ · V for a tyre, Im λ for the rigid wheel.
pub fn frequency_ratio_of(p: &ModelParams, im: f64) -> f64 {
    if p.kind.is_tyre() { im * p.v } else { im }
}

/// The `keep` rightmost roots (Im λ ≥ 0) of the point `p` found in `region`, with the exact count.
pub fn locus_point(
    x: f64,
    p: &ModelParams,
    keep: usize,
    region: Region,
) -> Result<LocusPoint, LocusError> {
    p.check_ranges().map_err(LocusError::Params)?;
    let s = spectrum(p, region).map_err(LocusError::Spectrum)?;
    let roots = s
        .roots
        .iter()
        .filter(|r| r.im >= 0.0)
        .take(keep)
        .map(|r: &Root| LocusRoot {
            re: r.re,
            im: r.im,
            f_over_fn: frequency_ratio_of(p, r.im),
        })
        .collect();
    Ok(LocusPoint {
        x,
        params: *p,
        unstable: s.unstable,
        roots,
    })
}

/// The line a locus follows.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum LocusLine {
    /// The dimensionless towing speed V of `base` (its L and the rest fixed).
    Speed {
        /// The point whose V runs.
        base: ModelParams,
    },
    /// A dimensional plane's belt speed v [m/s] at the caster length `caster_m` (Figs 5.15–5.17:
    /// the rig of Table 5.4).
    PlaneSpeed {
        /// The plane (the rig with its J_A+).
        plane: DimensionalPlane,
        /// The caster length l [m].
        caster_m: f64,
    },
}

impl LocusLine {
    /// The dimensionless point at the value `x` of the line's parameter.
    pub fn params_at(&self, x: f64) -> Result<ModelParams, ParamError> {
        match self {
            LocusLine::Speed { base } => Ok(ModelParams { v: x, ..*base }),
            LocusLine::PlaneSpeed { plane, caster_m } => plane.params_at(x, *caster_m),
        }
    }

    /// The natural frequency f_n [Hz] of a dimensional line (`None` for a dimensionless one).
    pub fn f_n_hz(&self) -> Option<f64> {
        match self {
            LocusLine::Speed { .. } => None,
            LocusLine::PlaneSpeed { plane, caster_m } => {
                Some(plane.omega_n_rad_per_s(*caster_m) / (2.0 * std::f64::consts::PI))
            }
        }
    }
}

/// Smallest |Im λ| searched by a locus limited in ω/ω_n.
pub const MIN_IM_MAX: f64 = 6.0;

/// A root locus computed point by point: `n` values of the line's parameter evenly from `from` to
/// `to`, each with its `keep` rightmost roots.
#[derive(Clone, Debug)]
pub struct RootLocus {
    /// The line followed.
    pub line: LocusLine,
    /// First and last value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of points.
    pub n: usize,
    /// Roots kept per point.
    pub keep: usize,
    /// The region searched at each point.
    pub region: Region,
    /// For a tyre: search only up to this ω/ω_n (Im λ < it / V, within `region`): the seed's modal
    /// figures show f/f_n ≤ 1, and the generator's size grows with Im λ (at small V a fixed
    /// |Im λ| < 60 costs ≈ 10× more than the roots below f/f_n = 2 need). `None`: all of `region`.
    pub f_over_fn_max: Option<f64>,
    /// The points done, in order (a point that failed is left out and its error kept).
    pub points: Vec<LocusPoint>,
    /// The points that failed: value and why.
    pub failed: Vec<(f64, LocusError)>,
    next: usize,
    /// The point after the last one this locus computes ([`RootLocus::band`]; `n` for all).
    end: usize,
}

impl RootLocus {
    /// A locus of `n` ≥ 2 points from `from` to `to` (nothing computed yet).
    pub fn new(line: LocusLine, from: f64, to: f64, n: usize, keep: usize, region: Region) -> Self {
        RootLocus {
            line,
            from,
            to,
            n: n.max(2),
            keep,
            region,
            f_over_fn_max: None,
            points: Vec::new(),
            failed: Vec::new(),
            next: 0,
            end: n.max(2),
        }
    }

    /// The same locus computing only its points `first .. end` (a band of them, for a worker:
    /// the points are independent, and each is computed as the whole locus computes it).
    pub fn band(self, first: usize, end: usize) -> Self {
        let end = end.min(self.n);
        RootLocus {
            next: first.min(end),
            end,
            ..self
        }
    }

    /// The same locus searching only up to ω/ω_n = `ratio` (see [`RootLocus::f_over_fn_max`]).
    pub fn up_to_frequency_ratio(self, ratio: f64) -> Self {
        RootLocus {
            f_over_fn_max: Some(ratio),
            ..self
        }
    }

    /// The region searched at the point `p`.
    pub fn region_at(&self, p: &ModelParams) -> Region {
        match self.f_over_fn_max {
            Some(r) if p.kind.is_tyre() && p.v > 0.0 => Region {
                im_max: (r / p.v).clamp(MIN_IM_MAX.min(self.region.im_max), self.region.im_max),
                ..self.region
            },
            _ => self.region,
        }
    }

    /// The value of the parameter at point `k`.
    pub fn value_at(&self, k: usize) -> f64 {
        self.from + (self.to - self.from) * k as f64 / (self.n - 1) as f64
    }

    /// Computes the next point: its result (an error with the parameter's value), or `None` when
    /// all are done; the point is also kept in [`RootLocus::points`] (or [`RootLocus::failed`]).
    pub fn step(&mut self) -> Option<Result<&LocusPoint, &(f64, LocusError)>> {
        if self.is_complete() {
            return None;
        }
        let x = self.value_at(self.next);
        self.next += 1;
        let r = self
            .line
            .params_at(x)
            .map_err(LocusError::Params)
            .and_then(|p| locus_point(x, &p, self.keep, self.region_at(&p)));
        match r {
            Ok(p) => {
                self.points.push(p);
                self.points.last().map(Ok)
            }
            Err(e) => {
                self.failed.push((x, e));
                self.failed.last().map(Err)
            }
        }
    }

    /// True when every point was computed (or failed).
    pub fn is_complete(&self) -> bool {
        self.next >= self.end
    }

    /// Points left to compute.
    pub fn remaining(&self) -> usize {
        self.end.saturating_sub(self.next)
    }

    /// Share of the points done (0..1).
    pub fn progress(&self) -> f32 {
        self.next as f32 / self.n as f32
    }
}
