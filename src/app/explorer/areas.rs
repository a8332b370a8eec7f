//! The explorer's chart area and the layout of each screen size (wide, tabs).

use super::*;

impl ExplorerApp {
    /// Carries out the plots' export clicks of this frame: a CSV is saved at once, a PNG from the
    /// next screenshot, cropped to the plot.
    pub(super) fn plot_exports(&mut self, ctx: &egui::Context) {
        use crate::app::export::request::{ExportRequest, take_requests};
        for r in take_requests(ctx) {
            match r {
                ExportRequest::Text { name, mime, text } => {
                    self.export_notice = Some(
                        platform::save_bytes(&name, mime, text.as_bytes()).unwrap_or_else(|e| e),
                    );
                }
                ExportRequest::Png { name, rect } => {
                    self.shot_region = Some((name, rect));
                    self.shot.request(ctx);
                }
            }
        }
    }

    /// The chart's heading row: title, exports, the refinement's progress.
    pub(super) fn chart_header_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.heading(match self.state.rig_chart() {
                Some(r) => format!(
                    "Stability chart — the rig of Table 5.4 in (v, l), J_A+ = {:.2} kg m²",
                    r.extra_inertia_kgm2
                ),
                None => format!("Stability chart — {}", self.state.params.kind.label()),
            });
            let csv = self.chart.shown.as_ref().map(|_| {
                ui.button("Export chart CSV")
                    .on_hover_text("V, L (or v, l) and the unstable-root count of every cell")
            });
            if let Some(b) = &csv {
                crate::app::widgets::handles::mark(ui, "button.csv", b.rect);
            }
            if let Some(chart) = &self.chart.shown
                && csv.is_some_and(|b| b.clicked())
            {
                let name = if chart.is_dimensional() {
                    "shimmy-chart-rig.csv".to_string()
                } else {
                    format!("shimmy-chart-{}.csv", self.state.params.kind.name())
                };
                self.export_notice =
                    Some(platform::save_text(&name, &chart.to_csv()).unwrap_or_else(|e| e));
            }
            let png = ui
                .button("Export PNG")
                .on_hover_text("The whole view as an image");
            crate::app::widgets::handles::mark(ui, "button.png", png.rect);
            if png.clicked() {
                self.shot_region = None;
                self.shot.request(ui.ctx());
            }
            if let Some(n) = &self.export_notice {
                ui.label(n);
            }
            let cells = self.state.chart_cells;
            let grid = egui::ComboBox::from_id_salt("chart.cells")
                .selected_text(format!("{cells}²"))
                .width(64.0)
                .show_ui(ui, |ui| {
                    for n in crate::app::state::explorer_state::CHART_CELLS {
                        ui.selectable_value(&mut self.state.chart_cells, n, format!("{n}²"));
                    }
                })
                .response
                .on_hover_text("Cells a side of the chart's finest grid");
            crate::app::widgets::handles::mark(ui, "chart.cells", grid.rect);
            if self.state.chart_cells != cells {
                self.on_params_changed();
            }
            if let Some((n, f)) = self.chart.progress() {
                ui.add(
                    egui::ProgressBar::new(f)
                        .desired_width(120.0)
                        .text(format!("{n}×{n}")),
                )
                .on_hover_text(format!("Computed by {}", self.pool.status()));
            }
        });
        // where the page's workers could not start, the jobs run on the UI thread: say so
        let pool = self.pool.status();
        if pool.starts_with("no workers (") && !pool.contains("workers=0") {
            ui.weak(pool);
        }
        if let Some(e) = &self.chart.error {
            ui.colored_label(egui::Color32::from_rgb(220, 60, 40), e);
        }
    }

    /// The chart with its frequency panel above, and the root locus beside it (a wide area) or
    /// below it (a tall one).
    pub(super) fn chart_area_ui(&mut self, ui: &mut egui::Ui) {
        self.chart_header_ui(ui);
        let avail = ui.available_size();
        let beside = avail.x >= 1.25 * avail.y && avail.x >= 640.0;
        // below the chart only where the chart keeps most of a tall area (the sweep panel or a
        // short window would leave the chart a strip: then the locus waits for more room)
        let below = !beside && avail.y >= 560.0;
        let gap = ui.spacing().item_spacing;
        let (chart_size, locus_size) = if !beside && !below {
            (avail, egui::Vec2::ZERO)
        } else if beside {
            let lw = (avail.x * 0.36).clamp(240.0, 520.0);
            (
                egui::vec2(avail.x - lw - gap.x, avail.y),
                egui::vec2(lw, avail.y),
            )
        } else {
            let lh = (avail.y * 0.34).clamp(150.0, 420.0);
            (
                egui::vec2(avail.x, avail.y - lh - gap.y),
                egui::vec2(avail.x, lh),
            )
        };
        let mut moved = false;
        let mut locus_v = None;
        let layout = if beside {
            egui::Layout::left_to_right(egui::Align::Min)
        } else {
            egui::Layout::top_down(egui::Align::Min)
        };
        ui.with_layout(layout, |ui| {
            ui.allocate_ui_with_layout(
                chart_size,
                egui::Layout::top_down(egui::Align::Min),
                |ui| {
                    ui.set_min_size(chart_size);
                    // the frequency panel only where it has room for numbers on its axis (issue 23)
                    if chart_size.y >= 360.0 {
                        let h = (chart_size.y * 0.2).clamp(90.0, 160.0);
                        frequency_panel_ui(ui, &self.chart, &self.state, h);
                    }
                    let senses = self
                        .tyre_nl
                        .as_ref()
                        .map(|m| &m.senses)
                        .filter(|s| s.target().is_some());
                    let export = senses.and_then(|s| {
                        crate::app::tyre_nonlinear::sense_view::senses_status_ui(ui, s)
                    });
                    moved = self
                        .chart_view
                        .chart_ui(ui, &self.chart, &mut self.state, senses);
                    if let Some(s) = senses {
                        let chart = crate::app::widgets::handles::rect_of(ui.ctx(), "view.chart");
                        crate::app::export::request::on_export(ui, export, "senses", chart, || {
                            crate::app::export::linear_csv::senses_table(
                                &s.sensed_in_order,
                                &s.bautin_points,
                                &s.zones,
                            )
                        });
                    }
                },
            );
            if !self.state.nonlinear_mode && (beside || below) {
                if self.state.surface.on {
                    // the boundary surfaces take the root locus's place
                    if self.surface_view.ui(
                        ui,
                        &self.surface,
                        &mut self.state,
                        locus_size,
                        self.gpu,
                    ) {
                        self.on_params_changed();
                    }
                } else {
                    locus_v = locus_view_ui(ui, &self.locus, &self.state, locus_size);
                }
            }
        });
        if let Some(v) = locus_v {
            moved |= match self.state.rig_chart() {
                Some(r) => {
                    let l = self.state.point_m().1;
                    self.state.set_rig_point(&r, v.max(1e-6), l)
                }
                None => {
                    self.state.params.v = v.max(1e-6);
                    true
                }
            };
        }
        if moved {
            self.on_params_changed();
        }
    }

    /// The sweep panel right of the chart, while the sweep is on.
    pub(super) fn tyre_sweep_panel_ui(&mut self, ui: &mut egui::Ui) {
        let Some(m) = self.tyre_nl.as_ref().filter(|_| self.state.tyre_sweep_on) else {
            return;
        };
        let mut action = None;
        let w = ui.available_width();
        egui::Panel::right("tyre_sweep")
            .resizable(true)
            .default_size((0.45 * w).max(300.0))
            .min_size(260.0)
            .show(ui, |ui| {
                action = m.panel_ui(ui);
            });
        if let Some(a) = action {
            self.sweep_action(a);
        }
    }

    pub(super) fn chart_panel_ui(&mut self, ui: &mut egui::Ui) {
        egui::CentralPanel::default().show(ui, |ui| {
            crate::app::widgets::handles::mark(ui, "panel.central", ui.max_rect());
            self.chart_area_ui(ui);
        });
    }

    /// The tyre in the central area (the hero), the chart's place.
    pub(super) fn tyre_central_ui(&mut self, ui: &mut egui::Ui) {
        egui::CentralPanel::default().show(ui, |ui| {
            crate::app::widgets::handles::mark(ui, "panel.central", ui.max_rect());
            self.tyre_area_ui(ui, false);
        });
    }

    /// Every panel of a frame, in the layout the window's size calls for ([`LayoutKind`]), then
    /// the lesson's judgement of the state (the app's frame without its jobs; tests call it on a
    /// headless context).
    pub fn panels_ui(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        crate::app::widgets::layout::set_projector(&ctx, self.state.projector);
        if self.hero != Hero::Off && ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
            self.set_hero(&ctx, Hero::Off);
        }
        let screen = ui.max_rect();
        self.layout = LayoutKind::for_screen(screen.width(), screen.height());
        match self.layout {
            LayoutKind::Wide => self.wide_ui(ui, screen),
            LayoutKind::Tabs => self.tabs_ui(ui),
        }
        self.observe_lesson();
    }

    /// The side-panel layout (laptop, projector, landscape tablet).
    pub(super) fn wide_ui(&mut self, ui: &mut egui::Ui, screen: egui::Rect) {
        if self.hero == Hero::Full && self.nonlinear.is_none() {
            egui::CentralPanel::default().show(ui, |ui| self.tyre_area_ui(ui, false));
            return;
        }
        let side = (screen.width() * 0.22).clamp(240.0, 320.0);
        self.side_panel_ui(ui, side);
        self.lessons_bar_ui(ui);
        if self.nonlinear.is_some() {
            self.lessons_panel_ui(ui);
            self.nonlinear_panel_ui(ui);
            return;
        }
        let sim_h = match self.sim_panel_frac {
            // the user's drag, as a share of the window (it follows the window's size)
            Some(f) => (screen.height() * f).clamp(160.0, screen.height() * 0.75),
            None => (screen.height() * 0.4).clamp(240.0, 480.0),
        };
        self.simulation_panel_ui(ui, sim_h, screen.height());
        self.lessons_panel_ui(ui);
        self.tyre_sweep_panel_ui(ui);
        if self.hero == Hero::Central {
            self.tyre_central_ui(ui);
        } else {
            self.chart_panel_ui(ui);
        }
    }

    /// The tab layout (phone, portrait tablet): a bar of tabs, one view under it.
    pub(super) fn tabs_ui(&mut self, ui: &mut egui::Ui) {
        touch_style_ui(ui);
        if self.hero == Hero::Full && self.nonlinear.is_none() {
            egui::CentralPanel::default().show(ui, |ui| self.tyre_area_ui(ui, false));
            return;
        }
        let mut action = None;
        egui::Panel::top("tabs").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                for t in Tab::ALL {
                    let r =
                        ui.selectable_label(self.tab == t, egui::RichText::new(t.label()).strong());
                    crate::app::widgets::handles::mark(ui, t.handle(), r.rect);
                    if r.clicked() {
                        self.tab = t;
                    }
                }
            });
            if self.lessons.at.is_some() && self.tab != Tab::Lessons {
                action = lessons_bar_ui(ui, &self.lessons);
            }
        });
        if let Some(a) = action {
            self.lesson_action(a);
        }
        egui::CentralPanel::default().show(ui, |ui| {
            crate::app::widgets::handles::mark(ui, "panel.central", ui.max_rect());
            match self.tab {
                Tab::Chart => match self.nonlinear.as_mut() {
                    Some(m) => {
                        if m.panel_ui(ui, &mut self.state.nonlinear, self.gpu) {
                            self.on_nonlinear_changed();
                        }
                    }
                    None => self.chart_area_ui(ui),
                },
                Tab::Tyre => self.tyre_area_ui(ui, true),
                Tab::Simulation => {
                    let act = sim_controls_ui(ui, &mut self.sim, &mut self.state);
                    sim_status_ui(ui, &self.sim);
                    self.sim_actions(ui.ctx(), act);
                    let size = ui.available_size();
                    let columns = if size.x >= 1.2 * size.y { 4 } else { 2 };
                    let size = if columns == 2 && size.x < 500.0 {
                        // one column of four on a phone held upright
                        egui::vec2(size.x, size.y.max(4.0 * 180.0))
                    } else {
                        size
                    };
                    let columns = if size.x < 500.0 { 1 } else { columns };
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        let wf = self.state.sim.waterfall.then_some(&mut self.waterfall);
                        sim_plots_ui(ui, &self.sim, wf, self.state.sim.force_plot, size, columns);
                    });
                }
                Tab::Parameters => self.parameters_ui(ui),
                Tab::Lessons => {
                    let mut action = lessons_bar_ui(ui, &self.lessons);
                    self.lessons.panel_open = true;
                    action = lessons_panel_ui(ui, &self.lessons).or(action);
                    if let Some(a) = action {
                        self.lesson_action(a);
                    }
                }
            }
        });
    }
}
