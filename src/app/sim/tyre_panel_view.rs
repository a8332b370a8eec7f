//! The deforming tyre (wgpu) and its view controls: the scene from the simulation (contact line,
//! sliding points, track), the enlarged (hero) view, the tilt and exaggeration controls.

use crate::app::sim::sim_job::SimJob;
use crate::app::state::explorer_state::ExplorerState;
use crate::app::widgets::layout::Hero;
use crate::render::{TyreScene, tyre_view_ui};

/// The largest |ψ| of the last 10 s of samples (the camera keeps the wheel in view over it).
pub fn recent_psi_span_rad(job: &SimJob) -> f64 {
    let psi = &job.trace.psi_rad;
    let from = psi.len().saturating_sub(2000);
    psi[from..]
        .iter()
        .filter(|p| p.is_finite())
        .fold(0.0f64, |m, p| m.max(p.abs()))
}

/// The tyre seen from above with the current contact line and the track.
pub fn tyre_scene(job: &SimJob, state: &ExplorerState) -> TyreScene {
    let a = state.sim.half_contact_m;
    let mut scene = TyreScene {
        caster_m: state.params.l * a,
        relaxation_m: state.params.effective_sigma() * a,
        exaggeration: state.sim.exaggeration,
        tilt_rad: state.sim.tilt_deg.clamp(0.0, 80.0).to_radians(),
        psi_span_rad: recent_psi_span_rad(job),
        line_scale: if state.projector { 1.6 } else { 1.0 },
        ..TyreScene::default()
    };
    if let Some(r) = job.rigid() {
        scene.caster_m = state.params.l * r.length_m;
        scene.half_contact_m = 0.002;
        scene.relaxation_m = 0.0;
        scene.wheel_radius_m = 0.04;
        scene.psi_rad = r.psi_rad();
        scene.pin_offset_m = r.q_m();
    }
    if let Some(sim) = job.sim() {
        let line = sim.line();
        scene.psi_rad = sim.psi_rad();
        scene.contact_line_m = line
            .x
            .iter()
            .zip(sim.deformation_m())
            .map(|(x, q)| [*x, *q])
            .collect();
        scene.sliding = (0..line.x.len()).map(|i| sim.sliding(i)).collect();
        scene.track_m = job.track_m(scene.exaggeration);
    }
    scene
}

/// The tyre view in `size` with its buttons above it (Enlarge / Full screen, or Back) and the
/// exaggeration factor written over it; returns where the user asked the view to go. Marked as
/// `view.tyre`, `button.hero` (enlarge or back) and `button.fullscreen`.
pub fn tyre_hero_ui(
    ui: &mut egui::Ui,
    job: &SimJob,
    state: &mut ExplorerState,
    gpu: bool,
    hero: Hero,
    size: egui::Vec2,
) -> Option<Hero> {
    let mut asked = None;
    ui.allocate_ui_with_layout(size, egui::Layout::top_down(egui::Align::Min), |ui| {
        ui.set_max_width(size.x);
        ui.horizontal_wrapped(|ui| {
            let (label, to, tip) = match hero {
                Hero::Off => (
                    "Enlarge",
                    Hero::Central,
                    "Show the tyre in the central area",
                ),
                _ => ("Back", Hero::Off, "The tyre back beside the plots"),
            };
            let b = ui.button(label).on_hover_text(tip);
            crate::app::widgets::handles::mark(ui, "button.hero", b.rect);
            if b.clicked() {
                asked = Some(to);
            }
            if hero != Hero::Full {
                let f = ui
                    .button("Full screen")
                    .on_hover_text("The tyre over the whole window (Back or Esc returns)");
                crate::app::widgets::handles::mark(ui, "button.fullscreen", f.rect);
                if f.clicked() {
                    asked = Some(Hero::Full);
                }
            }
            view_controls_ui(ui, &mut state.sim);
        });
        let h = ui.available_height().max(40.0);
        let view_size = egui::vec2(size.x, h);
        if let Some(r) = job.rigid() {
            // the rigid wheel has its own view: the caster from above and the contact point's track
            let track = job.rigid_track_m();
            let rect = crate::app::sim::rigid_top_view::rigid_top_view_ui(ui, r, &track, view_size);
            crate::app::widgets::handles::mark_view(ui, "view.tyre", rect);
            crate::app::widgets::handles::mark(ui, "view.rigid", rect);
        } else if gpu {
            let scene = tyre_scene(job, state);
            let view = tyre_view_ui(ui, &scene, view_size);
            crate::app::widgets::handles::mark_view(ui, "view.tyre", view.rect);
            exaggeration_label_ui(ui, view.rect, &scene, state.projector);
        } else {
            let (rect, _) = ui.allocate_exact_size(view_size, egui::Sense::hover());
            ui.painter()
                .rect_filled(rect, 4.0, egui::Color32::from_rgb(24, 28, 34));
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "The tyre view needs the wgpu renderer.",
                egui::FontId::proportional(13.0),
                egui::Color32::LIGHT_GRAY,
            );
            crate::app::widgets::handles::mark_view(ui, "view.tyre", rect);
        }
    });
    asked
}

