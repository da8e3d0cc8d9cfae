//! Render jobs over Redis Streams: a job is cut into tiles, each tile an entry of one stream
//! read by one consumer group of workers, anywhere. What lives in Redis (prefix `raytree:`):
//!
//! - `raytree:scene:{key}`: the scene's JSON text, by content key (`Scene` keys), shared by
//!   every job of that scene;
//! - `raytree:job:{id}`: a hash: `status` (queued, running, done, failed, cancelled), `key`,
//!   `width`, `height`, `tile` (side), `tiles` (count), `limits` (the JSON of the `Limits`
//!   the scene was validated with), `error`;
//! - `raytree:job:{id}:done`: the set of the indices of the tiles stored so far;
//! - `raytree:tile:{id}:{index}`: one tile's pixels as 8-bit sRGB, rows top first: exactly
//!   the bytes the whole render's PNG holds for them (`render_region`, `film::to_srgb8`);
//! - the stream `raytree:tiles`, group `workers`: one entry per tile, `job` and `index`.
//!
//! A tile is stored and its index added to the done set in one MULTI/EXEC, so a tile rendered
//! twice (its first worker died after storing it, or was only slow) is harmless, and no crash
//! can leave a tile stored but not counted. A worker that dies holding a
//! tile leaves it pending; another claims it with XAUTOCLAIM once it has been idle long
//! enough. Cancelling sets the job's status; workers read it before each tile.

pub mod worker;

use crate::film::{EncodeError, encode_srgb8_png};
use crate::render::Rect;
use crate::scene::{Limits, Scene, SceneError};
use redis::Commands;

pub const STREAM: &str = "raytree:tiles";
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

/// Validate and queue a scene: its text under its content key, the job's hash, then one
/// stream entry per tile. Returns the job id.
/// The job's hash and its scene expire after `ttl` (the tiles after the workers' own TTL).
pub fn submit(
    con: &mut redis::Connection,
    text: &str,
    limits: &Limits,
    tile: u32,
    ttl: std::time::Duration,
) -> Result<String, DistError> {
    let desc = Scene::parse(text)?;
    let key = desc.content_key().hex();
    let scene = Scene::from_desc(desc, limits)?;
    let (w, h) = (scene.world.camera.width, scene.world.camera.height);
    let rects = tiles(w, h, tile);
    let id = uuid::Uuid::new_v4().to_string();
    let limits_json = serde_json::to_string(limits).unwrap_or_default();
    // The group may exist already (BUSYGROUP): that is the normal case.
    let _: Result<(), _> = redis::cmd("XGROUP")
        .arg(&["CREATE", STREAM, GROUP, "0", "MKSTREAM"])
        .query(con);
    let mut pipe = redis::pipe();
    pipe.atomic()
        .set(scene_key(&key), text)
        .ignore()
        .hset_multiple(
            job_key(&id),
            &[
                ("status", "queued".to_owned()),
                ("key", key.clone()),
                ("width", w.to_string()),
                ("height", h.to_string()),
                ("tile", tile.max(1).to_string()),
                ("tiles", rects.len().to_string()),
                ("limits", limits_json),
            ],
        )
        .ignore()
        .pexpire(scene_key(&key), ttl.as_millis() as i64)
        .ignore()
        .pexpire(job_key(&id), ttl.as_millis() as i64)
        .ignore();
    for i in 0..rects.len() {
        pipe.cmd("XADD")
            .arg(STREAM)
            .arg("*")
            .arg("job")
            .arg(&id)
            .arg("index")
            .arg(i)
            .ignore();
    }
    pipe.query::<()>(con)?;
    Ok(id)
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
    let _: () = con.hset(job_key(id), "status", "cancelled")?;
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
