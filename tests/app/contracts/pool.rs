//! The native worker pool (issue 20): a stale job's waiting tasks are dropped before they run (a
//! worker is free again after the tasks it already holds), a bad task gets a typed error back,
//! and a pool of none says that the jobs run on the UI thread.

use shimmy::app::pool::WorkerPool;
use shimmy::job::{JobError, Task, TaskOutput};
use shimmy::model::{ModelKind, ModelParams};
use shimmy::stability::chart::{ChartSpec, StabilityChart};
use web_time::Duration;

fn bands(n: usize) -> Vec<Task> {
    let spec = ChartSpec {
        base: ModelParams::new(ModelKind::String),
        v_range: (0.0, 0.5),
        l_range: (0.0, 6.0),
        n_v: 200,
        n_l: n,
    };
    let mut c = StabilityChart::new(&spec).unwrap();
    std::iter::from_fn(|| c.next_band(1).map(Task::ChartBand)).collect()
}

/// Waits for the pool to empty (bounded), collecting what came back.
fn drain(pool: &mut WorkerPool) -> Vec<(u64, Result<TaskOutput, JobError>)> {
    let mut got = Vec::new();
    for _ in 0..20_000 {
        got.extend(pool.poll());
        if pool.pending() == 0 {
            return got;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    panic!("the pool did not empty: {} pending", pool.pending());
}

#[test]
fn a_stale_jobs_waiting_tasks_are_dropped_before_they_run() {
    let mut pool = WorkerPool::with_workers(2);
    let ids: Vec<u64> = bands(200).into_iter().map(|t| pool.submit(t)).collect();
    // the job is replaced: none of its tasks is wanted any more
    pool.retain_queued(|_| false);
    // only what the two threads already hold (two each at most) still runs
    assert!(pool.pending() <= 4, "{} pending", pool.pending());
    let got = drain(&mut pool);
    assert!(
        got.len() <= 4 && got.iter().all(|(id, _)| ids.contains(id)),
        "{} came back",
        got.len()
    );
    // and the pool works on: a new task comes back
    let id = pool.submit(bands(1).remove(0));
    let got = drain(&mut pool);
    assert!(matches!(got.as_slice(), [(i, Ok(TaskOutput::ChartBand(_)))] if *i == id));
}

#[test]
fn a_bad_task_gets_a_typed_error_and_no_pool_says_so() {
    let mut pool = WorkerPool::with_workers(1);
    let Task::ChartBand(mut band) = bands(3).remove(0) else {
        panic!("a band");
    };
    band.l = vec![f64::NAN];
    let id = pool.submit(Task::ChartBand(band));
    let got = drain(&mut pool);
    assert!(
        matches!(got.as_slice(), [(i, Err(JobError::BadInput(_)))] if *i == id),
        "{got:?}"
    );
    assert_eq!(pool.status(), "1 thread");
    let none = WorkerPool::with_workers(0);
    assert_eq!(none.ready(), 0);
    assert!(none.status().starts_with("no workers"), "{}", none.status());
}
