//! The keys of a link (the URL fragment), in one table: writing a link (`url_state::to_fragment`),
//! reading one (`url_state::from_fragment`) and the lessons' conditions (`lessons::course::Param`)
//! all go through [`LINK_KEYS`], so a key is added, renamed or given a unit in one place.
//!
//! A key is read into the state as it comes; the groups it belongs to (parameters, chart window,
//! simulation settings, nonlinear mode, sweep, orbit branches, rig chart) are checked afterwards as
//! wholes by `from_fragment`, which falls back to the defaults of a group that is not usable.

use crate::app::state::explorer_state::ExplorerState;
use crate::app::state::nonlinear_state::DiagramParam;
use crate::app::state::rig_chart::RigChart;

/// How a key's value is read and written.
#[derive(Clone, Copy)]
pub enum LinkValue {
    /// A number (flags are 0 | 1, counts whole numbers): its value in a state (`None`: the key is
    /// not written, as `rig` without the rig chart) and how a finite value from a link is applied.
    Number {
        get: fn(&ExplorerState) -> Option<f64>,
        set: fn(&mut ExplorerState, f64),
    },
    /// A word (`model`, `mode`, `diagram`): its value in a state and how a link's word is applied
    /// (`Err`: the notice for a word the key does not take).
    Word {
        get: fn(&ExplorerState) -> String,
        set: fn(&mut ExplorerState, &str) -> Result<(), String>,
    },
}

/// One key of a link.
#[derive(Clone, Copy)]
pub struct LinkKey {
    /// The name in the fragment (`V`, `zeta`, `swja`, …).
    pub name: &'static str,
    pub value: LinkValue,
    /// Whether a lesson's condition may name it ("V above 3"): the operating point's parameters and
    /// the settings a learner is asked to move.
    pub in_lessons: bool,
}

impl LinkKey {
    /// Its numeric value in `s` (none for a word, or for `rig` without the rig chart).
    pub fn number(&self, s: &ExplorerState) -> Option<f64> {
        match self.value {
            LinkValue::Number { get, .. } => get(s),
            LinkValue::Word { .. } => None,
        }
    }
}

/// The key called `name`.
pub fn link_key(name: &str) -> Option<&'static LinkKey> {
    LINK_KEYS.iter().find(|k| k.name == name)
}

/// A flag's value in a link.
fn flag(b: bool) -> Option<f64> {
    Some(f64::from(u8::from(b)))
}

/// A link's count: a whole number in 0..=1e6, else 0 (which the settings' checks reject).
fn whole_count(x: f64) -> usize {
    if x.fract() == 0.0 && (0.0..=1e6).contains(&x) {
        x as usize
    } else {
        0
    }
}

/// Shortens a user's text for a notice.
pub fn truncate(s: &str) -> String {
    s.chars().take(24).collect()
}

macro_rules! number {
    ($name:literal, $lessons:literal, |$s:ident| $get:expr, |$t:ident, $x:ident| $set:expr) => {
        LinkKey {
            name: $name,
            value: LinkValue::Number {
                get: |$s| Some(f64::from($get)),
                set: |$t, $x| $set,
            },
            in_lessons: $lessons,
        }
    };
}

macro_rules! switch {
    ($name:literal, |$s:ident| $field:expr) => {
        LinkKey {
            name: $name,
            value: LinkValue::Number {
                get: |$s| flag($field),
                set: |$s, x| $field = x != 0.0,
            },
            in_lessons: false,
        }
    };
}

fn set_mode(s: &mut ExplorerState, word: &str) -> Result<(), String> {
    match word {
        "nonlinear" => s.nonlinear_mode = true,
        "linear" => s.nonlinear_mode = false,
        _ => {
            return Err(format!(
                "mode = `{}` is neither `linear` nor `nonlinear`: kept {}",
                truncate(word),
                mode_word(s)
            ));
        }
    }
    Ok(())
}

