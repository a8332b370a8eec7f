//! Which arrangement of the views suits the screen (issue 12, "the classroom"): side panels on a
//! laptop or a projector, a tab bar (Chart | Tyre | Simulation | Parameters | Lessons) on a phone
//! or a portrait tablet; the tyre view as the hero (the central area, or the whole window); and the
//! projector mode's larger text and lines.

/// The arrangement of the views.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayoutKind {
    /// Parameters on the left, the chart and the root locus in the centre, the simulation below.
    Wide,
    /// One view at a time under a tab bar (phones, portrait tablets, short landscape screens).
    Tabs,
}

/// Narrower than this (in egui points) the views go under tabs: two panels beside a chart leave it
/// less than ≈ 500 points then, and the simulation's four plots do not fit a row.
pub const TABS_BELOW_WIDTH: f32 = 900.0;
/// Lower than this the side-panel layout leaves the chart too little height (a phone held
/// landscape, 844×390).
pub const TABS_BELOW_HEIGHT: f32 = 560.0;

impl LayoutKind {
    /// The layout for a screen of `width` × `height` egui points (after the zoom).
    pub fn for_screen(width: f32, height: f32) -> LayoutKind {
        if width < TABS_BELOW_WIDTH || height < TABS_BELOW_HEIGHT {
            LayoutKind::Tabs
        } else {
            LayoutKind::Wide
        }
    }
}

/// The tabs of the tab layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Tab {
    /// The stability chart and the root locus.
    #[default]
    Chart,
    /// The tyre view with the simulation's controls.
    Tyre,
    /// The simulation's plots.
    Simulation,
    /// Parameters, the operating point, presets.
    Parameters,
    /// The guided lessons.
    Lessons,
}

impl Tab {
    /// Every tab, in the bar's order.
    pub const ALL: [Tab; 5] = [
        Tab::Chart,
        Tab::Tyre,
        Tab::Simulation,
        Tab::Parameters,
        Tab::Lessons,
    ];

    /// The tab's label.
    pub fn label(self) -> &'static str {
        match self {
            Tab::Chart => "Chart",
            Tab::Tyre => "Tyre",
            Tab::Simulation => "Simulation",
            Tab::Parameters => "Parameters",
            Tab::Lessons => "Lessons",
        }
    }

    /// Its widget handle (`tab.chart`, ...).
    pub fn handle(self) -> &'static str {
        match self {
            Tab::Chart => "tab.chart",
            Tab::Tyre => "tab.tyre",
            Tab::Simulation => "tab.simulation",
            Tab::Parameters => "tab.parameters",
            Tab::Lessons => "tab.lessons",
        }
    }
}

/// Where the tyre view is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Hero {
    /// In the simulation panel, beside the plots.
    #[default]
    Off,
    /// In the central area, in place of the chart.
    Central,
    /// Over the whole window (and the browser's full screen on the page).
    Full,
}

/// The zoom factor of egui (points per CSS pixel × this): 1, or 1.6 in projector mode.
pub fn zoom_for(projector: bool) -> f32 {
    if projector { 1.6 } else { 1.0 }
}

/// Widths of plotted lines [points]: thicker in projector mode.
pub fn line_width(projector: bool) -> f32 {
    if projector { 2.8 } else { 1.5 }
}

fn projector_id() -> egui::Id {
    egui::Id::unique("shimmy_projector_mode")
}

/// Records for this frame whether projector mode is on (read by [`plot_line_width`]).
pub fn set_projector(ctx: &egui::Context, projector: bool) {
    ctx.data_mut(|d| d.insert_temp(projector_id(), projector));
}

/// The line width of plots for the frame being drawn (see [`set_projector`]).
pub fn plot_line_width(ui: &egui::Ui) -> f32 {
    line_width(
        ui.ctx()
            .data(|d| d.get_temp(projector_id()).unwrap_or(false)),
    )
}

/// Touch-friendly spacing for the tab layout: taller buttons and sliders, more room between them.
pub fn touch_style_ui(ui: &mut egui::Ui) {
    let s = ui.spacing_mut();
    s.interact_size.y = s.interact_size.y.max(30.0);
    s.button_padding = egui::vec2(10.0, 6.0);
    s.item_spacing = egui::vec2(10.0, 8.0);
    s.slider_width = s.slider_width.max(170.0);
}
