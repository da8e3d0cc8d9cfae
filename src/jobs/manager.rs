use super::state::{ErrorCode, JobSnapshot, JobState, Timings};
use crate::film::{BitDepth, encode_png};
use crate::render::{RenderControl, Rendered, Stats, Stopped, World, render};
use crate::scene::Scene;
use std::collections::{HashMap, HashSet, VecDeque};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};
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
}

/// Who owns a job: an API key's name, or None on a server without keys.
pub type Owner = Option<Arc<str>>;

struct Job {
    scene: Arc<Scene>,
    owner: Owner,
    /// Upper bound on the rays it casts; it decides the lane.
    max_rays: f64,
    lane: Lane,
    state: JobState,
    submitted: Instant,
    started: Option<Instant>,
    finished: Option<Instant>,
    control: Arc<Control>,
    png: Option<Arc<Vec<u8>>>,
    stats: Stats,
    error: Option<String>,
    error_code: Option<ErrorCode>,
    bytes: usize,
    notify: watch::Sender<JobState>,
}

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
    totals: Metrics,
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
        let m = JobManager {
            inner: Default::default(),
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

    pub fn submit(&self, scene: Scene, owner: Owner) -> Result<JobSnapshot, JobError> {
        let mut g = self.lock();
        if g.shutting_down {
            return Err(JobError::ShuttingDown);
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
        g.jobs.insert(
            id,
            Job {
                scene: Arc::new(scene),
                owner,
                max_rays,
                lane,
                state: JobState::Queued,
                submitted: Instant::now(),
                started: None,
                finished: None,
                control: Arc::new(Control {
                    cancel: AtomicBool::new(false),
                    progress: AtomicU64::new(0f64.to_bits()),
                }),
                png: None,
                stats: Stats::default(),
                error: None,
                error_code: None,
                bytes,
                notify,
            },
        );
        g.queue[lane as usize].push_back(id);
        g.totals.submitted += 1;
        let snap = snapshot(&g, id).ok_or(JobError::NotFound(id));
        drop(g);
        self.wake.notify_one();
        snap
    }

    /// That job `id` exists and belongs to `owner`: another owner's job is as unknown as one
    /// that never was (404).
    pub fn check_owner(&self, id: Uuid, owner: &Owner) -> Result<(), JobError> {
        let g = self.lock();
        match g.jobs.get(&id) {
            Some(j) if &j.owner == owner => Ok(()),
            Some(_) => Err(JobError::NotFound(id)),
            None => Err(missing(&g, id)),
        }
    }

    pub fn status(&self, id: Uuid) -> Result<JobSnapshot, JobError> {
        let g = self.lock();
        snapshot(&g, id).ok_or_else(|| missing(&g, id))
    }

    /// A receiver that changes whenever the job's state does.
    pub fn subscribe(&self, id: Uuid) -> Result<watch::Receiver<JobState>, JobError> {
        let g = self.lock();
        g.jobs
            .get(&id)
            .map(|j| j.notify.subscribe())
            .ok_or_else(|| missing(&g, id))
    }

    pub fn scene(&self, id: Uuid) -> Result<Arc<Scene>, JobError> {
        let g = self.lock();
        g.jobs
            .get(&id)
            .map(|j| j.scene.clone())
            .ok_or_else(|| missing(&g, id))
    }

    pub fn image(&self, id: Uuid) -> Result<Arc<Vec<u8>>, JobError> {
        let g = self.lock();
        let j = g.jobs.get(&id).ok_or_else(|| missing(&g, id))?;
        j.png.clone().ok_or(JobError::NotFinished {
            id,
            state: j.state.as_str(),
        })
    }

    /// Cancel a queued or running job (a running render stops at its next tile row), or
    /// forget a finished one. Returns the job's state afterwards (None when forgotten).
    pub fn cancel(&self, id: Uuid) -> Result<Option<JobSnapshot>, JobError> {
        let mut g = self.lock();
        let state = g
            .jobs
            .get(&id)
            .map(|j| j.state)
            .ok_or_else(|| missing(&g, id))?;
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
        Ok(snapshot(&g, id))
    }

    /// Whether `shutdown` has begun (new jobs are refused).
    pub fn is_shutting_down(&self) -> bool {
        self.lock().shutting_down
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
            j.state = JobState::Running;
            j.started = Some(Instant::now());
            j.notify.send_replace(JobState::Running);
            (j.scene.clone(), j.control.clone())
        };
        let started = Instant::now();
        let (tx, rx) = oneshot::channel();
        let ctl = control.clone();
        let renderer = self.renderer.clone();
        self.pools[lane as usize].spawn(move || {
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                let progress = |f: f64| ctl.progress.store(f.to_bits(), Ordering::Relaxed);
                let control = RenderControl {
                    cancel: Some(&ctl.cancel),
                    progress: Some(&progress),
                };
                let img = renderer(&scene.world, control)?;
                let png = encode_png(&img.pixels, img.width, img.height, BitDepth::Eight)
                    .map_err(|e| RunError::Failed(e.to_string()))?;
                Ok::<_, RunError>((png, img.stats))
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
            Ok(Ok((png, stats))) => {
                tracing::info!(job = %id, bytes = png.len(), render_ms = started.elapsed().as_millis() as u64, rays = stats.rays.total(), "job done")
            }
            Ok(Err(RunError::Cancelled)) => tracing::info!(job = %id, timed_out, "job stopped"),
            Ok(Err(RunError::Failed(msg) | RunError::Budget(msg))) => {
                tracing::warn!(job = %id, error = %msg, "job failed")
            }
            Err(_) => tracing::warn!(job = %id, "job worker vanished"),
        }
        match result {
            Ok(Ok((png, stats))) => finish(&mut g, id, Outcome::Done(png, stats)),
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

fn missing(g: &Inner, id: Uuid) -> JobError {
    if g.gone.contains(&id) {
        JobError::Gone(id)
    } else {
        JobError::NotFound(id)
    }
}

/// How a job ended.
enum Outcome {
    Done(Vec<u8>, Stats),
    Failed(ErrorCode, String),
    Cancelled(Option<String>),
}

fn finish(g: &mut Inner, id: Uuid, outcome: Outcome) {
    let (state, error, code, png, stats) = match outcome {
        Outcome::Done(png, stats) => (JobState::Done, None, None, Some(png), stats),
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
    let render_s = j.started.map(|s| s.elapsed().as_secs_f64()).unwrap_or(0.0);
    let bytes = j.bytes;
    let owner = j.owner.clone();
    j.notify.send_replace(state);
    g.pending_bytes = g.pending_bytes.saturating_sub(scene_bytes);
    g.stored_bytes += bytes;
    if let Some(n) = g.active.get_mut(&owner) {
        *n = n.saturating_sub(1);
    }
    *g.stored_by.entry(owner).or_default() += bytes;
    g.finished.push_back(id);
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
    if let Some(j) = g.jobs.remove(&id) {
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
        stats: j.stats,
        error: j.error.clone(),
        error_code: j.error_code,
        width: j.scene.world.camera.width,
        height: j.scene.world.camera.height,
    })
}
