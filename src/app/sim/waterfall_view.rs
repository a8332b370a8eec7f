//! The waterfall of a_t = l_p ψ̈: short-time amplitude spectra (1.28 s Hann windows, hop 0.32 s) of
//! the recent samples as an image in the (t, f) plane, rebuilt only when new samples arrived.

use crate::app::sim::sim_job::SimJob;
use crate::sim::spectrum::waterfall;
use egui_plot::{Plot, PlotImage, PlotPoint};

/// Samples per window and per hop (200 Hz sampling).
const WINDOW: usize = 256;
const HOP: usize = 64;
/// Highest frequency shown [Hz].
const F_MAX_HZ: f64 = 20.0;

/// The texture and what it was built from.
#[derive(Default)]
pub struct WaterfallView {
    texture: Option<egui::TextureHandle>,
    key: (usize, u64),
    extent: [f64; 4],
}

impl WaterfallView {
    /// Rebuilds the image if the samples changed; draws the plot.
    pub fn ui(&mut self, ui: &mut egui::Ui, job: &SimJob, width: f32, height: f32) {
        let tr = &job.trace;
        let key = (tr.len(), tr.t_s.last().copied().unwrap_or(0.0).to_bits());
        if key != self.key && tr.len() > WINDOW {
            self.key = key;
            let dt = tr.t_s[1] - tr.t_s[0];
            let cols = waterfall(&tr.tangential_acceleration_m_per_s2(), dt, WINDOW, HOP);
            if let Some((_, first)) = cols.first() {
                let bins = first
                    .freq_hz
                    .iter()
                    .take_while(|f| **f <= F_MAX_HZ)
                    .count()
                    .max(1);
                let top = cols
                    .iter()
                    .flat_map(|(_, s)| s.amplitude[..bins].iter())
                    .fold(1e-12f64, |m, a| m.max(*a));
                let mut img = egui::ColorImage::filled([cols.len(), bins], egui::Color32::BLACK);
                for (c, (_, s)) in cols.iter().enumerate() {
                    for b in 0..bins {
                        // rows from the top: highest frequency first
                        let v = (s.amplitude[b] / top).sqrt().clamp(0.0, 1.0) as f32;
                        img[(c, bins - 1 - b)] = heat(v);
                    }
                }
                self.texture = Some(ui.ctx().load_texture(
                    "waterfall",
                    img,
                    egui::TextureOptions::NEAREST,
                ));
                let t0 = tr.t_s[0];
                let half = 0.5 * WINDOW as f64 * dt;
                let df = first.freq_hz.get(1).copied().unwrap_or(1.0);
                self.extent = [
                    t0 + half,
                    t0 + half + (cols.len() - 1).max(1) as f64 * HOP as f64 * dt,
                    0.0,
                    bins as f64 * df,
                ];
            }
        }
        let [t0, t1, f0, f1] = self.extent;
        crate::app::widgets::ticks::nice_ticks(Plot::new("waterfall"))
            .width(width)
            .height(height)
            .x_axis_label("t [s]")
            .y_axis_label("f [Hz] (a_t)")
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .show(ui, |p| {
                if let Some(tex) = &self.texture {
                    p.image(PlotImage::new(
                        "waterfall of a_t",
                        tex.id(),
                        PlotPoint::new(0.5 * (t0 + t1), 0.5 * (f0 + f1)),
                        egui::vec2((t1 - t0).max(1e-3) as f32, (f1 - f0) as f32),
                    ));
                }
            });
    }
}

/// Black → red → yellow → white.
fn heat(v: f32) -> egui::Color32 {
    let r = (3.0 * v).min(1.0);
    let g = (3.0 * v - 1.0).clamp(0.0, 1.0);
    let b = (3.0 * v - 2.0).clamp(0.0, 1.0);
    egui::Color32::from_rgb((255.0 * r) as u8, (255.0 * g) as u8, (255.0 * b) as u8)
}
