//! Running a chart job to its end as the app's frames do: the pool's finished tasks taken, then
//! the job advanced.

use shimmy::app::chart::chart_job::ChartJob;
use shimmy::app::pool::WorkerPool;
use web_time::Duration;

/// Frames until `job` is done (bounded: a job that never ends fails the test).
pub fn finish(job: &mut ChartJob, pool: &mut WorkerPool) -> usize {
    let mut frames = 0;
    loop {
        let done = pool.poll();
        job.receive(&done, pool);
        job.advance(Duration::from_millis(50), pool);
        if !job.pending() {
            return frames;
        }
        frames += 1;
        assert!(frames < 1_000_000, "the chart job does not end");
        if pool.pending() > 0 {
            std::thread::sleep(Duration::from_micros(200));
        }
    }
}
