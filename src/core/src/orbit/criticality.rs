//! The sense of a Hopf bifurcation, decided twice by independent methods (issue 18):
//!
//! 1. **The normal form**: the first Lyapunov coefficient l₁ of the field at the Hopf point
//!    ([`super::normal_form`], exact third derivatives from Taylor jets; the n-dimensional
//!    counterpart of the seed's Δ (3.34)). l₁ > 0: subcritical, l₁ < 0: supercritical, and
//!    *undecided* where |l₁| is within its own error (the mesh difference the caller measures,
//!    or the rounding floor) — near a generalised-Hopf (Bautin) point.
//! 2. **The branch**: the orbit born at the Hopf point computed at a finite amplitude
//!    A_ψ ≈ [`CHECK_AMPLITUDE_RAD`] (shooting with the amplitude fixed and the parameter free);
//!    the side of the parameter it lies on, against the side where the equilibrium is unstable,
//!    gives the sense: cycles on the unstable side, supercritical; on the stable side,
//!    subcritical (the bistable case of seed sec. 5.3.1). At that amplitude the parameter offset
//!    is ~10³–10⁴ times the orbit solve's tolerance, so the side is not rounding noise (the first
//!    orbit at A_ψ ~ 1e-4 rad that decided it before was 1e-9 from the Hopf point).
//!
//! The two agree or the output says they do not; l₁ also predicts the branch's amplitude,
//! 2√(−Re λ′ Δp / Re c₁), which is compared with the orbit's.

use super::branch::{BranchPoint, BranchSettings};
use super::field::Family;
use super::hopf::{CriticalPlane, HopfPoint, hopf_closure, small_orbit_on};
use super::normal_form::{HopfNormalForm, normal_form};
use super::shooting::{Orbit, orbit_samples, shoot};
use crate::continuation::{EvalError, SolveError};
use serde::{Deserialize, Serialize};

/// The direction in which a Hopf branch leaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// The cycles exist where the equilibrium is unstable (small stable cycles).
    Supercritical,
    /// The cycles exist where the equilibrium is stable (small unstable cycles).
    Subcritical,
    /// Not decided: |l₁| within its error (a degenerate, generalised-Hopf point is near), or
    /// the branch's offset within its solve tolerance.
    Undecided,
}

impl Sense {
    /// "supercritical" / "subcritical" / "undecided".
    pub fn name(self) -> &'static str {
        match self {
            Sense::Supercritical => "supercritical",
            Sense::Subcritical => "subcritical",
            Sense::Undecided => "undecided",
        }
    }

    /// The sense of a first Lyapunov coefficient `l1` known to within `error`.
    pub fn of_l1(l1: f64, error: f64) -> Sense {
        if !(l1.is_finite() && error.is_finite()) || l1.abs() <= error {
            Sense::Undecided
        } else if l1 > 0.0 {
            Sense::Subcritical
        } else {
            Sense::Supercritical
        }
    }
}

/// A_ψ of the orbit that checks the sense [rad] (the 0.01–0.05: large enough that its
/// parameter offset dwarfs the solve tolerance, small enough for the cubic normal form).
pub const CHECK_AMPLITUDE_RAD: f64 = 0.04;

/// The smallest |Δp| / tolerance at which the check orbit's side counts.
const CHECK_MARGIN: f64 = 1e3;

/// The branch's side at a finite amplitude.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchCheck {
    /// The orbit of amplitude ≈ [`CHECK_AMPLITUDE_RAD`], with its multipliers.
    pub orbit: BranchPoint,
    /// Its parameter offset from the Hopf point.
    pub offset: f64,
    /// The sense its side gives.
    pub sense: Sense,
    /// l₁'s predicted A_ψ at the orbit's parameter (`None` if l₁ puts no cycle on that side).
    pub predicted_amplitude_psi_rad: Option<f64>,
}

/// One Hopf point with its sense by both methods.
#[derive(Clone, Debug, PartialEq)]
pub struct Criticality {
    /// The Hopf point.
    pub hopf: HopfPoint,
    /// Its normal form.
    pub normal_form: HopfNormalForm,
    /// The error of l₁ used for the sense (the larger of the caller's, e.g. a mesh difference,
    /// and the rounding floor).
    pub l1_error: f64,
    /// The sense from l₁.
    pub sense: Sense,
    /// The branch's side, or why it could not be computed.
    pub check: Result<BranchCheck, CheckError>,
}

