//! The linear picture (seed chs. 3–5): the stability chart in the (V, L) plane, its refinement job,
//! the root locus (Figs 5.15–5.17) and the operating point's characteristic roots.

pub mod chart_job;
pub mod chart_view;
pub mod locus_job;
pub mod locus_view;
pub mod point_view;
