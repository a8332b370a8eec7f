//! Tick numbers on every plot (issue 23). egui_plot's default grid steps are powers of ten, and
//! it paints an x tick label only where labels are at least 60 points apart (fading in up to 80):
//! on a 340-point axis over 0.2–0.9 m/s the steps are 0.1 (48 points: too close) or 1 (no
//! multiple inside the range), so the axis had no numbers at all. These steps are 1–2–5 numbers,
//! the labelled x step at least 40 points wide and x labels painted from 30 points apart; the
//! labelled y step 20–50 points (y labels need only a line's height): every axis about 100
//! points long carries two numbers or more.

use egui_plot::{AxisHints, GridInput, GridMark, Plot};

/// The plot with 1–2–5 grid steps and their numbers on both axes.
pub fn nice_ticks(plot: Plot<'_>) -> Plot<'_> {
    // x labels from 40 points apart (egui_plot's default 60 leaves a 230-point axis over ±170 mm
    // one number); the axis titles are set on these hints by the caller's `x_axis_label`
    let x = AxisHints::new_x()
        .label_spacing(LABEL_SPACING.0..=LABEL_SPACING.0 + 10.0)
        .formatter(|m, _| tick_label(m.value, m.step_size));
    let y = AxisHints::new_y()
        .label_spacing(LABEL_SPACING.1..=LABEL_SPACING.1 + 10.0)
        .formatter(|m, _| tick_label(m.value, m.step_size));
    plot.x_grid_spacer(nice_marks)
        .y_grid_spacer(nice_marks_y)
        .custom_x_axes(vec![x])
        .custom_y_axes(vec![y])
}

/// A tick's number with the decimals its step needs: egui_plot's own formatter rounds
/// −log10(step), which gives 0.05 one decimal (the ψ axis read 0.1, 0.1, 0.0, −0.1, −0.1).
pub fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step.is_finite() && step > 0.0 {
        libm::ceil(-libm::log10(step) - 1e-9).clamp(0.0, 12.0) as usize
    } else {
        0
    };
    // −0.0 reads as 0
    let v = if value.abs() < 0.5 * step { 0.0 } else { value };
    format!("{v:.decimals$}")
}

/// The smallest 1, 2 or 5 × 10^k at or above `x` (> 0).
pub fn nice_step(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let p = 10f64.powi(libm::floor(libm::log10(x)) as i32);
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= x * (1.0 - 1e-12))
        .unwrap_or(10.0 * p)
}

/// egui_plot's smallest grid line spacing [points] (its `grid_spacing` default, 8–300).
const MIN_LINE_SPACING: f64 = 8.0;
/// The spacing below which egui_plot paints no x and no y tick label [points] (fading in over the
/// next 10 points), set on the axes by [`nice_ticks`].
const LABEL_SPACING: (f32, f32) = (30.0, 20.0);

/// How many tick numbers a plot drawn with [`nice_ticks`] shows on its x and y axes: the marks of
/// the finest of its three steps that egui_plot labels (spaced beyond its label spacing) inside
/// the bounds. The rule is egui_plot's (`AxisWidget::add_tick_labels`), counted from the plot's
/// transform.
pub fn labelled_ticks(t: &egui_plot::PlotTransform) -> (usize, usize) {
    let frame = t.frame();
    let b = t.bounds();
    let count = |lo: f64, hi: f64, px: f64, min_label: f64, factors: [f64; 3]| -> usize {
        if !(px > 0.0 && hi > lo) {
            return 0;
        }
        let per_px = (hi - lo) / px;
        let base = per_px * MIN_LINE_SPACING;
        let steps = steps_of(base, factors);
        let Some(step) = steps.iter().find(|s| **s / per_px > min_label) else {
            return 0;
        };
        let (a, z) = (libm::ceil(lo / step), libm::floor(hi / step));
        if z >= a { (z - a) as usize + 1 } else { 0 }
    };
    (
        count(
            b.min()[0],
            b.max()[0],
            frame.width() as f64,
            f64::from(LABEL_SPACING.0),
            X_FACTORS,
        ),
        count(
            b.min()[1],
            b.max()[1],
            frame.height() as f64,
            f64::from(LABEL_SPACING.1),
            Y_FACTORS,
        ),
    )
}

/// The x grid's steps over egui_plot's base step (8 points): minor, medium, labelled (≥ 40 points
/// apart, where the labels are at full strength).
const X_FACTORS: [f64; 3] = [1.0, 2.5, 5.0];
/// The y grid's: y labels need only 20 points (one line of text), so a short plot (a laptop's
/// 90-point-high contact line over ±276 mm) keeps two or three numbers: the labelled step is the
/// first 1–2–5 number ≥ 2.5 × base (20–50 points apart).
const Y_FACTORS: [f64; 3] = [1.0, 1.5, 2.5];

/// The 1–2–5 steps at or above `base` × each factor.
fn steps_of(base: f64, factors: [f64; 3]) -> [f64; 3] {
    factors.map(|f| nice_step(f * base))
}

/// The x grid marks: minor lines at the finest sensible 1–2–5 step (egui_plot's base step, its
/// minimum line spacing), medium at ≥ 2.5× it, labelled at ≥ 5× it (≥ 40 points apart, where
/// the x labels are at full strength).
pub fn nice_marks(input: GridInput) -> Vec<GridMark> {
    marks_with(input, X_FACTORS)
}

/// The y grid marks: as [`nice_marks`] with steps of 1, 1.5 and 2.5 × the base.
pub fn nice_marks_y(input: GridInput) -> Vec<GridMark> {
    marks_with(input, Y_FACTORS)
}

fn marks_with(input: GridInput, factors: [f64; 3]) -> Vec<GridMark> {
    let base = input.base_step_size;
    let (lo, hi) = input.bounds;
    if !(base.is_finite() && base > 0.0 && lo.is_finite() && hi.is_finite() && hi > lo) {
        return Vec::new();
    }
    let steps = steps_of(base, factors);
    let mut marks = Vec::new();
    // the finest step's multiples inside the bounds, each with the largest step it is a multiple of
    let first = libm::ceil(lo / steps[0]) as i64;
    let last = libm::floor(hi / steps[0]) as i64;
    if last - first > 10_000 {
        return Vec::new();
    }
    for i in first..=last {
        let value = i as f64 * steps[0];
        let step_size = steps
            .iter()
            .rev()
            .find(|s| {
                let k = value / **s;
                (k - libm::round(k)).abs() < 1e-6
            })
            .copied()
            .unwrap_or(steps[0]);
        marks.push(GridMark { value, step_size });
    }
    marks
}
