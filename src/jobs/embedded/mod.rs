//! The embedded job queue of this process: jobs, their states and results in memory (and,
//! with `--data-dir`, in a store on disk), two lanes of renders on rayon pools of their own.

use super::state::{ErrorCode, JobSnapshot, JobState, Timings};
use super::types::*;
use crate::film::{BitDepth, encode_classes_png, encode_png};
use crate::render::{RenderControl, Rendered, Stats, Stopped, World, render};
use crate::scene::{ContentKey, Scene};
use std::collections::{HashMap, HashSet, VecDeque};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant, SystemTime};
use store::{Damaged, JobRecord, Store, Stored, Written};
use tokio::sync::{Notify, oneshot, watch};
use uuid::Uuid;

mod backend;
mod cache;
mod queue;
mod recover;
mod runner;
mod store;
mod sweep;
#[cfg(test)]
mod tests;

use queue::*;

struct Control {
    cancel: AtomicBool,
    /// f64 bits of the fraction done.
    progress: AtomicU64,
    /// The rays counted so far, while it renders.
    live: Mutex<Stats>,
}

struct Job {
    /// None only for a stored job whose scene no longer compiles (it is failed).
    scene: Option<Arc<Scene>>,
    width: u32,
    height: u32,
    owner: Owner,
    /// Upper bound on the rays it casts; it decides the lane.
    max_rays: f64,
    lane: Lane,
    state: JobState,
    submitted: Instant,
    /// The same instant as wall-clock milliseconds, for the store.
    submitted_ms: u64,
    started: Option<Instant>,
    finished: Option<Instant>,
    control: Arc<Control>,
    png: Option<Arc<Vec<u8>>>,
    /// Adaptive sampling's class of each pixel as a grey PNG (`render::PixelClass` × 85);
    /// None for uniform sampling, and for jobs read back from the store.
    classes: Option<Arc<Vec<u8>>>,
    stats: Stats,
    error: Option<String>,
    error_code: Option<ErrorCode>,
    bytes: usize,
    notify: watch::Sender<JobState>,
    /// Deleted by its client: unknown to lookups (404) from then on, but kept until it has
    /// stopped and a grace period has passed, so that event streams see how it ended.
    deleted: bool,
    /// The scene's content key, when the result may serve later submits of it.
    key: Option<ContentKey>,
    /// Answered from the result cache: its image and scene are another job's.
    cached: bool,
}

/// How long a deleted job lingers, unseen, after it stops (see `Job::deleted`).
const DELETED_GRACE: Duration = Duration::from_secs(5);

/// Which queue and pool a job goes to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Lane {
    Long = 0,
    Short = 1,
}

#[derive(Default)]
struct Inner {
    jobs: HashMap<Uuid, Job>,
    /// Waiting jobs, per lane (long, short).
    queue: [VecDeque<Uuid>; 2],
    /// Finished jobs in the order they finished, for eviction.
    finished: VecDeque<Uuid>,
    gone: HashSet<Uuid>,
    gone_order: VecDeque<Uuid>,
    stored_bytes: usize,
    /// Scene bytes of queued and running jobs, bounded like the store (a burst of large
    /// scenes would otherwise wait in memory up to the queue's capacity).
    pending_bytes: usize,
    /// Jobs rendering, per lane.
    running: [usize; 2],
    /// Per owner: jobs queued or running, and bytes held by finished ones.
    active: HashMap<Owner, usize>,
    stored_by: HashMap<Owner, usize>,
    /// Finished jobs holding each image (by its address): the jobs a cached submit makes
    /// share their source's image and scene, which are charged to the memory bounds once,
    /// while any of them holds them.
    holders: HashMap<usize, usize>,
    shutting_down: bool,
    /// Stored jobs not yet read back (`JobManager::recover`); lookups and submits wait.
    recovering: bool,
    to_recover: Vec<Stored>,
    store: Option<Store>,
    totals: Metrics,
    /// The result cache: content key → the newest done job holding that scene's image.
    by_key: HashMap<ContentKey, Uuid>,
}

