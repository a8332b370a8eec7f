//! The explorer's charts are fixed views: their windows come from the physics (the seed's figure,
//! the sweep's range), and a click means "put the operating point here", so egui_plot's own drag,
//! zoom, scroll, boxed zoom and double-click reset are all off.

use egui_plot::Plot;

/// A plot of `size` with axis labels and no navigation of its own.
pub fn fixed_plot<'a>(id: &str, size: egui::Vec2, x_label: &'a str, y_label: &'a str) -> Plot<'a> {
    crate::app::widgets::ticks::nice_ticks(Plot::new(id))
        .width(size.x)
        .height(size.y)
        .x_axis_label(x_label)
        .y_axis_label(y_label)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
}
