//! Render jobs over Redis Streams: a job is cut into tiles, each tile an entry of one stream
//! read by one consumer group of workers, anywhere. What lives in Redis (prefix `raytree:`):
//!
//! - `raytree:scene:{key}`: the scene's JSON text, by content key (`Scene` keys), shared by
//!   every job of that scene;
//! - `raytree:job:{id}`: a hash: `status` (queued, running, done, failed, cancelled), `key`,
//!   `width`, `height`, `tile` (side), `tiles` (count), `limits` (the JSON of the `Limits`
//!   the scene was validated with), `owner`, `submitted_ms`/`started_ms`/`finished_ms`,
//!   `max_rays` (the cost bound), `ttl_ms`, `result_memory` and `max_render_ms` (the bounds of
//!   the node that took it), `cached` and `source` (a cache hit: the job whose tiles it
//!   shows), `error` and `error_code`, `deleted`, `evicted`, and the ray counters `s:*`
//!   (each tile's added once);
//! - `raytree:job:{id}:done`: the set of the indices of the tiles stored so far;
//! - `raytree:tile:{id}:{index}`: one tile's pixels as 8-bit sRGB, rows top first: exactly
//!   the bytes the whole render's PNG holds for them (`render_region`, `film::to_srgb8`);
//! - the stream `raytree:tiles`, group `workers`: one entry per tile, `job` and `index`;
//! - `raytree:active` and `raytree:active:{owner}`: the jobs queued or running (the queue's
//!   bounds, across every API node); `raytree:cache:{key}`: the done job of a scene;
//!   `raytree:results` (finish times) and `raytree:result_sizes`: finished results, for the
//!   memory bound; `raytree:counters`: the totals `/metrics` shows.
//!
//! Every change of a job's state is a script (`scripts`), which Redis runs whole: the
//! queue's bounds and the queueing they allow, a tile's count and the job's end, a cancel.
//! A tile's pixels are stored first and then counted, so a worker killed in between leaves the
//! tile pending, to be claimed and rendered again; a tile counted twice (its first worker
//! died after counting it, or was only slow) adds nothing. A worker that dies holding a
//! tile leaves it pending; another claims it with XAUTOCLAIM once it has been idle long
//! enough. Cancelling sets the job's status; workers read it before each tile.

mod api;
pub mod scripts;
pub mod worker;

pub use api::{RedisConfig, RedisJobs};

use crate::film::{EncodeError, encode_srgb8_png};
use crate::render::Rect;
use crate::scene::{Limits, Scene, SceneError};
use redis::Commands;

pub const STREAM: &str = "raytree:tiles";

/// When the data set Redis holds began: the issue time (ms) of the first job submitted to it,
/// set by the submit scripts when absent. A job id issued before it names a job Redis lost
/// (`JobError::Lost`).
pub const EPOCH: &str = "raytree:epoch";

/// A new job's id: a UUIDv7, whose first 48 bits are its issue time, so that a job Redis no
/// longer holds can be told lost (issued before the data set began) from one never known.
pub fn new_job_id() -> uuid::Uuid {
    uuid::Uuid::now_v7()
}

/// When a job id was issued (ms), for the ids `new_job_id` makes.
pub fn issued_ms(id: uuid::Uuid) -> Option<u64> {
    if id.get_version_num() != 7 {
        return None;
    }
    let (secs, nanos) = id.get_timestamp()?.to_unix();
    Some(secs * 1000 + u64::from(nanos) / 1_000_000)
}
pub const GROUP: &str = "workers";

pub fn job_key(id: &str) -> String {
    format!("raytree:job:{id}")
}

pub fn scene_key(key: &str) -> String {
    format!("raytree:scene:{key}")
}

/// The set of a job's tiles stored so far (their indices).
pub fn done_key(id: &str) -> String {
    format!("raytree:job:{id}:done")
}

pub fn tile_key(id: &str, index: u32) -> String {
    format!("raytree:tile:{id}:{index}")
}

