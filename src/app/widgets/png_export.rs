//! The current view as a PNG file: egui's screenshot of the viewport, encoded by the `png` crate.

use std::sync::{Arc, Mutex};

/// A screenshot requested from the integration and not yet saved.
#[derive(Clone, Default)]
pub struct PendingShot(Arc<Mutex<Option<Arc<egui::ColorImage>>>>);

impl PendingShot {
    /// Asks the integration for a screenshot of the viewport (it arrives after a frame or two).
    pub fn request(&self, ctx: &egui::Context) {
        let slot = self.0.clone();
        let wake = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            // the integration does not repaint when the pixels arrive: ask for the frame that saves them
            wake.request_repaint();
        });
        ctx.request_repaint();
    }

    /// The screenshot, once it arrived.
    pub fn take(&self) -> Option<Arc<egui::ColorImage>> {
        self.0.lock().ok().and_then(|mut s| s.take())
    }
}

/// RGBA PNG bytes of an image.
pub fn encode_png(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let mut rgba = Vec::with_capacity(w * h * 4);
    for c in &image.pixels {
        rgba.extend_from_slice(&c.to_srgba_unmultiplied());
    }
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(|e| format!("PNG: {e}"))?;
    writer
        .write_image_data(&rgba)
        .map_err(|e| format!("PNG: {e}"))?;
    writer.finish().map_err(|e| format!("PNG: {e}"))?;
    Ok(out)
}