/// Remember at most this many evicted ids (to answer 410 rather than 404).
const GONE_MEMORY: usize = 100_000;

/// What a job runs: `render` in production; tests substitute one that panics or blocks.
pub type Renderer =
    Arc<dyn Fn(&World, RenderControl<'_>) -> Result<Rendered, Stopped> + Send + Sync>;

/// The job service: cheap to clone, shared by every request handler.
#[derive(Clone)]
pub struct JobManager {
    inner: Arc<Mutex<Inner>>,
    wake: Arc<Notify>,
    /// Render pools, per lane: the OS shares the cores between a long job and a short one.
    pools: Arc<[rayon::ThreadPool; 2]>,
    config: Arc<JobConfig>,
    renderer: Renderer,
}

impl JobManager {
    /// Create the manager and start its dispatcher and sweeper on the current tokio runtime.
    pub fn start(config: JobConfig) -> std::io::Result<Self> {
        Self::start_with_renderer(
            config,
            Arc::new(|w: &World, c: RenderControl<'_>| render(w, c)),
        )
    }

    pub fn start_with_renderer(config: JobConfig, renderer: Renderer) -> std::io::Result<Self> {
        let pool = |name: &'static str| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(config.threads)
                .thread_name(move |i| format!("{name}-{i}"))
                .build()
                .map_err(std::io::Error::other)
        };
        let mut inner = Inner::default();
        if let Some(dir) = &config.data_dir {
            let damaged = match config.move_damaged_store {
                true => Damaged::MoveAside,
                false => Damaged::Refuse,
            };
            let (store, stored) = Store::open(dir, damaged).map_err(std::io::Error::other)?;
            inner.recovering = !stored.is_empty();
            inner.to_recover = stored;
            inner.store = Some(store);
        }
        let m = JobManager {
            inner: Arc::new(Mutex::new(inner)),
            wake: Arc::new(Notify::new()),
            pools: Arc::new([pool("render")?, pool("render-short")?]),
            config: Arc::new(config),
            renderer,
        };
        tokio::spawn(m.clone().dispatch());
        tokio::spawn(m.clone().sweep());
        Ok(m)
    }

    pub fn config(&self) -> &JobConfig {
        &self.config
    }

    fn lock(&self) -> MutexGuard<'_, Inner> {
        // A panic while holding the lock cannot leave the maps half-updated in a way that
        // matters more than refusing all further service, so keep going with the data.
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Whether jobs are kept across restarts (then `submit` wants the scene's text).
    pub fn is_persistent(&self) -> bool {
        self.config.data_dir.is_some()
    }

    /// That job `id` exists and belongs to `owner`: another owner's job is as unknown as one
    /// that never was (404).
    pub fn check_owner(&self, id: Uuid, owner: &Owner) -> Result<(), JobError> {
        let g = self.lock();
        match visible(&g, id)? {
            j if &j.owner == owner => Ok(()),
            _ => Err(JobError::NotFound(id)),
        }
    }

    pub fn status(&self, id: Uuid) -> Result<JobSnapshot, JobError> {
        let g = self.lock();
        visible(&g, id)?;
        snapshot(&g, id).ok_or_else(|| missing(&g, id))
    }

    /// The job's state also after its client deleted it, until it is forgotten: for the
    /// event streams that were following it.
    pub fn follow(&self, id: Uuid) -> Result<JobSnapshot, JobError> {
        let g = self.lock();
        snapshot(&g, id).ok_or_else(|| missing(&g, id))
    }

    /// A receiver that changes whenever the job's state does.
    pub fn subscribe(&self, id: Uuid) -> Result<watch::Receiver<JobState>, JobError> {
        let g = self.lock();
        Ok(visible(&g, id)?.notify.subscribe())
    }

    pub fn scene(&self, id: Uuid) -> Result<Arc<Scene>, JobError> {
        let g = self.lock();
        let j = visible(&g, id)?;
        j.scene.clone().ok_or(JobError::NotFinished {
            id,
            state: j.state.as_str(),
        })
    }

    /// Adaptive sampling's class of each pixel, as a grey PNG (see `Job::classes`).
    pub fn pixel_classes(&self, id: Uuid) -> Result<Arc<Vec<u8>>, JobError> {
        let g = self.lock();
        let j = visible(&g, id)?;
        if j.state != JobState::Done {
            return Err(JobError::NotFinished {
                id,
                state: j.state.as_str(),
            });
        }
        j.classes.clone().ok_or(JobError::NoPixelClasses(id))
    }

    pub fn image(&self, id: Uuid) -> Result<Arc<Vec<u8>>, JobError> {
        let g = self.lock();
        let j = visible(&g, id)?;
        j.png.clone().ok_or(JobError::NotFinished {
            id,
            state: j.state.as_str(),
        })
    }

    /// Delete a job: from now on it is unknown (404), once its removal is on disk (a DELETE
    /// answered is never undone by a restart). A queued one is cancelled, a running one told
    /// to stop (its render stops within a sample's time); for these it returns the job as it
    /// is now and a receiver to wait for it to stop (`follow` then sees it). A finished one
    /// is forgotten (None). Should the store fail to write the removal, the job stays (it is
    /// cancelled if it was queued or running) and the error says so.
    pub async fn delete(
        &self,
        id: Uuid,
    ) -> Result<Option<(JobSnapshot, watch::Receiver<JobState>)>, JobError> {
        let (written, finished, job) = {
            let mut g = self.lock();
            let state = visible(&g, id)?.state;
            if let Some(j) = g.jobs.get_mut(&id) {
                // Before the cancel below: a deleted job's ending is not written back.
                j.deleted = true;
            }
            match state {
                JobState::Queued => {
                    for q in &mut g.queue {
                        q.retain(|q| *q != id);
                    }
                    finish(&mut g, id, Outcome::Cancelled(None));
                }
                JobState::Running => {
                    if let Some(j) = g.jobs.get(&id) {
                        j.control.cancel.store(true, Ordering::Relaxed);
                    }
                }
                _ => {}
            }
            let written = g.store.as_ref().map(|s| s.remove_acked(id));
            let job = match g.jobs.get(&id) {
                Some(j) if !state.is_terminal() => {
                    let rx = j.notify.subscribe();
                    snapshot(&g, id).map(|s| (s, rx))
                }
                _ => None,
            };
            (written, state.is_terminal(), job)
        };
        if let Some(written) = written {
            let failed = match written.await {
                Ok(Ok(())) => None,
                Ok(Err(e)) => Some(e),
                Err(_) => Some("the store's writer stopped".into()),
            };
            if let Some(why) = failed {
                self.undelete(id);
                return Err(JobError::Storage(format!(
                    "its deletion could not be written ({why}); the job is kept{}, retry the \
                     DELETE",
                    if finished { "" } else { " (cancelled)" }
                )));
            }
        }
        if finished {
            let mut g = self.lock();
            drop_job(&mut g, id, false);
        }
        Ok(job)
    }

    /// Take back a job whose submit could not be written (the client is told 500): gone
    /// from memory at once, whatever the store does with the removal sent after it.
    pub(super) fn withdraw(&self, id: Uuid) {
        let mut g = self.lock();
        let Some(j) = g.jobs.get_mut(&id) else { return };
        j.deleted = true;
        match j.state {
            JobState::Queued => {
                for q in &mut g.queue {
                    q.retain(|q| *q != id);
                }
                finish(&mut g, id, Outcome::Cancelled(None));
            }
            JobState::Running => j.control.cancel.store(true, Ordering::Relaxed),
            _ => forget(&mut g, id, false),
        }
        if let Some(store) = &g.store {
            store.remove(id);
        }
    }

    /// A deletion that could not be written: the job is visible again, as it is on disk (a
    /// cancel that happened meanwhile is written now).
    fn undelete(&self, id: Uuid) {
        let mut g = self.lock();
        let Some(j) = g.jobs.get_mut(&id) else { return };
        j.deleted = false;
        if j.state.is_terminal()
            && let Some(store) = &g.store
            && let Some(j) = g.jobs.get(&id)
        {
            let mut r = record_of(id, j);
            r.finished_ms = Some(unix_ms(SystemTime::now()));
            store.finish(r, j.png.clone());
        }
    }

    /// Once every change made so far is on disk (at once without a store): a client told
    /// that a job is deleted or cancelled is not contradicted by a restart.
    pub async fn flush(&self) -> Result<(), JobError> {
        let ack = self.lock().store.as_ref().map(Store::flush);
        match ack {
            None => Ok(()),
            Some(ack) => match ack.await {
                Ok(r) => r.map_err(JobError::Storage),
                Err(_) => Err(JobError::Storage("the store's writer stopped".into())),
            },
        }
    }

    /// Whether `shutdown` has begun (new jobs are refused).
    /// Jobs of `owner` queued or running.
    pub fn active_jobs(&self, owner: &Owner) -> usize {
        self.lock().active.get(owner).copied().unwrap_or(0)
    }

    /// Why the store on disk cannot be written, while it cannot.
    pub fn store_failing(&self) -> Option<String> {
        self.lock().store.as_ref().and_then(Store::failing)
    }

    pub fn is_shutting_down(&self) -> bool {
        self.lock().shutting_down
    }

    /// Whether stored jobs are still being read back (new jobs are refused meanwhile).
    pub fn is_recovering(&self) -> bool {
        self.lock().recovering
    }

    pub fn metrics(&self) -> Metrics {
        let g = self.lock();
        let mut m = g.totals.clone();
        m.queue_depth = g.queue[0].len() + g.queue[1].len();
        m.stored_bytes = g.stored_bytes;
        m.pending_bytes = g.pending_bytes;
        m.jobs_by_state = JobState::ALL
            .iter()
            .map(|s| (*s, g.jobs.values().filter(|j| j.state == *s).count()))
            .collect();
        m
    }

    /// Stop taking jobs, cancel the queued ones, give running ones until `deadline` to
    /// finish, then cancel them and wait for them to stop.
    pub async fn shutdown(&self, deadline: Duration) {
        let running: Vec<watch::Receiver<JobState>> = {
            let mut g = self.lock();
            g.shutting_down = true;
            let queued: Vec<Uuid> = g.queue.iter_mut().flat_map(|q| q.drain(..)).collect();
            for id in queued {
                finish(
                    &mut g,
                    id,
                    Outcome::Cancelled(Some(SHUTDOWN_CANCELLED.into())),
                );
            }
            g.jobs
                .values()
                .filter(|j| j.state == JobState::Running)
                .map(|j| j.notify.subscribe())
                .collect()
        };
        let wait_all = async {
            for mut rx in running {
                let _ = rx.wait_for(|s| s.is_terminal()).await;
            }
        };
        if tokio::time::timeout(deadline, wait_all).await.is_err() {
            let rxs: Vec<_> = {
                let g = self.lock();
                g.jobs
                    .values()
                    .filter(|j| j.state == JobState::Running)
                    .map(|j| {
                        j.control.cancel.store(true, Ordering::Relaxed);
                        j.notify.subscribe()
                    })
                    .collect()
            };
            for mut rx in rxs {
                let _ =
                    tokio::time::timeout(Duration::from_secs(5), rx.wait_for(|s| s.is_terminal()))
                        .await;
            }
        }
        // Every ending is on disk before its job was seen to end; this waits for the rest
        // (updates, removals) before the process exits.
        if let Err(e) = self.flush().await {
            tracing::error!(error = %e, "the job store could not be flushed at shutdown");
        }
    }
}
