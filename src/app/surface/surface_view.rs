//! The boundary surfaces' 3-D view (issue 22, Figs 4.5 and 5.8): its settings row, then the
//! surfaces drawn with wgpu (lit, translucent, depth-sorted), the current slice p = const as a
//! plane, the operating point, the rig's parameter surfaces and their thick intersection curves,
//! the regions' unstable-root counts. Drag (or a finger) turns it, the wheel or a pinch zooms,
//! the arrow keys turn it and + / − zoom while the pointer is over it; Reset brings the default
//! view back. Drawing only: the scene is rebuilt from the job's surfaces when they, the camera,
//! the slice or the view's size change, never solved here.

use crate::app::state::explorer_state::ExplorerState;
use crate::app::surface::surface_job::SurfaceJob;
use crate::app::tasks::PoolJob;
use crate::model::ModelKind;
use crate::render::Vertex;
use crate::render::surface_scene::{
    Projection, SceneCurve, SceneSurface, SurfaceCamera, SurfaceScene, shade_color,
};
use crate::render::surface_view::paint_surfaces;
use crate::stability::boundary::BoundaryKind;
use crate::stability::surface::{Surfaces, ThirdParam};
use std::sync::Arc;
use web_time::Instant;

const HOPF: [f32; 4] = [0.80, 0.22, 0.18, 0.55];
const SADDLE_NODE: [f32; 4] = [0.15, 0.65, 0.30, 0.55];
const RIG: [f32; 4] = [0.55, 0.75, 0.95, 0.38];
const INTERSECTION: [f32; 4] = [0.05, 0.05, 0.08, 1.0];

/// What a scene was built for: when any of it changes, the scene is built again.
#[derive(Clone, Debug, PartialEq)]
struct SceneKey {
    generation: u64,
    camera: SurfaceCamera,
    size: [i32; 2],
    slice: Option<f64>,
    point: Option<[f64; 3]>,
    by_omega: bool,
}

/// The view's own state (not persisted: the camera, the built scene).
#[derive(Default)]
pub struct SurfaceView {
    /// The camera.
    pub camera: Option<SurfaceCamera>,
    cache: Option<(SceneKey, Arc<Vec<Vertex>>, u64)>,
    uploads: u64,
    /// CPU time of the last scene build [ms] (projection and sort; the frame's draw work).
    pub build_ms: f64,
    /// Triangles in the last scene.
    pub triangles: usize,
    /// Scene builds so far.
    pub builds: u64,
}

/// The frequency a vertex's colour maps: the boundary's own f/f_n (ωV for the tyres, ω for the
/// rigid wheel), as the charts' frequency panel computes it.
fn frequency_ratio(base: &crate::model::ModelParams, v: f64, omega: f64) -> f64 {
    crate::stability::boundary::frequency_ratio(
        base,
        &crate::stability::boundary::BoundaryPoint { v, l: 0.0, omega },
    )
}

/// The scene of `surfaces` at the state's slice and operating point.
pub fn scene_of(surfaces: &Surfaces, state: &ExplorerState, by_omega: bool) -> SurfaceScene {
    let s = &state.surface;
    let base = &state.params;
    let p_now = s.third.get(&state.params);
    // the colour bar's range: the Hopf vertices' frequencies
    let hopf = surfaces
        .meshes
        .iter()
        .find(|m| m.kind == BoundaryKind::Hopf);
    let (f_lo, f_hi) = hopf.map_or((0.0, 1.0), |m| {
        m.vertices
            .iter()
            .zip(&m.omega)
            .map(|(x, w)| frequency_ratio(base, x[0], *w))
            .filter(|f| f.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), f| {
                (a.min(f), b.max(f))
            })
    });
    let span = if f_hi > f_lo { f_hi - f_lo } else { 1.0 };
    let mut scene = SurfaceScene {
        surfaces: Vec::new(),
        curves: Vec::new(),
        window: [state.window.v, state.window.l, s.range()],
        slice: (s.from..=s.to).contains(&p_now).then_some(p_now),
        point: None,
    };
    for m in &surfaces.meshes {
        let (color, shade) = match m.kind {
            BoundaryKind::Hopf if by_omega => (
                HOPF,
                m.vertices
                    .iter()
                    .zip(&m.omega)
                    .map(|(x, w)| (frequency_ratio(base, x[0], *w) - f_lo) / span)
                    .collect(),
            ),
            BoundaryKind::Hopf => (HOPF, Vec::new()),
            BoundaryKind::SaddleNode => (SADDLE_NODE, Vec::new()),
        };
        scene.surfaces.push(SceneSurface {
            vertices: m.vertices.clone(),
            triangles: m.triangles.clone(),
            shade,
            color,
        });
    }
    for ps in &surfaces.parameter_surfaces {
        scene.surfaces.push(SceneSurface {
            vertices: ps.vertices.clone(),
            triangles: ps.triangles.clone(),
            shade: Vec::new(),
            color: RIG,
        });
        for c in &ps.intersections {
            scene.curves.push(SceneCurve {
                points: c.iter().map(|x| [x.v, x.l, x.zeta]).collect(),
                color: INTERSECTION,
                width: 3.0,
            });
        }
    }
    let (v, l) = (state.params.v, state.params.l);
    let inside = |x: f64, r: (f64, f64)| x >= r.0 && x <= r.1;
    if inside(v, state.window.v) && inside(l, state.window.l) && scene.slice.is_some() {
        scene.point = Some([v, l, p_now]);
    }
    scene
}

