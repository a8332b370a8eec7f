//! Tick numbers on every plot (issue 23): the 1–2–5 grid steps and the labelled step's spacing.

use egui_plot::GridInput;
use shimmy::app::widgets::ticks::{nice_marks, nice_step, tick_label};

#[test]
fn steps_are_one_two_five() {
    assert_eq!(nice_step(0.013), 0.02);
    assert_eq!(nice_step(0.02), 0.02);
    assert_eq!(nice_step(0.03), 0.05);
    assert_eq!(nice_step(0.07), 0.1);
    assert_eq!(nice_step(4.0), 5.0);
    assert_eq!(nice_step(f64::NAN), 1.0);
}

/// The case of the sweep diagram at 1400×900: 0.2–0.9 m/s over 340 points had no x numbers with
/// egui_plot's powers of ten (steps 0.1 at 48 points, under its 60-point label spacing, or 1).
/// Now x labels are painted from 30 points apart (at full strength from 40) and the labelled step
/// is at least 40 points wide; the medium step stays under 30 (no half-faded numbers between).
#[test]
fn a_short_speed_axis_gets_labelled_marks_40_points_apart() {
    let (lo, hi, px) = (0.2, 0.9, 340.0);
    let base = (hi - lo) / px * 8.0;
    let marks = nice_marks(GridInput {
        bounds: (lo, hi),
        base_step_size: base,
    });
    let labelled: Vec<f64> = marks
        .iter()
        .filter(|m| m.step_size / (hi - lo) * px >= 30.0)
        .map(|m| m.value)
        .collect();
    assert!(labelled.len() >= 3, "{labelled:?}");
    let spacing_px = (labelled[1] - labelled[0]) / (hi - lo) * px;
    assert!(
        spacing_px >= 40.0,
        "{labelled:?}: {spacing_px} points apart"
    );
    assert!(marks.iter().all(|m| m.value >= lo && m.value <= hi));
}

/// Each tick's number shows the digits its step needs (0.05 steps: two decimals).
#[test]
fn tick_numbers_carry_their_steps_decimals() {
    assert_eq!(tick_label(0.05, 0.05), "0.05");
    assert_eq!(tick_label(-0.1, 0.05), "-0.10");
    assert_eq!(tick_label(0.4, 0.2), "0.4");
    assert_eq!(tick_label(15.0, 5.0), "15");
    assert_eq!(tick_label(-1e-17, 0.1), "0.0");
}
