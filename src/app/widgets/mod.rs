//! Widgets shared by the views: the parameter panel, the presets bar, fixed plot windows, PNG
//! export, the page's fonts and the stable names of widgets for the end-to-end tests.

pub mod fixed_plot;
pub mod fonts;
pub mod handles;
pub mod layout;
pub mod params_ui;
pub mod plot_key;
pub mod png_export;
pub mod presets_ui;
pub mod ticks;
