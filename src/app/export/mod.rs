//! Every plot's data as CSV and its picture as PNG and SVG (issue 23): the tables are built from the jobs'
//! results on a click (never per frame), in long form where a plot draws several series (a
//! `series` column names each), and saved through the platform (a download in the page).
//!
//! - `csv_table`: the table and its text
//! - `request`: the plots' export buttons and the requests they queue for the shell
//! - `svg`: a plot drawn from its own shapes (egui's paint list) as SVG
//! - `sweep_csv`: Fig 5.23c's sweep, basin edge and orbit branches (pure rolling and sliding)
//! - `rigid_csv`: Fig 3.8's fold chart (Hopf marks, fold curves, bistable polygons) and the
//!   bifurcation diagram's branches
//! - `linear_csv`: the root locus and the chart's Hopf senses

pub mod csv_table;
pub mod linear_csv;
pub mod request;
pub mod rigid_csv;
pub mod svg;
pub mod sweep_csv;
