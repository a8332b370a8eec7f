//! The parameter panel: model choice and one slider per dimensionless parameter.

use super::state::ExplorerState;
use crate::model::ModelKind;

/// One slider row; returns true when the value changed.
fn param_slider(
    ui: &mut egui::Ui,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    label: &str,
    tip: &str,
    log: bool,
) -> bool {
    let r = ui
        .add(
            egui::Slider::new(value, range)
                .text(label)
                .logarithmic(log)
                .clamping(egui::SliderClamping::Never),
        )
        .on_hover_text(tip);
    r.changed()
}

/// The panel. Returns true when anything changed.
pub fn params_ui(ui: &mut egui::Ui, state: &mut ExplorerState) -> bool {
    let mut changed = false;
    ui.heading("Model");
    let mut kind = state.params.kind;
    egui::ComboBox::from_id_salt("model")
        .selected_text(kind.label())
        .width(ui.available_width() - 8.0)
        .show_ui(ui, |ui| {
            for k in ModelKind::ALL {
                ui.selectable_value(&mut kind, k, k.label());
            }
        });
    if kind != state.params.kind {
        state.set_model(kind);
        changed = true;
    }
    ui.separator();
    ui.heading("Parameters");
    let w = state.window;
    let p = &mut state.params;
    let (v_tip, l_tip, z_tip) = match p.kind {
        ModelKind::Rigid => (
            "Towing speed V = v/(ω_n l_c) (3.20)",
            "Caster length L = l/l_c (3.20)",
            "Damping ratio ζ = b_l ω_n/(2k_l) (3.21)",
        ),
        _ => (
            "Towing speed V = v/(2aω_n) (4.38)",
            "Caster length L = l/a; negative: pushed tyre (4.38)",
            "Damping ratio ζ (4.37), (4.63), (4.77)",
        ),
    };
    changed |= param_slider(ui, &mut p.v, w.v.0.max(1e-4)..=w.v.1, "V", v_tip, false);
    changed |= param_slider(ui, &mut p.l, w.l.0..=w.l.1, "L", l_tip, false);
    changed |= param_slider(ui, &mut p.zeta, 0.0..=0.3, "ζ", z_tip, false);
    if matches!(p.kind, ModelKind::String | ModelKind::Steer) {
        changed |= param_slider(
            ui,
            &mut p.sigma,
            0.05..=20.0,
            "Σ",
            "Relaxation length Σ = σ/a (4.63)",
            true,
        );
    }
    match p.kind {
        ModelKind::Rigid => {
            changed |= param_slider(
                ui,
                &mut p.kappa,
                -0.5..=1.0,
                "κ",
                "κ = m_c l_c (l − l_c)/J_0 (3.22); Table 3.1: 0.203",
                false,
            );
            changed |= param_slider(
                ui,
                &mut p.chi,
                0.0..=20.0,
                "χ",
                "χ = ((m_c+m_w) l² + J_wy l²/R²)/J_0 (3.22); Table 3.1: 5.67",
                false,
            );
        }
        ModelKind::Brush | ModelKind::String => {}
        ModelKind::Steer => {
            changed |= param_slider(
                ui,
                &mut p.k,
                0.0..=100.0,
                "K",
                "Steering spring K = k_t/(2a³k) (4.78)",
                false,
            );
            changed |= param_slider(
                ui,
                &mut p.b,
                0.0..=1000.0,
                "B",
                "Shimmy damper B = b_t/(2a³b) (4.78)",
                false,
            );
        }
    }
    if p.kind.is_tyre() {
        // Table 4.1's tyre: a = 39.5 mm, ω_n = 4π rad/s (4.38): v = 2aω_n V, l = aL, σ = aΣ
        let (a, wn) = (0.0395, 4.0 * std::f64::consts::PI);
        ui.label(format!(
            "Table 4.1 tyre (a = 39.5 mm, ω_n = 4π): v = {:.3} m/s, l = {:.1} mm, σ = {:.1} mm",
            2.0 * a * wn * p.v,
            1e3 * a * p.l,
            1e3 * a * p.effective_sigma()
        ))
        .on_hover_text("V = v/(2aω_n), L = l/a, Σ = σ/a (4.38), (4.63)");
    }
    ui.checkbox(
        &mut state.show_counts,
        "Label domains with their unstable-root count",
    );
    ui.checkbox(&mut state.dimensional_axes, "Chart axes in v [m/s], l [mm]")
        .on_hover_text(
            "Label the chart in dimensional units: the Table 4.1 tyre (v = 2aω_nV, l = aL) or the \
             Table 3.1 trolley (v = ω_n l_c V, l = l_c L, k_l = 100 N/m inferred)",
        );
    ui.horizontal(|ui| {
        ui.checkbox(&mut state.dark, "Dark theme");
        ui.checkbox(&mut state.projector, "Projector (large text)");
    });
    changed
}
