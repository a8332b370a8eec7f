//! The tyre's flags shared by `simulate`, `cycles`, `criticality` and `sweep`, and the
//! configurations they build (a Table 4.2 point, the rig of Table 5.4).

use super::args::{CliError, ModelArg, finite};
use crate::model::TyreDimensional;
use crate::model::presets::Presets;
use crate::sim::tyre::{ContactModel, TailTransport, TyreSimConfig};
use clap::{Args, ValueEnum};

/// `--tails`: how ẋ is read in the tail damping terms (see README, open choices of the seed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum TailsArg {
    /// ẋ of (4.4) at the edge (default).
    #[default]
    Edge,
    /// The rim speed.
    Rim,
    /// (4.4) with the tail's own q.
    Local,
    /// −v.
    Straight,
}

/// The dimensional tyre's parameters a command line may set over a preset (SI): `--a --k --b
/// --sigma --JA --kt --bt`, shared by `simulate`, `cycles`, `criticality` and `sweep`.
#[derive(Args, Debug, Clone, Copy, Default)]
pub struct TyreOverrides {
    /// Tyres: half contact length a [m].
    #[arg(long = "a", value_parser = finite, allow_hyphen_values = true)]
    pub a: Option<f64>,
    /// Tyres: stiffness k [N/m²].
    #[arg(long = "k", value_parser = finite, allow_hyphen_values = true)]
    pub k: Option<f64>,
    /// Tyres: damping b [N s/m²].
    #[arg(long = "b", value_parser = finite, allow_hyphen_values = true)]
    pub b: Option<f64>,
    /// Tyres: relaxation length σ [m].
    #[arg(long = "sigma", value_parser = finite, allow_hyphen_values = true)]
    pub sigma: Option<f64>,
    /// Tyres: J_A [kg m²].
    #[arg(long = "JA", value_parser = finite, allow_hyphen_values = true)]
    pub ja: Option<f64>,
    /// Tyres: steering spring k_t [N m/rad].
    #[arg(long = "kt", value_parser = finite, allow_hyphen_values = true)]
    pub kt: Option<f64>,
    /// Tyres: shimmy damper b_t [N m s/rad].
    #[arg(long = "bt", value_parser = finite, allow_hyphen_values = true)]
    pub bt: Option<f64>,
}

impl TyreOverrides {
    /// The flags given, by name.
    pub fn given(&self) -> [(&'static str, Option<f64>); 7] {
        [
            ("a", self.a),
            ("k", self.k),
            ("b", self.b),
            ("sigma", self.sigma),
            ("JA", self.ja),
            ("kt", self.kt),
            ("bt", self.bt),
        ]
    }

    /// `t` with the given values set.
    pub fn apply(&self, t: &mut TyreDimensional) {
        for (given, slot) in [
            (self.a, &mut t.half_contact_m as &mut f64),
            (self.k, &mut t.stiffness_n_per_m2),
            (self.b, &mut t.damping_ns_per_m2),
            (self.sigma, &mut t.relaxation_m),
            (self.ja, &mut t.inertia_kgm2),
            (self.kt, &mut t.torsional_stiffness_nm_per_rad),
            (self.bt, &mut t.torsional_damping_nms_per_rad),
        ] {
            if let Some(x) = given {
                *slot = x;
            }
        }
    }
}

/// The tyre's flags besides --model --preset --v --l (SI; override the preset).
#[derive(Args, Debug, Clone, Default)]
pub struct TyreFlags {
    #[command(flatten)]
    pub set: TyreOverrides,
    /// Tyres: mesh intervals of the patch (even, 4..4000; the simulation's default 100).
    #[arg(long)]
    pub mesh: Option<usize>,
    /// Tyres: tail transport reading (default edge).
    #[arg(long, value_enum)]
    pub tails: Option<TailsArg>,
}

/// The pure-rolling configuration: `preset` (Table 4.2 A–K, Table 5.5, Q; default A), then the
/// flags; the string model (steer: the string with k_t, b_t).
pub fn tyre_point(
    model: ModelArg,
    preset: Option<&str>,
    v: Option<f64>,
    l: Option<f64>,
    fl: &TyreFlags,
) -> Result<TyreSimConfig, CliError> {
    if !matches!(model, ModelArg::String | ModelArg::Steer) {
        return Err(CliError(format!(
            "the tyre's periodic orbits are computed for --model string|steer (not {model:?})"
        )));
    }
    let name = preset.unwrap_or("A");
    let p = Presets::get()
        .tyre(name)
        .ok_or_else(|| CliError(format!("unknown --preset `{name}` (A–K, M1–M4, S1–S4, Q)")))?;
    let mut t: TyreDimensional = p.tyre;
    t.speed_m_per_s = v.unwrap_or(t.speed_m_per_s);
    t.caster_m = l.unwrap_or(t.caster_m);
    fl.set.apply(&mut t);
    let mut cfg = TyreSimConfig::new(t);
    cfg.contact = ContactModel::String;
    if let Some(m) = fl.mesh {
        cfg.mesh = m;
    }
    if let Some(tl) = fl.tails {
        cfg.tails = match tl {
            TailsArg::Rim => TailTransport::Rim,
            TailsArg::Local => TailTransport::TailLocal,
            TailsArg::Edge => TailTransport::Edge,
            TailsArg::Straight => TailTransport::Straight,
        };
    }
    cfg.validate().map_err(|e| CliError(e.0))?;
    Ok(cfg)
}

/// The rig's configuration (Table 5.4 with J_A(l) of (5.1), the steering model) when `name` is
/// `rig` or one of its points (M1–M4, S1–S4, Q): at speed `v`, caster `l` (the point's if not
/// given; required for `rig`), added inertia `ja_plus` (the point's if not given, 0 for `rig`),
/// then the tyre flags; `None` for any other preset. Shared by `sweep` and `cycles`.
pub fn rig_config(
    name: &str,
    v: f64,
    l: Option<f64>,
    ja_plus: Option<f64>,
    fl: &TyreFlags,
) -> Result<Option<TyreSimConfig>, CliError> {
    let ps = Presets::get();
    let rig_point = ps
        .rig_points
        .iter()
        .find(|p| p.name.eq_ignore_ascii_case(name));
    let is_rig = name.eq_ignore_ascii_case("rig") || rig_point.is_some();
    if !is_rig {
        if ja_plus.is_some() {
            return Err(CliError(
                "--JA-plus belongs to the rig (--preset rig, M1–M4, S1–S4, Q)".into(),
            ));
        }
        return Ok(None);
    }
    if ja_plus.is_some() && fl.set.ja.is_some() {
        return Err(CliError(
            "give either --JA-plus (the rig's added inertia, J_A from (5.1)) or --JA, not both"
                .into(),
        ));
    }
    let l = match (l, rig_point) {
        (Some(l), _) => l,
        (None, Some(p)) => p.tyre.caster_m,
        (None, None) => {
            return Err(CliError(
                "--preset rig needs --l (caster length [m])".into(),
            ));
        }
    };
    let extra = ja_plus
        .or_else(|| rig_point.map(|p| ps.rig.extra_inertia_kgm2(&p.tyre)))
        .unwrap_or(0.0);
    let mut t = ps.rig.tyre(v, l, extra);
    fl.set.apply(&mut t);
    let mut cfg = tyre_point(ModelArg::Steer, Some("M1"), Some(v), Some(l), fl)?;
    cfg.tyre = t;
    cfg.validate().map_err(|e| CliError(e.0))?;
    Ok(Some(cfg))
}
