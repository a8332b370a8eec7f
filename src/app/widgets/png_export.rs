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

/// The pixels of `image` (the viewport, `pixels_per_point` pixels a point) inside `rect` (points),
/// clipped to the image; an error where nothing of it is on screen.
pub fn crop(
    image: &egui::ColorImage,
    rect: egui::Rect,
    pixels_per_point: f32,
) -> Result<egui::ColorImage, String> {
    let [w, h] = image.size;
    let px = |x: f32, n: usize| ((x * pixels_per_point).round().max(0.0) as usize).min(n);
    let (x0, x1) = (px(rect.min.x, w), px(rect.max.x, w));
    let (y0, y1) = (px(rect.min.y, h), px(rect.max.y, h));
    if !(rect.is_finite() && x1 > x0 && y1 > y0) {
        return Err("PNG: the plot is not on screen".into());
    }
    let mut pixels = Vec::with_capacity((x1 - x0) * (y1 - y0));
    for row in y0..y1 {
        pixels.extend_from_slice(&image.pixels[row * w + x0..row * w + x1]);
    }
    Ok(egui::ColorImage::new([x1 - x0, y1 - y0], pixels))
}
