//! What every job backend speaks: its configuration, its errors, its owner and its totals.

use super::state::JobState;
use crate::render::Stats;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, SystemTime, UNIX_EPOCH};
use uuid::Uuid;

#[derive(Clone, Debug)]
pub struct JobConfig {
    /// Jobs waiting to start (running ones not counted).
    pub queue_capacity: usize,
    /// Jobs rendering at once.
    pub max_concurrent: usize,
    /// Threads of the render pool (0 = one per core).
    pub threads: usize,
    /// Finished jobs are forgotten this long after they finish.
    pub result_ttl: Duration,
    /// Bound on the bytes kept by finished jobs (PNG and scene); the oldest go first.
    pub result_memory: usize,
    /// A render running longer than this is stopped and fails.
    pub max_render_time: Duration,
    /// Jobs whose ray bound (`render::cost::max_rays`) is at most this are short: they wait in
    /// a lane of their own and render on a pool of their own, beside the long ones, so a
    /// small job never waits behind a heavy one.
    pub short_job_rays: f64,
    /// Per API key: jobs queued or running at once, and bytes of finished results (its own
    /// oldest evicted first). Not applied to the anonymous tenant of a server without keys.
    pub tenant_max_jobs: usize,
    pub tenant_result_memory: usize,
    /// Where jobs are kept across restarts (`--data-dir`); None: in memory only.
    pub data_dir: Option<PathBuf>,
    /// A store file that cannot be read is moved aside and an empty store begun
    /// (`--move-damaged-store`); otherwise the server refuses to start, naming it.
    pub move_damaged_store: bool,
}

impl Default for JobConfig {
    fn default() -> Self {
        JobConfig {
            queue_capacity: 64,
            max_concurrent: 1,
            threads: 0,
            result_ttl: Duration::from_secs(3600),
            result_memory: 512 << 20,
            max_render_time: Duration::from_secs(300),
            short_job_rays: 2e8,
            tenant_max_jobs: 16,
            tenant_result_memory: 256 << 20,
            data_dir: None,
            move_damaged_store: false,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum JobError {
    #[error("the queue is full ({capacity} jobs waiting)")]
    QueueFull { capacity: usize },
    #[error(
        "the queued and running jobs' scenes already take what the server allows ({limit} \
         bytes); retry when some have finished"
    )]
    QueueMemoryFull { limit: usize },
    #[error("the server is shutting down")]
    ShuttingDown,
    #[error("no job with id {0}")]
    NotFound(Uuid),
    #[error("job {0} has expired and its result was discarded")]
    Gone(Uuid),
    /// Accepted, but its record is gone with the store that held it (a Redis restarted
    /// without its data, or flushed).
    #[error(
        "job {0} was accepted, but the Redis that held it has lost it (restarted without \
         persistence, or flushed, after the job was submitted); submit the scene again"
    )]
    Lost(Uuid),
    #[error(
        "the scene takes about {need} bytes, more than the server keeps for finished jobs \
         ({limit} bytes)"
    )]
    TooLarge { need: usize, limit: usize },
    #[error("job {id} is {state}, not done")]
    NotFinished { id: Uuid, state: &'static str },
    #[error("this key already has {limit} jobs queued or running; retry when one has finished")]
    TenantBusy { limit: usize },
    #[error("the server is reading back the jobs it kept; retry in a moment")]
    Recovering,
    #[error("the job could not be stored: {0}")]
    Storage(String),
    #[error(
        "job {0} has no pixel classes: it was not rendered adaptively, or was rendered by \
         another process (a restarted server, Redis workers)"
    )]
    NoPixelClasses(Uuid),
    /// The shared job store (Redis) cannot be reached: retry when it is back.
    #[error("the job store is unreachable ({0}); retry in a moment")]
    Unavailable(String),
}

/// Totals for `/metrics`.
#[derive(Clone, Debug, Default)]
pub struct Metrics {
    pub queue_depth: usize,
    pub jobs_by_state: Vec<(JobState, usize)>,
    pub submitted: u64,
    pub completed: u64,
    pub failed: u64,
    pub cancelled: u64,
    pub evicted: u64,
    /// Submits answered from the result cache, and submits that looked and rendered.
    pub cache_hits: u64,
    pub cache_misses: u64,
    pub render_seconds: f64,
    pub stats: Stats,
    pub last_rays_per_second: f64,
    pub stored_bytes: usize,
    pub pending_bytes: usize,
}

/// Who owns a job: an API key's name, or None on a server without keys.
pub type Owner = Option<Arc<str>>;

/// How the error of a job stopped by the wall-time limit begins.
pub const WALL_TIME_EXCEEDED: &str = "the render exceeded the wall-time limit";

/// The error of a job the shutdown cancelled, queued or running.
pub const SHUTDOWN_CANCELLED: &str = "cancelled: the server is shutting down";

/// Wall-clock milliseconds since the Unix epoch (0 before it).
pub fn unix_ms(t: SystemTime) -> u64 {
    t.duration_since(UNIX_EPOCH)
        .unwrap_or(Duration::ZERO)
        .as_millis() as u64
}
