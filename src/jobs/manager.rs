use super::state::{ErrorCode, JobSnapshot, JobState, Timings};
use super::store::{JobRecord, Store, Stored, Written, unix_ms};
use crate::film::{BitDepth, encode_classes_png, encode_png};
use crate::render::{RenderControl, Rendered, Stats, Stopped, World, render};
use crate::scene::{ContentKey, Scene};
use std::collections::{HashMap, HashSet, VecDeque};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant, SystemTime};
use tokio::sync::{Notify, oneshot, watch};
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

struct Control {
    cancel: AtomicBool,
    /// f64 bits of the fraction done.
    progress: AtomicU64,
    /// The rays counted so far, while it renders.
    live: Mutex<Stats>,
}

/// Who owns a job: an API key's name, or None on a server without keys.
pub type Owner = Option<Arc<str>>;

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
    shutting_down: bool,
    /// Stored jobs not yet read back (`JobManager::recover`); lookups and submits wait.
    recovering: bool,
    to_recover: Vec<Stored>,
    store: Option<Store>,
    totals: Metrics,
    /// The result cache: content key → the newest done job holding that scene's image.
    by_key: HashMap<ContentKey, Uuid>,
}

/// How the error of a job stopped by the wall-time limit begins.
pub const WALL_TIME_EXCEEDED: &str = "the render exceeded the wall-time limit";

