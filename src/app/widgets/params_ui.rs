//! The parameter panel: model choice and one slider per dimensionless parameter.

use crate::app::state::explorer_state::{ExplorerState, RigChart};
use crate::model::ModelKind;

/// One slider row, marked `slider.<handle>` for the tests (`handles.rs`); returns true when the
/// value changed.
fn param_slider(
    ui: &mut egui::Ui,
    handle: &str,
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
    crate::app::widgets::handles::mark_slider(ui, &format!("slider.{handle}"), &r);
    r.changed()
}

/// The panel. Returns true when anything changed.
pub fn params_ui(ui: &mut egui::Ui, state: &mut ExplorerState) -> bool {
    let mut changed = false;
    ui.heading("Model");
    let mut kind = state.params.kind;
    let combo = egui::ComboBox::from_id_salt("model")
        .selected_text(kind.label())
        .width(ui.available_width() - 8.0)
        .show_ui(ui, |ui| {
            for k in ModelKind::ALL {
                ui.selectable_value(&mut kind, k, k.label());
            }
        });
    crate::app::widgets::handles::mark(ui, "combo.model", combo.response.rect);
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
    changed |= param_slider(
        ui,
        "V",
        &mut p.v,
        w.v.0.max(1e-4)..=w.v.1,
        "V",
        v_tip,
        false,
    );
    changed |= param_slider(ui, "L", &mut p.l, w.l.0..=w.l.1, "L", l_tip, false);
    changed |= param_slider(ui, "zeta", &mut p.zeta, 0.0..=0.3, "ζ", z_tip, false);
    if matches!(p.kind, ModelKind::String | ModelKind::Steer) {
        changed |= param_slider(
            ui,
            "Sigma",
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
                "kappa",
                &mut p.kappa,
                -0.5..=1.0,
                "κ",
                "κ = m_c l_c (l − l_c)/J_0 (3.22); Table 3.1: 0.203",
                false,
            );
            changed |= param_slider(
                ui,
                "chi",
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
                "K",
                &mut p.k,
                0.0..=100.0,
                "K",
                "Steering spring K = k_t/(2a³k) (4.78)",
                true,
            );
            changed |= param_slider(
                ui,
                "B",
                &mut p.b,
                0.0..=1000.0,
                "B",
                "Shimmy damper B = b_t/(2a³b) (4.78)",
                true,
            );
        }
    }
    if p.kind.is_tyre() {
        changed |= tyre_more_ui(ui, state);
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
    if state.params.kind.is_tyre() {
        changed |= rig_chart_ui(ui, state);
    }
    ui.horizontal(|ui| {
        ui.checkbox(&mut state.dark, "Dark theme");
        let p = ui
            .checkbox(&mut state.projector, "Projector (large text)")
            .on_hover_text("Zoom 1.6 and thicker plot lines, for a classroom projector");
        crate::app::widgets::handles::mark(ui, "check.projector", p.rect);
    });
    changed
}

