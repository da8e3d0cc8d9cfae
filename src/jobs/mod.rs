//! Render jobs: a bounded FIFO queue, job states, cancellation, and a result store with a
//! memory bound and a TTL. Renders run on a dedicated rayon pool; results come back to tokio
//! through a oneshot channel, so no render ever runs on a tokio worker thread.
//!
//! `redis`: the other place jobs can live, Redis Streams and job records, with the worker
//! loop that renders their tiles anywhere.

//!
//! Without the `server` feature (a light `client` build) only the job's wire types (`state`)
//! are compiled.

mod state;

pub use state::{ErrorCode, JobSnapshot, JobState, Progress, Timings, Validation};

crate::server_only! {
    pub mod backend;
    mod embedded;
    pub mod redis;
    pub mod submit;
    mod types;

    pub use backend::{JobBackend, Watch, wait_terminal};
    pub use embedded::{JobManager, Renderer};
    pub use types::{
        JobConfig, JobError, Metrics, Owner, SHUTDOWN_CANCELLED, WALL_TIME_EXCEEDED, unix_ms,
    };
}
