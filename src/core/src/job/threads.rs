//! Tasks on native threads (the CLI's pooled runs, `shimmy bench`): the same [`Task::run`] the
//! page's workers call, taken in order from one queue by `threads` scoped threads.

use super::{JobError, Task, TaskOutput};
use std::sync::Mutex;

/// Runs `tasks` on `threads` threads (on the calling one for 1, or where no thread can be
/// started, as in the page); the results in the tasks' order.
pub fn run_on_threads(tasks: Vec<Task>, threads: usize) -> Vec<Result<TaskOutput, JobError>> {
    let n = tasks.len();
    let queue = Mutex::new(tasks.into_iter().enumerate().rev().collect::<Vec<_>>());
    let results: Mutex<Vec<Option<Result<TaskOutput, JobError>>>> =
        Mutex::new((0..n).map(|_| None).collect());
    let work = || {
        loop {
            let next = queue.lock().ok().and_then(|mut q| q.pop());
            let Some((i, task)) = next else { break };
            let out = task.run();
            if let Ok(mut r) = results.lock() {
                r[i] = Some(out);
            }
        }
    };
    std::thread::scope(|s| {
        for k in 1..threads.max(1) {
            // a thread that cannot start leaves its share to the others
            let _ = std::thread::Builder::new()
                .name(format!("shimmy-task-{k}"))
                .spawn_scoped(s, work);
        }
        // the calling thread works too
        work();
    });
    results
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Err(JobError::Lost("a thread stopped".into()))))
        .collect()
}

/// The rigid wheel's fold chart (Fig 3.8) with each stage's parts on `threads` threads, joined as
/// [`crate::orbit::fold_chart::FoldChartJob`] joins them on one: the same chart bit for bit.
pub fn fold_chart_on_threads(
    spec: crate::orbit::fold_chart::FoldChartSpec,
    threads: usize,
) -> Result<crate::orbit::fold_chart::FoldChart, JobError> {
    use crate::orbit::fold_chart::{FoldChartPlan, FoldPartTask, FoldStage};
    use crate::orbit::rigid::param;
    spec.validate().map_err(|e| JobError::BadInput(e.0))?;
    let mut plan = FoldChartPlan::new(spec, (param::V, param::L));
    while plan.stage() != FoldStage::Done {
        let tasks = plan
            .parts()
            .into_iter()
            .map(|part| Task::FoldPart(FoldPartTask { spec, part }))
            .collect();
        let outputs = run_on_threads(tasks, threads)
            .into_iter()
            .map(|r| match r? {
                TaskOutput::FoldPart(o) => Ok(o),
                _ => Err(JobError::Lost("not a fold chart part".into())),
            })
            .collect::<Result<Vec<_>, _>>()?;
        plan.finish_stage(outputs);
    }
    Ok(plan.chart().clone())
}
