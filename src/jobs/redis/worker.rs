//! `raytree worker`: takes tiles from the stream with XREADGROUP, renders them on its rayon
//! pool, stores their pixels and acknowledges them; claims tiles a dead worker left pending.

use super::api::stat_fields;
use super::{
    DistError, GROUP, HEARTBEAT, STREAM, WORKERS, done_key, job_key, now_ms, scene_key, scripts,
    tile_key, tiles,
};
use crate::film::to_srgb8;
use crate::jobs::{ErrorCode, WALL_TIME_EXCEEDED};
use crate::render::{RenderControl, Stopped, render_region_within};
use crate::scene::{Limits, Scene};
use rayon::prelude::*;
use redis::{Commands, Value};
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

#[derive(Clone, Debug)]
pub struct WorkerConfig {
    pub redis_url: String,
    /// This worker's name in the consumer group (unique per process).
    pub consumer: String,
    /// A tile pending this long with its worker silent is claimed by another.
    pub claim_idle: Duration,
    /// How long a tile's pixels are kept in Redis.
    pub tile_ttl: Duration,
    /// Compiled scenes kept, by content key.
    pub scene_cache: usize,
}

/// What a worker has done, for its log and `/metrics`.
#[derive(Default, Debug)]
pub struct WorkerStats {
    pub tiles_done: AtomicU64,
    /// Tiles rendered again after another worker had stored them first (harmless).
    pub tiles_duplicate: AtomicU64,
    pub tiles_skipped: AtomicU64,
    pub tiles_reclaimed: AtomicU64,
    pub tile_micros: AtomicU64,
}

impl WorkerStats {
    /// The counters in Prometheus' text format, for a worker's `/metrics`.
    pub fn prometheus(&self) -> String {
        use crate::prometheus::{
            Exposition,
            Kind::{Counter, Gauge},
        };
        let get = |c: &AtomicU64| c.load(Ordering::Relaxed);
        let mut e = Exposition::new();
        for (name, help, value) in [
            (
                "raytree_worker_tiles_done_total",
                "Tiles rendered and stored.",
                get(&self.tiles_done),
            ),
            (
                "raytree_worker_tiles_duplicate_total",
                "Tiles rendered that another worker had stored first (harmless).",
                get(&self.tiles_duplicate),
            ),
            (
                "raytree_worker_tiles_skipped_total",
                "Tiles of cancelled, failed or deleted jobs, dropped unrendered.",
                get(&self.tiles_skipped),
            ),
            (
                "raytree_worker_tiles_reclaimed_total",
                "Tiles claimed from a worker that held them too long (XAUTOCLAIM).",
                get(&self.tiles_reclaimed),
            ),
        ] {
            e.one(name, Counter, help, value);
        }
        e.one(
            "raytree_worker_tile_seconds_total",
            Counter,
            "Wall time spent preparing, rendering and storing tiles.",
            format!("{:.6}", get(&self.tile_micros) as f64 / 1e6),
        )
        .by(
            "raytree_traversal_isa",
            Gauge,
            "1 for the instruction set this worker's traversal runs in (avx2 or portable).",
            "isa",
            [(crate::accel::isa_name(), 1)],
        );
        e.finish()
    }
}

/// One tile as the stream carries it.
struct Entry {
    stream_id: String,
    job: String,
    index: u32,
}

/// Runs until `stop` is set (checked between tiles and every blocking read, 1 s): the
/// worker loop (`work`), with its heartbeat beside it.
pub fn run(config: &WorkerConfig, stats: &WorkerStats, stop: &AtomicBool) -> Result<(), DistError> {
    let client = redis::Client::open(config.redis_url.as_str())?;
    // Said to the API nodes (their /readyz) on a connection of its own, so that a long tile
    // does not make the worker look gone; taken back when it stops.
    let ended = AtomicBool::new(false);
    std::thread::scope(|s| {
        s.spawn(|| heartbeat(&client, &config.consumer, stop, &ended));
        let out = work(&client, config, stats, stop);
        ended.store(true, Ordering::Relaxed);
        out
    })
}

/// `ZADD raytree:workers NOW NAME` every `HEARTBEAT` until `stop` or `ended`, then `ZREM`.
/// A Redis that does not answer is tried again at the next beat.
fn heartbeat(client: &redis::Client, name: &str, stop: &AtomicBool, ended: &AtomicBool) {
    let mut con = None;
    let running = || !stop.load(Ordering::Relaxed) && !ended.load(Ordering::Relaxed);
    while running() {
        if con.is_none() {
            con = client.get_connection_with_timeout(HEARTBEAT).ok();
        }
        if let Some(c) = con.as_mut() {
            let said: redis::RedisResult<i64> = c.zadd(WORKERS, name, now_ms());
            if said.is_err() {
                con = None;
            }
        }
        let next = Instant::now() + HEARTBEAT;
        while running() && Instant::now() < next {
            std::thread::sleep(Duration::from_millis(50));
        }
    }
    if let Some(c) = con.as_mut() {
        let _: redis::RedisResult<i64> = c.zrem(WORKERS, name);
    }
}

