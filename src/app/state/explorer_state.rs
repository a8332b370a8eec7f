//! The persisted state of the explorer.

use crate::app::state::nonlinear_state::NonlinearSettings;
pub use crate::app::state::rig_chart::RigChart;
use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::model::presets::TABLE_4_1;
use crate::model::{ModelKind, ModelParams};
use serde::{Deserialize, Serialize};

/// What a stability chart depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ChartKey {
    /// A (V, L) chart: the parameters other than V, L and the window.
    Dimensionless(ModelParams, ChartWindow),
    /// The rig's (v, l) chart.
    Rig(RigChart),
}

/// The (V, L) window of a stability chart.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChartWindow {
    /// V range.
    pub v: (f64, f64),
    /// L range.
    pub l: (f64, f64),
}

impl ChartWindow {
    /// The seed's figure window for each model: Fig 3.2(a) rigid, Fig 4.4/4.6 brush, Fig 4.10 strings.
    pub fn default_for(kind: ModelKind) -> Self {
        match kind {
            ModelKind::Rigid => ChartWindow {
                v: (0.0, 25.0),
                l: (0.0, 5.0),
            },
            ModelKind::Brush => ChartWindow {
                v: (0.0, 0.6),
                l: (-1.0, 4.0),
            },
            ModelKind::String | ModelKind::Steer => ChartWindow {
                v: (0.0, 0.5),
                l: (0.0, 6.0),
            },
        }
    }
}

/// Everything the user set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplorerState {
    /// The model and its dimensionless parameters; (V, L) is the operating point.
    pub params: ModelParams,
    /// The chart window of the current model.
    pub window: ChartWindow,
    /// Label regions with their unstable-root count.
    pub show_counts: bool,
    /// Dark theme.
    #[serde(default)]
    pub dark: bool,
    /// Large fonts for a classroom projector.
    #[serde(default)]
    pub projector: bool,
    /// The live simulation's settings.
    #[serde(default)]
    pub sim: SimSettings,
    /// Chart axes in dimensional units (v [m/s], l [mm]).
    #[serde(default)]
    pub dimensional_axes: bool,
    /// The rig's (v, l) chart in place of the (V, L) one (tyre models only).
    #[serde(default)]
    pub rig_chart: Option<RigChart>,
    /// The rigid wheel's nonlinear mode (the trolley's Fig 3.8 chart, bifurcation diagram, phase
    /// space) in place of the stability chart and the simulation panel.
    #[serde(default)]
    pub nonlinear_mode: bool,
    /// The nonlinear mode's settings.
    #[serde(default)]
    pub nonlinear: NonlinearSettings,
    /// The tyre's speed-sweep panel (Fig 5.23c–d) beside the chart (tyre models only).
    #[serde(default)]
    pub tyre_sweep_on: bool,
    /// The speed sweep's settings.
    #[serde(default)]
    pub tyre_sweep: TyreSweepSettings,
    /// The senses of the Hopf boundaries (solid supercritical, dashed subcritical) and the
    /// bistable zones on the chart of a tyre model.
    #[serde(default)]
    pub senses_on: bool,
    /// With the senses, the bistable zones too (each subcritical point's branch followed to its
    /// folds: slow, 1–18 s per point).
    #[serde(default)]
    pub zones_on: bool,
    /// The pure-rolling orbit branches drawn in the sweep's amplitude diagram.
    #[serde(default)]
    pub tyre_branches: crate::app::state::tyre_sweep_state::TyreBranchSettings,
    /// Cells a side of the chart's finest refinement (one of [`CHART_CELLS`]).
    #[serde(default = "default_chart_cells")]
    pub chart_cells: usize,
    /// The boundary surfaces' 3-D view over (V, L, p) (Figs 4.5, 5.8) in the root locus's place.
    #[serde(default)]
    pub surface: crate::app::state::surface_state::SurfaceSettings,
}

/// The chart's finest refinements offered (cells a side): the default, and finer ones for a
/// close look or a print (the pool's workers count them).
pub const CHART_CELLS: [usize; 4] = [300, 400, 600, 800];

fn default_chart_cells() -> usize {
    CHART_CELLS[0]
}

