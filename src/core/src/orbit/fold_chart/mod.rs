//! The (v, l) chart of Fig 3.8 at one b_l: the Hopf boundary with its sense, the fold curves of
//! cycles and the bistable region, computed a slice at a time in stages of independent parts
//! ([`FoldChartPlan`]), on one thread ([`FoldChartJob`]) or in a pool (the parts as tasks). The
//! job is generic over the model family ([`crate::orbit::study::StudyFamily`]) and its two chart
//! parameters; [`FoldChartJob::new`] runs it on the rigid wheel.

mod chart;
mod job;
mod part;
mod plan;

pub use chart::{FoldChart, FoldChartSpec, HopfMark, SEED_AMPLITUDE_MAX_RAD};
pub use job::FoldChartJob;
pub use part::{FoldPart, FoldPartJob, FoldPartOutput, FoldPartTask, MAX_TRACE_POINTS, column_v};
pub use plan::{FoldChartPlan, FoldStage, REGION_PART_COLUMNS};