/// The worker's loop, kept whole: claim or read a batch, prepare its tiles, render them in
/// parallel, store and acknowledge, each step using what the one before left.
fn work(
    client: &redis::Client,
    config: &WorkerConfig,
    stats: &WorkerStats,
    stop: &AtomicBool,
) -> Result<(), DistError> {
    let mut con = client.get_connection()?;
    let _: Result<(), _> = redis::cmd("XGROUP")
        .arg(&["CREATE", STREAM, GROUP, "0", "MKSTREAM"])
        .query(&mut con);
    let mut scenes: HashMap<String, Arc<Scene>> = HashMap::new();
    let mut next_claim = Instant::now();
    let mut cursor = "0-0".to_owned();
    while !stop.load(Ordering::Relaxed) {
        let mut batch = Vec::new();
        if Instant::now() >= next_claim {
            batch = claim(&mut con, config, &mut cursor)?;
            stats
                .tiles_reclaimed
                .fetch_add(batch.len() as u64, Ordering::Relaxed);
            // Soon again while the scan is under way; otherwise twice per idle time.
            next_claim = if cursor == "0-0" {
                Instant::now() + config.claim_idle / 2
            } else {
                Instant::now()
            };
        }
        if batch.is_empty() {
            batch = read(&mut con, config)?;
        }
        // The batch's tiles are prepared (job and scene read), rendered in parallel on the
        // pool, then stored: the cores do not wait for Redis between tiles.
        let t0 = Instant::now();
        let mut ready = Vec::new();
        for e in &batch {
            match prepare(&mut con, config, &mut scenes, e) {
                Ok(Ready::Tile(p)) => ready.push(p),
                Ok(Ready::Skip) => {
                    stats.tiles_skipped.fetch_add(1, Ordering::Relaxed);
                }
                Ok(Ready::Stop(why, code)) => {
                    stats.tiles_skipped.fetch_add(1, Ordering::Relaxed);
                    fail(&mut con, &e.job, &why, code)?
                }
                Err(DistError::Redis(err)) => return Err(DistError::Redis(err)),
                Err(other) => fail(
                    &mut con,
                    &e.job,
                    &other.to_string(),
                    ErrorCode::RenderFailed,
                )?,
            }
        }
        // A panic in a render fails its job (as in the embedded mode) instead of the worker,
        // which would otherwise die on the same tile again each time it is claimed.
        let rendered: Vec<_> = ready
            .par_iter()
            .map(|p| {
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    render_region_within(
                        &p.scene.world,
                        p.rect,
                        RenderControl::default(),
                        p.rays_left,
                    )
                    .map_err(|e| {
                        let code = match e {
                            Stopped::BudgetExceeded { .. } => ErrorCode::BudgetExceeded,
                            _ => ErrorCode::RenderFailed,
                        };
                        (e.to_string(), code)
                    })
                }))
                .unwrap_or_else(|_| {
                    Err(("the render panicked".to_owned(), ErrorCode::RenderFailed))
                })
            })
            .collect();
        for (p, r) in ready.iter().zip(rendered) {
            match r {
                Ok(img) => match store(&mut con, config, p, &to_srgb8(&img.pixels), &img.stats)? {
                    Outcome::Stored => {
                        stats.tiles_done.fetch_add(1, Ordering::Relaxed);
                    }
                    Outcome::Duplicate => {
                        stats.tiles_duplicate.fetch_add(1, Ordering::Relaxed);
                    }
                },
                Err((why, code)) => fail(&mut con, &p.job, &why, code)?,
            }
        }
        stats
            .tile_micros
            .fetch_add(t0.elapsed().as_micros() as u64, Ordering::Relaxed);
        if !batch.is_empty() {
            let mut ack = redis::cmd("XACK");
            ack.arg(STREAM).arg(GROUP);
            for e in &batch {
                ack.arg(&e.stream_id);
            }
            let _: i64 = ack.query(&mut con)?;
        }
    }
    Ok(())
}

enum Outcome {
    Stored,
    Duplicate,
}

/// A tile ready to render: its job's scene, compiled (or from the cache), and its rectangle.
struct Prepared {
    job: String,
    index: u32,
    scene: Arc<Scene>,
    rect: crate::render::Rect,
    /// What is left of the job's ray budget (u64::MAX: none).
    rays_left: u64,
}