/// Settings of the live simulation (persisted with the state).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SimSettings {
    /// Simulated seconds per wall second.
    pub speed: f64,
    /// Partial sliding (sec. 4.9) on.
    pub sliding: bool,
    /// Coupled sliding integration instead of the seed's fast/slow split.
    pub coupled: bool,
    /// Normal load F_z [N].
    pub normal_load_n: f64,
    /// µ_s.
    pub mu_static: f64,
    /// µ_d.
    pub mu_dynamic: f64,
    /// ψ̇ at the start and the size of a kick [rad/s] (the seed: −2).
    pub kick_rad_per_s: f64,
    /// Drawing exaggeration of q in the tyre view.
    pub exaggeration: f64,
    /// Mesh intervals on the patch.
    pub mesh: usize,
    /// ω_n of the simulated tyre [rad/s] (Table 4.1: 4π; the rig of Table 5.4 has its own).
    pub omega_n_rad_per_s: f64,
    /// Half contact length a of the simulated tyre [m] (Table 4.1: 0.0395).
    pub half_contact_m: f64,
    /// Lateral stiffness k of the simulated tyre [N/m²] (Table 4.1: 62600).
    pub stiffness_n_per_m2: f64,
    /// Show the waterfall of a_t instead of its spectrum.
    pub waterfall: bool,
    /// Show the force density p(x) instead of the contact line q*(x).
    pub force_plot: bool,
    /// Camera tilt of the tyre view [deg] (0: from above).
    pub tilt_deg: f64,
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            speed: 1.0,
            sliding: false,
            coupled: false,
            normal_load_n: 200.0,
            mu_static: 1.0,
            mu_dynamic: 0.7,
            kick_rad_per_s: -2.0,
            exaggeration: 1.0,
            mesh: 100,
            omega_n_rad_per_s: TABLE_4_1.omega_n_rad_per_s,
            half_contact_m: TABLE_4_1.half_contact_m,
            stiffness_n_per_m2: TABLE_4_1.stiffness_n_per_m2,
            waterfall: false,
            force_plot: false,
            tilt_deg: 0.0,
        }
    }
}

impl SimSettings {
    /// The simulated tyre back to Table 4.1's half contact length a, stiffness k and ω_n.
    pub fn use_table_4_1_tyre(&mut self) {
        self.half_contact_m = TABLE_4_1.half_contact_m;
        self.stiffness_n_per_m2 = TABLE_4_1.stiffness_n_per_m2;
        self.omega_n_rad_per_s = TABLE_4_1.omega_n_rad_per_s;
    }

    /// The settings a restart depends on (speed and drawing do not restart the run).
    pub fn physics_key(&self) -> SimSettings {
        SimSettings {
            speed: 0.0,
            exaggeration: 0.0,
            waterfall: false,
            force_plot: false,
            tilt_deg: 0.0,
            ..*self
        }
    }
}

impl Default for ExplorerState {
    fn default() -> Self {
        ExplorerState::for_model(ModelKind::String)
    }
}

impl ExplorerState {
    /// Defaults for a model.
    pub fn for_model(kind: ModelKind) -> Self {
        ExplorerState {
            params: ModelParams::new(kind),
            window: ChartWindow::default_for(kind),
            show_counts: true,
            dark: false,
            projector: false,
            sim: SimSettings::default(),
            dimensional_axes: false,
            rig_chart: None,
            nonlinear_mode: false,
            nonlinear: NonlinearSettings::default(),
            tyre_sweep_on: false,
            tyre_sweep: TyreSweepSettings::default(),
            senses_on: false,
            zones_on: false,
            tyre_branches: Default::default(),
            chart_cells: default_chart_cells(),
            surface: Default::default(),
        }
    }

    /// Switches model, keeping ζ.
    pub fn set_model(&mut self, kind: ModelKind) {
        if kind != self.params.kind {
            let zeta = self.params.zeta;
            *self = ExplorerState {
                show_counts: self.show_counts,
                dark: self.dark,
                projector: self.projector,
                sim: self.sim,
                dimensional_axes: self.dimensional_axes,
                nonlinear_mode: self.nonlinear_mode,
                nonlinear: self.nonlinear,
                tyre_sweep_on: self.tyre_sweep_on,
                tyre_sweep: self.tyre_sweep,
                senses_on: self.senses_on,
                zones_on: self.zones_on,
                tyre_branches: self.tyre_branches,
                chart_cells: self.chart_cells,
                surface: self.surface.clone(),
                ..ExplorerState::for_model(kind)
            };
            self.params.zeta = zeta;
            // the surfaces keep their axis where the new model reads it, else take ζ's
            let s = &mut self.surface;
            if !s.third.is_read_by(kind) {
                *s = crate::app::state::surface_state::SurfaceSettings {
                    on: s.on,
                    ..Default::default()
                };
            }
            s.rig &= kind == ModelKind::Steer;
        }
    }