/// Why a [`Criticality`] has no check orbit.
#[derive(Clone, Debug, PartialEq)]
pub enum CheckError {
    /// None was asked for (l₁ alone).
    NotChecked,
    /// The check orbit could not be computed.
    Failed(SolveError),
}

impl std::fmt::Display for CheckError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CheckError::NotChecked => f.write_str("not checked (l1 alone)"),
            CheckError::Failed(e) => e.fmt(f),
        }
    }
}

impl Criticality {
    /// Whether the two methods agree (`None` where either is undecided or the check failed).
    pub fn agree(&self) -> Option<bool> {
        let b = self.check.as_ref().ok()?.sense;
        if b == Sense::Undecided || self.sense == Sense::Undecided {
            return None;
        }
        Some(b == self.sense)
    }

    /// The sense to draw: l₁'s where decided, else the branch's.
    pub fn best_sense(&self) -> Sense {
        match (self.sense, &self.check) {
            (Sense::Undecided, Ok(c)) => c.sense,
            (s, _) => s,
        }
    }
}

/// What a Hopf point's sense is, in numbers (the CLI's `criticality` and the chart senses'
/// JSON): l₁ and its error, both senses and whether they agree, the check orbit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct SenseSummary {
    /// The first Lyapunov coefficient l₁ = Re c₁/ω, q normalised to q_ψ = 1 [1/(s rad²)].
    pub l1: f64,
    /// Its error (mesh difference or rounding floor).
    pub l1_error: f64,
    /// The sense from l₁.
    // nullable in the schema: a chart's `SensePoint` flattens this summary over its own
    // `sense: Option<Sense>`, which is null where no summary was computed
    #[cfg_attr(feature = "schemars", schemars(with = "Option<Sense>"))]
    pub sense: Sense,
    /// The sense from the branch's orbit at A_ψ ≈ [`CHECK_AMPLITUDE_RAD`] (`None`: not computed).
    pub branch_sense: Option<Sense>,
    /// Whether the two agree (`None` where either is undecided or missing).
    pub agree: Option<bool>,
    /// The check orbit's parameter offset from the Hopf point.
    pub branch_offset: Option<f64>,
    /// The check orbit's A_ψ [rad].
    pub branch_amplitude_psi_rad: Option<f64>,
    /// l₁'s predicted A_ψ at that offset [rad].
    pub predicted_amplitude_psi_rad: Option<f64>,
    /// Whether the check orbit is orbitally stable (its Floquet multipliers).
    pub branch_orbit_stable: Option<bool>,
    /// Why the check orbit could not be computed.
    pub branch_error: Option<String>,
}

impl Criticality {
    /// The numbers of [`SenseSummary`].
    pub fn summary(&self) -> SenseSummary {
        let ok = self.check.as_ref().ok();
        SenseSummary {
            l1: self.normal_form.l1,
            l1_error: self.l1_error,
            sense: self.sense,
            branch_sense: ok.map(|c| c.sense),
            agree: self.agree(),
            branch_offset: ok.map(|c| c.offset),
            branch_amplitude_psi_rad: ok.and_then(|c| c.orbit.amplitude.first().copied()),
            predicted_amplitude_psi_rad: ok.and_then(|c| c.predicted_amplitude_psi_rad),
            branch_orbit_stable: ok.map(|c| c.orbit.stable),
            branch_error: self.check.as_ref().err().map(ToString::to_string),
        }
    }
}

/// The sense of Hopf point `h` of `f` at equilibrium `eq` by the normal form (l₁ to its
/// rounding floor: a field without a discretisation error, such as the rigid wheel) and by the
/// branch ([`criticality_from`]).
pub fn criticality<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    settings: BranchSettings,
) -> Result<Criticality, SolveError> {
    let nf = normal_form(f, eq, h, 0)?;
    Ok(criticality_from(f, eq, h, nf, 0.0, Some(settings)))
}

/// The sense of Hopf point `h` from its normal form `nf` (l₁ known to within `l1_error`, e.g. a
/// mesh difference) and from the branch's orbit of amplitude A_ψ ≈ [`CHECK_AMPLITUDE_RAD`]
/// (component 0 is ψ for both wheels) with `check` = the branch's settings (`None`: l₁ alone);
/// a failed or skipped check orbit is reported in [`Criticality::check`].
pub fn criticality_from<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    nf: HopfNormalForm,
    l1_error: f64,
    check: Option<BranchSettings>,
) -> Criticality {
    let err = l1_error.max(nf.l1_rounding);
    let sense = Sense::of_l1(nf.l1, err);
    let check = match check {
        Some(settings) => check_orbit(f, eq, h, &nf, settings).map_err(CheckError::Failed),
        None => Err(CheckError::NotChecked),
    };
    Criticality {
        hopf: h.clone(),
        normal_form: nf,
        l1_error: err,
        sense,
        check,
    }
}

