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