fn mode_word(s: &ExplorerState) -> String {
    if s.nonlinear_mode {
        "nonlinear"
    } else {
        "linear"
    }
    .into()
}

fn set_diagram(s: &mut ExplorerState, word: &str) -> Result<(), String> {
    match DiagramParam::parse(word) {
        Some(d) => {
            s.nonlinear.diagram = d;
            Ok(())
        }
        None => Err(format!(
            "diagram = `{}` is not v, l or bl: kept {}",
            truncate(word),
            s.nonlinear.diagram.name()
        )),
    }
}

fn set_surface_third(s: &mut ExplorerState, word: &str) -> Result<(), String> {
    match crate::stability::surface::ThirdParam::parse(word) {
        Some(t) => {
            s.surface.third = t;
            Ok(())
        }
        None => Err(format!(
            "surfp = `{}` is not zeta, Sigma, K, B or kappa: kept {}",
            truncate(word),
            s.surface.third.name()
        )),
    }
}

/// Every key, in the order a link writes them.
pub const LINK_KEYS: &[LinkKey] = &[
    LinkKey {
        name: "model",
        value: LinkValue::Word {
            get: |s| s.params.kind.name().into(),
            // applied before every other key, as it resets the state to the model's defaults
            // (`url_state::from_fragment` does that)
            set: |_, _| Ok(()),
        },
        in_lessons: false,
    },
    // the model's dimensionless parameters; (V, L) is the operating point
    number!("V", true, |s| s.params.v, |s, x| s.params.v = x),
    number!("L", true, |s| s.params.l, |s, x| s.params.l = x),
    number!("zeta", true, |s| s.params.zeta, |s, x| s.params.zeta = x),
    number!("Sigma", true, |s| s.params.sigma, |s, x| s.params.sigma = x),
    number!("K", true, |s| s.params.k, |s, x| s.params.k = x),
    number!("B", true, |s| s.params.b, |s, x| s.params.b = x),
    number!("kappa", true, |s| s.params.kappa, |s, x| s.params.kappa = x),
    number!("chi", true, |s| s.params.chi, |s, x| s.params.chi = x),
    // the chart window
    number!("Vmin", false, |s| s.window.v.0, |s, x| s.window.v.0 = x),
    number!("Vmax", false, |s| s.window.v.1, |s, x| s.window.v.1 = x),
    number!("Lmin", false, |s| s.window.l.0, |s, x| s.window.l.0 = x),
    number!("Lmax", false, |s| s.window.l.1, |s, x| s.window.l.1 = x),
    // the live simulation
    number!("speed", true, |s| s.sim.speed, |s, x| s.sim.speed = x),
    switch!("sliding", |s| s.sim.sliding),
    switch!("coupled", |s| s.sim.coupled),
    number!("Fz", false, |s| s.sim.normal_load_n, |s, x| s
        .sim
        .normal_load_n =
        x),
    number!("mus", false, |s| s.sim.mu_static, |s, x| s.sim.mu_static =
        x),
    number!("mud", false, |s| s.sim.mu_dynamic, |s, x| s
        .sim
        .mu_dynamic =
        x),
    number!("kick", true, |s| s.sim.kick_rad_per_s, |s, x| s
        .sim
        .kick_rad_per_s =
        x),
    number!("wn", false, |s| s.sim.omega_n_rad_per_s, |s, x| s
        .sim
        .omega_n_rad_per_s =
        x),
    number!("a", false, |s| s.sim.half_contact_m, |s, x| s
        .sim
        .half_contact_m =
        x),
    number!("ktyre", false, |s| s.sim.stiffness_n_per_m2, |s, x| s
        .sim
        .stiffness_n_per_m2 =
        x),
    number!("mesh", false, |s| s.sim.mesh as f64, |s, x| s.sim.mesh =
        whole_count(x)),
    number!("tilt", false, |s| s.sim.tilt_deg, |s, x| s.sim.tilt_deg = x),
    number!("exag", false, |s| s.sim.exaggeration, |s, x| s
        .sim
        .exaggeration =
        x),
    switch!("waterfall", |s| s.sim.waterfall),
    switch!("dim", |s| s.dimensional_axes),
    // the rig's (v, l) chart: its added inertia J_A+ [kg m²]; absent without the rig chart
    LinkKey {
        name: "rig",
        value: LinkValue::Number {
            get: |s| s.rig_chart.map(|r| r.extra_inertia_kgm2),
            set: |s, x| s.rig_chart = Some(RigChart::fig_5_10(x)),
        },
        in_lessons: true,
    },
    // the rigid wheel's nonlinear mode
    LinkKey {
        name: "mode",
        value: LinkValue::Word {
            get: mode_word,
            set: set_mode,
        },
        in_lessons: false,
    },
    number!("bl", true, |s| s.nonlinear.bl_ns_per_m, |s, x| s
        .nonlinear
        .bl_ns_per_m =
        x),
    number!("nlv", true, |s| s.nonlinear.v_m_per_s, |s, x| s
        .nonlinear
        .v_m_per_s =
        x),
    number!("nll", true, |s| s.nonlinear.l_m, |s, x| s.nonlinear.l_m = x),
    LinkKey {
        name: "diagram",
        value: LinkValue::Word {
            get: |s| s.nonlinear.diagram.name().into(),
            set: set_diagram,
        },
        in_lessons: false,
    },
    number!("psi0", true, |s| s.nonlinear.psi0_rad, |s, x| s
        .nonlinear
        .psi0_rad =
        x),
    // the tyre's speed sweep of Fig 5.23 and its orbit branches
    switch!("sweep", |s| s.tyre_sweep_on),
    number!("swl", false, |s| s.tyre_sweep.caster_m, |s, x| s
        .tyre_sweep
        .caster_m =
        x),
    number!(
        "swja",
        false,
        |s| s.tyre_sweep.extra_inertia_kgm2,
        |s, x| s.tyre_sweep.extra_inertia_kgm2 = x
    ),
    number!("swfrom", false, |s| s.tyre_sweep.from_m_per_s, |s, x| s
        .tyre_sweep
        .from_m_per_s =
        x),
    number!("swto", false, |s| s.tyre_sweep.to_m_per_s, |s, x| s
        .tyre_sweep
        .to_m_per_s =
        x),
    number!("swn", false, |s| s.tyre_sweep.speeds as f64, |s, x| s
        .tyre_sweep
        .speeds =
        whole_count(x)),
    switch!("swslide", |s| s.tyre_sweep.sliding),
    switch!("swedge", |s| s.tyre_sweep.unstable_branch),
    switch!("swbr", |s| s.tyre_branches.on),
    number!("swbm", false, |s| s.tyre_branches.mesh as f64, |s, x| s
        .tyre_branches
        .mesh =
        whole_count(x)),
    // the Hopf boundaries' senses on the chart, and the bistable zones
    switch!("senses", |s| s.senses_on),
    switch!("zones", |s| s.zones_on),
    number!("cells", false, |s| s.chart_cells as f64, |s, x| s
        .chart_cells =
        x as usize),
    // the boundary surfaces' 3-D view (issue 22): on, third axis, its range and slices, the
    // rig's parameter surfaces
    switch!("surf", |s| s.surface.on),
    LinkKey {
        name: "surfp",
        value: LinkValue::Word {
            get: |s| s.surface.third.name().into(),
            set: set_surface_third,
        },
        in_lessons: false,
    },
    number!("surffrom", false, |s| s.surface.from, |s, x| s
        .surface
        .from = x),
    number!("surfto", false, |s| s.surface.to, |s, x| s.surface.to = x),
    number!("surfn", false, |s| s.surface.slices as f64, |s, x| s
        .surface
        .slices =
        whole_count(x)),
    switch!("surfrig", |s| s.surface.rig),
];
