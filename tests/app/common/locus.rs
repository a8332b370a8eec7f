use serde_json::Value;
use shimmy::app::ExplorerState;
use shimmy::app::chart::locus_job::{LocusJob, LocusKey};
use shimmy::app::state::explorer_state::RigChart;
use shimmy::app::tasks::PoolJob;
use std::time::Duration;

pub(crate) fn cli(args: &str) -> Value {
    let argv: Vec<String> = args.split_whitespace().map(String::from).collect();
    let s = shimmy_cli::run(&argv, &|| 0.0).expect("the CLI answers");
    serde_json::from_str(&s).expect("JSON")
}

/// The state with the rig chart of J_A+ and the operating point at (v, l).
pub(crate) fn rig_state(extra: f64, v: f64, l: f64) -> ExplorerState {
    let mut s = ExplorerState::default();
    assert!(s.show_rig_chart(RigChart::fig_5_10(extra), v, l));
    s
}

/// Runs the job to its end in 6 ms slices, here (no workers).
pub(crate) fn run_job(state: &ExplorerState) -> LocusJob {
    let mut job = LocusJob::new(LocusKey::of(state));
    let mut here = crate::common::pool::here();
    while job.advance(Duration::from_millis(6), &mut here) {}
    assert!(job.is_complete());
    job
}