    /// (v per V [m/s], l per L [m]) of the dimensional axes: the simulated tyre (a = 39.5 mm, the
    /// simulation's ω_n) or the Table 3.1 trolley.
    pub fn dimensional_scale(&self) -> (f64, f64) {
        if self.params.kind.is_tyre() {
            let a = self.sim.half_contact_m;
            (2.0 * a * self.sim.omega_n_rad_per_s, a)
        } else {
            let t = crate::model::presets::Presets::get().trolley;
            (t.omega_n_rad_per_s() * t.caster_cg_m, t.caster_cg_m)
        }
    }

    /// Whether the tyre's nonlinear picture (sweep panel or senses) is asked for and applies (a
    /// tyre model in the linear explorer).
    pub fn tyre_nonlinear(&self) -> bool {
        (self.tyre_sweep_on || self.senses_on) && self.params.kind.is_tyre() && !self.nonlinear_mode
    }

    /// The rig chart shown, if any (it needs a tyre model).
    pub fn rig_chart(&self) -> Option<RigChart> {
        self.rig_chart.filter(|_| self.params.kind.is_tyre())
    }

    /// What the chart depends on (V and L are the chart's axes, not inputs; the rig chart depends
    /// on J_A+ and its window only).
    pub fn chart_key(&self) -> ChartKey {
        match self.rig_chart() {
            Some(r) => ChartKey::Rig(r),
            None => ChartKey::Dimensionless(self.params.at(1.0, 1.0), self.window),
        }
    }

    /// The operating point in the rig chart's (v [m/s], l [m]): the simulated tyre's v = 2aω_nV,
    /// l = aL (a rig preset or a click on the rig chart sets a and ω_n to the rig's).
    pub fn point_m(&self) -> (f64, f64) {
        let a = self.sim.half_contact_m;
        (
            2.0 * a * self.sim.omega_n_rad_per_s * self.params.v,
            a * self.params.l,
        )
    }

    /// Puts the operating point on the rig at (v, l): its dimensionless point (5.1), (4.76)–(4.78)
    /// and the simulated tyre's a, k and ω_n(l). Returns false (nothing changed) where the rig
    /// rejects the point.
    pub fn set_rig_point(&mut self, rig: &RigChart, speed_m_per_s: f64, caster_m: f64) -> bool {
        let plane = rig.plane();
        let (Ok(p), Some(t)) = (
            plane.params_at(speed_m_per_s, caster_m),
            plane.tyre_at(speed_m_per_s, caster_m),
        ) else {
            return false;
        };
        self.params = p;
        self.sim.half_contact_m = t.half_contact_m;
        self.sim.stiffness_n_per_m2 = t.stiffness_n_per_m2;
        self.sim.omega_n_rad_per_s = plane.omega_n_rad_per_s(caster_m);
        // the sliders' (V, L) ranges cover the rig window at this ω_n
        let per_v = 1.0 / (2.0 * t.half_contact_m * self.sim.omega_n_rad_per_s);
        self.window = ChartWindow {
            v: (rig.v_m_per_s.0 * per_v, rig.v_m_per_s.1 * per_v),
            l: (rig.l_m.0 / t.half_contact_m, rig.l_m.1 / t.half_contact_m),
        };
        true
    }

    /// Shows the rig chart `rig` with the operating point put on the rig at (v, l) (see
    /// [`Self::set_rig_point`]); nothing changes where the rig rejects the point.
    pub fn show_rig_chart(&mut self, rig: RigChart, speed_m_per_s: f64, caster_m: f64) -> bool {
        if !self.set_rig_point(&rig, speed_m_per_s, caster_m) {
            return false;
        }
        self.rig_chart = Some(rig);
        true
    }
}