/// The orbit of amplitude A_ψ ≈ [`CHECK_AMPLITUDE_RAD`] born at `h` and the side it lies on;
/// where its parameter lies too close to the Hopf point to tell the side (a small l₁ against a
/// steep d(Re λ)/dp), the orbit of twice that amplitude (four times the offset).
fn check_orbit<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    nf: &HopfNormalForm,
    settings: BranchSettings,
) -> Result<BranchCheck, SolveError> {
    let first = check_orbit_at(f, eq, h, nf, settings.clone(), CHECK_AMPLITUDE_RAD)?;
    if first.sense != Sense::Undecided {
        return Ok(first);
    }
    match check_orbit_at(f, eq, h, nf, settings, 2.0 * CHECK_AMPLITUDE_RAD) {
        Ok(second) if second.sense != Sense::Undecided => Ok(second),
        _ => Ok(first),
    }
}

/// [`check_orbit`] at amplitude A_ψ ≈ `amplitude_psi_rad`.
fn check_orbit_at<F: Family>(
    f: &F,
    eq: &[f64],
    h: &HopfPoint,
    nf: &HopfNormalForm,
    mut settings: BranchSettings,
    amplitude_psi_rad: f64,
) -> Result<BranchCheck, SolveError> {
    let n = f.dim();
    let plane = CriticalPlane::at(f, eq, h)?;
    let per_eps = plane.amplitude(1.0, 0);
    if !(per_eps.is_finite() && per_eps > 0.0) {
        return Err(SolveError::Eval(EvalError(
            "the critical eigenvector does not move ψ".into(),
        )));
    }
    // the orbit's correction tolerance, 1e-3 of the start tolerance: its parameter then sits
    // ≥ 1e3 tolerances from the Hopf point at this amplitude
    settings.start_tol *= 0.1;
    let tol = 0.01 * settings.start_tol;
    let eps = amplitude_psi_rad / per_eps;
    let (u, _) = small_orbit_on(f, eq, h, eps, &settings)?;
    let g = f.with_param(h.param, u[n + 1])?;
    let x0: Vec<f64> = u.rows(0, n).iter().copied().collect();
    let closure = hopf_closure(f, eq);
    let shot = shoot(&g, &x0, u[n], &closure, true, &[], &settings.flow)?;
    let m = shot
        .map
        .ok_or_else(|| EvalError("no return-map Jacobian".into()))?;
    let orbit = Orbit::from_map(x0.clone(), u[n], &m, closure)?;
    let mut amplitude = vec![0.0f64; n];
    for (_, x) in orbit_samples(&g, &x0, u[n], 4, &settings.flow)? {
        for i in 0..n {
            amplitude[i] = amplitude[i].max((x[i] - eq[i]).abs());
        }
    }
    let point = BranchPoint {
        params: (0..g.param_names().len()).map(|i| g.param(i)).collect(),
        period_s: u[n],
        x0,
        amplitude,
        floquet_max_abs: orbit.floquet_max_abs(),
        unstable_multipliers: orbit.unstable_multipliers(),
        stable: orbit.stable(),
        multipliers: orbit.nontrivial_multipliers(),
    };
    let offset = point.params[h.param] - h.value;
    let sense = if offset.abs() < CHECK_MARGIN * tol {
        Sense::Undecided
    } else {
        sense_of(offset, h.re_dlambda_dp)
    };
    Ok(BranchCheck {
        predicted_amplitude_psi_rad: nf.amplitude_at(offset),
        orbit: point,
        offset,
        sense,
    })
}

/// The sense from a branch's offset p₁ − p_H and d(Re λ)/dp at the Hopf point: the equilibrium
/// is unstable on the side sign(p − p_H) = sign(d Re λ/dp).
pub fn sense_of(dp: f64, re_dlambda_dp: f64) -> Sense {
    if dp * re_dlambda_dp > 0.0 {
        Sense::Supercritical
    } else {
        Sense::Subcritical
    }
}
