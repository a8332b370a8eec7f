//! One slice of the stack: the D-subdivision curves (4.50) of the (V, L) plane at one value of the
//! third parameter. The first slice, the last and every `reseed_every`-th are traced as the
//! charts trace them, from row scans ([`boundaries`]); the slices between are continued from the
//! previous slice's curves: points along each of them corrected by Newton onto the new slice's
//! exact curves and traced from there ([`boundaries_from`]), which costs a fraction of the scans.

use super::spec::SurfaceSpec;
use crate::model::ParamError;
use crate::stability::boundary::{BoundaryCurve, BoundaryPoint, DoubleHopf, boundaries_from};
use serde::{Deserialize, Serialize};

/// Points of a previous curve used as seeds: one every this many.
const SEED_SPACING: usize = 8;

/// A slice's curves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurfaceSlice {
    /// Its index in the stack.
    pub index: usize,
    /// The third parameter's value.
    pub p: f64,
    /// Whether its rows were scanned for curves (else it was continued from the previous slice).
    pub scanned: bool,
    /// Its Hopf and saddle-node curves, each point on the exact boundary.
    pub curves: Vec<BoundaryCurve>,
    /// Its double-Hopf points (where two Hopf surfaces cross).
    pub double_hopf: Vec<DoubleHopf>,
}

impl SurfaceSlice {
    /// Traces slice `index` of `spec`, continuing `previous`'s curves (their points every
    /// [`SEED_SPACING`], and each curve's ends) and, on a scanned slice, scanning its rows.
    pub fn trace(
        spec: &SurfaceSpec,
        index: usize,
        previous: Option<&SurfaceSlice>,
    ) -> Result<SurfaceSlice, ParamError> {
        let p = spec.value(index);
        let scanned = previous.is_none() || spec.is_reseeded(index);
        let bspec = spec.boundary_spec(p, if scanned { spec.seed_rows } else { 0 });
        let seeds: Vec<BoundaryPoint> = previous
            .map(|s| {
                s.curves
                    .iter()
                    .flat_map(|c| {
                        let n = c.points.len();
                        c.points
                            .iter()
                            .enumerate()
                            .filter(move |(k, _)| {
                                k % SEED_SPACING == SEED_SPACING / 2 || *k + 1 == n
                            })
                            .map(|(_, q)| *q)
                    })
                    .collect()
            })
            .unwrap_or_default();
        let b = boundaries_from(&bspec, &seeds)?;
        Ok(SurfaceSlice {
            index,
            p,
            scanned,
            curves: b.curves,
            double_hopf: b.double_hopf,
        })
    }
}
