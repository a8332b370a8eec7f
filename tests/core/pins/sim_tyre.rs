//! The tyre simulation's pins.

use crate::common::sim_tyre::{config, run};

/// Point A's simulated shimmy frequency, 2.040 Hz (the seed prints none for A; shooting finds
/// the same orbit at 2.0403 Hz, docs/validation.md).
#[test]
fn pin_point_a_simulated_frequency_hz() {
    let (_, tr) = run(config("A"), 32.0);
    let f = tr
        .summary()
        .and_then(|s| s.frequency_hz)
        .expect("a frequency");
    assert!((f - 2.040).abs() < 0.005, "f = {f} Hz");
}
