//! The Redis backend of an API node (`raytree serve --redis`): the node keeps no job state
//! of its own, so any number of them behind one address serve the same jobs, and one can be
//! restarted mid-job. Calls run on tokio's blocking pool over a few kept connections.

use super::{
    ACTIVE, DistError, Queueing, Refused, assemble_png, cache_key, counters_key, done_key, enqueue,
    job_key, now_ms, scene_key, scripts,
};
use crate::jobs::backend::{BoxFuture, JobBackend, Watch};
use crate::jobs::{JobError, JobSnapshot, JobState, Metrics, Owner, Timings};
use crate::render::Stats;
use crate::scene::{ContentKey, Limits, Scene};
use redis::{Commands, ConnectionLike};
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use uuid::Uuid;

#[derive(Clone, Debug)]
pub struct RedisConfig {
    pub url: String,
    pub queueing: Queueing,
    /// The limits scenes are validated with; workers compile with the same.
    pub limits: Limits,
}

/// A Redis that does not answer within this is taken as unreachable (503), rather than
/// holding the request.
const CONNECT_TIMEOUT: Duration = Duration::from_secs(2);
const IO_TIMEOUT: Duration = Duration::from_secs(10);
/// Connections kept for reuse; more are opened under load and dropped after.
const POOL: usize = 8;
/// Compiled scenes kept for ray trees, by content key.
const SCENES: usize = 8;

#[derive(Clone)]
pub struct RedisJobs {
    inner: Arc<Inner>,
}

struct Inner {
    config: RedisConfig,
    client: redis::Client,
    pool: Mutex<Vec<redis::Connection>>,
    scenes: Mutex<HashMap<String, Arc<Scene>>>,
    shutting_down: AtomicBool,
}

fn unavailable(url: &str, e: &redis::RedisError) -> JobError {
    JobError::Unavailable(format!("redis at {url}: {e}"))
}

impl RedisJobs {
    /// No connection is made yet: a node started before its Redis answers 503 until it is up.
    pub fn new(config: RedisConfig) -> Result<Self, DistError> {
        let client = redis::Client::open(config.url.as_str())?;
        Ok(RedisJobs {
            inner: Arc::new(Inner {
                config,
                client,
                pool: Mutex::new(Vec::new()),
                scenes: Mutex::new(HashMap::new()),
                shutting_down: AtomicBool::new(false),
            }),
        })
    }

    /// Run `f` with a connection, off the async workers. A connection that failed is
    /// dropped, so the next call connects afresh (and recovers once Redis is back); a kept
    /// one that fails (Redis restarted since) is replaced and `f` tried once more, unless
    /// `once` (a submit: its script may have run before the answer was lost).
    async fn call<T: Send + 'static>(
        &self,
        once: bool,
        f: impl Fn(&mut redis::Connection, &Inner) -> Result<T, JobError> + Send + 'static,
    ) -> Result<T, JobError> {
        let inner = self.inner.clone();
        tokio::task::spawn_blocking(move || {
            let kept = inner.pool.lock().ok().and_then(|mut p| p.pop());
            let fresh = || -> Result<redis::Connection, JobError> {
                let c = inner
                    .client
                    .get_connection_with_timeout(CONNECT_TIMEOUT)
                    .map_err(|e| unavailable(&inner.config.url, &e))?;
                let _ = c.set_read_timeout(Some(IO_TIMEOUT));
                let _ = c.set_write_timeout(Some(IO_TIMEOUT));
                Ok(c)
            };
            let was_kept = kept.is_some();
            let mut con = match kept {
                Some(c) => c,
                None => fresh()?,
            };
            let mut out = f(&mut con, &inner);
            if was_kept && !once && matches!(&out, Err(JobError::Unavailable(_))) {
                con = fresh()?;
                out = f(&mut con, &inner);
            }
            let broken = matches!(&out, Err(JobError::Unavailable(_))) || !con.is_open();
            if !broken
                && let Ok(mut p) = inner.pool.lock()
                && p.len() < POOL
            {
                p.push(con);
            }
            out
        })
        .await
        .map_err(|e| JobError::Storage(format!("a Redis call stopped: {e}")))?
    }

    async fn with<T: Send + 'static>(
        &self,
        f: impl Fn(&mut redis::Connection, &Inner) -> Result<T, JobError> + Send + 'static,
    ) -> Result<T, JobError> {
        self.call(false, f).await
    }
}