/// What can go wrong between the service and Redis.
#[derive(Debug, thiserror::Error)]
pub enum DistError {
    #[error("redis: {0}")]
    Redis(#[from] redis::RedisError),
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error("job {0} is not known to redis")]
    UnknownJob(String),
    #[error("job {id} has a malformed field {field}")]
    Malformed { id: String, field: &'static str },
    #[error("job {0}: tile {1} is missing")]
    MissingTile(String, u32),
    #[error(transparent)]
    Encode(#[from] EncodeError),
    #[error("not queued: {0}")]
    Refused(String),
}

/// The tiles of a `width` × `height` image, row by row: tile `i` is `tiles(..)[i]`.
pub fn tiles(width: u32, height: u32, side: u32) -> Vec<Rect> {
    let side = side.max(1);
    let mut out = Vec::new();
    for y0 in (0..height).step_by(side as usize) {
        for x0 in (0..width).step_by(side as usize) {
            out.push(Rect {
                x0,
                y0,
                x1: (x0 + side).min(width),
                y1: (y0 + side).min(height),
            });
        }
    }
    out
}

/// A job as Redis holds it.
#[derive(Clone, Debug, PartialEq)]
pub struct JobInfo {
    pub id: String,
    pub status: String,
    pub key: String,
    pub width: u32,
    pub height: u32,
    pub tile: u32,
    pub tiles: u32,
    pub done: u32,
    pub error: Option<String>,
}

/// Where a job goes and what bounds it (the API node's settings).
#[derive(Clone, Debug)]
pub struct Queueing {
    /// The tiles' side in pixels.
    pub tile: u32,
    /// A finished job is kept this long.
    pub ttl: std::time::Duration,
    /// Jobs queued or running at once, across every API node (0: no bound).
    pub capacity: usize,
    /// Of those, one owner's (0: no bound).
    pub owner_capacity: usize,
    /// Bytes of finished results kept; past it the oldest are evicted (0: no bound).
    pub result_memory: usize,
    /// A job rendering longer than this (from its first tile) fails (None: no bound).
    pub max_render: Option<std::time::Duration>,
}

impl Queueing {
    /// No bound on the queue, an owner's jobs, the results kept or a render's time: how a
    /// command line (`raytree render --redis`) queues its one job.
    pub fn unbounded(tile: u32, ttl: std::time::Duration) -> Self {
        Queueing {
            tile,
            ttl,
            capacity: 0,
            owner_capacity: 0,
            result_memory: 0,
            max_render: None,
        }
    }
}

/// Why a job was not queued.
#[derive(Debug, thiserror::Error)]
pub enum Refused {
    #[error("the queue is full")]
    QueueFull,
    #[error("the owner has as many jobs as it may")]
    OwnerBusy,
    #[error(transparent)]
    Dist(#[from] DistError),
}

impl From<redis::RedisError> for Refused {
    fn from(e: redis::RedisError) -> Self {
        Refused::Dist(DistError::Redis(e))
    }
}

pub fn now_ms() -> u64 {
    crate::jobs::unix_ms(std::time::SystemTime::now())
}

/// A duration as Redis expiry milliseconds, at most ten years (PEXPIRE refuses the
/// largest values, and "no TTL" is meant as "a very long one").
pub fn expiry_ms(d: std::time::Duration) -> u64 {
    d.as_millis().clamp(1, 315_360_000_000) as u64
}

pub fn counters_key() -> &'static str {
    "raytree:counters"
}

pub const ACTIVE: &str = "raytree:active";
/// Workers alive: each consumer's name, scored by the time it last said so (ms since the
/// epoch), every `HEARTBEAT`; an API node is ready only while one has within `WORKER_SEEN`.
pub const WORKERS: &str = "raytree:workers";
pub const HEARTBEAT: std::time::Duration = std::time::Duration::from_secs(1);
pub const WORKER_SEEN: std::time::Duration = std::time::Duration::from_secs(10);

pub fn active_key(owner: &str) -> String {
    format!("raytree:active:{owner}")
}

pub fn cache_key(key: &str) -> String {
    format!("raytree:cache:{key}")
}

/// A job to queue: its id, its compiled scene, the scene's text and content key (hex), the
/// limits it was validated with, and its owner's name ("" for none).
pub struct NewJob<'a> {
    pub id: &'a str,
    pub scene: &'a Scene,
    pub text: &'a str,
    pub key: &'a str,
    pub limits: &'a Limits,
    pub owner: &'a str,
}

/// Queue a compiled scene: its text under its content key, the job's hash, one stream entry
/// per tile, all in one script that first checks the queue's bounds.
pub fn enqueue(con: &mut redis::Connection, job: &NewJob, q: &Queueing) -> Result<(), Refused> {
    let NewJob {
        id,
        scene,
        text,
        key,
        limits,
        owner,
    } = *job;
    let (w, h) = (scene.world.camera.width, scene.world.camera.height);
    let count = tiles(w, h, q.tile).len();
    let limits_json = serde_json::to_string(limits).unwrap_or_default();
    // The group may exist already (BUSYGROUP): that is the normal case.
    let _: Result<(), _> = redis::cmd("XGROUP")
        .arg(&["CREATE", STREAM, GROUP, "0", "MKSTREAM"])
        .query(con);
    let max_rays = crate::render::cost::max_rays(&scene.world);
    let fields: [(&str, String); 15] = [
        ("status", "queued".to_owned()),
        ("key", key.to_owned()),
        ("width", w.to_string()),
        ("height", h.to_string()),
        ("tile", q.tile.max(1).to_string()),
        ("tiles", count.to_string()),
        ("limits", limits_json),
        ("owner", owner.to_owned()),
        ("submitted_ms", now_ms().to_string()),
        ("max_rays", max_rays.to_string()),
        ("ttl_ms", expiry_ms(q.ttl).to_string()),
        ("result_memory", q.result_memory.to_string()),
        ("cached", "0".to_owned()),
        (
            "warnings",
            serde_json::to_string(&scene.warnings).unwrap_or_default(),
        ),
        (
            "max_render_ms",
            q.max_render.map_or(0, expiry_ms).to_string(),
        ),
    ];
    let mut call = scripts::SUBMIT.prepare_invoke();
    call.key(ACTIVE)
        .key(active_key(owner))
        .key(job_key(id))
        .key(scene_key(key))
        .key(STREAM)
        .key(counters_key())
        .key(EPOCH)
        .arg(q.capacity)
        .arg(q.owner_capacity)
        .arg(id)
        .arg(count)
        .arg(text)
        .arg(
            uuid::Uuid::parse_str(id)
                .ok()
                .and_then(issued_ms)
                .unwrap_or_else(now_ms),
        );
    for (k, v) in &fields {
        call.arg(*k).arg(v);
    }
    match call.invoke::<i64>(con)? {
        0 => Ok(()),
        1 => Err(Refused::QueueFull),
        _ => Err(Refused::OwnerBusy),
    }
}

fn field<T: std::str::FromStr>(
    map: &std::collections::HashMap<String, String>,
    id: &str,
    name: &'static str,
) -> Result<T, DistError> {
    map.get(name)
        .and_then(|v| v.parse().ok())
        .ok_or(DistError::Malformed {
            id: id.to_owned(),
            field: name,
        })
}

pub fn job(con: &mut redis::Connection, id: &str) -> Result<JobInfo, DistError> {
    let map: std::collections::HashMap<String, String> = con.hgetall(job_key(id))?;
    let done: u32 = con.scard(done_key(id))?;
    if map.is_empty() {
        return Err(DistError::UnknownJob(id.to_owned()));
    }
    Ok(JobInfo {
        id: id.to_owned(),
        status: field(&map, id, "status")?,
        key: field(&map, id, "key")?,
        width: field(&map, id, "width")?,
        height: field(&map, id, "height")?,
        tile: field(&map, id, "tile")?,
        tiles: field(&map, id, "tiles")?,
        done,
        error: map.get("error").cloned(),
    })
}

/// Stop a job: workers skip its remaining tiles.
pub fn cancel(con: &mut redis::Connection, id: &str) -> Result<(), DistError> {
    let _: i64 = scripts::CANCEL
        .key(job_key(id))
        .arg(now_ms())
        .arg(id)
        .invoke(con)?;
    Ok(())
}

/// The PNG of a finished job, from its tiles: the bytes the embedded render writes.
pub fn assemble_png(con: &mut redis::Connection, id: &str) -> Result<Vec<u8>, DistError> {
    let info = job(con, id)?;
    let (w, h) = (info.width, info.height);
    let mut rgb = vec![0u8; (w as usize) * (h as usize) * 3];
    for (i, r) in tiles(w, h, info.tile).into_iter().enumerate() {
        let bytes: Option<Vec<u8>> = con.get(tile_key(id, i as u32))?;
        let bytes = bytes.ok_or(DistError::MissingTile(id.to_owned(), i as u32))?;
        let tw = (r.x1 - r.x0) as usize * 3;
        if bytes.len() != tw * (r.y1 - r.y0) as usize {
            return Err(DistError::Malformed {
                id: id.to_owned(),
                field: "tile",
            });
        }
        for (j, row) in bytes.chunks(tw).enumerate() {
            let at = ((r.y0 as usize + j) * w as usize + r.x0 as usize) * 3;
            rgb[at..at + tw].copy_from_slice(row);
        }
    }
    Ok(encode_srgb8_png(&rgb, w, h)?)
}
