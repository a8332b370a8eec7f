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