/// A Redis error as the client sees it: the store gone is a 503, anything else a fault.
fn redis_err(url: &str) -> impl Fn(redis::RedisError) -> JobError + '_ {
    move |e| {
        if e.is_io_error()
            || e.is_connection_dropped()
            || e.is_timeout()
            || e.is_connection_refusal()
        {
            unavailable(url, &e)
        } else {
            JobError::Storage(format!("redis: {e}"))
        }
    }
}

fn dist_err(url: &str, id: Uuid) -> impl Fn(DistError) -> JobError + '_ {
    move |e| match e {
        DistError::Redis(e) => redis_err(url)(e),
        DistError::MissingTile(..) => JobError::Gone(id),
        DistError::UnknownJob(_) => JobError::NotFound(id),
        other => JobError::Storage(other.to_string()),
    }
}

type Fields = HashMap<String, String>;

/// The job's hash and the count of its tiles stored; an empty hash: no such job.
fn read_job(con: &mut redis::Connection, id: Uuid) -> redis::RedisResult<(Fields, u32)> {
    let map: Fields = con.hgetall(job_key(&id.to_string()))?;
    let source = map.get("source").cloned().unwrap_or_else(|| id.to_string());
    let done: u32 = con.scard(done_key(&source))?;
    Ok((map, done))
}

/// A job's ray counters as fields of its hash (`s:rays.primary`, ...; workers add each
/// tile's with HINCRBY): the `Stats` fields as serde names them, so the two cannot drift.
pub fn stat_fields(s: &Stats) -> Vec<(String, u64)> {
    let mut out = Vec::new();
    if let Ok(serde_json::Value::Object(groups)) = serde_json::to_value(s) {
        for (group, counts) in groups {
            for (name, n) in counts.as_object().into_iter().flatten() {
                out.push((format!("s:{group}.{name}"), n.as_u64().unwrap_or(0)));
            }
        }
    }
    out
}

/// The counters back from the hash (absent ones 0).
fn stats_of(map: &Fields) -> Stats {
    let mut v = serde_json::to_value(Stats::default()).unwrap_or_default();
    for (key, n) in map {
        if let Some((group, name)) = key.strip_prefix("s:").and_then(|k| k.split_once('.'))
            && let Some(slot) = v.get_mut(group).and_then(|g| g.get_mut(name))
        {
            *slot = n.parse::<u64>().unwrap_or(0).into();
        }
    }
    serde_json::from_value(v).unwrap_or_default()
}

fn state_of(s: &str) -> Option<JobState> {
    JobState::ALL.into_iter().find(|k| k.as_str() == s)
}

fn snapshot(id: Uuid, map: &Fields, done: u32, now: u64) -> Result<JobSnapshot, JobError> {
    let bad = |f: &str| JobError::Storage(format!("job {id} has a malformed field {f} in Redis"));
    let num = |f: &str| map.get(f).and_then(|v| v.parse::<u64>().ok());
    let status = map
        .get("status")
        .and_then(|s| state_of(s))
        .ok_or_else(|| bad("status"))?;
    let tiles = num("tiles").ok_or_else(|| bad("tiles"))?.max(1);
    let submitted = num("submitted_ms").unwrap_or(now);
    let started = num("started_ms");
    let finished = num("finished_ms");
    let progress = if status == JobState::Done {
        1.0
    } else {
        (done as f64 / tiles as f64).min(1.0)
    };
    Ok(JobSnapshot {
        id,
        status,
        progress,
        // The stream is shared by every job: a place in it is not kept per job.
        queue_position: None,
        estimated_max_rays: map
            .get("max_rays")
            .and_then(|v| v.parse().ok())
            .unwrap_or(0.0),
        timings: Timings {
            queued_ms: started
                .or(finished)
                .unwrap_or(now)
                .saturating_sub(submitted),
            render_ms: started.map(|s| finished.unwrap_or(now).saturating_sub(s)),
        },
        stats: stats_of(map),
        error: map.get("error").cloned(),
        error_code: map
            .get("error_code")
            .and_then(|c| serde_json::from_value(serde_json::Value::String(c.clone())).ok()),
        width: num("width").ok_or_else(|| bad("width"))? as u32,
        height: num("height").ok_or_else(|| bad("height"))? as u32,
        cached: map.get("cached").map(String::as_str) == Some("1"),
        warnings: map
            .get("warnings")
            .and_then(|w| serde_json::from_str(w).ok())
            .unwrap_or_default(),
    })
}