/// A job this worker cannot render (its scene gone, or no longer valid) fails, saying why,
/// rather than have its tiles claimed for ever.
fn fail(
    con: &mut redis::Connection,
    job: &str,
    why: &str,
    code: ErrorCode,
) -> Result<(), DistError> {
    let _: i64 = scripts::FAIL
        .key(job_key(job))
        .arg(now_ms())
        .arg(job)
        .arg(why)
        .arg(code.as_str())
        .invoke(con)?;
    Ok(())
}

/// What to do with a tile.
enum Ready {
    Tile(Prepared),
    /// Its job is no longer to be rendered (cancelled, failed, deleted).
    Skip,
    /// Its job is over its wall time or ray budget: it fails, saying so.
    Stop(String, ErrorCode),
}

fn prepare(
    con: &mut redis::Connection,
    config: &WorkerConfig,
    scenes: &mut HashMap<String, Arc<Scene>>,
    e: &Entry,
) -> Result<Ready, DistError> {
    let job: HashMap<String, String> = con.hgetall(job_key(&e.job))?;
    let status = job.get("status").map(String::as_str).unwrap_or("");
    if !matches!(status, "queued" | "running") {
        return Ok(Ready::Skip);
    }
    let number = |name: &str| job.get(name).and_then(|v| v.parse::<u64>().ok());
    // The job's wall time runs from its first tile, on whichever worker: checked before each
    // tile, so a job stops within a tile's time of its limit.
    if let (Some(limit), Some(started)) = (number("max_render_ms"), number("started_ms"))
        && limit > 0
        && now_ms().saturating_sub(started) > limit
    {
        let why = format!("{WALL_TIME_EXCEEDED} of {} s", limit as f64 / 1e3);
        return Ok(Ready::Stop(why, ErrorCode::WallTimeExceeded));
    }
    let malformed = |field: &'static str| DistError::Malformed {
        id: e.job.clone(),
        field,
    };
    let field = |name: &'static str| job.get(name).ok_or_else(|| malformed(name));
    let key = field("key")?.clone();
    let side: u32 = field("tile")?.parse().map_err(|_| malformed("tile"))?;
    let scene = match scenes.get(&key) {
        Some(s) => s.clone(),
        None => {
            let limits: Limits =
                serde_json::from_str(field("limits")?).map_err(|_| malformed("limits"))?;
            let text: Option<String> = con.get(scene_key(&key))?;
            let text = text.ok_or_else(|| DistError::UnknownJob(e.job.clone()))?;
            let scene = Arc::new(Scene::from_json_with_limits(&text, &limits)?);
            if scenes.len() >= config.scene_cache.max(1) {
                scenes.clear();
            }
            scenes.insert(key, scene.clone());
            scene
        }
    };
    let (w, h) = (scene.world.camera.width, scene.world.camera.height);
    let rect = tiles_of(w, h, side, e.index).ok_or_else(|| malformed("index"))?;
    if status == "queued" {
        // Queued becomes running in one script, so a cancel that came in between is kept.
        let now: String = scripts::START
            .key(job_key(&e.job))
            .arg(now_ms())
            .invoke(con)?;
        if now != "running" {
            return Ok(Ready::Skip);
        }
    }
    // The job's ray budget is shared by its tiles: each may spend what the stored ones
    // left, so a job stops past its budget by at most the tiles rendering at that moment.
    let budget = scene.world.settings.max_rays;
    let spent: u64 = ["primary", "shadow", "reflection", "refraction"]
        .iter()
        .filter_map(|k| number(&format!("s:rays.{k}")))
        .sum();
    if budget != u64::MAX && spent >= budget {
        let why = Stopped::BudgetExceeded { limit: budget }.to_string();
        return Ok(Ready::Stop(why, ErrorCode::BudgetExceeded));
    }
    Ok(Ready::Tile(Prepared {
        job: e.job.clone(),
        index: e.index,
        scene,
        rect,
        rays_left: if budget == u64::MAX {
            u64::MAX
        } else {
            budget - spent
        },
    }))
}

fn tiles_of(w: u32, h: u32, side: u32, index: u32) -> Option<crate::render::Rect> {
    tiles(w, h, side).get(index as usize).copied()
}

