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
}

/// An export the shell carries out.
#[derive(Clone, Debug, PartialEq)]
pub enum ExportRequest {
    /// Save this text.
    Csv {
        /// File name.
        name: String,
        /// The CSV text.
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

/// The two small buttons, named `<id>.csv` and `<id>.png` for the page's scripts; the one clicked.
pub fn export_buttons_ui(ui: &mut egui::Ui, id: &str) -> Option<ExportFormat> {
    let mut clicked = None;
    for (label, format, hover) in [
        ("CSV", ExportFormat::Csv, "This plot's data as CSV"),
        ("PNG", ExportFormat::Png, "This plot as a PNG image"),
    ] {
        let b = ui.small_button(label).on_hover_text(hover);
        let suffix = if format == ExportFormat::Csv {
            "csv"
        } else {
            "png"
        };
        crate::app::widgets::handles::mark(ui, &format!("{id}.{suffix}"), b.rect);
        if b.clicked() {
            clicked = Some(format);
        }
    }
    clicked
}

/// Carries out a click on a plot's buttons: the table (built only now) or the plot's picture,
/// saved as `shimmy-<file>.csv` / `.png`.
pub fn on_export(
    ctx: &egui::Context,
    click: Option<ExportFormat>,
    file: &str,
    rect: egui::Rect,
    table: impl FnOnce() -> CsvTable,
) {
    let request = match click {
        None => return,
        Some(ExportFormat::Csv) => ExportRequest::Csv {
            name: format!("shimmy-{file}.csv"),
            text: table().to_csv(),
        },
        Some(ExportFormat::Png) => ExportRequest::Png {
            name: format!("shimmy-{file}.png"),
            rect,
        },
    };
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<Vec<ExportRequest>>(queue_id())
            .push(request)
    });
}

/// The requests queued this frame (for the shell).
pub fn take_requests(ctx: &egui::Context) -> Vec<ExportRequest> {
    ctx.data_mut(|d| d.remove_temp::<Vec<ExportRequest>>(queue_id()))
        .unwrap_or_default()
}
