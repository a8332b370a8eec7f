//! The native worker pool (issue 20): a stale job's waiting tasks are dropped before they run and
//! its running ones are cancelled (a worker is free again within one step), a long task streams
//! partial reports with its workers' busy time, a bad task gets a typed error back, a pool of
//! none says that the jobs run on the UI thread, and a job run in the pool equals the same job
//! stepped here, bit for bit.

use crate::common::pool::{frames_until_done, here};
use crate::common::tyre_nonlinear::settings;
use shimmy::app::pool::WorkerPool;
use shimmy::app::tasks::PoolJob;
use shimmy::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use shimmy::job::{JobError, Report, SweepPartTask, Task, TaskOutput};
use shimmy::model::{ModelKind, ModelParams};
use shimmy::sim::sweep::{SweepPart, SweepPiece};
use shimmy::stability::chart::{ChartSpec, StabilityChart};
use web_time::{Duration, Instant};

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
fn drain(pool: &mut WorkerPool) -> Vec<Report> {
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

/// The up sweep of a 6-speed Fig 5.23 row: several seconds of work, in 1 s slices of simulated time.
fn long_task() -> Task {
    let spec = settings(0.3, 0.8, 6).spec().expect("a sweep");
    Task::SweepPart(SweepPartTask {
        spec,
        part: SweepPart::Up,
    })
}

#[test]
fn a_stale_jobs_waiting_tasks_are_dropped_before_they_run() {
    let mut pool = WorkerPool::with_workers(2);
    let ids: Vec<u64> = bands(200).into_iter().map(|t| pool.submit(t)).collect();
    // the job is replaced: none of its tasks is wanted any more
    pool.retain(|_| false);
    // only what the two threads already hold (two each at most) still runs, and says nothing
    assert!(pool.pending() <= 4, "{} pending", pool.pending());
    let got = drain(&mut pool);
    assert!(got.is_empty(), "{} came back", got.len());
    assert!(ids.len() == 200);
    // and the pool works on: a new task comes back
    let id = pool.submit(bands(1).remove(0));
    let got = drain(&mut pool);
    assert!(
        matches!(got.as_slice(), [Report { id: i, result: Ok(TaskOutput::ChartBand(_)), last: true, .. }] if *i == id)
    );
}

/// A long task reports what it has found as it goes (a sweep's finished speeds), with its busy
/// time growing; cancelled, its worker is free within one step (a 1 s slice of simulated time,
/// well under a second natively), and a new task runs at once.
#[test]
fn a_long_task_streams_partial_reports_and_a_cancel_frees_its_worker_within_a_step() {
    let mut pool = WorkerPool::with_workers(1);
    let id = pool.submit(long_task());
    let start = Instant::now();
    let mut partial = None;
    while partial.is_none() {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no partial report"
        );
        partial = pool.poll().into_iter().find(|r| r.id == id && !r.last);
        std::thread::sleep(Duration::from_millis(2));
    }
    let r = partial.expect("a partial report");
    let Ok(TaskOutput::SweepPiece(SweepPiece::Leg(points))) = &r.result else {
        panic!("a sweep leg's points: {:?}", r.result);
    };
    assert!(
        !points.is_empty() && points.len() < 6,
        "{} points so far",
        points.len()
    );
    assert!(r.busy_s > 0.0 && r.max_step_s > 0.0 && r.max_step_s <= r.busy_s);
    let max_step_s = r.max_step_s;
    pool.cancel(id);
    let cancelled = Instant::now();
    let got = drain(&mut pool);
    let freed_s = cancelled.elapsed().as_secs_f64();
    eprintln!(
        "worker free {freed_s:.3} s after the cancel (longest step so far {max_step_s:.3} s)"
    );
    assert!(
        got.iter().all(|r| r.id != id || !r.last),
        "nothing more of it"
    );
    assert!(
        freed_s < 1.0 + 4.0 * max_step_s,
        "freed after {freed_s:.2} s"
    );
    let id = pool.submit(bands(1).remove(0));
    let got = drain(&mut pool);
    assert!(got.iter().any(|r| r.id == id && r.last && r.result.is_ok()));
}

#[test]
fn a_bad_task_gets_a_typed_error_and_no_pool_says_so() {
    let mut pool = WorkerPool::with_workers(1);
    let Task::ChartBand(mut band) = bands(3).remove(0) else {
        panic!("a band");
    };
    band.l = vec![f64::NAN];
    let id = pool.submit(Task::ChartBand(band));
    let mut spec = settings(0.3, 0.8, 6).spec().expect("a sweep");
    spec.n = 0;
    let bad_sweep = pool.submit(Task::SweepPart(SweepPartTask {
        spec,
        part: SweepPart::Down,
    }));
    let got = drain(&mut pool);
    for want in [id, bad_sweep] {
        assert!(
            got.iter()
                .any(|r| r.id == want && r.last && matches!(r.result, Err(JobError::BadInput(_)))),
            "{got:?}"
        );
    }
    assert_eq!(pool.status(), "1 thread");
    let none = here();
    assert_eq!(none.ready(), 0);
    assert!(!none.usable());
    assert!(none.status().starts_with("no workers"), "{}", none.status());
}

/// The same small sweep (0.38–0.40 m/s, two speeds: both directions and the bisections) stepped
/// on this thread and run in a pool of two threads: the same result, bit for bit, and the pooled
/// one says its workers' busy time.
#[test]
fn a_sweep_in_the_pool_equals_the_sweep_stepped_here() {
    let s = settings(0.38, 0.40, 2);
    let run = |pool: &mut WorkerPool| {
        let mut job = TyreSweepJob::default();
        job.sync(&s);
        frames_until_done(pool, |pool| {
            let reports = pool.poll();
            job.receive(&reports, pool);
            job.advance(Duration::from_millis(6), pool);
            job.pending()
        });
        job
    };
    let single = run(&mut here());
    let pooled = run(&mut WorkerPool::with_workers(2));
    assert!(single.tasks.error.is_none() && pooled.tasks.error.is_none());
    assert!(
        single.tasks.steps_here > 0 && pooled.tasks.steps_here == 0,
        "pooled: no step here"
    );
    assert!(pooled.tasks.busy_s > 0.0 && pooled.tasks.finished_after_s.is_some());
    assert_eq!(single.result.points.len(), 4);
    assert_eq!(single.result, pooled.result);
}