/// Runs `add` in a child ui whose whole space is `rect`, clipped to it.
pub fn fixed_rect_ui<R>(
    ui: &mut egui::Ui,
    rect: egui::Rect,
    add: impl FnOnce(&mut egui::Ui) -> R,
) -> R {
    let builder = egui::UiBuilder::new()
        .max_rect(rect)
        .layout(egui::Layout::top_down(egui::Align::Min));
    ui.scope_builder(builder, |ui| {
        ui.set_clip_rect(rect.intersect(ui.clip_rect()));
        add(ui)
    })
    .inner
}

/// The drawing's settings beside the tyre view: the exaggeration of q and the camera's tilt. In a
/// wrapped row each label starts a new row together with its slider when the two do not fit in what
/// is left of the row (a slider does not wrap by itself: it would be cut at the row's end).
pub fn view_controls_ui(ui: &mut egui::Ui, s: &mut crate::app::state::explorer_state::SimSettings) {
    labelled_slider_break(ui);
    ui.label("q x");
    ui.add(
        egui::Slider::new(&mut s.exaggeration, 1.0..=20.0)
            .logarithmic(true)
            .max_decimals(1),
    )
    .on_hover_text("The contact line's deformation is drawn exaggerated by this factor");
    labelled_slider_break(ui);
    ui.label("tilt");
    ui.add(
        egui::Slider::new(&mut s.tilt_deg, 0.0..=70.0)
            .suffix("°")
            .max_decimals(0),
    )
    .on_hover_text("0°: from above; tilted: the wheel stands up as a disc");
}

/// Ends a wrapped row when a short label, a slider and its value box no longer fit in it.
fn labelled_slider_break(ui: &mut egui::Ui) {
    let spacing = ui.spacing();
    // the label (20-30 points), the rail, the value box (at least interact_size.x) and the gaps
    let needed =
        36.0 + spacing.slider_width + spacing.interact_size.x + 3.0 * spacing.item_spacing.x;
    if ui.available_size_before_wrap().x < needed {
        ui.end_row();
    }
}

/// Writes the exaggeration factor and the colours' meaning in the view's top-left corner, one per
/// line (so that the projector's larger text stays inside a narrow view).
fn exaggeration_label_ui(ui: &egui::Ui, rect: egui::Rect, scene: &TyreScene, projector: bool) {
    let size = if projector { 15.0 } else { 12.0 };
    let text = if scene.exaggeration > 1.0 + 1e-6 {
        format!(
            "deformation q x{:.1}\ntails: sigma = {:.0} mm\nred-orange: sliding",
            scene.exaggeration,
            1e3 * scene.relaxation_m
        )
    } else {
        format!(
            "deformation q true size\ntails: sigma = {:.0} mm\nred-orange: sliding",
            1e3 * scene.relaxation_m
        )
    };
    ui.painter().text(
        rect.left_top() + egui::vec2(6.0, 4.0),
        egui::Align2::LEFT_TOP,
        text,
        egui::FontId::proportional(size),
        egui::Color32::from_rgb(230, 232, 236),
    );
}
