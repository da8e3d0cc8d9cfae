//! Render jobs: a bounded FIFO queue, job states, cancellation, and a result store with a
//! memory bound and a TTL. Renders run on a dedicated rayon pool; results come back to tokio
//! through a oneshot channel, so no render ever runs on a tokio worker thread.

mod manager;
mod state;
mod store;

pub use manager::{
    JobConfig, JobError, JobManager, Metrics, Renderer, SHUTDOWN_CANCELLED, WALL_TIME_EXCEEDED,
};
pub use state::{ErrorCode, JobSnapshot, JobState, Timings};
