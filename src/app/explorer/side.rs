//! The explorer's side panel (parameters, presets, the nonlinear switches) and its simulation
//! panel.

use super::*;

impl ExplorerApp {
    /// The tyre's nonlinear switches and the sweep's settings (tyre models, linear explorer).
    pub(super) fn tyre_nonlinear_side_ui(&mut self, ui: &mut egui::Ui) {
        if !self.state.params.kind.is_tyre() {
            return;
        }
        let mut changed = false;
        let sweep = ui
            .checkbox(
                &mut self.state.tyre_sweep_on,
                "Speed sweep with sliding (Fig 5.23c-d)",
            )
            .on_hover_text(
                "brute-force sweeps up and down in v on the rig, and the unstable branch by \
                 bisection: A_ψ and the mean sliding power against v",
            );
        crate::app::widgets::handles::mark(ui, "toggle.sweep", sweep.rect);
        changed |= sweep.changed();
        if self.state.tyre_sweep_on {
            changed |= tyre_sweep_controls_ui(
                ui,
                &mut self.state.tyre_sweep,
                &mut self.state.tyre_branches,
            );
            if let Err(e) = self.state.tyre_sweep.check() {
                ui.colored_label(
                    egui::Color32::from_rgb(220, 60, 40),
                    format!("Sweep settings rejected: {e}"),
                );
            }
        }
        let senses = ui
            .checkbox(&mut self.state.senses_on, "Senses of the Hopf boundaries")
            .on_hover_text(
                "solid where supercritical, dashed where subcritical (from the first orbit of the \
                 contact line's branch at each point), bistable zones shaded",
            );
        crate::app::widgets::handles::mark(ui, "toggle.senses", senses.rect);
        changed |= senses.changed();
        if self.state.senses_on {
            changed |= ui
                .checkbox(&mut self.state.zones_on, "and bistable zones (takes a while)")
                .on_hover_text(
                    "after the senses, each point's branch is followed (the subcritical ones first), \
                     one orbit per frame (1-18 s per branch natively at mesh 40, several times that \
                     in the browser); the zones where straight rolling is stable and a stable cycle \
                     exists are shaded",
                )
                .changed();
        }
        if changed {
            self.on_tyre_nonlinear_changed();
        }
        if let Some(m) = &self.tyre_nl {
            for n in m.notices().iter().take(6) {
                ui.colored_label(egui::Color32::from_rgb(220, 60, 40), n);
            }
        }
    }

    pub(super) fn nonlinear_side_ui(&mut self, ui: &mut egui::Ui) {
        if nonlinear_controls_ui(ui, &mut self.state.nonlinear) {
            self.on_nonlinear_changed();
        }
        if let Err(e) = self.state.nonlinear.check() {
            ui.colored_label(
                egui::Color32::from_rgb(220, 60, 40),
                format!("Settings rejected: {e}"),
            );
        }
        if let Some(m) = &self.nonlinear {
            for n in m.notices().iter().take(6) {
                ui.colored_label(egui::Color32::from_rgb(220, 60, 40), n);
            }
        }
        ui.label(
            "Chart: Hopf boundary solid where supercritical, dashed where subcritical; green: folds \
             of cycles; orange: bistable (stable rolling and a stable cycle). Click to move the point.",
        );
    }