/// The error of a job the shutdown cancelled, queued or running.
pub const SHUTDOWN_CANCELLED: &str = "cancelled: the server is shutting down";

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
            let (store, stored) = Store::open(dir).map_err(std::io::Error::other)?;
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

    /// Queue a job. With a store, `text` (the scene as submitted) is kept with it, and this
    /// returns once the job is on disk: a 202 is never lost to a restart.
    /// With a `key`, the job's result joins the cache when it is done.
    pub async fn submit(
        &self,
        scene: Scene,
        text: Option<Arc<str>>,
        key: Option<ContentKey>,
        owner: Owner,
    ) -> Result<JobSnapshot, JobError> {
        let (snap, ack) = self.enqueue(scene, text, key, owner)?;
        self.kept(snap, ack).await
    }

    /// A job answered from the result cache, if a done job holds the scene of `key`: it is
    /// created done, sharing that job's image and compiled scene (so it can be traced), and
    /// owned by `owner`. None (a miss) when no such result is stored.
    pub async fn submit_cached(
        &self,
        key: ContentKey,
        text: Option<Arc<str>>,
        owner: Owner,
    ) -> Result<Option<JobSnapshot>, JobError> {
        let Some((snap, ack)) = self.take_from_cache(key, text, owner)? else {
            return Ok(None);
        };
        self.kept(snap, ack).await.map(Some)
    }

    fn take_from_cache(
        &self,
        key: ContentKey,
        text: Option<Arc<str>>,
        owner: Owner,
    ) -> Result<Option<(JobSnapshot, Option<Written>)>, JobError> {
        let mut g = self.lock();
        if g.shutting_down {
            return Err(JobError::ShuttingDown);
        }
        if g.recovering {
            return Err(JobError::Recovering);
        }
        let source = g
            .by_key
            .get(&key)
            .and_then(|id| g.jobs.get(id))
            .and_then(|j| {
                // A deleted job's result is gone for good, even while it lingers for listeners.
                let png = j
                    .png
                    .clone()
                    .filter(|_| j.state == JobState::Done && !j.deleted)?;
                Some((
                    j.scene.clone()?,
                    (png, j.classes.clone()),
                    j.stats,
                    j.width,
                    j.height,
                    j.max_rays,
                    j.lane,
                    j.bytes,
                ))
            });
        let Some((scene, (png, classes), stats, width, height, max_rays, lane, bytes)) = source
        else {
            g.totals.cache_misses += 1;
            return Ok(None);
        };
        let id = Uuid::new_v4();
        let (notify, _) = watch::channel(JobState::Done);
        let now = Instant::now();
        g.jobs.insert(
            id,
            Job {
                scene: Some(scene),
                width,
                height,
                owner: owner.clone(),
                max_rays,
                lane,
                state: JobState::Done,
                submitted: now,
                submitted_ms: unix_ms(SystemTime::now()),
                started: None,
                finished: Some(now),
                control: Arc::new(Control {
                    cancel: AtomicBool::new(false),
                    progress: AtomicU64::new(1f64.to_bits()),
                    live: Mutex::new(Stats::default()),
                }),
                png: Some(png),
                classes,
                stats,
                error: None,
                error_code: None,
                // Counted as if it were its own copy: the memory bound stays an upper bound
                // whichever of the sharing jobs goes first.
                bytes,
                notify,
                deleted: false,
                key: Some(key),
                cached: true,
            },
        );
        g.stored_bytes += bytes;
        *g.stored_by.entry(owner).or_default() += bytes;
        g.finished.push_back(id);
        g.by_key.insert(key, id);
        g.totals.submitted += 1;
        g.totals.completed += 1;
        g.totals.cache_hits += 1;
        let snap = snapshot(&g, id).ok_or(JobError::NotFound(id))?;
        let ack = match (&g.store, g.jobs.get(&id)) {
            (Some(store), Some(j)) => {
                let text = text.unwrap_or_else(|| Arc::from(""));
                store.submit(record_of(id, j), text);
                let mut r = record_of(id, j);
                r.finished_ms = Some(unix_ms(SystemTime::now()));
                store.finish(r, j.png.clone());
                // Acknowledged once both writes before it are on disk.
                Some(store.flush())
            }
            _ => None,
        };
        self.enforce_memory(&mut g, id);
        Ok(Some((snap, ack)))
    }

    /// Waits until the store has the job (when there is one); withdraws it if it could not.
    async fn kept(&self, snap: JobSnapshot, ack: Option<Written>) -> Result<JobSnapshot, JobError> {
        let Some(ack) = ack else { return Ok(snap) };
        let written = match ack.await {
            Ok(r) => r,
            Err(_) => Err("the store's writer stopped".to_owned()),
        };
        if let Err(e) = written {
            // Not kept, so not taken: withdraw it (it may have started already).
            let _ = self.delete(snap.id);
            return Err(JobError::Storage(e));
        }
        Ok(snap)
    }

    fn enqueue(
        &self,
        scene: Scene,
        text: Option<Arc<str>>,
        key: Option<ContentKey>,
        owner: Owner,
    ) -> Result<(JobSnapshot, Option<Written>), JobError> {
        let mut g = self.lock();
        if g.shutting_down {
            return Err(JobError::ShuttingDown);
        }
        if g.recovering {
            return Err(JobError::Recovering);
        }
        if owner.is_some()
            && g.active.get(&owner).copied().unwrap_or(0) >= self.config.tenant_max_jobs
        {
            return Err(JobError::TenantBusy {
                limit: self.config.tenant_max_jobs,
            });
        }
        if g.queue[0].len() + g.queue[1].len() >= self.config.queue_capacity {
            return Err(JobError::QueueFull {
                capacity: self.config.queue_capacity,
            });
        }
        // A scene that alone overflows the store could not be kept once done.
        let bytes = scene.approx_bytes();
        if bytes > self.config.result_memory {
            return Err(JobError::TooLarge {
                need: bytes,
                limit: self.config.result_memory,
            });
        }
        if g.pending_bytes + bytes > self.config.result_memory {
            return Err(JobError::QueueMemoryFull {
                limit: self.config.result_memory,
            });
        }
        g.pending_bytes += bytes;
        let id = Uuid::new_v4();
        let (notify, _) = watch::channel(JobState::Queued);
        let max_rays = crate::render::cost::max_rays(&scene.world);
        let lane = if max_rays <= self.config.short_job_rays {
            Lane::Short
        } else {
            Lane::Long
        };
        *g.active.entry(owner.clone()).or_default() += 1;
        let (width, height) = (scene.world.camera.width, scene.world.camera.height);
        g.jobs.insert(
            id,
            Job {
                scene: Some(Arc::new(scene)),
                width,
                height,
                owner,
                max_rays,
                lane,
                state: JobState::Queued,
                submitted: Instant::now(),
                submitted_ms: unix_ms(SystemTime::now()),
                started: None,
                finished: None,
                control: Arc::new(Control {
                    cancel: AtomicBool::new(false),
                    progress: AtomicU64::new(0f64.to_bits()),
                    live: Mutex::new(Stats::default()),
                }),
                png: None,
                classes: None,
                stats: Stats::default(),
                error: None,
                error_code: None,
                bytes,
                notify,
                deleted: false,
                key,
                cached: false,
            },
        );
        g.queue[lane as usize].push_back(id);
        g.totals.submitted += 1;
        let snap = snapshot(&g, id).ok_or(JobError::NotFound(id))?;
        // Sent under the lock, so the store sees a job's writes in the order they happen.
        let ack = match (&g.store, g.jobs.get(&id)) {
            (Some(store), Some(j)) => {
                let text = text.unwrap_or_else(|| Arc::from(""));
                Some(store.submit(record_of(id, j), text))
            }
            _ => None,
        };
        drop(g);
        self.wake.notify_one();
        Ok((snap, ack))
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

    /// Delete a job: from now on it is unknown (404). A queued one is cancelled, a running
    /// one told to stop (its render stops within a sample's time); for these it returns the
    /// job as it is now and a receiver to wait for it to stop (`follow` then sees it). A
    /// finished one is simply forgotten (None).
    pub fn delete(
        &self,
        id: Uuid,
    ) -> Result<Option<(JobSnapshot, watch::Receiver<JobState>)>, JobError> {
        let mut g = self.lock();
        let state = visible(&g, id)?.state;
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
            _ => {
                forget(&mut g, id, false);
                return Ok(None);
            }
        }
        if let Some(store) = &g.store {
            store.remove(id);
        }
        let Some(j) = g.jobs.get_mut(&id) else {
            return Ok(None);
        };
        j.deleted = true;
        let rx = j.notify.subscribe();
        Ok(snapshot(&g, id).map(|s| (s, rx)))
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
    pub fn is_shutting_down(&self) -> bool {
        self.lock().shutting_down
    }

    /// Whether stored jobs are still being read back (new jobs are refused meanwhile).
    pub fn is_recovering(&self) -> bool {
        self.lock().recovering
    }

    /// Read back the jobs the store kept, compiling each scene with `compile` (the server's
    /// current limits): finished ones are served again, queued ones and those a stop
    /// interrupted are queued again in the order they were submitted. A scene that no longer
    /// compiles (the limits have changed) fails its job with the reason. Blocking: run it off
    /// the async workers.
    pub fn recover(&self, compile: impl Fn(&str) -> Result<(Scene, ContentKey), String>) {
        let stored = std::mem::take(&mut self.lock().to_recover);
        let (mut requeued, mut kept, mut failed) = (0usize, 0usize, 0usize);
        let now = SystemTime::now();
        let now_ms = unix_ms(now);
        let instant = |ms: u64| {
            let ago = Duration::from_millis(now_ms.saturating_sub(ms));
            Instant::now().checked_sub(ago).unwrap_or_else(Instant::now)
        };
        for Stored { record, scene, png } in stored {
            let compiled = compile(&scene);
            let mut g = self.lock();
            let id = record.id;
            let owner: Owner = record.owner.as_deref().map(Arc::from);
            let resume =
                !record.state.is_terminal() || (record.state == JobState::Done && png.is_none());
            let key = compiled.as_ref().ok().map(|(_, k)| *k);
            let (scene, state, error, error_code, png) = match compiled {
                Ok((sc, _)) if resume => (Some(sc), JobState::Queued, None, None, None),
                Ok((sc, _)) => (Some(sc), record.state, record.error, record.error_code, png),
                Err(e) => {
                    // Kept as a failed job that says why (the limits have changed).
                    failed += 1;
                    let msg = format!("the stored scene no longer compiles: {e}");
                    (
                        None,
                        JobState::Failed,
                        Some(msg),
                        Some(ErrorCode::RenderFailed),
                        None,
                    )
                }
            };
            let max_rays = scene
                .as_ref()
                .map_or(0.0, |sc| crate::render::cost::max_rays(&sc.world));
            let lane = if max_rays <= self.config.short_job_rays {
                Lane::Short
            } else {
                Lane::Long
            };
            let scene_bytes = scene.as_ref().map_or(0, Scene::approx_bytes);
            let png_bytes = png.as_ref().map_or(0, Vec::len);
            let (notify, _) = watch::channel(state);
            let finished = state
                .is_terminal()
                .then(|| instant(record.finished_ms.unwrap_or(now_ms)));
            let rewrite = scene.is_none();
            g.jobs.insert(
                id,
                Job {
                    scene: scene.map(Arc::new),
                    width: record.width,
                    height: record.height,
                    owner: owner.clone(),
                    max_rays,
                    lane,
                    state,
                    submitted: instant(record.submitted_ms),
                    submitted_ms: record.submitted_ms,
                    started: None,
                    finished,
                    control: Arc::new(Control {
                        cancel: AtomicBool::new(false),
                        progress: AtomicU64::new(0f64.to_bits()),
                        live: Mutex::new(Stats::default()),
                    }),
                    png: png.map(Arc::new),
                    classes: None,
                    stats: if state == JobState::Done {
                        record.stats
                    } else {
                        Stats::default()
                    },
                    error,
                    error_code,
                    bytes: scene_bytes + png_bytes,
                    notify,
                    deleted: false,
                    key,
                    cached: false,
                },
            );
            if let Some(key) = key
                && state == JobState::Done
            {
                g.by_key.insert(key, id);
            }
            if rewrite && let (Some(store), Some(j)) = (&g.store, g.jobs.get(&id)) {
                let mut r = record_of(id, j);
                r.finished_ms = Some(now_ms);
                store.finish(r, None);
            }
            if state.is_terminal() {
                kept += 1;
                g.stored_bytes += scene_bytes + png_bytes;
                *g.stored_by.entry(owner).or_default() += scene_bytes + png_bytes;
                g.finished.push_back(id);
            } else {
                requeued += 1;
                g.pending_bytes += scene_bytes;
                *g.active.entry(owner).or_default() += 1;
                g.queue[lane as usize].push_back(id);
                if let Some(store) = &g.store
                    && let Some(j) = g.jobs.get(&id)
                {
                    store.update(record_of(id, j));
                }
            }
        }
        let mut g = self.lock();
        // Finished in the order they finished, for the TTL and the memory bound.
        let mut finished: Vec<Uuid> = g.finished.drain(..).collect();
        finished.sort_by_key(|id| g.jobs.get(id).and_then(|j| j.finished));
        g.finished = finished.into();
        while g.stored_bytes > self.config.result_memory && g.finished.len() > 1 {
            let Some(old) = g.finished.front().copied() else {
                break;
            };
            forget(&mut g, old, true);
        }
        g.recovering = false;
        drop(g);
        tracing::info!(requeued, kept, failed, "stored jobs read back");
        self.wake.notify_one();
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
    }

    async fn dispatch(self) {
        loop {
            let next = {
                let mut g = self.lock();
                let mut next = None;
                // Each lane runs up to max_concurrent jobs: the short one beside the long.
                for lane in [Lane::Short, Lane::Long] {
                    let l = lane as usize;
                    if g.running[l] < self.config.max_concurrent.max(1) {
                        // Counted here, under the lock that pops it: counted in the spawned
                        // task, the loop would pop the whole queue before the first count.
                        if let Some(id) = g.queue[l].pop_front() {
                            g.running[l] += 1;
                            next = Some((id, lane));
                            break;
                        }
                    }
                }
                next
            };
            match next {
                Some((id, lane)) => {
                    let m = self.clone();
                    tokio::spawn(async move { m.run(id, lane).await });
                }
                None => self.wake.notified().await,
            }
        }
    }

    async fn run(&self, id: Uuid, lane: Lane) {
        let (scene, control) = {
            let mut g = self.lock();
            let Some(j) = g.jobs.get_mut(&id) else {
                g.running[lane as usize] -= 1;
                drop(g);
                self.wake.notify_one();
                return;
            };
            let Some(scene) = j.scene.clone() else {
                // Never queued without a scene; should it happen, it fails rather than hangs.
                g.running[lane as usize] -= 1;
                finish(
                    &mut g,
                    id,
                    Outcome::Failed(ErrorCode::RenderFailed, "the job has no scene".into()),
                );
                drop(g);
                self.wake.notify_one();
                return;
            };
            j.state = JobState::Running;
            j.started = Some(Instant::now());
            j.notify.send_replace(JobState::Running);
            let ctl = (scene, j.control.clone());
            if let Some(store) = &g.store
                && let Some(j) = g.jobs.get(&id)
            {
                store.update(record_of(id, j));
            }
            ctl
        };
        let started = Instant::now();
        let (tx, rx) = oneshot::channel();
        let ctl = control.clone();
        let renderer = self.renderer.clone();
        self.pools[lane as usize].spawn(move || {
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                let progress = |f: f64| ctl.progress.store(f.to_bits(), Ordering::Relaxed);
                let counted = |s: &Stats| {
                    if let Ok(mut live) = ctl.live.lock() {
                        *live += *s;
                    }
                };
                let control = RenderControl {
                    cancel: Some(&ctl.cancel),
                    progress: Some(&progress),
                    stats: Some(&counted),
                    ..Default::default()
                };
                let img = renderer(&scene.world, control)?;
                let png = encode_png(&img.pixels, img.width, img.height, BitDepth::Eight)
                    .map_err(|e| RunError::Failed(e.to_string()))?;
                let classes = match img.classes.is_empty() {
                    true => None,
                    false => Some(
                        encode_classes_png(&img.classes, img.width, img.height)
                            .map_err(|e| RunError::Failed(e.to_string()))?,
                    ),
                };
                Ok::<_, RunError>(((png, classes), img.stats))
            }));
            let _ = tx.send(match outcome {
                Ok(r) => r,
                Err(panic) => Err(RunError::Failed(format!(
                    "render panicked: {}",
                    panic_message(&panic)
                ))),
            });
        });
        let limit = self.config.max_render_time;
        let mut timed_out = false;
        let mut rx = rx;
        let result = match tokio::time::timeout(limit, &mut rx).await {
            Ok(r) => r,
            Err(_) => {
                timed_out = true;
                control.cancel.store(true, Ordering::Relaxed);
                rx.await
            }
        };
        let mut g = self.lock();
        g.running[lane as usize] -= 1;
        match &result {
            Ok(Ok(((png, _), stats))) => {
                tracing::info!(job = %id, bytes = png.len(), render_ms = started.elapsed().as_millis() as u64, rays = stats.rays.total(), "job done")
            }
            Ok(Err(RunError::Cancelled)) => tracing::info!(job = %id, timed_out, "job stopped"),
            Ok(Err(RunError::Failed(msg) | RunError::Budget(msg))) => {
                tracing::warn!(job = %id, error = %msg, "job failed")
            }
            Err(_) => tracing::warn!(job = %id, "job worker vanished"),
        }
        match result {
            Ok(Ok(((png, classes), stats))) => {
                finish(&mut g, id, Outcome::Done(png, classes, stats))
            }
            Ok(Err(RunError::Cancelled)) if timed_out => finish(
                &mut g,
                id,
                Outcome::Failed(
                    ErrorCode::WallTimeExceeded,
                    format!("{WALL_TIME_EXCEEDED} of {} s", limit.as_secs_f64()),
                ),
            ),
            Ok(Err(RunError::Budget(msg))) => {
                finish(&mut g, id, Outcome::Failed(ErrorCode::BudgetExceeded, msg))
            }
            Ok(Err(RunError::Cancelled)) => {
                let why = g.shutting_down.then(|| SHUTDOWN_CANCELLED.to_owned());
                finish(&mut g, id, Outcome::Cancelled(why))
            }
            Ok(Err(RunError::Failed(msg))) => {
                finish(&mut g, id, Outcome::Failed(ErrorCode::RenderFailed, msg))
            }
            Err(_) => finish(
                &mut g,
                id,
                Outcome::Failed(ErrorCode::RenderFailed, "the render worker stopped".into()),
            ),
        }
        self.enforce_memory(&mut g, id);
        drop(g);
        self.wake.notify_one();
    }

    /// Evict the oldest finished jobs until the store fits, but never the newest: a result
    /// larger than the bound on its own (its image, as a scene that large is refused) is kept
    /// until the next one finishes rather than lost as it is made.
    ///
    /// With API keys, memory is shared fairly: a key over its own bound loses its own oldest
    /// results, and when the store as a whole is over, the key holding the most loses first.
    fn enforce_memory(&self, g: &mut Inner, just_finished: Uuid) {
        let newest = g.finished.back().copied();
        // The oldest finished job of `owner` other than the newest of all.
        let oldest_of = |g: &Inner, owner: &Owner| {
            g.finished
                .iter()
                .find(|id| {
                    Some(**id) != newest && g.jobs.get(id).is_some_and(|j| &j.owner == owner)
                })
                .copied()
        };
        if let Some(owner) = g.jobs.get(&just_finished).map(|j| j.owner.clone())
            && owner.is_some()
        {
            while g.stored_by.get(&owner).copied().unwrap_or(0) > self.config.tenant_result_memory {
                let Some(old) = oldest_of(g, &owner) else {
                    break;
                };
                forget(g, old, true);
            }
        }
        while g.stored_bytes > self.config.result_memory && g.finished.len() > 1 {
            let heaviest = g
                .stored_by
                .iter()
                .filter(|(o, _)| oldest_of(g, o).is_some())
                .max_by_key(|(_, b)| **b)
                .map(|(o, _)| o.clone());
            let Some(old) = heaviest.and_then(|o| oldest_of(g, &o)) else {
                break;
            };
            forget(g, old, true);
        }
    }

    async fn sweep(self) {
        let mut tick = tokio::time::interval(Duration::from_millis(500));
        loop {
            tick.tick().await;
            let mut g = self.lock();
            let ttl = self.config.result_ttl;
            while let Some(&old) = g.finished.front() {
                let expired = g
                    .jobs
                    .get(&old)
                    .and_then(|j| j.finished)
                    .is_none_or(|t| t.elapsed() >= ttl);
                if !expired {
                    break;
                }
                g.finished.pop_front();
                forget(&mut g, old, true);
            }
            let lapsed: Vec<Uuid> = g
                .finished
                .iter()
                .filter(|id| {
                    g.jobs.get(id).is_some_and(|j| {
                        j.deleted && j.finished.is_some_and(|t| t.elapsed() >= DELETED_GRACE)
                    })
                })
                .copied()
                .collect();
            for id in lapsed {
                forget(&mut g, id, false);
            }
        }
    }
}