fn owner_name(owner: &Owner) -> String {
    owner.as_deref().unwrap_or("").to_owned()
}

/// The job's hash, if any client may see it (`visible`).
fn visible_job(con: &mut redis::Connection, url: &str, id: Uuid) -> Result<Fields, JobError> {
    let map: Fields = con
        .hgetall(job_key(&id.to_string()))
        .map_err(redis_err(url))?;
    present(con, url, &map, id)?;
    visible(&map, id, None)?;
    Ok(map)
}

/// A job Redis holds no record of is lost when its id was issued before the data set
/// Redis holds began (`EPOCH`; none at all: everything since was lost), else unknown (404):
/// never submitted, forgotten after its TTL, or deleted.
fn present(con: &mut redis::Connection, url: &str, map: &Fields, id: Uuid) -> Result<(), JobError> {
    if !map.is_empty() {
        return Ok(());
    }
    Err(absent(con, url, id))
}

fn absent(con: &mut redis::Connection, url: &str, id: Uuid) -> JobError {
    let Some(issued) = super::issued_ms(id) else {
        return JobError::NotFound(id);
    };
    let epoch: Option<u64> = match con.get(super::EPOCH) {
        Ok(e) => e,
        Err(e) => return redis_err(url)(e),
    };
    // An id from the future was not issued here.
    let lost = match epoch {
        Some(began) => issued < began,
        None => issued <= now_ms(),
    };
    if lost {
        JobError::Lost(id)
    } else {
        JobError::NotFound(id)
    }
}

/// The job as its owner may see it: NotFound when it is unknown, another's, or deleted.
fn visible(map: &Fields, id: Uuid, owner: Option<&Owner>) -> Result<(), JobError> {
    if map.is_empty() || map.get("deleted").map(String::as_str) == Some("1") {
        return Err(JobError::NotFound(id));
    }
    if let Some(owner) = owner
        && map.get("owner").map(String::as_str).unwrap_or("") != owner_name(owner)
    {
        return Err(JobError::NotFound(id));
    }
    Ok(())
}

impl JobBackend for RedisJobs {
    fn wants_text(&self) -> bool {
        true
    }

