//! Fig 5.23 from the page's sweep job: the seed's linearly unstable range ≈ 0.44–0.75 m/s, the
//! stable branch ≲ 0.02 rad, the heating inside 0.25–0.6 m/s.

use crate::common::pool::here;
use crate::common::tyre_nonlinear::*;
use shimmy::app::tasks::PoolJob;
use shimmy::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use shimmy::sim::sweep::Direction;
use web_time::Duration;

/// Panels (b)–(d) of Fig 5.23 from the page's job, stepped under a 6 ms budget as the frames do:
/// the linearly unstable interval ≈ 0.44–0.75 m/s, the stable branch ≲ 0.02 rad, the down
/// sweep's cycle below the lower Hopf speed with the unstable branch under it, the heating
/// inside 0.25–0.6 m/s.
#[test]
fn the_sweep_job_gives_fig_5_23_in_slices() {
    let s = settings(0.3, 0.8, 6);
    let mut job = TyreSweepJob::default();
    job.sync(&s);
    assert!(job.tasks.error.is_none(), "{:?}", job.tasks.error);
    // the plan is the first task: nothing is computed by the restart itself
    assert!(job.unstable_intervals.is_empty() && job.result.linear.is_empty());
    let (mut frames, mut last_done) = (0u64, 0usize);
    while job.advance(Duration::from_millis(6), &mut here()) {
        frames += 1;
        assert!(frames < 1_000_000);
        let (done, all) = job.progress();
        assert!(done >= last_done && done <= all, "{done}/{all}");
        last_done = done;
    }
    assert!(job.tasks.error.is_none(), "{:?}", job.tasks.error);
    assert_eq!(
        job.unstable_intervals.len(),
        1,
        "{:?}",
        job.unstable_intervals
    );
    let (lo, hi) = job.unstable_intervals[0];
    eprintln!("linearly unstable {lo:.4}–{hi:.4} m/s");
    assert!((lo - 0.44).abs() <= 0.02 && (hi - 0.75).abs() <= 0.02);
    let (done, all) = job.progress();
    eprintln!(
        "sweep: {frames} frames, {} steps; progress {done}/{all}",
        job.tasks.steps_here
    );
    assert_eq!(done, all);
    assert!(frames > 100, "sliced over frames: {frames}");
    let r = &job.result;
    assert_eq!(r.points.len(), 12);
    for p in &r.points {
        eprintln!(
            "{:?} v = {:.2}: {} A = {:.3e} rad P = {:.4} W",
            p.direction, p.v_m_per_s, p.outcome, p.amplitude_psi_rad, p.mean_sliding_power_w
        );
        // the stable branch stays small (≲ 0.02 rad)
        assert!(p.amplitude_psi_rad <= 0.021, "{p:?}");
    }
    for e in &r.unstable {
        eprintln!("edge {e:?}");
    }
    let down = r
        .points
        .iter()
        .find(|p| p.direction == Direction::Down && (p.v_m_per_s - 0.4).abs() < 1e-9)
        .expect("down sweep at 0.4");
    assert!(
        down.outcome == "cycle" && down.amplitude_psi_rad > 5e-3,
        "{down:?}"
    );
    let edge = r
        .unstable
        .iter()
        .find(|e| (e.v_m_per_s - 0.4).abs() < 1e-9)
        .expect("the unstable branch at 0.4 m/s");
    assert!(edge.amplitude_psi_rad > 0.0 && edge.amplitude_psi_rad < down.amplitude_psi_rad);
    let hot = r
        .points
        .iter()
        .max_by(|a, b| a.mean_sliding_power_w.total_cmp(&b.mean_sliding_power_w))
        .expect("points");
    assert!(
        (0.25..=0.6).contains(&hot.v_m_per_s) && hot.mean_sliding_power_w > 0.1,
        "{hot:?}"
    );
}
