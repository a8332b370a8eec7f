//! The rigid wheel's point and the flags of `shimmy cycles` (both models).

use super::args::{CliError, ModelArg, finite, positive};
use crate::model::TrolleyDimensional;
use crate::orbit::trolley;
use clap::{Args, ValueEnum};

/// The rigid wheel's point in SI units: Table 3.1 with the inferred k_l = 100 N/m and the
/// χ-consistent J_wy, `--preset B3.8` (point B of Fig 3.8: v = 3 m/s, l = 0.1 m, b_l = 0.5 N s/m),
/// then the flags.
#[derive(Args, Debug, Clone)]
pub struct TrolleyPoint {
    /// The model: rigid (ch. 3), or the tyre's string | steer (pure rolling, the contact line
    /// meshed; brush has no orbit layer).
    #[arg(long, value_enum, default_value = "rigid")]
    pub model: ModelArg,
    /// B3.8 (point B of Fig 3.8); the tyre's A..K (Table 4.2), rig, M1..M4, S1..S4, Q.
    #[arg(long)]
    pub preset: Option<String>,
    /// Towing speed v [m/s].
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub v: Option<f64>,
    /// Caster length l [m].
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub l: Option<f64>,
    /// Lateral damping of the king pin b_l [N s/m].
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub bl: Option<f64>,
    /// Lateral stiffness of the king pin k_l [N/m] (inferred 100; the seed does not print it).
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub kl: Option<f64>,
}

impl TrolleyPoint {
    /// The trolley it describes.
    pub fn trolley(&self) -> Result<TrolleyDimensional, CliError> {
        if self.model != ModelArg::Rigid {
            return Err(CliError(format!(
                "periodic orbits are computed for --model rigid only so far (not {:?}): the tyre's come with the contact-line vector field",
                self.model
            )));
        }
        rigid_point(self.preset.as_deref(), self.v, self.l, self.bl, self.kl)
    }
}

/// Table 3.1 with k_l = 100 N/m and the χ-consistent J_wy; `B3.8` sets point B of Fig 3.8; the
/// flags (SI) override.
pub fn rigid_point(
    preset: Option<&str>,
    v: Option<f64>,
    l: Option<f64>,
    bl: Option<f64>,
    kl: Option<f64>,
) -> Result<TrolleyDimensional, CliError> {
    let mut t = trolley::trolley(3.0, 0.1, 0.5, 100.0);
    let base = crate::model::presets::Presets::get().trolley;
    match preset {
        None => {
            t.speed_m_per_s = base.speed_m_per_s;
            t.caster_m = base.caster_m;
            t.lateral_damping_ns_per_m = base.lateral_damping_ns_per_m;
        }
        Some(p) if p.eq_ignore_ascii_case("B3.8") => {}
        Some(p) => {
            return Err(CliError(format!(
                "unknown rigid-wheel --preset `{p}` (B3.8)"
            )));
        }
    }
    for (given, slot) in [
        (v, &mut t.speed_m_per_s as &mut f64),
        (l, &mut t.caster_m),
        (bl, &mut t.lateral_damping_ns_per_m),
        (kl, &mut t.lateral_stiffness_n_per_m),
    ] {
        if let Some(x) = given {
            *slot = x;
        }
    }
    crate::orbit::rigid::RigidFamily::new(t).map_err(|e| CliError(e.0))?;
    Ok(t)
}

/// The parameter of `--continue`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ContinueArg {
    /// Towing speed v [m/s].
    V,
    /// Caster length l [m].
    L,
    /// Lateral damping b_l [N s/m].
    Bl,
}

/// `shimmy cycles`.
#[derive(Args, Debug)]
pub struct CyclesArgs {
    #[command(flatten)]
    pub point: TrolleyPoint,
    /// Continue the branches in this parameter instead of listing the orbits at the point.
    #[arg(long = "continue", value_enum)]
    pub continue_in: Option<ContinueArg>,
    /// Start of the continuation window.
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// End of the continuation window.
    #[arg(long, value_parser = finite, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Point bound per branch (≤ 5000).
    #[arg(long, value_parser = positive, default_value_t = 400)]
    pub n: usize,
    /// The tyre's flags (with --model string|steer).
    #[command(flatten)]
    pub tyre: super::tyre_args::TyreFlags,
    /// Tyres: partial sliding (with --continue v: the sliding orbits' branch, shot through the
    /// simulation, from the cycle it settles on at --v or the window's middle).
    #[command(flatten)]
    pub friction: super::simulate::FrictionFlags,
    /// Tyres: the rig's added inertia J_A+ [kg m²] of (5.1) (with --preset rig, M1–M4, S1–S4, Q;
    /// default: the point's, 0 for `rig`).
    #[arg(long = "JA-plus", value_parser = finite, allow_hyphen_values = true)]
    pub ja_plus: Option<f64>,
}