    fn submit_cached(
        &self,
        key: ContentKey,
        _text: Option<Arc<str>>,
        owner: Owner,
    ) -> BoxFuture<'_, Result<Option<JobSnapshot>, JobError>> {
        Box::pin(async move {
            self.refuse_if_stopping()?;
            let id = super::new_job_id();
            self.with(move |con, inner| {
                let err = redis_err(&inner.config.url);
                let ttl = super::expiry_ms(inner.config.queueing.ttl);
                let hit: i64 = scripts::CACHED
                    .key(cache_key(&key.hex()))
                    .key(job_key(&id.to_string()))
                    .key(super::EPOCH)
                    .arg(now_ms())
                    .arg(owner_name(&owner))
                    .arg(ttl)
                    .arg(super::issued_ms(id).unwrap_or_else(now_ms))
                    .invoke(con)
                    .map_err(&err)?;
                if hit == 0 {
                    return Ok(None);
                }
                let (map, done) = read_job(con, id).map_err(&err)?;
                snapshot(id, &map, done, now_ms()).map(Some)
            })
            .await
        })
    }

    fn submit(
        &self,
        scene: Scene,
        text: Option<Arc<str>>,
        key: ContentKey,
        owner: Owner,
    ) -> BoxFuture<'_, Result<JobSnapshot, JobError>> {
        Box::pin(async move {
            self.refuse_if_stopping()?;
            let text = text
                .ok_or_else(|| JobError::Storage("a job on Redis needs its scene's text".into()))?;
            let q = &self.inner.config.queueing;
            let (w, h) = (scene.world.camera.width, scene.world.camera.height);
            let need = (w as usize) * (h as usize) * 3 + text.len();
            if q.result_memory > 0 && need > q.result_memory {
                return Err(JobError::TooLarge {
                    need,
                    limit: q.result_memory,
                });
            }
            let id = super::new_job_id();
            self.call(true, move |con, inner| {
                let q = &inner.config.queueing;
                let name = owner_name(&owner);
                let (id_text, key_text) = (id.to_string(), key.hex());
                let job = super::NewJob {
                    id: &id_text,
                    scene: &scene,
                    text: &text,
                    key: &key_text,
                    limits: &inner.config.limits,
                    owner: &name,
                };
                let r = enqueue(con, &job, q);
                match r {
                    Ok(()) => {}
                    Err(Refused::QueueFull) => {
                        return Err(JobError::QueueFull {
                            capacity: q.capacity,
                        });
                    }
                    Err(Refused::OwnerBusy) => {
                        return Err(JobError::TenantBusy {
                            limit: q.owner_capacity,
                        });
                    }
                    Err(Refused::Dist(e)) => return Err(dist_err(&inner.config.url, id)(e)),
                }
                let (map, done) = read_job(con, id).map_err(redis_err(&inner.config.url))?;
                snapshot(id, &map, done, now_ms())
            })
            .await
        })
    }

    fn check_owner<'a>(
        &'a self,
        id: Uuid,
        owner: &'a Owner,
    ) -> BoxFuture<'a, Result<(), JobError>> {
        let owner = owner.clone();
        Box::pin(self.with(move |con, inner| {
            let url = &inner.config.url;
            let map: Fields = con
                .hgetall(job_key(&id.to_string()))
                .map_err(redis_err(url))?;
            present(con, url, &map, id)?;
            visible(&map, id, Some(&owner))
        }))
    }

    fn status(&self, id: Uuid) -> BoxFuture<'_, Result<JobSnapshot, JobError>> {
        Box::pin(self.with(move |con, inner| {
            let url = &inner.config.url;
            let (map, done) = read_job(con, id).map_err(redis_err(url))?;
            present(con, url, &map, id)?;
            visible(&map, id, None)?;
            snapshot(id, &map, done, now_ms())
        }))
    }

    fn follow(&self, id: Uuid) -> BoxFuture<'_, Result<JobSnapshot, JobError>> {
        Box::pin(self.with(move |con, inner| {
            let url = &inner.config.url;
            let (map, done) = read_job(con, id).map_err(redis_err(url))?;
            present(con, url, &map, id)?;
            snapshot(id, &map, done, now_ms())
        }))
    }

    fn watch(&self, _id: Uuid) -> BoxFuture<'_, Result<Watch, JobError>> {
        Box::pin(async { Ok(Watch::polling()) })
    }

    fn image(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Vec<u8>>, JobError>> {
        Box::pin(self.with(move |con, inner| {
            let url = &inner.config.url;
            let map = visible_job(con, url, id)?;
            let status = map.get("status").map(String::as_str).unwrap_or("");
            if status != "done" {
                let state = state_of(status).map(JobState::as_str).unwrap_or("unknown");
                return Err(JobError::NotFinished { id, state });
            }
            if map.contains_key("evicted") {
                return Err(JobError::Gone(id));
            }
            let source = map.get("source").cloned().unwrap_or_else(|| id.to_string());
            if source != id.to_string() {
                let evicted: bool = con
                    .hexists(job_key(&source), "evicted")
                    .map_err(redis_err(url))?;
                if evicted {
                    return Err(JobError::Gone(id));
                }
            }
            assemble_png(con, &source)
                .map(Arc::new)
                .map_err(dist_err(url, id))
        }))
    }

    fn pixel_classes(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Vec<u8>>, JobError>> {
        // Workers keep only the tiles' pixels (409 no_pixel_classes).
        Box::pin(self.with(move |con, inner| {
            visible_job(con, &inner.config.url, id)?;
            Err(JobError::NoPixelClasses(id))
        }))
    }

    fn scene(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Scene>, JobError>> {
        Box::pin(self.with(move |con, inner| {
            let url = &inner.config.url;
            let map = visible_job(con, url, id)?;
            let key = map
                .get("key")
                .cloned()
                .ok_or_else(|| JobError::Storage(format!("job {id} has no scene key")))?;
            if let Some(s) = inner.scenes.lock().ok().and_then(|m| m.get(&key).cloned()) {
                return Ok(s);
            }
            let text: Option<String> = con.get(scene_key(&key)).map_err(redis_err(url))?;
            let text = text.ok_or(JobError::Gone(id))?;
            let limits = map
                .get("limits")
                .and_then(|l| serde_json::from_str::<Limits>(l).ok())
                .unwrap_or_else(|| inner.config.limits.clone());
            // Validated when it was submitted; a change of limits since is the only way
            // this fails.
            let scene = Scene::from_json_with_limits(&text, &limits)
                .map_err(|e| JobError::Storage(format!("job {id}: its scene: {e}")))?;
            let scene = Arc::new(scene);
            if let Ok(mut m) = inner.scenes.lock() {
                if m.len() >= SCENES {
                    m.clear();
                }
                m.insert(key, scene.clone());
            }
            Ok(scene)
        }))
    }

    fn delete(&self, id: Uuid) -> BoxFuture<'_, Result<Option<(JobSnapshot, Watch)>, JobError>> {
        Box::pin(self.with(move |con, inner| {
            let err = redis_err(&inner.config.url);
            let r: i64 = scripts::CANCEL
                .key(job_key(&id.to_string()))
                .arg(now_ms())
                .arg(id.to_string())
                .invoke(con)
                .map_err(&err)?;
            match r {
                -1 => Err(absent(con, &inner.config.url, id)),
                -2 => Err(JobError::NotFound(id)),
                0 => Ok(None),
                _ => {
                    let (map, done) = read_job(con, id).map_err(&err)?;
                    let snap = snapshot(id, &map, done, now_ms())?;
                    Ok(Some((snap, Watch::polling())))
                }
            }
        }))
    }

    fn metrics(&self) -> BoxFuture<'_, Result<Metrics, JobError>> {
        Box::pin(self.with(move |con, inner| {
            let err = redis_err(&inner.config.url);
            let counters: Fields = con.hgetall(counters_key()).map_err(&err)?;
            let active: Vec<String> = con.smembers(ACTIVE).map_err(&err)?;
            let mut pipe = redis::pipe();
            for id in &active {
                pipe.hget(job_key(id), "status");
            }
            let states: Vec<Option<String>> = pipe.query(con).map_err(&err)?;
            let done: usize = con.zcard("raytree:results").map_err(&err)?;
            let count = |s: &str| states.iter().filter(|v| v.as_deref() == Some(s)).count();
            let get = |k: &str| counters.get(k).and_then(|v| v.parse().ok()).unwrap_or(0u64);
            Ok(Metrics {
                queue_depth: count("queued"),
                jobs_by_state: vec![
                    (JobState::Queued, count("queued")),
                    (JobState::Running, count("running")),
                    (JobState::Done, done),
                ],
                submitted: get("submitted"),
                completed: get("completed"),
                failed: get("failed"),
                cancelled: get("cancelled"),
                evicted: get("evicted"),
                cache_hits: get("cache_hits"),
                cache_misses: get("cache_misses"),
                stored_bytes: get("result_bytes") as usize,
                ..Metrics::default()
            })
        }))
    }

    fn readiness(&self) -> BoxFuture<'_, Result<(), JobError>> {
        Box::pin(async move {
            self.refuse_if_stopping()?;
            self.with(|con, inner| {
                let err = redis_err(&inner.config.url);
                // Workers that said so within WORKER_SEEN; older entries are dropped.
                let since = now_ms().saturating_sub(super::WORKER_SEEN.as_millis() as u64);
                let _: i64 = con
                    .zrembyscore(super::WORKERS, 0, since as f64)
                    .map_err(&err)?;
                let live: u64 = con.zcard(super::WORKERS).map_err(&err)?;
                if live == 0 {
                    return Err(JobError::Unavailable(format!(
                        "no raytree worker has reported to redis at {} in the last {} s: jobs \
                         would be queued but not rendered (start `raytree worker --redis URL`)",
                        inner.config.url,
                        super::WORKER_SEEN.as_secs()
                    )));
                }
                Ok(())
            })
            .await
        })
    }

    fn shutdown(&self, _deadline: Duration) -> BoxFuture<'_, ()> {
        // Nothing runs here: the jobs go on on the workers, and any node serves them.
        self.inner.shutting_down.store(true, Ordering::Relaxed);
        Box::pin(async {})
    }
}

impl RedisJobs {
    fn refuse_if_stopping(&self) -> Result<(), JobError> {
        if self.inner.shutting_down.load(Ordering::Relaxed) {
            return Err(JobError::ShuttingDown);
        }
        Ok(())
    }
}
