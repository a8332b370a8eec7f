//! Shimmy Explorer: the app, as a native window or (wasm32) on the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    env_logger::init();
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 820.0])
            .with_title("Shimmy Explorer"),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "Shimmy Explorer",
        options,
        Box::new(|cc| Ok(Box::new(shimmy::app::ExplorerApp::new(cc)))),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use eframe::wasm_bindgen::JsCast as _;
    // Errors only: wgpu and egui-wgpu log environment notices (no WebGPU adapter, software
    // rasteriser) as warnings, which are not the user's business.
    eframe::WebLogger::init(log::LevelFilter::Error).ok();
    wasm_bindgen_futures::spawn_local(async {
        let document = web_sys::window().and_then(|w| w.document());
        let Some(document) = document else { return };
        let canvas = document
            .get_element_by_id("the_canvas_id")
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let Some(canvas) = canvas else {
            log::error!("no <canvas id=the_canvas_id> on the page");
            return;
        };
        // wgpu on WebGL2 by default: asking for a WebGPU adapter where the browser has none makes
        // Chromium print "No available adapters." on the console. `?webgpu` in the URL opts in.
        let mut options = eframe::WebOptions::default();
        let want_webgpu = web_sys::window()
            .and_then(|w| w.location().search().ok())
            .is_some_and(|q| q.contains("webgpu"));
        if !want_webgpu
            && let eframe::egui_wgpu::WgpuSetup::CreateNew(setup) =
                &mut options.wgpu_options.wgpu_setup
        {
            setup.instance_descriptor.backends = eframe::wgpu::Backends::GL;
        }
        let result = eframe::WebRunner::new()
            .start(
                canvas,
                options,
                Box::new(|cc| Ok(Box::new(shimmy::app::ExplorerApp::new(cc)))),
            )
            .await;
        if let Some(body) = document.body() {
            match result {
                Ok(()) => {
                    let _ = body.dataset().set("eframe", "ready");
                }
                Err(e) => {
                    let _ = body.dataset().set("eframe", "failed");
                    body.set_inner_html(&format!("<p style='color:#e66;font:16px sans-serif;padding:2em'>Shimmy Explorer could not start: {e:?}</p>"));
                }
            }
        }
    });
}
