//! Amplitude and frequency of a settled oscillation from a sampled signal.

/// (amplitude, frequency [Hz]) of `x(t)` over samples with t ≥ `from`: the largest |x| and the
/// mean period between upward zero crossings (linear interpolation). `None` with fewer than two
/// crossings.
pub fn amplitude_and_frequency(t: &[f64], x: &[f64], from: f64) -> Option<(f64, f64)> {
    let start = t.iter().position(|&s| s >= from)?;
    let (t, x) = (&t[start..], &x[start..]);
    let amp = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut ups = Vec::new();
    for k in 1..x.len() {
        if x[k - 1] < 0.0 && x[k] >= 0.0 {
            let f = x[k - 1] / (x[k - 1] - x[k]);
            ups.push(t[k - 1] + f * (t[k] - t[k - 1]));
        }
    }
    if ups.len() < 2 {
        return None;
    }
    let period = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
    Some((amp, 1.0 / period))
}

/// [`amplitude_and_frequency`] fed one sample at a time, in O(1) memory: the same largest |x| and
/// the same mean period between the first and last upward zero crossings (same interpolation), so
/// a long run need not keep its integration steps (`shimmy simulate --model rigid --t-end 3600`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettledMotion {
    from: f64,
    amp: f64,
    started: bool,
    prev: Option<(f64, f64)>,
    first_up: f64,
    last_up: f64,
    ups: usize,
}

impl SettledMotion {
    /// Considers samples with t ≥ `from`.
    pub fn new(from: f64) -> Self {
        SettledMotion {
            from,
            amp: 0.0,
            started: false,
            prev: None,
            first_up: 0.0,
            last_up: 0.0,
            ups: 0,
        }
    }

    /// One sample (t ascending).
    pub fn push(&mut self, t: f64, x: f64) {
        if !self.started {
            if t < self.from {
                return;
            }
            self.started = true;
        }
        self.amp = self.amp.max(x.abs());
        if let Some((t0, x0)) = self.prev
            && x0 < 0.0
            && x >= 0.0
        {
            let up = t0 + x0 / (x0 - x) * (t - t0);
            if self.ups == 0 {
                self.first_up = up;
            }
            self.last_up = up;
            self.ups += 1;
        }
        self.prev = Some((t, x));
    }

    /// (amplitude, frequency [Hz]); `None` with fewer than two upward crossings.
    pub fn result(&self) -> Option<(f64, f64)> {
        if !self.started || self.ups < 2 {
            return None;
        }
        let period = (self.last_up - self.first_up) / (self.ups - 1) as f64;
        Some((self.amp, 1.0 / period))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_streaming_summary_equals_the_slice_one_bit_for_bit() {
        let t: Vec<f64> = (0..20_000).map(|k| k as f64 * 1e-3).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&s| 0.7 * (2.0 * std::f64::consts::PI * 3.4 * s).sin() * (1.0 - (-s).exp()))
            .collect();
        for from in [0.0, 5.0, 19.99, 30.0] {
            let mut m = SettledMotion::new(from);
            for (&a, &b) in t.iter().zip(&x) {
                m.push(a, b);
            }
            assert_eq!(
                m.result(),
                amplitude_and_frequency(&t, &x, from),
                "from {from}"
            );
        }
    }
}
