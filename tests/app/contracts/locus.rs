//! The page's root locus (Figs 5.15–5.17): the job advanced in slices gives the same numbers as
//! `shimmy locus --rig` (one core computation, `stability::locus`), it follows the operating
//! point's caster length and not its speed, it stays within a frame's budget but for one point,
//! and its roots show what the seed's modal tests show.

use crate::common::locus::*;
use shimmy::app::ExplorerState;
use shimmy::app::chart::locus_job::{LocusJob, LocusKey};
use shimmy::app::state::explorer_state::RigChart;
use std::time::Duration;

#[test]
fn the_locus_follows_the_caster_length_not_the_speed() {
    let mut state = rig_state(0.0, 0.5, 0.03);
    let mut job = LocusJob::new(LocusKey::of(&state));
    job.advance(Duration::from_millis(1));
    let done = job.locus.points.len();
    assert!(done >= 1);
    // a new speed on the same row: the same job, nothing recomputed
    let rig = RigChart::fig_5_10(0.0);
    assert!(state.set_rig_point(&rig, 0.9, 0.03));
    assert!(!job.sync(&state));
    assert_eq!(job.locus.points.len(), done);
    // another caster length: a new locus
    assert!(state.set_rig_point(&rig, 0.9, 0.06));
    assert!(job.sync(&state));
    assert!(job.locus.points.is_empty());
    // the dimensionless chart: V at the point's L
    let mut s = ExplorerState::default();
    let mut j = LocusJob::new(LocusKey::of(&s));
    s.params.v = 0.31;
    assert!(!j.sync(&s));
    s.params.l = 2.5;
    assert!(j.sync(&s));
    j.advance(Duration::from_millis(1));
    let p = &j.locus.points[0];
    assert!((p.params.l - 2.5).abs() < 1e-12 && p.x > 0.0);
}
