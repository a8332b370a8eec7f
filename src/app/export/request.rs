//! The plots' export buttons ("CSV", "PNG" beside a plot's key) and what a click asks of the shell:
//! a click queues an [`ExportRequest`] in egui's memory; the shell saves it after the frame (a
//! CSV at once, a PNG from the next screenshot cropped to the plot).

use super::csv_table::CsvTable;

/// What a button asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    /// The plot's data.
    Csv,
    /// The plot's picture.
    Png,
    /// The plot's shapes as a vector drawing.
    Svg,
}

/// An export the shell carries out.
#[derive(Clone, Debug, PartialEq)]
pub enum ExportRequest {
    /// Save this text (a CSV table, an SVG drawing).
    Text {
        /// File name.
        name: String,
        /// Its media type.
        mime: &'static str,
        /// The text.
        text: String,
    },
    /// Save the screen's pixels in this rect (points) as a PNG.
    Png {
        /// File name.
        name: String,
        /// The plot's rect, key and axes included.
        rect: egui::Rect,
    },
}

fn queue_id() -> egui::Id {
    egui::Id::unique("shimmy_export_requests")
}

/// The small buttons, named `<id>.csv`, `<id>.png` and `<id>.svg` for the page's scripts; the one
/// clicked.
pub fn export_buttons_ui(ui: &mut egui::Ui, id: &str) -> Option<ExportFormat> {
    let mut clicked = None;
    for (label, format, suffix, hover) in [
        ("CSV", ExportFormat::Csv, "csv", "This plot's data as CSV"),
        ("PNG", ExportFormat::Png, "png", "This plot as a PNG image"),
        (
            "SVG",
            ExportFormat::Svg,
            "svg",
            "This plot as an SVG drawing (its lines, markers and text)",
        ),
    ] {
        let b = ui.small_button(label).on_hover_text(hover);
        crate::app::widgets::handles::mark(ui, &format!("{id}.{suffix}"), b.rect);
        if b.clicked() {
            clicked = Some(format);
        }
    }
    clicked
}

/// Carries out a click on a plot's buttons, after the plot was drawn into `ui` within `rect`: the
/// table (built only now), the plot's picture or its drawing, saved as `shimmy-<file>.csv` / `.png`
/// / `.svg`.
pub fn on_export(
    ui: &egui::Ui,
    click: Option<ExportFormat>,
    file: &str,
    rect: egui::Rect,
    table: impl FnOnce() -> CsvTable,
) {
    let request = match click {
        None => return,
        Some(ExportFormat::Csv) => ExportRequest::Text {
            name: format!("shimmy-{file}.csv"),
            mime: "text/csv",
            text: table().to_csv(),
        },
        Some(ExportFormat::Png) => ExportRequest::Png {
            name: format!("shimmy-{file}.png"),
            rect,
        },
        Some(ExportFormat::Svg) => ExportRequest::Text {
            name: format!("shimmy-{file}.svg"),
            mime: "image/svg+xml",
            text: super::svg::plot_svg(ui.ctx(), ui.layer_id(), rect),
        },
    };
    ui.ctx().data_mut(|d| {
        d.get_temp_mut_or_default::<Vec<ExportRequest>>(queue_id())
            .push(request)
    });
}

/// The requests queued this frame (for the shell).
pub fn take_requests(ctx: &egui::Context) -> Vec<ExportRequest> {
    ctx.data_mut(|d| d.remove_temp::<Vec<ExportRequest>>(queue_id()))
        .unwrap_or_default()
}
