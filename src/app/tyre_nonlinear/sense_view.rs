//! The senses on a tyre chart: each Hopf boundary drawn through its computed points, solid where
//! the bifurcation is supercritical (first Lyapunov coefficient l₁ < 0), dashed where it is
//! subcritical (l₁ > 0), dotted grey where l₁ is within its error (a stretch between points of
//! different senses split at its middle), the Bautin points (l₁ = 0) as diamonds, points without
//! a sense as grey crosses, and the bistable zones (linearly stable, with a stable cycle) shaded.
//! Drawing only (the runs of one sense come from `sense_job::sense_runs`).

use crate::app::tyre_nonlinear::sense_job::{SenseJob, sense_runs};
use crate::orbit::criticality::Sense;
use egui::Color32;
use egui_plot::{Line, LineStyle, MarkerShape, PlotUi, Points, Polygon};

const SUPER: Color32 = Color32::from_rgb(110, 0, 20);
const SUB: Color32 = Color32::from_rgb(230, 90, 0);
const UNDECIDED: Color32 = Color32::from_rgb(120, 120, 120);
const BAUTIN: Color32 = Color32::from_rgb(0, 110, 160);
const BISTABLE: Color32 = Color32::from_rgba_premultiplied(120, 70, 0, 90);

/// The senses and the bistable zones over a chart in its own coordinates.
pub fn senses_overlay(plot: &mut PlotUi<'_>, job: &SenseJob) {
    for z in &job.zones {
        plot.polygon(
            Polygon::new("bistable (stable rolling and a stable cycle)", z.0.clone())
                .fill_color(BISTABLE)
                .stroke(egui::Stroke::new(1.0, Color32::from_rgb(200, 120, 0))),
        );
    }
    // the points sensed so far, in order along their curves (the pool's arrive in any order)
    for (sense, run) in sense_runs(&job.sensed_in_order) {
        let (name, colour, style) = match sense {
            Sense::Supercritical => ("Hopf, supercritical", SUPER, LineStyle::Solid),
            Sense::Subcritical => ("Hopf, subcritical", SUB, LineStyle::dashed_dense()),
            Sense::Undecided => (
                "Hopf, sense undecided (|l1| within its error)",
                UNDECIDED,
                LineStyle::dotted_dense(),
            ),
        };
        if run.len() >= 2 {
            plot.line(
                Line::new(name, run.clone())
                    .color(colour)
                    .width(3.0)
                    .style(style),
            );
        }
        plot.points(Points::new(name, run).radius(2.5).color(colour));
    }
    if !job.bautin_points.is_empty() {
        let b: Vec<[f64; 2]> = job.bautin_points.iter().map(|p| [p.v, p.l]).collect();
        plot.points(
            Points::new("Bautin point (l1 = 0: the sense changes)", b)
                .shape(MarkerShape::Diamond)
                .filled(true)
                .radius(6.0)
                .color(BAUTIN),
        );
    }
    let failed: Vec<[f64; 2]> = job
        .sensed_in_order
        .iter()
        .filter(|p| p.sense.is_none())
        .map(|p| [p.v, p.l])
        .collect();
    if !failed.is_empty() {
        plot.points(
            Points::new("no sense found", failed)
                .shape(MarkerShape::Cross)
                .radius(4.0)
                .color(Color32::from_rgb(110, 110, 110)),
        );
    }
}

/// The senses' status: progress and mesh on one row, the legend of the lines (coloured, with
/// the counts) on the next.
pub fn senses_status_ui(
    ui: &mut egui::Ui,
    job: &SenseJob,
) -> Option<crate::app::export::request::ExportFormat> {
    let mut export = None;
    let (sup, sub, none) = job.counts();
    let all = job.points.len();
    ui.horizontal(|ui| {
        let f = job.done as f32 / all.max(1) as f32;
        let bar = ui.add(
            egui::ProgressBar::new(f)
                .desired_width(120.0)
                .text(format!("senses {}/{all}", job.done)),
        );
        crate::app::widgets::handles::mark(ui, "senses.progress", bar.rect);
        // the senses are drawn over the chart: their PNG and SVG are the chart's, with them
        // (carried out by the caller once the chart is drawn)
        export = crate::app::export::request::export_buttons_ui(ui, "senses");
        if let Some((d, n)) = job.zone_progress() {
            ui.add(
                egui::ProgressBar::new(d as f32 / n.max(1) as f32)
                    .desired_width(120.0)
                    .text(format!("zones {d}/{n}")),
            );
        }
        ui.label(format!(
            "mesh {} (coarse, for speed), longest point {:.2} s",
            crate::app::tyre_nonlinear::sense_job::PAGE_MESH,
            job.tasks.max_step_s
        ));
    });
    ui.horizontal_wrapped(|ui| {
        ui.label("Hopf boundary:");
        ui.label(egui::RichText::new(format!("solid: {sup} supercritical")).color(SUPER));
        ui.label(egui::RichText::new(format!("dashed: {sub} subcritical")).color(SUB));
        if none > 0 {
            ui.label(format!("crosses or dots: {none} without a decided sense"));
        }
        if !job.bautin_points.is_empty() {
            ui.label(
                egui::RichText::new(format!(
                    "diamonds: {} Bautin point(s), where l1 changes sign",
                    job.bautin_points.len()
                ))
                .color(BAUTIN),
            );
        }
        if job.zones_wanted {
            ui.label(
                egui::RichText::new(format!("shaded: {} bistable zone(s)", job.zones.len()))
                    .color(Color32::from_rgb(200, 120, 0)),
            );
        }
    });
    export
}
