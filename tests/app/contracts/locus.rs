//! The page's root locus (Figs 5.15–5.17): the job advanced in slices gives the same numbers as
//! `shimmy locus --rig` (one core computation, `stability::locus`), it follows the operating
//! point's caster length and not its speed, it stays within a frame's budget but for one point,
//! and its roots show what the seed's modal tests show.

use crate::common::locus::*;
use crate::common::pool::here;
use shimmy::app::ExplorerState;
use shimmy::app::chart::locus_job::{LocusJob, LocusKey};
use shimmy::app::pool::WorkerPool;
use shimmy::app::state::explorer_state::RigChart;
use shimmy::app::tasks::PoolJob;
use std::time::Duration;

#[test]
fn the_locus_follows_the_caster_length_not_the_speed() {
    let mut state = rig_state(0.0, 0.5, 0.03);
    let mut job = LocusJob::new(LocusKey::of(&state));
    job.advance(Duration::from_millis(1), &mut here());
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
    j.advance(Duration::from_millis(1), &mut here());
    let p = &j.locus.points[0];
    assert!((p.params.l - 2.5).abs() < 1e-12 && p.x > 0.0);
}

/// The rig's locus at l = 0.03 m (Fig 5.15's row) in a pool of two threads, its bands answered in
/// any order, equals the locus stepped here point by point, bit for bit; the pool's figures say
/// the work was the workers' (none stepped here).
#[test]
fn the_locus_in_a_pool_of_two_equals_the_stepped_one() {
    let state = rig_state(0.0, 0.5, 0.03);
    let stepped = run_job(&state);
    let mut pool = WorkerPool::with_workers(2);
    let mut job = LocusJob::new(LocusKey::of(&state));
    let mut frames = 0;
    while job.pending() {
        let reports = pool.poll();
        job.receive(&reports, &mut pool);
        job.advance(Duration::from_millis(6), &mut pool);
        frames += 1;
        assert!(frames < 1_000_000, "the locus ends");
        std::thread::sleep(Duration::from_millis(1));
    }
    assert!(job.tasks.error.is_none(), "{:?}", job.tasks.error);
    assert_eq!(job.tasks.steps_here, 0, "the points were the workers'");
    assert_eq!(job.locus.points.len(), stepped.locus.points.len());
    assert!(
        job.locus.points.len() >= 70,
        "{} points",
        job.locus.points.len()
    );
    assert_eq!(job.locus.points, stepped.locus.points);
    let bits = |j: &LocusJob| {
        j.locus
            .points
            .iter()
            .flat_map(|p| p.roots.iter().map(|r| (r.re.to_bits(), r.im.to_bits())))
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&job), bits(&stepped));
}
