//! `shimmy locus`: the rightmost roots along a line of one parameter, or the rig's roots against
//! the belt speed (Figs 5.15–5.17).

use super::args::{CliError, Point, finite, positive, req};
use crate::output::common::{PointParams, ReIm};
use crate::output::locus::{LineLocus, LocusOutput, LocusRow, RigLocus, RigLocusRow, RigRoot};
use crate::output::to_json;
use crate::stability::Region;
use crate::stability::locus::{LocusLine, RootLocus, locus_point};
use crate::stability::plane::DimensionalPlane;
use clap::{Args, ValueEnum};

/// The parameter `--vary` runs over.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Vary {
    /// Towing speed.
    #[value(name = "V")]
    V,
    /// Caster length.
    #[value(name = "L")]
    L,
    /// Damping ratio.
    #[value(name = "zeta")]
    Zeta,
    /// Relaxation length.
    #[value(name = "Sigma")]
    Sigma,
    /// Steering spring.
    #[value(name = "K")]
    K,
    /// Shimmy damper.
    #[value(name = "B")]
    B,
}

impl Vary {
    fn name(self) -> &'static str {
        match self {
            Vary::V => "V",
            Vary::L => "L",
            Vary::Zeta => "zeta",
            Vary::Sigma => "Sigma",
            Vary::K => "K",
            Vary::B => "B",
        }
    }
}

/// Most points along a locus (each a pseudospectral eigenvalue problem of ≈ 10 ms).
pub const MAX_POINTS: usize = 10_000;

/// `shimmy locus`.
#[derive(Args, Debug)]
pub struct LocusArgs {
    #[command(flatten)]
    pub point: Point,
    /// The parameter that runs from --from to --to.
    #[arg(long, value_enum)]
    pub vary: Option<Vary>,
    /// First value (with --rig: belt speed v [m/s]).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// Last value (with --rig: belt speed v [m/s]).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Points along the line (at least 2).
    #[arg(long, value_parser = positive, default_value_t = 50)]
    pub n: usize,
    /// Roots kept per point, rightmost first.
    #[arg(long, value_parser = positive, default_value_t = 6)]
    pub roots: usize,
    /// The Table 5.4 rig with added inertia J_A+ [kg m²] (5.1): its roots against the belt speed.
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub rig: Option<f64>,
    /// The rig's caster length l [m] (with --rig).
    #[arg(long = "l", value_parser = finite, allow_hyphen_values = true)]
    pub l_m: Option<f64>,
}

/// `shimmy locus`.
pub fn locus(a: &LocusArgs) -> Result<String, CliError> {
    if let Some(extra) = a.rig {
        return rig_locus(a, extra);
    }
    if a.l_m.is_some() {
        return Err(CliError(
            "--l (the rig's caster in m) needs --rig; the dimensionless caster is --L".into(),
        ));
    }
    let vary = a
        .vary
        .ok_or_else(|| CliError("missing --vary (V, L, zeta, Sigma, K, B)".into()))?;
    a.point
        .refuse(&[vary.name()], "--vary runs it from --from to --to")?;
    let p = a.point.params(false)?;
    let (from, to) = (req(a.from, "from")?, req(a.to, "to")?);
    let n = a.n.max(2);
    if n > MAX_POINTS {
        return Err(CliError(format!("--n {n}: at most {MAX_POINTS} points")));
    }
    let keep = a.roots;
    let mut rows = Vec::new();
    for k in 0..n {
        let x = from + (to - from) * k as f64 / (n - 1) as f64;
        let mut q = p;
        match vary {
            Vary::V => q.v = x,
            Vary::L => q.l = x,
            Vary::Zeta => q.zeta = x,
            Vary::Sigma => q.sigma = x,
            Vary::K => q.k = x,
            Vary::B => q.b = x,
        }
        let pt = locus_point(x, &q, keep, Region::default())
            .map_err(|e| CliError(format!("at {} = {x}: {e}", vary.name())))?;
        let mut row = LocusRow {
            unstable: pt.unstable,
            roots: pt
                .roots
                .iter()
                .map(|r| ReIm { re: r.re, im: r.im })
                .collect(),
            ..LocusRow::default()
        };
        *match vary {
            Vary::V => &mut row.v,
            Vary::L => &mut row.l,
            Vary::Zeta => &mut row.zeta,
            Vary::Sigma => &mut row.sigma,
            Vary::K => &mut row.k,
            Vary::B => &mut row.b,
        } = Some(x);
        rows.push(row);
    }
    Ok(to_json(&LocusOutput::Line(LineLocus {
        model: p.kind.name(),
        params: PointParams::of(&p),
        vary: vary.name(),
        locus: rows,
    })))
}

/// `shimmy locus --rig J_A+ --l <m> --from <m/s> --to <m/s>`: the rightmost roots of the Table 5.4
/// rig at a fixed caster length against the belt speed, as the modal tests of Figs 5.15–5.17 show
/// them: each root's real part and its frequency f = Im λ · v/(4πa) [Hz] and f/f_n = Im λ · V.
fn rig_locus(a: &LocusArgs, extra: f64) -> Result<String, CliError> {
    a.point.refuse(
        &["V", "L", "zeta", "Sigma", "K", "B", "kappa", "chi"],
        "--rig takes the rig of Table 5.4 at --l [m] and belt speeds --from … --to [m/s]",
    )?;
    if a.point.model.is_some() || a.point.preset.is_some() || a.vary.is_some() {
        return Err(CliError(
            "--rig takes no --model, --preset or --vary (the rig's model is steer, varied in v)"
                .into(),
        ));
    }
    if !(0.0..=100.0).contains(&extra) {
        return Err(CliError(format!(
            "--rig {extra}: J_A+ must be in 0..100 kg m²"
        )));
    }
    let plane = DimensionalPlane::rig(extra);
    let l = req(a.l_m, "l")?;
    let (from, to) = (req(a.from, "from")?, req(a.to, "to")?);
    if !(from > 0.0 && to > from) {
        return Err(CliError(
            "need 0 < --from < --to (belt speeds in m/s)".into(),
        ));
    }
    let n = a.n.max(2);
    if n > MAX_POINTS {
        return Err(CliError(format!("--n {n}: at most {MAX_POINTS} points")));
    }
    let omega_n = plane.omega_n_rad_per_s(l);
    let mut job = RootLocus::new(
        LocusLine::PlaneSpeed { plane, caster_m: l },
        from,
        to,
        n,
        a.roots,
        Region::default(),
    );
    let mut rows = Vec::new();
    while let Some(r) = job.step() {
        let pt = r.map_err(|(v, e)| CliError(format!("at v = {v} m/s: {e}")))?;
        let roots = pt
            .roots
            .iter()
            .map(|r| RigRoot {
                re: r.re,
                im: r.im,
                f_hz: r.f_over_fn * omega_n / (2.0 * std::f64::consts::PI),
                f_over_fn: r.f_over_fn,
            })
            .collect();
        rows.push(RigLocusRow {
            v_m_per_s: pt.x,
            unstable: pt.unstable,
            roots,
        });
    }
    Ok(to_json(&LocusOutput::Rig(RigLocus {
        rig_extra_inertia_kgm2: extra,
        l_m: l,
        omega_n_rad_per_s: omega_n,
        f_n_hz: omega_n / (2.0 * std::f64::consts::PI),
        params: PointParams::of(&plane.params_at(1.0, l)?),
        locus: rows,
    })))
}
