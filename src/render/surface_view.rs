//! The wgpu side of the boundary surfaces' 3-D view: a triangle-list pipeline of its own (the tyre
//! view's vertex format and shader, a larger buffer) in egui-wgpu's callback resources, and a paint
//! callback that uploads the projected, depth-sorted triangles of [`super::surface_scene`] only
//! when they changed (a new generation), and draws them into the view rect.

use super::scene::Vertex;
use super::tyre_view::vertex_pipeline_with;
use eframe::egui_wgpu::{self, CallbackTrait, wgpu};
use std::sync::Arc;

/// Vertices the view's buffer holds (a third as many triangles; 6 MB of GPU memory).
pub const SURFACE_MAX_VERTICES: usize = 262_144;

/// GPU resources of the surfaces' view.
pub struct SurfaceRenderer {
    pipeline: wgpu::RenderPipeline,
    vertices: wgpu::Buffer,
    /// The generation of the vertices in the buffer.
    uploaded: Option<u64>,
    count: u32,
}

impl SurfaceRenderer {
    /// Creates the pipeline and stores it in the renderer's callback resources. Call once at start-up.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let (pipeline, vertices) = vertex_pipeline_with(
            render_state,
            "surface_view",
            wgpu::PrimitiveTopology::TriangleList,
            SURFACE_MAX_VERTICES,
        );
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(SurfaceRenderer {
                pipeline,
                vertices,
                uploaded: None,
                count: 0,
            });
    }
}

/// One frame's drawing: the vertices (shared with the view's cache) and their generation.
pub struct SurfaceCallback {
    /// Triangle-list vertices, back to front.
    pub vertices: Arc<Vec<Vertex>>,
    /// Changes whenever `vertices` do.
    pub generation: u64,
}

impl CallbackTrait for SurfaceCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get_mut::<SurfaceRenderer>()
            && r.uploaded != Some(self.generation)
        {
            // whole triangles only
            let n = self.vertices.len().min(SURFACE_MAX_VERTICES) / 3 * 3;
            queue.write_buffer(&r.vertices, 0, bytemuck::cast_slice(&self.vertices[..n]));
            r.uploaded = Some(self.generation);
            r.count = n as u32;
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<SurfaceRenderer>() {
            pass.set_pipeline(&r.pipeline);
            pass.set_vertex_buffer(0, r.vertices.slice(..));
            pass.draw(0..r.count, 0..1);
        }
    }
}

/// Draws `vertices` into `rect`: through wgpu where it runs (`gpu`), else with egui's painter (the
/// tests, a failed adapter), as one mesh.
pub fn paint_surfaces(
    ui: &egui::Ui,
    rect: egui::Rect,
    vertices: &Arc<Vec<Vertex>>,
    generation: u64,
    gpu: bool,
) {
    if gpu {
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            SurfaceCallback {
                vertices: vertices.clone(),
                generation,
            },
        ));
        return;
    }
    let mut mesh = egui::Mesh::default();
    for v in vertices.iter() {
        let at = rect.min
            + egui::vec2(
                (0.5 + 0.5 * v.pos[0]) * rect.width(),
                (0.5 - 0.5 * v.pos[1]) * rect.height(),
            );
        let c = v.color.map(|x| (x.clamp(0.0, 1.0) * 255.0) as u8);
        let i = mesh.vertices.len() as u32;
        mesh.colored_vertex(
            at,
            egui::Color32::from_rgba_unmultiplied(c[0], c[1], c[2], c[3]),
        );
        mesh.indices.push(i);
    }
    ui.painter().add(egui::Shape::mesh(mesh));
}
