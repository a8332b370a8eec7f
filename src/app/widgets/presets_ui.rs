//! One-click parameter sets of the seed.

use crate::app::state::explorer_state::{ChartWindow, ExplorerState, RigChart};
use crate::app::state::presets::{apply_fig_4_5, apply_fig_5_8, apply_fig_5_23, apply_point};
use crate::model::presets::{PresetKind, Presets};
use crate::model::{ModelKind, ModelParams};

/// A row of figure presets: its label, four (button text, parameters), and the chart window (the
/// model's default if none).
type Series = (
    &'static str,
    [(String, ModelParams); 4],
    Option<ChartWindow>,
);

/// Preset buttons; returns true when one was applied.
pub fn presets_ui(ui: &mut egui::Ui, state: &mut ExplorerState) -> bool {
    let mut changed = false;
    let heading = ui.label(egui::RichText::new("Presets").strong());
    crate::app::widgets::handles::mark(ui, "heading.presets", heading.rect);
    ui.horizontal_wrapped(|ui| {
        ui.label("Micro-shimmy:");
        let button = ui.button("Fig 5.23").on_hover_text(
            "sec. 5.3.5: the rig chart at J_A+ = 3.17 kg m², the point l = 0.3 m, v = 0.5 m/s in the \
             upper island, sliding (F_z = 180 N, µs = 1.5, µd = 1.0), the speed sweep 0.2-0.9 m/s \
             with the unstable branch, and the Hopf boundaries' senses",
        );
        crate::app::widgets::handles::mark(ui, "preset.fig523", button.rect);
        if button.clicked() {
            changed |= apply_fig_5_23(state);
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label("Boundary surfaces:");
        let b45 = ui.button("Fig 4.5").on_hover_text(
            "sec. 4.5: the brush tyre's Hopf surfaces in (V, L, ζ), V 0–0.3, L 0–5, ζ 0–0.1 \
             (41 slices); Fig 4.6's charts are its slices",
        );
        crate::app::widgets::handles::mark(ui, "preset.fig45", b45.rect);
        if b45.clicked() {
            apply_fig_4_5(state);
            changed = true;
        }
        let b58 = ui.button("Fig 5.8").on_hover_text(
            "sec. 5.3: the string with steering at the rig's Σ, K, B in (V, L, ζ), with the rig's \
             parameter surfaces for J_A+ = 0, 0.25, 1, 3 kg m² and their intersections (Fig 5.9)",
        );
        crate::app::widgets::handles::mark(ui, "preset.fig58", b58.rect);
        if b58.clicked() {
            apply_fig_5_8(state);
            changed = true;
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label("Table 4.2:");
        for t in &Presets::get().table_4_2 {
            let button = ui.button(&t.name).on_hover_text(format!(
                "v = {} m/s, l = {} m, b = {} N s/m², J_A = {} kg m², σ = {} m",
                t.tyre.speed_m_per_s,
                t.tyre.caster_m,
                t.tyre.damping_ns_per_m2,
                t.tyre.inertia_kgm2,
                t.tyre.relaxation_m
            ));
            crate::app::widgets::handles::mark(ui, &format!("preset.{}", t.name), button.rect);
            if button.clicked()
                && let Ok(p) = t.tyre.to_params(ModelKind::String)
            {
                apply_point(
                    state,
                    p,
                    ChartWindow {
                        v: (0.0, 0.5),
                        l: if p.l < 0.0 { (-0.3, 0.3) } else { (0.0, 6.0) },
                    },
                );
                if p.v > 0.5 {
                    state.window.v = (0.0, 3.0);
                }
                changed = true;
            }
        }
    });
    // figure series of the stretched string: one row of buttons per figure
    let string = |zeta: f64, sigma: f64| ModelParams {
        zeta,
        sigma,
        ..ModelParams::new(ModelKind::String)
    };
    // the steering spring and the shimmy damper (string with steering, Σ = 2)
    let steer = |zeta: f64, k: f64, b: f64| ModelParams {
        zeta,
        sigma: 2.0,
        k,
        b,
        ..ModelParams::new(ModelKind::Steer)
    };
    // Fig 4.13 at a fixed damping ratio: B moves the damping from the tyre into the shimmy damper
    // (4.78); its charts span V ≤ 5, |L| ≤ 5, where the loss of stable area shows from B ≈ 10 on
    // (in this window 41 % stable at B = 0, 40 % at 10, 37 % at 20: tests/charts.rs)
    let fig_4_13 = ChartWindow {
        v: (0.0, 5.0),
        l: (-5.0, 5.0),
    };
    let series: [Series; 4] = [
        (
            "Fig 4.10 (Σ = 2):",
            [0.01, 0.02, 0.03, 0.04].map(|z| (format!("ζ = {z}"), string(z, 2.0))),
            None,
        ),
        (
            "Fig 4.8 (ζ = 0):",
            [1.0, 2.0, 3.0, 4.0].map(|s| (format!("Σ = {s}"), string(0.0, s))),
            None,
        ),
        (
            "Fig 4.12 (ζ = 0, Σ = 2):",
            [1.0, 2.0, 4.0, 8.0].map(|k| (format!("K = {k}"), steer(0.0, k, 0.0))),
            None,
        ),
        (
            "Fig 4.13 set (ζ = 0.08, Σ = 2, K = 1):",
            [0.0, 5.0, 10.0, 20.0].map(|b| (format!("B = {b}"), steer(0.08, 1.0, b))),
            Some(fig_4_13),
        ),
    ];
    for (label, buttons, window) in series {
        ui.horizontal_wrapped(|ui| {
            ui.label(label);
            for (text, p) in buttons {
                if ui.button(text).clicked() {
                    apply_point(state, p, window.unwrap_or(ChartWindow::default_for(p.kind)));
                    changed = true;
                }
            }
        });
    }
    // the rig of Table 5.4 in its (v, l) plane (Figs 5.9–5.10) at the points of Table 5.5 and Q;
    // S points and Q switch sliding on (sec. 5.3.2)
    ui.horizontal_wrapped(|ui| {
        ui.label("Rig (v, l) chart, J_A+ [kg m²]:");
        for (text, extra) in [
            ("0", 0.0),
            ("0.25", 0.25),
            ("1", 1.0),
            ("3", 3.0),
            ("3.17", 3.17),
        ] {
            let button = ui.button(text).on_hover_text(
                "Fig 5.9 (0, 0.25, 1, 3) and Fig 5.10 (0, 3.17): the rig of Table 5.4",
            );
            crate::app::widgets::handles::mark(ui, &format!("preset.rig{text}"), button.rect);
            if button.clicked() {
                let (v, l) = state.point_m();
                changed |= state.show_rig_chart(
                    RigChart::fig_5_10(extra),
                    v.clamp(0.05, 4.0),
                    l.clamp(0.005, 0.3),
                );
            }
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label("Rig points:");
        let ps = Presets::get();
        for t in &ps.rig_points {
            let extra = ps.rig.extra_inertia_kgm2(&t.tyre);
            let what = match t.kind {
                PresetKind::QuasiPeriodicSimulated => {
                    "the seed's simulated quasi-periodic point (Figs 5.19-5.21): sliding on, kick -0.1 rad/s; \
                     look at the a_t spectrum for f1 = 0.23 f_n and its third harmonic"
                }
                PresetKind::Simulated => {
                    "simulated with sliding (Table 5.5): F_z = 180 N, µs = 1.5, µd = 1.0, kick −0.1 rad/s"
                }
                PresetKind::QuasiPeriodicMeasured => {
                    "quasi-periodic vibration measured here (Fig 5.18); the theory puts Q just on the \
                     stable side of the Hopf boundary (v ≈ 0.295 m/s, f ≈ 0.17 f_n); sliding on"
                }
                PresetKind::Measured | PresetKind::Table42 => "measured point (Table 5.5)",
            };
            let hover = format!(
                "v = {} m/s, l = {} m, J_A+ = {extra:.2} kg m², J_A = {:.4} kg m² (5.1); {what}",
                t.tyre.speed_m_per_s, t.tyre.caster_m, t.tyre.inertia_kgm2,
            );
            let button = ui.button(&t.name).on_hover_text(hover);
            crate::app::widgets::handles::mark(ui, &format!("preset.{}", t.name), button.rect);
            if button.clicked()
                && state.show_rig_chart(
                    RigChart::fig_5_10(extra),
                    t.tyre.speed_m_per_s,
                    t.tyre.caster_m,
                )
            {
                if t.kind.slides() {
                    let rig = crate::sim::tyre::Friction::rig();
                    state.sim.sliding = true;
                    state.sim.normal_load_n = rig.normal_load_n;
                    state.sim.mu_static = rig.mu_static;
                    state.sim.mu_dynamic = rig.mu_dynamic;
                    state.sim.kick_rad_per_s = -0.1;
                }
                changed = true;
            }
        }
    });
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Trolley (Table 3.1), ζ = 0.1")
            .on_hover_text("κ = 0.203, χ = 5.67: Fig 3.2(a)")
            .clicked()
        {
            let (kappa, chi) = Presets::get().trolley_kappa_chi;
            let p = ModelParams {
                zeta: 0.1,
                kappa,
                chi,
                ..ModelParams::new(ModelKind::Rigid)
            };
            apply_point(state, p, ChartWindow::default_for(ModelKind::Rigid));
            changed = true;
        }
        if ui.button("Brush, ζ = 0 (Fig 4.4)").clicked() {
            let p = ModelParams {
                zeta: 0.0,
                ..ModelParams::new(ModelKind::Brush)
            };
            apply_point(state, p, ChartWindow::default_for(ModelKind::Brush));
            changed = true;
        }
    });
    changed
}
