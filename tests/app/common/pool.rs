//! Pools for the tests: none (every job stepped on the calling thread, as the page without
//! workers), or threads, and running a job to its end as the app's frames do.

use shimmy::app::pool::WorkerPool;

/// No workers: the jobs step on the calling thread under their budgets.
pub fn here() -> WorkerPool {
    WorkerPool::with_workers(0)
}

/// Frames of `frame` (poll the pool, hand its reports over, advance, say whether work is
/// pending) until no work is left (bounded: a job that never ends fails the test). Sleeps a little while the pool works.
pub fn frames_until_done(
    pool: &mut WorkerPool,
    mut frame: impl FnMut(&mut WorkerPool) -> bool,
) -> usize {
    let mut frames = 0;
    loop {
        if !frame(pool) {
            return frames;
        }
        frames += 1;
        assert!(frames < 10_000_000, "the job does not end");
        if pool.pending() > 0 {
            std::thread::sleep(std::time::Duration::from_micros(500));
        }
    }
}
