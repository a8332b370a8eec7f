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
        // wgpu's web backend is chosen at build time: web/build.sh builds the page twice, with the
        // cargo feature `webgpu` (no shader translator: the smaller download) and with `webgl`, and
        // index.html loads the WebGPU build only where the browser gives it a WebGPU adapter.
        // A build with both (a developer's `--features webgl,webgpu`) asks for WebGL2 unless the
        // URL has `?webgpu`: asking for WebGPU where the browser has none makes Chromium print
        // "No available adapters." on the console.
        let mut options = eframe::WebOptions::default();
        if let eframe::egui_wgpu::WgpuSetup::CreateNew(setup) = &mut options.wgpu_options.wgpu_setup
        {
            setup.instance_descriptor.backends = web_backends();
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

/// The wgpu backends this build asks for (see `main`).
#[cfg(target_arch = "wasm32")]
fn web_backends() -> eframe::wgpu::Backends {
    use eframe::wgpu::Backends;
    let has_webgl = cfg!(feature = "webgl");
    let has_webgpu = cfg!(feature = "webgpu");
    let want_webgpu = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .is_some_and(|q| q.contains("webgpu"));
    if has_webgpu && (!has_webgl || want_webgpu) {
        Backends::BROWSER_WEBGPU
    } else {
        Backends::GL
    }
}
