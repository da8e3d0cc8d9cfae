//! Where jobs and results live, as one trait: the HTTP layer is written once against it. Two
//! implementations: the embedded queue of this process (`embedded::JobManager`, optionally
//! persistent with `--data-dir`), and Redis (`redis::RedisJobs`: job records, scenes and tiles in Redis,
//! rendered by `raytree worker` processes anywhere).

use super::state::{JobSnapshot, JobState};
use super::types::{JobError, Metrics, Owner};
use crate::scene::{ContentKey, Scene};
use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::watch;
use uuid::Uuid;

pub type BoxFuture<'a, T> = Pin<Box<dyn Future<Output = T> + Send + 'a>>;

/// How often a backend without change notifications (Redis) is looked at again by a client
/// waiting for a job: a tile takes longer than this, so progress is not missed.
pub const POLL: Duration = Duration::from_millis(50);

/// Something to wait on for a job's state to change: a notification where the backend has
/// one, otherwise a short sleep before looking again.
pub struct Watch(Option<watch::Receiver<JobState>>);

impl Watch {
    pub fn polling() -> Self {
        Watch(None)
    }

    /// Waits on the backend's notifications of the job's state.
    pub fn notified(rx: watch::Receiver<JobState>) -> Self {
        Watch(Some(rx))
    }

    /// Returns when the job may have changed, or after `within` at the latest.
    pub async fn changed(&mut self, within: Duration) {
        match &mut self.0 {
            Some(rx) => match tokio::time::timeout(within, rx.changed()).await {
                Ok(Ok(())) | Err(_) => {}
                // The job was forgotten: from now on look again now and then.
                Ok(Err(_)) => {
                    self.0 = None;
                    tokio::time::sleep(within.min(POLL)).await;
                }
            },
            None => tokio::time::sleep(within.min(POLL)).await,
        }
    }
}

pub trait JobBackend: Send + Sync + 'static {
    /// Whether `submit` wants the scene's text (to keep it with the job).
    fn wants_text(&self) -> bool;

    /// A job answered from the result cache, if a done job holds the scene of `key`; None
    /// (a miss) otherwise.
    fn submit_cached(
        &self,
        key: ContentKey,
        text: Option<Arc<str>>,
        owner: Owner,
    ) -> BoxFuture<'_, Result<Option<JobSnapshot>, JobError>>;

    /// Queue a compiled scene (the caller validated it). Once this returns the job is
    /// accepted: a restart of this process does not lose it.
    fn submit(
        &self,
        scene: Scene,
        text: Option<Arc<str>>,
        key: ContentKey,
        owner: Owner,
    ) -> BoxFuture<'_, Result<JobSnapshot, JobError>>;

    /// That job `id` exists and belongs to `owner` (another owner's job: NotFound).
    fn check_owner<'a>(&'a self, id: Uuid, owner: &'a Owner)
    -> BoxFuture<'a, Result<(), JobError>>;

    fn status(&self, id: Uuid) -> BoxFuture<'_, Result<JobSnapshot, JobError>>;

    /// The job's state also after its client deleted it, until it is forgotten.
    fn follow(&self, id: Uuid) -> BoxFuture<'_, Result<JobSnapshot, JobError>>;

    fn watch(&self, id: Uuid) -> BoxFuture<'_, Result<Watch, JobError>>;

    fn image(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Vec<u8>>, JobError>>;

    /// Adaptive sampling's class of each pixel of a done job, as a grey PNG.
    fn pixel_classes(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Vec<u8>>, JobError>>;

    /// The job's compiled scene (for its ray trees).
    fn scene(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Scene>, JobError>>;

    /// Delete a job: a queued one is cancelled, a running one told to stop, and these come
    /// back with a watch to wait for the stop; a finished one is forgotten (None). Returns
    /// once the change is durable.
    fn delete(&self, id: Uuid) -> BoxFuture<'_, Result<Option<(JobSnapshot, Watch)>, JobError>>;

    fn metrics(&self) -> BoxFuture<'_, Result<Metrics, JobError>>;

    /// Jobs of `owner` queued or running (what its quota, `JobConfig::tenant_max_jobs`,
    /// counts); a backend that keeps no such count answers 0.
    fn active_jobs<'a>(&'a self, owner: &'a Owner) -> BoxFuture<'a, usize> {
        let _ = owner;
        Box::pin(async { 0 })
    }

    /// Whether new jobs are taken now (ShuttingDown, Recovering, Unavailable otherwise).
    fn readiness(&self) -> BoxFuture<'_, Result<(), JobError>>;

    /// Stop taking jobs; the embedded queue cancels its queued ones and waits up to
    /// `deadline` for the running ones.
    fn shutdown(&self, deadline: Duration) -> BoxFuture<'_, ()>;
}

/// The job, once it has ended or `limit` has passed (then as it is).
pub async fn wait_terminal(
    jobs: &dyn JobBackend,
    id: Uuid,
    limit: Duration,
) -> Result<JobSnapshot, JobError> {
    let until = tokio::time::Instant::now() + limit;
    let mut watch = jobs.watch(id).await?;
    loop {
        let snap = jobs.follow(id).await?;
        let now = tokio::time::Instant::now();
        if snap.status.is_terminal() || now >= until {
            return Ok(snap);
        }
        watch.changed(until - now).await;
    }
}