/// The third axis' label.
pub fn third_label(t: ThirdParam) -> &'static str {
    match t {
        ThirdParam::Zeta => "ζ",
        ThirdParam::Sigma => "Σ",
        ThirdParam::K => "K",
        ThirdParam::B => "B",
        ThirdParam::Kappa => "κ",
    }
}

impl SurfaceView {
    /// The settings row and the 3-D view in `size`; true where a setting changed (the job then
    /// restarts).
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        job: &SurfaceJob,
        state: &mut ExplorerState,
        size: egui::Vec2,
        gpu: bool,
    ) -> bool {
        let before = state.surface.clone();
        let outer = ui
            .allocate_ui_with_layout(size, egui::Layout::top_down(egui::Align::Min), |ui| {
                ui.set_max_width(size.x);
                self.settings_ui(ui, job, state);
                let rest = egui::vec2(size.x, (ui.available_height() - 4.0).max(80.0));
                self.view_ui(ui, job, state, rest, gpu);
            })
            .response;
        crate::app::widgets::handles::mark_view(ui, "view.surface", outer.rect);
        state.surface != before
    }

    fn settings_ui(&mut self, ui: &mut egui::Ui, job: &SurfaceJob, state: &mut ExplorerState) {
        let kind = state.params.kind;
        let s = &mut state.surface;
        ui.horizontal_wrapped(|ui| {
            ui.label(egui::RichText::new("Boundary surfaces").strong());
            let combo = egui::ComboBox::from_id_salt("surface.third")
                .selected_text(format!("(V, L, {})", third_label(s.third)))
                .width(80.0)
                .show_ui(ui, |ui| {
                    for t in ThirdParam::ALL.into_iter().filter(|t| t.is_read_by(kind)) {
                        ui.selectable_value(&mut s.third, t, format!("(V, L, {})", third_label(t)));
                    }
                })
                .response
                .on_hover_text("The third axis: one of the model's parameters");
            crate::app::widgets::handles::mark(ui, "surface.third", combo.rect);
            ui.label("from");
            ui.add(egui::DragValue::new(&mut s.from).speed(0.01).max_decimals(4));
            ui.label("to");
            ui.add(egui::DragValue::new(&mut s.to).speed(0.01).max_decimals(4));
            ui.add(
                egui::DragValue::new(&mut s.slices)
                    .range(2..=crate::app::state::surface_state::SurfaceSettings::MAX_SLICES)
                    .suffix(" slices"),
            );
            ui.checkbox(&mut s.color_by_omega, "colour by f")
                .on_hover_text("Hopf surfaces coloured by their vibration frequency (else by kind)");
            if kind == ModelKind::Steer {
                ui.checkbox(&mut s.rig, "rig surfaces")
                    .on_hover_text("Fig 5.8: the rig's (v, l) planes for J_A+ = 0, 0.25, 1, 3 kg m², and where they cut the boundaries (Fig 5.9's charts)");
            }
            let reset = ui.small_button("Reset view");
            crate::app::widgets::handles::mark(ui, "surface.reset", reset.rect);
            if reset.clicked() {
                self.camera = Some(SurfaceCamera::default());
            }
            let (done, all) = job.progress();
            if job.pending() {
                ui.add(
                    egui::ProgressBar::new(done as f32 / all.max(1) as f32)
                        .desired_width(90.0)
                        .text(format!("slices {done}/{all}")),
                );
            } else if all > 0 {
                ui.weak(format!(
                    "{all} slices, {:.2} s of work, {} triangles",
                    job.tasks.busy_s, self.triangles
                ));
            }
        });
        if let Some(e) = &job.tasks.error {
            ui.colored_label(egui::Color32::from_rgb(220, 60, 40), e);
        }
    }

    fn view_ui(
        &mut self,
        ui: &mut egui::Ui,
        job: &SurfaceJob,
        state: &ExplorerState,
        size: egui::Vec2,
        gpu: bool,
    ) {
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
        let mut cam = self.camera.unwrap_or_default();
        if response.dragged() {
            let d = response.drag_delta();
            cam.drag(d.x, d.y);
        }
        if response.hovered() {
            let (zoom, scroll, keys) = ui.input(|i| {
                let k = |key| i.key_pressed(key);
                (
                    i.zoom_delta(),
                    i.smooth_scroll_delta.y,
                    [
                        k(egui::Key::ArrowLeft),
                        k(egui::Key::ArrowRight),
                        k(egui::Key::ArrowUp),
                        k(egui::Key::ArrowDown),
                        k(egui::Key::Plus) || k(egui::Key::Equals),
                        k(egui::Key::Minus),
                    ],
                )
            });
            cam.zoom_by(f64::from(zoom) * (f64::from(scroll) * 0.002).exp());
            let step = 12.0;
            if keys[0] {
                cam.drag(-step, 0.0);
            }
            if keys[1] {
                cam.drag(step, 0.0);
            }
            if keys[2] {
                cam.drag(0.0, -step);
            }
            if keys[3] {
                cam.drag(0.0, step);
            }
            if keys[4] {
                cam.zoom_by(1.15);
            }
            if keys[5] {
                cam.zoom_by(1.0 / 1.15);
            }
        }
        self.camera = Some(cam);
        ui.painter()
            .rect_filled(rect, 4.0, egui::Color32::from_rgb(24, 28, 34));
        let Some(surfaces) = job.surfaces.as_ref() else {
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "Boundary surfaces: off",
                egui::FontId::proportional(14.0),
                egui::Color32::from_rgb(200, 200, 210),
            );
            return;
        };
        let scene = scene_of(surfaces, state, state.surface.color_by_omega);
        let key = SceneKey {
            generation: job.generation,
            camera: cam,
            size: [rect.width() as i32, rect.height() as i32],
            slice: scene.slice,
            point: scene.point,
            by_omega: state.surface.color_by_omega,
        };
        let proj = Projection::new(&scene, cam, [rect.width(), rect.height()]);
        if self.cache.as_ref().is_none_or(|(k, _, _)| *k != key) {
            let t0 = Instant::now();
            let vertices = proj.triangles();
            self.build_ms = 1e3 * t0.elapsed().as_secs_f64();
            self.triangles = vertices.len() / 3;
            self.builds += 1;
            self.uploads += 1;
            self.cache = Some((key, Arc::new(vertices), self.uploads));
        }
        if let Some((_, vertices, generation)) = &self.cache {
            paint_surfaces(ui, rect, vertices, *generation, gpu);
        }
        self.labels_ui(ui, rect, &proj, surfaces, state);
    }

    /// The axes' names at their ends, the regions' counts, the colour bar's range.
    fn labels_ui(
        &self,
        ui: &egui::Ui,
        rect: egui::Rect,
        proj: &Projection<'_>,
        surfaces: &Surfaces,
        state: &ExplorerState,
    ) {
        let s = &state.surface;
        let (v, l, p) = (state.window.v, state.window.l, s.range());
        let at = |q: [f64; 3]| {
            let u = proj.screen_unit(q);
            rect.min + egui::vec2(u[0] * rect.width(), u[1] * rect.height())
        };
        let text = egui::Color32::from_rgb(220, 220, 230);
        let font = egui::FontId::proportional(14.0);
        let painter = ui.painter_at(rect);
        for (q, name) in [
            ([v.1, l.0, p.0], format!("V {:.2}", v.1)),
            ([v.0, l.1, p.0], format!("L {:.1}", l.1)),
            ([v.0, l.0, p.1], format!("{} {}", third_label(s.third), p.1)),
            ([v.0, l.0, p.0], "0".to_string()),
        ] {
            painter.text(at(q), egui::Align2::LEFT_BOTTOM, name, font.clone(), text);
        }
        // the largest regions' unstable-root counts (0: stable)
        let mut regions = surfaces.regions.clone();
        regions.sort_by_key(|r| std::cmp::Reverse(r.cells));
        for r in regions.iter().take(6) {
            let c = if r.unstable == 0 {
                egui::Color32::from_rgb(120, 200, 255)
            } else {
                egui::Color32::from_rgb(255, 170, 120)
            };
            painter.text(
                at(r.label_at),
                egui::Align2::CENTER_CENTER,
                r.unstable.to_string(),
                egui::FontId::proportional(16.0),
                c,
            );
        }
        if s.color_by_omega {
            // the colour bar: f/f_n from its lowest to its highest on the Hopf surfaces
            let bar = egui::Rect::from_min_size(
                rect.right_top() + egui::vec2(-26.0, 10.0),
                egui::vec2(10.0, (rect.height() * 0.4).min(160.0)),
            );
            let n = 12;
            for k in 0..n {
                let t = 1.0 - k as f64 / (n - 1) as f64;
                let c = shade_color(t).map(|x| (x.clamp(0.0, 1.0) * 255.0) as u8);
                let h = bar.height() / n as f32;
                painter.rect_filled(
                    egui::Rect::from_min_size(
                        bar.min + egui::vec2(0.0, k as f32 * h),
                        egui::vec2(bar.width(), h + 0.5),
                    ),
                    0.0,
                    egui::Color32::from_rgb(c[0], c[1], c[2]),
                );
            }
            painter.text(
                bar.left_top(),
                egui::Align2::RIGHT_TOP,
                "f/f_n high ",
                egui::FontId::proportional(11.0),
                text,
            );
            painter.text(
                bar.left_bottom(),
                egui::Align2::RIGHT_BOTTOM,
                "low ",
                egui::FontId::proportional(11.0),
                text,
            );
        }
    }
}
