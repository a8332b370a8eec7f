//! The native worker pool (issue 20): a stale job's waiting tasks are dropped before they run and
//! its running ones are cancelled (a worker is free again within one step), a long task streams
//! partial reports with its workers' busy time, a bad task gets a typed error back, a pool of
//! none says that the jobs run on the UI thread, and a job run in the pool equals the same job
//! stepped here, bit for bit.

use crate::common::pool::{frames_until_done, here};
use crate::common::tyre_nonlinear::settings;
use shimmy::app::pool::WorkerPool;
use shimmy::app::state::tyre_sweep_state::TyreSweepSettings;
use shimmy::app::tasks::PoolJob;
use shimmy::app::tyre_nonlinear::tyre_sweep_job::TyreSweepJob;
use shimmy::job::{JobError, Report, SweepPartTask, Task, TaskOutput};
use shimmy::model::{ModelKind, ModelParams};
use shimmy::sim::sweep::{SweepJob, SweepPart, SweepPiece};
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
    let ids: Vec<u64> = bands(200).into_iter().map(|t| pool.submit(t, 1)).collect();
    // the job is replaced: none of its tasks is wanted any more
    pool.retain(|_| false);
    // only what the two threads already hold (two each at most) still runs, and says nothing
    assert!(pool.pending() <= 4, "{} pending", pool.pending());
    let got = drain(&mut pool);
    assert!(got.is_empty(), "{} came back", got.len());
    assert!(ids.len() == 200);
    // and the pool works on: a new task comes back
    let id = pool.submit(bands(1).remove(0), 1);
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
    let id = pool.submit(long_task(), 1);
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
    let id = pool.submit(bands(1).remove(0), 1);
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
    let id = pool.submit(Task::ChartBand(band), 1);
    let mut spec = settings(0.3, 0.8, 6).spec().expect("a sweep");
    spec.n = 0;
    let bad_sweep = pool.submit(
        Task::SweepPart(SweepPartTask {
            spec,
            part: SweepPart::Down,
        }),
        2,
    );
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
    // 5 speeds: each direction a chain of 3 chunks (2 + 2 + 1 speeds), each from the one before's
    // end state; no bisections (the other test's)
    let s = TyreSweepSettings {
        unstable_branch: false,
        ..settings(0.3, 0.8, 5)
    };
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
    assert_eq!(single.result.points.len(), 10);
    assert_eq!(single.result, pooled.result);
    // and the core's one-thread sweep, each direction in one go
    let core = SweepJob::new(&s.spec().expect("a sweep"))
        .expect("a sweep")
        .run();
    assert_eq!(format!("{:?}", core), format!("{:?}", pooled.result));
    assert!(
        pooled.result.points.iter().any(|p| p.outcome == "cycle")
            && pooled.result.points.iter().any(|p| p.outcome == "decayed"),
        "{:?}",
        pooled.result.points
    );
}

/// The pool's queue (issue 20): the next task is the oldest of the job that has had the least of
/// the workers' time, so a short job queued behind a long one's chunks gets the next worker; the
/// time counts from the running tasks' partial reports too; first come, first served between
/// jobs with the same time; a background job's task only when no other waits; a dropped task
/// never comes out.
#[test]
fn the_queue_hands_the_next_worker_to_the_job_with_the_least_time_so_far() {
    use shimmy::app::tasks::task_queue::TaskQueue;
    let (sweep, branches, chart) = (1, 2, 3);
    let mut q = TaskQueue::default();
    for id in [10, 11, 12] {
        q.push(id, sweep, "sweep chunk");
    }
    q.push(20, branches, "branches");
    // nobody has had time yet: first come, first served
    assert_eq!(q.pop(), Some((10, "sweep chunk")));
    q.reported(10, 0.2, false);
    q.reported(10, 0.5, true);
    assert!((q.attained_s(sweep) - 0.5).abs() < 1e-12);
    // the branches (no time yet) before the sweep's next chunk
    assert_eq!(q.pop(), Some((20, "branches")));
    q.push(30, chart, "chart band");
    // a running task's partial report counts: the branches have had 0.8 s, the sweep 0.5 s,
    // the chart none
    q.reported(20, 0.8, false);
    assert_eq!(q.pop(), Some((30, "chart band")));
    q.reported(30, 0.01, true);
    assert_eq!(q.pop(), Some((11, "sweep chunk")));
    q.reported(11, 0.6, true);
    q.push(21, branches, "branches again");
    // the sweep has had 1.1 s, the branches 0.8 s
    assert_eq!(q.pop(), Some((21, "branches again")));
    // a background job's long task (the sliding branch) waits while another job's task does,
    // although it has had no time
    let sliding = shimmy::app::tasks::task_queue::background(4);
    q.push(40, sliding, "sliding branch");
    q.push(13, sweep, "sweep chunk");
    assert_eq!(q.pop(), Some((12, "sweep chunk")));
    q.retain(|id| id != 13);
    assert_eq!(q.pop(), Some((40, "sliding branch")));
    assert_eq!((q.pop(), q.len()), (None, 0));
}