enum RunError {
    Cancelled,
    Budget(String),
    Failed(String),
}

impl From<Stopped> for RunError {
    fn from(s: Stopped) -> Self {
        match s {
            Stopped::Cancelled => RunError::Cancelled,
            b @ Stopped::BudgetExceeded { .. } => RunError::Budget(b.to_string()),
        }
    }
}

fn panic_message(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Job `id` unless it is unknown, evicted or deleted.
fn visible(g: &Inner, id: Uuid) -> Result<&Job, JobError> {
    match g.jobs.get(&id) {
        Some(j) if !j.deleted => Ok(j),
        Some(_) => Err(JobError::NotFound(id)),
        None => Err(missing(g, id)),
    }
}

fn missing(g: &Inner, id: Uuid) -> JobError {
    if g.recovering {
        // It may be among the stored jobs not yet read back.
        JobError::Recovering
    } else if g.gone.contains(&id) {
        JobError::Gone(id)
    } else {
        JobError::NotFound(id)
    }
}

/// How a job ended.
enum Outcome {
    Done(Vec<u8>, Option<Vec<u8>>, Stats),
    Failed(ErrorCode, String),
    Cancelled(Option<String>),
}

fn finish(g: &mut Inner, id: Uuid, outcome: Outcome) {
    let mut classes = None;
    let (state, error, code, png, stats) = match outcome {
        Outcome::Done(png, kinds, stats) => {
            classes = kinds;
            (JobState::Done, None, None, Some(png), stats)
        }
        Outcome::Failed(code, msg) => (
            JobState::Failed,
            Some(msg),
            Some(code),
            None,
            Stats::default(),
        ),
        Outcome::Cancelled(why) => {
            let code = why.as_ref().map(|_| ErrorCode::ShuttingDown);
            (JobState::Cancelled, why, code, None, Stats::default())
        }
    };
    // A job the shutdown stops stays queued (or running) in the store: the next start
    // resumes it.
    let resumable = error.as_deref() == Some(SHUTDOWN_CANCELLED);
    let Some(j) = g.jobs.get_mut(&id) else { return };
    let scene_bytes = j.bytes;
    j.state = state;
    j.finished = Some(Instant::now());
    j.error = error;
    j.error_code = code;
    j.stats = stats;
    if let Some(png) = png {
        j.bytes += png.len();
        j.png = Some(Arc::new(png));
    }
    if let Some(classes) = classes {
        j.bytes += classes.len();
        j.classes = Some(Arc::new(classes));
    }
    let render_s = j.started.map(|s| s.elapsed().as_secs_f64()).unwrap_or(0.0);
    let bytes = j.bytes;
    let owner = j.owner.clone();
    let cache_key = j.key.filter(|_| state == JobState::Done && !j.deleted);
    j.notify.send_replace(state);
    if let Some(store) = &g.store
        && !resumable
        && !j.deleted
    {
        let mut r = record_of(id, j);
        r.finished_ms = Some(unix_ms(SystemTime::now()));
        store.finish(r, j.png.clone());
    }
    g.pending_bytes = g.pending_bytes.saturating_sub(scene_bytes);
    g.stored_bytes += bytes;
    if let Some(n) = g.active.get_mut(&owner) {
        *n = n.saturating_sub(1);
    }
    *g.stored_by.entry(owner).or_default() += bytes;
    g.finished.push_back(id);
    if let Some(key) = cache_key {
        g.by_key.insert(key, id);
    }
    match state {
        JobState::Done => {
            g.totals.completed += 1;
            g.totals.render_seconds += render_s;
            g.totals.stats += stats;
            if render_s > 0.0 {
                g.totals.last_rays_per_second = stats.rays.total() as f64 / render_s;
            }
        }
        JobState::Failed => g.totals.failed += 1,
        JobState::Cancelled => g.totals.cancelled += 1,
        _ => {}
    }
}

/// Drop a finished job and its memory. Evicted ones (TTL, memory bound) answer 410 from now
/// on; a deleted one is simply unknown (404), as the client asked.
fn forget(g: &mut Inner, id: Uuid, evicted: bool) {
    if let Some(store) = &g.store {
        store.remove(id);
    }
    if let Some(j) = g.jobs.remove(&id) {
        if let Some(key) = j.key
            && g.by_key.get(&key) == Some(&id)
        {
            g.by_key.remove(&key);
        }
        g.stored_bytes = g.stored_bytes.saturating_sub(j.bytes);
        if let Some(b) = g.stored_by.get_mut(&j.owner) {
            *b = b.saturating_sub(j.bytes);
        }
    }
    g.finished.retain(|f| *f != id);
    if !evicted {
        return;
    }
    g.totals.evicted += 1;
    g.gone.insert(id);
    g.gone_order.push_back(id);
    while g.gone_order.len() > GONE_MEMORY {
        if let Some(old) = g.gone_order.pop_front() {
            g.gone.remove(&old);
        }
    }
}

/// What the store keeps of job `id` (its finish time is set by `finish`).
fn record_of(id: Uuid, j: &Job) -> JobRecord {
    JobRecord {
        id,
        owner: j.owner.as_deref().map(str::to_owned),
        state: j.state,
        submitted_ms: j.submitted_ms,
        finished_ms: None,
        width: j.width,
        height: j.height,
        error: j.error.clone(),
        error_code: j.error_code,
        stats: j.stats,
    }
}

fn snapshot(g: &Inner, id: Uuid) -> Option<JobSnapshot> {
    let j = g.jobs.get(&id)?;
    let now = Instant::now();
    let queued_until = j.started.or(j.finished).unwrap_or(now);
    let render_ms = j
        .started
        .map(|s| j.finished.unwrap_or(now).duration_since(s).as_millis() as u64);
    let progress = match j.state {
        JobState::Done => 1.0,
        _ => f64::from_bits(j.control.progress.load(Ordering::Relaxed)),
    };
    Some(JobSnapshot {
        id,
        status: j.state,
        progress,
        queue_position: (j.state == JobState::Queued)
            .then(|| {
                g.queue[j.lane as usize]
                    .iter()
                    .position(|q| *q == id)
                    .map(|p| p + 1)
            })
            .flatten(),
        estimated_max_rays: j.max_rays,
        timings: Timings {
            queued_ms: queued_until.duration_since(j.submitted).as_millis() as u64,
            render_ms,
        },
        // While it renders, the rays counted so far.
        stats: match j.state {
            JobState::Running => j.control.live.lock().map(|l| *l).unwrap_or(j.stats),
            _ => j.stats,
        },
        error: j.error.clone(),
        error_code: j.error_code,
        width: j.width,
        height: j.height,
        cached: j.cached,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = r#"{"camera": {"eye": [0, 0, -3], "look_at": [0, 0, 0], "width": 4, "height": 3},
        "materials": {"m": {}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]}"#;

    fn compile(text: &str) -> Result<(Scene, ContentKey), String> {
        let desc = Scene::parse(text).map_err(|e| e.to_string())?;
        let key = desc.content_key();
        Scene::from_desc(desc, &Default::default())
            .map(|s| (s, key))
            .map_err(|e| e.to_string())
    }

    #[tokio::test]
    async fn until_stored_jobs_are_read_back_submits_and_lookups_answer_recovering() {
        let dir = std::env::temp_dir().join(format!("raytree-recover-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let config = JobConfig {
            data_dir: Some(dir.clone()),
            threads: 1,
            ..JobConfig::default()
        };
        let id = {
            let (store, _) = Store::open(&dir).unwrap();
            let id = Uuid::new_v4();
            let record = JobRecord {
                id,
                owner: None,
                state: JobState::Running,
                submitted_ms: 1,
                finished_ms: None,
                width: 4,
                height: 3,
                error: None,
                error_code: None,
                stats: Stats::default(),
            };
            store
                .submit(record, Arc::from(SCENE))
                .await
                .unwrap()
                .unwrap();
            id
        };
        // The writer lets go of the database once its channel is closed.
        tokio::time::sleep(Duration::from_millis(100)).await;
        let m = JobManager::start(config).unwrap();
        assert!(m.is_recovering());
        let (scene, key) = compile(SCENE).unwrap();
        assert_eq!(
            m.submit(scene, Some(Arc::from(SCENE)), Some(key), None)
                .await
                .err(),
            Some(JobError::Recovering)
        );
        assert_eq!(m.status(id).err(), Some(JobError::Recovering));
        let r = m.clone();
        tokio::task::spawn_blocking(move || r.recover(compile))
            .await
            .unwrap();
        assert!(!m.is_recovering());
        let mut rx = m.subscribe(id).unwrap();
        tokio::time::timeout(Duration::from_secs(30), rx.wait_for(|s| s.is_terminal()))
            .await
            .unwrap()
            .unwrap();
        assert_eq!(m.status(id).unwrap().status, JobState::Done);
        assert!(m.image(id).unwrap().len() > 8);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
