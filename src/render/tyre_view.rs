//! The wgpu side of the tyre view: a pipeline kept in egui-wgpu's callback resources (created once)
//! and a paint callback that uploads the scene's triangles and draws them into the view rect.

use super::scene::{TyreScene, Vertex};
use eframe::egui_wgpu::{self, CallbackTrait, wgpu};
use wgpu::util::DeviceExt;

const SHADER: &str = r#"
struct VsOut { @builtin(position) pos: vec4<f32>, @location(0) color: vec4<f32> };
@vertex fn vs_main(@location(0) pos: vec2<f32>, @location(1) color: vec4<f32>) -> VsOut {
    var o: VsOut;
    o.pos = vec4<f32>(pos, 0.0, 1.0);
    o.color = color;
    return o;
}
@fragment fn fs_main(i: VsOut) -> @location(0) vec4<f32> { return i.color; }
"#;

/// Most vertices one frame can draw (the buffer is allocated once).
pub const MAX_VERTICES: usize = 65_536;

/// GPU resources of the tyre view.
pub struct TyreRenderer {
    pipeline: wgpu::RenderPipeline,
    vertices: wgpu::Buffer,
}

/// A pipeline of coloured vertices in NDC (the tyre view's triangles, the phase view's lines) and a
/// vertex buffer of [`MAX_VERTICES`], allocated once.
pub(crate) fn vertex_pipeline(
    render_state: &egui_wgpu::RenderState,
    label: &str,
    topology: wgpu::PrimitiveTopology,
) -> (wgpu::RenderPipeline, wgpu::Buffer) {
    vertex_pipeline_with(render_state, label, topology, MAX_VERTICES)
}

/// [`vertex_pipeline`] with a buffer of `capacity` vertices.
pub(crate) fn vertex_pipeline_with(
    render_state: &egui_wgpu::RenderState,
    label: &str,
    topology: wgpu::PrimitiveTopology,
    capacity: usize,
) -> (wgpu::RenderPipeline, wgpu::Buffer) {
    let device = &render_state.device;
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(SHADER.into()),
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[],
        immediate_size: 0,
    });
    let attributes = wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x4];
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &attributes,
            })],
        },
        primitive: wgpu::PrimitiveState {
            topology,
            ..Default::default()
        },
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: render_state.target_format,
                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    });
    let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytemuck::cast_slice(&vec![
            Vertex {
                pos: [0.0; 2],
                color: [0.0; 4]
            };
            capacity
        ]),
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
    });
    (pipeline, vertices)
}

impl TyreRenderer {
    /// Creates the pipeline and stores it in the renderer's callback resources. Call once at start-up.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let (pipeline, vertices) = vertex_pipeline(
            render_state,
            "tyre_view",
            wgpu::PrimitiveTopology::TriangleList,
        );
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(TyreRenderer { pipeline, vertices });
    }
}

struct TyreCallback {
    vertices: Vec<Vertex>,
}

impl CallbackTrait for TyreCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get::<TyreRenderer>() {
            let n = self.vertices.len().min(MAX_VERTICES);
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
        if let Some(r) = resources.get::<TyreRenderer>() {
            let n = self.vertices.len().min(MAX_VERTICES) as u32;
            pass.set_pipeline(&r.pipeline);
            pass.set_vertex_buffer(0, r.vertices.slice(..));
            pass.draw(0..n, 0..1);
        }
    }
}

/// Draws the scene into a `size` rect at `ui`'s cursor (a dark panel behind it).
pub fn tyre_view_ui(ui: &mut egui::Ui, scene: &TyreScene, size: egui::Vec2) -> egui::Response {
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::hover());
    ui.painter()
        .rect_filled(rect, 4.0, egui::Color32::from_rgb(24, 28, 34));
    let aspect = f64::from(rect.width() / rect.height().max(1.0));
    let vertices = scene.triangles(aspect);
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        TyreCallback { vertices },
    ));
    response
}