    /// The parameters, the operating point, presets and notices (the left panel, or a tab).
    pub(super) fn parameters_ui(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            if self.state.nonlinear_mode {
                self.nonlinear_toggle_ui(ui);
                self.nonlinear_side_ui(ui);
                if let Some(n) = &self.link_notice {
                    ui.colored_label(egui::Color32::from_rgb(200, 120, 20), n);
                }
                return;
            }
            if params_ui(ui, &mut self.state) {
                self.on_params_changed();
            }
            ui.separator();
            ui.label(egui::RichText::new("Operating point").strong());
            ui.label(self.point.summary());
            root_view_ui(ui, &self.point, 170.0);
            ui.separator();
            if presets_ui(ui, &mut self.state) {
                self.on_params_changed();
            }
            if let Some(n) = &self.link_notice {
                ui.colored_label(egui::Color32::from_rgb(200, 120, 20), n);
            }
            if let Some(n) = &self.notice {
                ui.colored_label(egui::Color32::from_rgb(220, 60, 40), n);
            }
            // below the linear controls, so their places on screen stay where they were
            ui.separator();
            self.nonlinear_toggle_ui(ui);
            self.tyre_nonlinear_side_ui(ui);
        });
    }

    pub(super) fn side_panel_ui(&mut self, ui: &mut egui::Ui, width: f32) {
        egui::Panel::left("parameters")
            .resizable(true)
            .default_size(width)
            .show(ui, |ui| self.parameters_ui(ui));
    }

    /// The switch between the linear explorer and the nonlinear picture.
    pub(super) fn nonlinear_toggle_ui(&mut self, ui: &mut egui::Ui) {
        if ui
            .checkbox(
                &mut self.state.nonlinear_mode,
                "Nonlinear picture (rigid wheel, ch. 3)",
            )
            .on_hover_text(
                "the trolley's (v, l) chart with folds and the bistable region (Fig 3.8), \
                 bifurcation diagram, phase space",
            )
            .changed()
        {
            self.on_nonlinear_changed();
            self.on_tyre_nonlinear_changed();
        }
    }

    pub(super) fn simulation_panel_ui(&mut self, ui: &mut egui::Ui, height: f32, window_h: f32) {
        let mut act = SimActions::default();
        // sized from the window every frame (egui's remembered size would keep the first frame's,
        // taken while the page's canvas was still its default 300 x 150); the strip along its top
        // edge resizes it, kept as a share of the window's height
        let mut dragged = 0.0;
        egui::Panel::bottom("simulation")
            .resizable(false)
            .exact_size(height)
            .show(ui, |ui| {
                dragged = resize_strip_ui(ui);
                act = simulation_panel_ui(
                    ui,
                    &mut self.sim,
                    &mut self.state,
                    &mut self.waterfall,
                    self.gpu,
                    self.hero,
                );
            });
        if dragged != 0.0 && window_h > 0.0 {
            self.sim_panel_frac = Some(((height - dragged) / window_h).clamp(0.15, 0.75));
        }
        self.sim_actions(ui.ctx(), act);
    }

    /// Applies what the simulation's controls asked for.
    pub(super) fn sim_actions(&mut self, ctx: &egui::Context, act: SimActions) {
        if act.reset {
            self.sim.reset(&self.state);
        } else if act.restart {
            self.sim.sync(&self.state);
        }
        if act.export_csv {
            let name = format!("shimmy-simulation-{}.csv", self.state.params.kind.name());
            self.export_notice =
                Some(platform::save_text(&name, &self.sim.trace.to_csv()).unwrap_or_else(|e| e));
        }
        if let Some(h) = act.hero {
            self.set_hero(ctx, h);
        }
    }

    /// The tyre view filling `ui` (the central area, the whole window or the Tyre tab), with the
    /// simulation's controls above it when `controls`.
    pub(super) fn tyre_area_ui(&mut self, ui: &mut egui::Ui, controls: bool) {
        let mut act = SimActions::default();
        let full_w = ui.available_width();
        if controls {
            act = sim_controls_ui(ui, &mut self.sim, &mut self.state);
            sim_status_ui(ui, &self.sim);
        }
        // the panel's own width: a wide control row must not widen the view beyond the window
        let size = egui::vec2(full_w, ui.available_height());
        act.hero =
            tyre_hero_ui(ui, &self.sim, &mut self.state, self.gpu, self.hero, size).or(act.hero);
        self.sim_actions(ui.ctx(), act);
    }

    pub(super) fn nonlinear_panel_ui(&mut self, ui: &mut egui::Ui) {
        let gpu = self.gpu;
        let mut moved = false;
        if let Some(m) = self.nonlinear.as_mut() {
            let s = &mut self.state.nonlinear;
            egui::CentralPanel::default().show(ui, |ui| {
                crate::app::widgets::handles::mark(ui, "panel.central", ui.max_rect());
                moved = m.panel_ui(ui, s, gpu);
            });
        }
        if moved {
            self.on_nonlinear_changed();
        }
    }
}
