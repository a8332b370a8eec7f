//! How the app's jobs run their core [`Task`]s (issue 20): in the worker pool where it has (or is
//! starting) workers, stepped on the UI thread under the frame budget where it has none, with
//! the same [`crate::job::TaskRun`] either way, so the results are the same numbers.
//!
//! - [`task_slot::TaskSlot`]: one task, wherever it runs, with its busy time and its reports.
//! - [`task_group::TaskGroup`]: the tasks of one job (a sweep's parts), advanced and received
//!   together.
//! - [`job_tasks::JobTasks`]: a job's group with the figures the page publishes and its error.
//! - [`task_queue::TaskQueue`]: the pools' waiting tasks, the job with the least time so far first.

pub mod job_tasks;
pub mod task_group;
pub mod task_queue;
pub mod task_slot;

pub use job_tasks::{JobTasks, PoolJob};
pub use task_group::TaskGroup;
pub use task_slot::TaskSlot;
