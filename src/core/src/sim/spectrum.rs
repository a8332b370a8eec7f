//! Amplitude spectra (FFT by `rustfft`) and short-time spectra (waterfall) of sampled signals.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// One-sided amplitude spectrum.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Spectrum {
    /// Frequencies [Hz], 0 … Nyquist.
    pub freq_hz: Vec<f64>,
    /// Amplitude of a sinusoid at that frequency (Hann window, corrected for its gain).
    pub amplitude: Vec<f64>,
}

impl Spectrum {
    /// Spectrum of `x` sampled every `dt_s` (mean removed, Hann window). Empty for < 4 samples or a
    /// bad step.
    pub fn of(x: &[f64], dt_s: f64) -> Spectrum {
        let n = x.len();
        if n < 4 || !(dt_s > 0.0 && dt_s.is_finite()) || !x.iter().all(|v| v.is_finite()) {
            return Spectrum::default();
        }
        let mean = x.iter().sum::<f64>() / n as f64;
        let window =
            |i: usize| 0.5 - 0.5 * libm::cos(2.0 * std::f64::consts::PI * i as f64 / n as f64);
        let mut buf: Vec<Complex<f64>> = x
            .iter()
            .enumerate()
            .map(|(i, v)| Complex::new((v - mean) * window(i), 0.0))
            .collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut buf);
        let half = n / 2 + 1;
        // Hann's coherent gain is ½; one-sided doubles: |X| · 2 / (n · ½).
        let scale = 4.0 / n as f64;
        Spectrum {
            freq_hz: (0..half).map(|k| k as f64 / (n as f64 * dt_s)).collect(),
            amplitude: buf[..half].iter().map(|c| c.norm() * scale).collect(),
        }
    }

    /// The frequency of the largest peak above 0 Hz, refined by a parabola through the three bins
    /// around it [Hz].
    pub fn dominant_hz(&self) -> Option<f64> {
        let n = self.amplitude.len();
        if n < 3 {
            return None;
        }
        let k = (1..n).max_by(|&a, &b| self.amplitude[a].total_cmp(&self.amplitude[b]))?;
        let df = self.freq_hz[1] - self.freq_hz[0];
        if k + 1 >= n {
            return Some(self.freq_hz[k]);
        }
        let (a, b, c) = (
            self.amplitude[k - 1],
            self.amplitude[k],
            self.amplitude[k + 1],
        );
        let den = a - 2.0 * b + c;
        let shift = if den.abs() > 0.0 {
            0.5 * (a - c) / den
        } else {
            0.0
        };
        Some(self.freq_hz[k] + shift.clamp(-0.5, 0.5) * df)
    }

    /// Local maxima above `fraction` of the largest amplitude, by frequency [Hz].
    pub fn peaks_hz(&self, fraction: f64) -> Vec<f64> {
        let top = self.amplitude.iter().skip(1).fold(0.0f64, |m, v| m.max(*v));
        (2..self.amplitude.len().saturating_sub(1))
            .filter(|&k| {
                let a = &self.amplitude;
                a[k] > a[k - 1] && a[k] >= a[k + 1] && a[k] >= fraction * top
            })
            .map(|k| self.freq_hz[k])
            .collect()
    }
}

/// Short-time spectra: windows of `window` samples every `hop` samples; one [`Spectrum`] each, with
/// its centre time (samples from the start × dt) [s].
pub fn waterfall(x: &[f64], dt_s: f64, window: usize, hop: usize) -> Vec<(f64, Spectrum)> {
    if window < 4 || hop == 0 || x.len() < window {
        return Vec::new();
    }
    (0..=(x.len() - window) / hop)
        .map(|j| {
            let s = j * hop;
            (
                (s as f64 + 0.5 * window as f64) * dt_s,
                Spectrum::of(&x[s..s + window], dt_s),
            )
        })
        .collect()
}