fn store(
    con: &mut redis::Connection,
    config: &WorkerConfig,
    p: &Prepared,
    bytes: &[u8],
    stats: &crate::render::Stats,
) -> Result<Outcome, DistError> {
    // The pixels first, then a script that counts the tile (Redis runs it whole): a worker
    // killed between the two leaves the tile stored but uncounted and pending, so it is
    // claimed and rendered again, the same bytes. A tile is counted by adding its index to
    // the job's set of done tiles, so a second copy (a reclaimed tile whose first worker had
    // counted it) adds nothing, its ray counts included. The last tile ends the job. Both go
    // in one round trip (EVALSHA; the script is loaded again after a Redis restart).
    let script = &*scripts::STORE;
    let ttl = config.tile_ttl.as_millis() as u64;
    for attempt in 0..2 {
        let mut pipe = redis::pipe();
        pipe.cmd("SET")
            .arg(tile_key(&p.job, p.index))
            .arg(bytes)
            .arg("PX")
            .arg(ttl)
            .ignore();
        let eval = pipe.cmd("EVALSHA").arg(script.get_hash()).arg(3);
        eval.arg(tile_key(&p.job, p.index))
            .arg(done_key(&p.job))
            .arg(job_key(&p.job))
            .arg(ttl)
            .arg(p.index)
            .arg(now_ms())
            .arg(&p.job);
        for (name, n) in &stat_fields(stats) {
            if *n > 0 {
                eval.arg(name).arg(n);
            }
        }
        match pipe.query::<(i64,)>(con) {
            Ok((1,)) => return Ok(Outcome::Stored),
            Ok((0,)) => return Ok(Outcome::Duplicate),
            Ok(_) => {
                return Err(DistError::Malformed {
                    id: p.job.clone(),
                    field: "tile",
                });
            }
            Err(e) if e.kind() == redis::ErrorKind::NoScriptError && attempt == 0 => {
                script.prepare_invoke().load(con)?;
            }
            Err(e) => return Err(e.into()),
        }
    }
    Err(DistError::Malformed {
        id: p.job.clone(),
        field: "tile",
    })
}

/// Tiles taken at once: one per thread (and their rows shared out by rayon), so that a
/// cancel is seen within one tile per thread and a dead worker loses as little.
fn batch_size() -> usize {
    rayon::current_num_threads().max(1)
}

/// New tiles for this consumer, waiting up to a second for one.
fn read(con: &mut redis::Connection, config: &WorkerConfig) -> Result<Vec<Entry>, DistError> {
    let v: Value = redis::cmd("XREADGROUP")
        .arg("GROUP")
        .arg(GROUP)
        .arg(&config.consumer)
        .arg("COUNT")
        .arg(batch_size())
        .arg("BLOCK")
        .arg(1000)
        .arg("STREAMS")
        .arg(STREAM)
        .arg(">")
        .query(con)?;
    // [[stream, [[id, [k, v, ...]], ...]]] or nil.
    let mut out = Vec::new();
    if let Value::Array(streams) = v {
        for s in streams {
            if let Value::Array(parts) = s
                && let Some(Value::Array(entries)) = parts.get(1)
            {
                out.extend(entries.iter().filter_map(entry));
            }
        }
    }
    Ok(out)
}

/// Tiles pending longer than `claim_idle` (their worker died, or stalls), now this one's.
/// XAUTOCLAIM looks at a bounded stretch of the pending list per call, so the scan goes on
/// from `cursor` (which comes back to "0-0" once it has gone round).
fn claim(
    con: &mut redis::Connection,
    config: &WorkerConfig,
    cursor: &mut String,
) -> Result<Vec<Entry>, DistError> {
    let v: Value = redis::cmd("XAUTOCLAIM")
        .arg(STREAM)
        .arg(GROUP)
        .arg(&config.consumer)
        .arg(config.claim_idle.as_millis() as u64)
        .arg(cursor.as_str())
        .arg("COUNT")
        .arg(batch_size())
        .query(con)?;
    // [next-cursor, [[id, [k, v, ...]], ...], [deleted ids]]
    let mut out = Vec::new();
    if let Value::Array(parts) = v {
        *cursor = parts.first().and_then(text).unwrap_or_else(|| "0-0".into());
        if let Some(Value::Array(entries)) = parts.get(1) {
            out.extend(entries.iter().filter_map(entry));
        }
    }
    Ok(out)
}

fn text(v: &Value) -> Option<String> {
    match v {
        Value::BulkString(b) => String::from_utf8(b.clone()).ok(),
        Value::SimpleString(s) => Some(s.clone()),
        _ => None,
    }
}

fn entry(v: &Value) -> Option<Entry> {
    let Value::Array(pair) = v else { return None };
    let stream_id = text(pair.first()?)?;
    let Value::Array(fields) = pair.get(1)? else {
        return None;
    };
    let mut job = None;
    let mut index = None;
    for kv in fields.chunks(2) {
        match (
            kv.first().and_then(text).as_deref(),
            kv.get(1).and_then(text),
        ) {
            (Some("job"), Some(v)) => job = Some(v),
            (Some("index"), Some(v)) => index = v.parse().ok(),
            _ => {}
        }
    }
    Some(Entry {
        stream_id,
        job: job?,
        index: index?,
    })
}