/// The dimensional tyre behind the dimensionless point (what the simulation runs): a, k and ω_n
/// typed in, and v, l, σ, b, J_A, k_t, b_t read off (4.38), (4.63), (4.76)–(4.78).
fn tyre_more_ui(ui: &mut egui::Ui, state: &mut ExplorerState) -> bool {
    let mut changed = false;
    let m = &mut state.sim;
    let (a, wn) = (m.half_contact_m, m.omega_n_rad_per_s);
    let p = state.params;
    ui.label(format!(
        "Tyre: v = {:.3} m/s, l = {:.1} mm, σ = {:.1} mm",
        2.0 * a * wn * p.v,
        1e3 * a * p.l,
        1e3 * a * p.effective_sigma()
    ))
    .on_hover_text("V = v/(2aω_n), L = l/a, Σ = σ/a (4.38), (4.63)");
    egui::CollapsingHeader::new("More: the dimensional tyre")
        .id_salt("tyre_more")
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                let mut a_mm = a * 1e3;
                ui.label("a");
                if ui
                    .add(egui::DragValue::new(&mut a_mm).range(1.0..=500.0).speed(0.1).suffix(" mm"))
                    .on_hover_text("Half contact length (Table 4.1: 39.5 mm)")
                    .changed()
                {
                    m.half_contact_m = a_mm * 1e-3;
                    changed = true;
                }
                ui.label("k");
                changed |= ui
                    .add(
                        egui::DragValue::new(&mut m.stiffness_n_per_m2)
                            .range(1.0..=1e8)
                            .speed(100.0)
                            .suffix(" N/m²"),
                    )
                    .on_hover_text("Lateral tyre stiffness per length (Table 4.1: 62 600 N/m²)")
                    .changed();
            });
            ui.horizontal(|ui| {
                ui.label("ω_n");
                changed |= ui
                    .add(
                        egui::DragValue::new(&mut m.omega_n_rad_per_s)
                            .range(0.1..=1000.0)
                            .speed(0.05)
                            .suffix(" rad/s"),
                    )
                    .on_hover_text("Natural angular frequency (4.37), (4.63), (4.76); Table 4.1: 4π")
                    .changed();
                if ui.button("Table 4.1").clicked() {
                    m.use_table_4_1_tyre();
                    changed = true;
                }
            });
            match crate::model::TyreDimensional::from_params(
                &p,
                m.half_contact_m,
                m.stiffness_n_per_m2,
                m.omega_n_rad_per_s,
            ) {
                Ok(t) => {
                    ui.label(format!(
                        "b = {:.2} N s/m², J_A = {:.4} kg m², k_t = {:.3} N m/rad, b_t = {:.4} N m s/rad",
                        t.damping_ns_per_m2,
                        t.inertia_kgm2,
                        t.torsional_stiffness_nm_per_rad,
                        t.torsional_damping_nms_per_rad
                    ))
                    .on_hover_text("J_A = (2ka³S + k_t)/ω_n², b = ζω_nJ_A/(a³(S + B)) (4.76)–(4.78)");
                }
                Err(e) => {
                    ui.colored_label(egui::Color32::from_rgb(220, 60, 40), e.to_string());
                }
            }
        });
    changed
}

/// The rig's (v, l) chart on or off, and its added inertia J_A+ (sec. 5.3, Figs 5.9–5.10).
fn rig_chart_ui(ui: &mut egui::Ui, state: &mut ExplorerState) -> bool {
    let mut on = state.rig_chart.is_some();
    let toggled = ui
        .checkbox(&mut on, "Rig chart in (v, l) (Table 5.4, Figs 5.9–5.10)")
        .on_hover_text(
            "The experimental rig's stability chart: on every row of caster length l the rig's own \
             J_A(l) of (5.1), ω_n(l) and ζ(l) of (4.76)–(4.78), with Σ = 3.29, K = 0, B = 260. \
             Click it to put the operating point on the rig.",
        )
        .changed();
    let Some(mut rig) = state.rig_chart.or(on.then(|| RigChart::fig_5_10(3.17))) else {
        return toggled;
    };
    if !on {
        state.rig_chart = None;
        return true;
    }
    let moved = ui
        .add(
            egui::Slider::new(
                &mut rig.extra_inertia_kgm2,
                0.0..=RigChart::MAX_EXTRA_INERTIA_KGM2,
            )
            .text("J_A+ [kg m²]"),
        )
        .on_hover_text("Added yaw inertia on the caster (5.1); Fig 5.10: 0 and 3.17");
    crate::app::widgets::handles::mark_slider(ui, "slider.JA_plus", &moved);
    let moved = moved.changed();
    if toggled || moved {
        let (v, l) = state.point_m();
        let (v, l) = (
            v.clamp(rig.v_m_per_s.0.max(0.01), rig.v_m_per_s.1),
            l.clamp(rig.l_m.0, rig.l_m.1),
        );
        state.show_rig_chart(rig, v, l);
        return true;
    }
    ui.label(
        egui::RichText::new(
            "ζ, Σ, K, B of the chart follow the rig row by row; the sliders move only the \
             operating point.",
        )
        .small(),
    );
    false
}
