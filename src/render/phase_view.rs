//! The wgpu side of the phase-space view: a line-list pipeline of its own in egui-wgpu's callback
//! resources (the tyre view's vertex format and shader), and a paint callback that uploads the
//! projected segments of [`super::phase_scene`] and draws them into the view rect.

use super::phase_scene::{OrbitCamera, PhaseCurve, axis_label_positions, phase_lines};
use super::scene::Vertex;
use super::tyre_view::{MAX_VERTICES, vertex_pipeline};
use eframe::egui_wgpu::{self, CallbackTrait, wgpu};

/// GPU resources of the phase view.
pub struct PhaseRenderer {
    pipeline: wgpu::RenderPipeline,
    vertices: wgpu::Buffer,
}

impl PhaseRenderer {
    /// Creates the pipeline and stores it in the renderer's callback resources. Call once at start-up.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let (pipeline, vertices) = vertex_pipeline(
            render_state,
            "phase_view",
            wgpu::PrimitiveTopology::LineList,
        );
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(PhaseRenderer { pipeline, vertices });
    }
}

struct PhaseCallback {
    vertices: Vec<Vertex>,
}

impl PhaseCallback {
    fn count(&self) -> usize {
        // whole segments only
        self.vertices.len().min(MAX_VERTICES) & !1
    }
}

impl CallbackTrait for PhaseCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get::<PhaseRenderer>() {
            let n = self.count();
            queue.write_buffer(&r.vertices, 0, bytemuck::cast_slice(&self.vertices[..n]));
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<PhaseRenderer>() {
            pass.set_pipeline(&r.pipeline);
            pass.set_vertex_buffer(0, r.vertices.slice(..));
            pass.draw(0..self.count() as u32, 0..1);
        }
    }
}

/// Draws the curves into a `height` tall view (a dark panel behind, axis labels on top); a drag
/// turns the camera. Without wgpu (`gpu` false: tests, a failed adapter) the same segments are
/// drawn by egui's painter.
pub fn phase_view_ui(
    ui: &mut egui::Ui,
    curves: &[PhaseCurve],
    cam: &mut OrbitCamera,
    gpu: bool,
    height: f32,
) -> egui::Response {
    let size = egui::vec2(ui.available_width(), height);
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::drag());
    if response.dragged() {
        let d = response.drag_delta();
        cam.drag(d.x, d.y);
    }
    ui.painter()
        .rect_filled(rect, 4.0, egui::Color32::from_rgb(24, 28, 34));
    let aspect = f64::from(rect.width() / rect.height().max(1.0));
    let vertices = phase_lines(curves, cam, aspect);
    if gpu {
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            PhaseCallback { vertices },
        ));
    } else {
        let at = |p: [f32; 2]| {
            rect.min
                + egui::vec2(
                    (0.5 + 0.5 * p[0]) * rect.width(),
                    (0.5 - 0.5 * p[1]) * rect.height(),
                )
        };
        for w in vertices.chunks_exact(2) {
            let c = w[0].color.map(|x| (x.clamp(0.0, 1.0) * 255.0) as u8);
            ui.painter().line_segment(
                [at(w[0].pos), at(w[1].pos)],
                egui::Stroke::new(
                    1.0,
                    egui::Color32::from_rgba_unmultiplied(c[0], c[1], c[2], c[3]),
                ),
            );
        }
    }
    let labels = axis_label_positions(curves, cam, aspect);
    for (p, name) in labels.iter().zip(["ψ", "dψ/dt", "q"]) {
        let at = rect.min + egui::vec2(p[0] * rect.width(), p[1] * rect.height());
        ui.painter().text(
            at,
            egui::Align2::LEFT_BOTTOM,
            name,
            egui::FontId::proportional(14.0),
            egui::Color32::from_rgb(220, 220, 230),
        );
    }
    response
}
