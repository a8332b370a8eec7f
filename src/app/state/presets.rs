//! What a preset button does to the state (the buttons are `widgets/presets_ui.rs`): a point of
//! the seed with its chart window, or Fig 5.23's whole set.

use crate::app::state::explorer_state::{ChartWindow, ExplorerState, RigChart};
use crate::app::state::tyre_sweep_state::TyreSweepSettings;
use crate::model::ModelParams;

/// Fig 5.23's whole set (sec. 5.3.5): the rig chart at J_A+ = 3.17 kg m² with the operating point
/// at l = 0.300 m, v = 0.5 m/s (inside the upper island, where straight rolling is linearly
/// unstable), the live simulation with the rig's friction and the seed's kick −0.1 rad/s at mesh
/// 100, the speed sweep of panels (c)–(d) with its unstable branch, and the senses. False where
/// the rig rejects the point (it does not).
pub fn apply_fig_5_23(state: &mut ExplorerState) -> bool {
    let sweep = TyreSweepSettings::default();
    if !state.show_rig_chart(
        RigChart::fig_5_10(sweep.extra_inertia_kgm2),
        0.5,
        sweep.caster_m,
    ) {
        return false;
    }
    let f = crate::sim::tyre::Friction::rig();
    let m = &mut state.sim;
    m.sliding = true;
    m.coupled = false;
    m.normal_load_n = f.normal_load_n;
    m.mu_static = f.mu_static;
    m.mu_dynamic = f.mu_dynamic;
    m.kick_rad_per_s = -0.1;
    m.mesh = TyreSweepSettings::MESH;
    state.nonlinear_mode = false;
    state.tyre_sweep = sweep;
    state.tyre_sweep_on = true;
    state.senses_on = true;
    true
}

/// Sets the point and the (V, L) window (leaving the rig chart); the simulated tyre goes back to
/// Table 4.1's a, k, ω_n.
pub fn apply_point(state: &mut ExplorerState, p: ModelParams, window: ChartWindow) {
    state.params = p;
    state.window = window;
    state.rig_chart = None;
    state.sim.use_table_4_1_tyre();
}

/// A figure's boundary surfaces: the point `p` in the (V, L) window, the surfaces on (with the
/// rig's parameter surfaces if `rig`), the other analyses off.
fn apply_surfaces(state: &mut ExplorerState, p: ModelParams, window: ChartWindow, rig: bool) {
    apply_point(state, p, window);
    state.nonlinear_mode = false;
    state.tyre_sweep_on = false;
    state.senses_on = false;
    state.surface = crate::app::state::surface_state::SurfaceSettings {
        on: true,
        rig,
        ..Default::default()
    };
}

/// Fig 4.5 (sec. 4.5): the brush tyre's Hopf surfaces over V 0–0.3, L 0–5, ζ 0–0.1 in 41 slices,
/// the operating point at V = 0.1, L = 2, ζ = 0.05 (the slice plane; Fig 4.6's charts are such
/// slices).
pub fn apply_fig_4_5(state: &mut ExplorerState) {
    let mut p = ModelParams::new(crate::model::ModelKind::Brush);
    (p.v, p.l, p.zeta) = (0.1, 2.0, 0.05);
    let window = ChartWindow {
        v: (0.0, 0.3),
        l: (0.0, 5.0),
    };
    apply_surfaces(state, p, window, false);
}

/// Fig 5.8 (sec. 5.3): the string with steering at the rig's Σ, K, B (Table 5.4) over V 0–8,
/// L 0–8, ζ 0–0.1, with the rig's parameter surfaces for J_A+ = 0, 0.25, 1, 3 kg m² and their
/// intersections (the boundaries of Fig 5.9's charts); the point at V = 2, L = 4, ζ = 0.02.
pub fn apply_fig_5_8(state: &mut ExplorerState) {
    let rig = crate::stability::surface::RigSurfaceSpec::fig_5_9(
        &crate::app::state::surface_state::SurfaceSettings::RIG_EXTRA_INERTIAS_KGM2,
    );
    let mut p = rig.base();
    (p.v, p.l, p.zeta) = (2.0, 4.0, 0.02);
    let window = ChartWindow {
        v: (0.0, 8.0),
        l: (0.0, 8.0),
    };
    apply_surfaces(state, p, window, true);
}
