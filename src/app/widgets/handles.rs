//! Stable names for the places of widgets on screen, for the end-to-end tests (and anyone
//! scripting the page): a widget that tests use is marked with [`mark`] while it is drawn; at the
//! end of a frame [`take`] hands the frame's marks to the platform, which publishes them on the
//! page (`document.body.dataset.widgets`, only when they changed). A test then clicks a widget by
//! its name, not by a pixel position that any layout change would move.
//!
//! Each entry is `[x, y, w, h]` in egui points relative to the canvas's top-left corner, the part
//! of the widget inside its clip rectangle (a widget scrolled out of view has no entry). Sliders
//! are marked by their rail (`slider.*`): a click at a fraction f of its width sets the value
//! min + f (max − min) for a linear slider (up to the handle's radius at each end). Plots are
//! marked by their frame (`chart`, ...) and, as `<name>.data`, by their data window
//! `[x_min, y_min, x_max − x_min, y_max − y_min]` in plot coordinates (y upwards).

/// The marks of one frame, in the order they were drawn.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Handles {
    entries: Vec<(String, [f32; 4])>,
}

impl Handles {
    /// Sets `name` to `value` (a later mark of the same name in the frame wins).
    pub fn put(&mut self, name: &str, value: [f32; 4]) {
        match self.entries.iter_mut().find(|(n, _)| n == name) {
            Some((_, v)) => *v = value,
            None => self.entries.push((name.to_string(), value)),
        }
    }

    /// The value under `name`, if it was marked.
    pub fn get(&self, name: &str) -> Option<[f32; 4]> {
        self.entries
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }

    /// The names marked, in drawing order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.entries.iter().map(|(n, _)| n.as_str())
    }

    /// A JSON object `{"name":[x,y,w,h],...}`; screen values are multiplied by `scale` (CSS pixels
    /// per egui point) and rounded to 0.1, data windows (`*.data`) and tick counts (`*.ticks`) are
    /// written as they are.
    pub fn to_json(&self, scale: f32) -> String {
        let mut out = String::from("{");
        for (i, (name, v)) in self.entries.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            // names are this crate's literals and preset names: no quote or backslash to escape
            let clean: String = name.chars().filter(|c| *c != '"' && *c != '\\').collect();
            out.push_str(&format!("\"{clean}\":["));
            for (j, x) in v.iter().enumerate() {
                if j > 0 {
                    out.push(',');
                }
                // data windows and tick counts are not screen values
                let x = if name.ends_with(".data") || name.ends_with(".ticks") {
                    *x
                } else {
                    (x * scale * 10.0).round() / 10.0
                };
                // JSON has no NaN or infinity
                if x.is_finite() {
                    out.push_str(&format!("{x}"));
                } else {
                    out.push_str("null");
                }
            }
            out.push(']');
        }
        out.push('}');
        out
    }
}

fn id() -> egui::Id {
    egui::Id::unique("shimmy_widget_handles")
}

/// Marks `rect` (screen, in points) as the widget `name`, clipped to what `ui` shows.
pub fn mark(ui: &egui::Ui, name: &str, rect: egui::Rect) {
    let r = rect.intersect(ui.clip_rect());
    if !r.is_positive() {
        return;
    }
    let value = [r.min.x, r.min.y, r.width(), r.height()];
    ui.ctx()
        .data_mut(|d| d.get_temp_mut_or_default::<Handles>(id()).put(name, value));
}

/// Marks a main view (the chart, the tyre, the locus, a plot) by its whole rect, not clipped: the
/// end-to-end tests check that it lies inside the window with a useful size, so a view cut off
/// at the window's edge shows as one reaching beyond it. Nothing is marked for a view that is
/// wholly outside what `ui` shows.
pub fn mark_view(ui: &egui::Ui, name: &str, rect: egui::Rect) {
    if !rect.intersect(ui.clip_rect()).is_positive() {
        return;
    }
    let value = [rect.min.x, rect.min.y, rect.width(), rect.height()];
    ui.ctx()
        .data_mut(|d| d.get_temp_mut_or_default::<Handles>(id()).put(name, value));
}

/// Marks a slider's rail: the slider is the first part of `response` (egui lays out the rail,
/// then the value and the label, vertically centred in one row), `ui.spacing().slider_width` wide.
pub fn mark_slider(ui: &egui::Ui, name: &str, response: &egui::Response) {
    let r = response.rect;
    let h = ui.spacing().interact_size.y.min(r.height());
    let w = ui.spacing().slider_width.min(r.width());
    let rail = egui::Rect::from_min_size(
        egui::pos2(r.left(), r.center().y - 0.5 * h),
        egui::vec2(w, h),
    );
    mark(ui, name, rail);
}

/// Marks a plot: its frame as `name`, its data window as `name.data` and the number of tick
/// numbers on its x and y axes as `name.ticks` (for the e2e test: every plot has numbers).
pub fn mark_plot(ui: &egui::Ui, name: &str, transform: &egui_plot::PlotTransform) {
    let frame = *transform.frame();
    mark(ui, name, frame);
    if ui.clip_rect().intersects(frame) {
        let b = transform.bounds();
        let (min, max) = (b.min(), b.max());
        let value = [
            min[0] as f32,
            min[1] as f32,
            (max[0] - min[0]) as f32,
            (max[1] - min[1]) as f32,
        ];
        let data = format!("{name}.data");
        let ticks = format!("{name}.ticks");
        let (nx, ny) = crate::app::widgets::ticks::labelled_ticks(transform);
        ui.ctx().data_mut(|d| {
            let h = d.get_temp_mut_or_default::<Handles>(id());
            h.put(&data, value);
            h.put(&ticks, [nx as f32, ny as f32, 0.0, 0.0]);
        });
    }
}

/// The frame's marks; clears them for the next frame.
pub fn take(ctx: &egui::Context) -> Handles {
    ctx.data_mut(|d| d.remove_temp::<Handles>(id()))
        .unwrap_or_default()
}

/// Where `name` was marked so far this frame (screen, in points), or [`egui::Rect::NOTHING`].
pub fn rect_of(ctx: &egui::Context, name: &str) -> egui::Rect {
    ctx.data(|d| d.get_temp::<Handles>(id()))
        .and_then(|h| h.get(name))
        .map_or(egui::Rect::NOTHING, |[x, y, w, h]| {
            egui::Rect::from_min_size(egui::pos2(x, y), egui::vec2(w, h))
        })
}
