//! Render jobs over Redis Streams with real processes: a Redis of the test's own on a free
//! loopback port, `raytree worker`s, and the library's submit and assembly. Needs
//! `redis-server`: those tests are ignored by a plain `cargo test`, and fail without it when
//! included.

use raytree::film::{BitDepth, encode_png};
use raytree::jobs::redis::{self as distributed, STREAM};
use raytree::{Limits, Scene, render};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const TTL: Duration = Duration::from_secs(600);

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

struct Redis {
    child: Child,
    url: String,
}

impl Redis {
    fn connect(&self) -> redis::Connection {
        redis::Client::open(self.url.as_str())
            .unwrap()
            .get_connection()
            .unwrap()
    }
}

impl Drop for Redis {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start_redis() -> Redis {
    start_redis_with(free_port(), &[])
}

fn require_redis() {
    let found = Command::new("redis-server")
        .arg("--version")
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    crate::needs::program(found, "redis-server", "apt-get install redis-server");
}

fn start_redis_with(port: u16, extra: &[&str]) -> Redis {
    require_redis();
    let child = Command::new("redis-server")
        .args(["--port", &port.to_string(), "--bind", "127.0.0.1"])
        .args(["--save", ""])
        .args(if extra.is_empty() {
            &["--appendonly", "no"][..]
        } else {
            extra
        })
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let url = format!("redis://127.0.0.1:{port}/");
    let start = Instant::now();
    loop {
        if let Ok(mut c) = redis::Client::open(url.as_str()).and_then(|c| c.get_connection())
            && redis::cmd("PING").query::<String>(&mut c).is_ok()
        {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "redis did not start"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    Redis { child, url }
}

/// A fresh folder for a Redis's append-only file.
fn aof_dir(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("raytree-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Persistence on, every write synced before its answer: nothing acknowledged is lost.
fn aof_args(dir: &std::path::Path) -> Vec<String> {
    ["--appendonly", "yes", "--appendfsync", "always", "--dir"]
        .iter()
        .map(|s| s.to_string())
        .chain([dir.display().to_string()])
        .collect()
}

struct Worker(Child);

impl Drop for Worker {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn worker(url: &str, name: &str) -> Worker {
    worker_with(url, name, &[])
}

fn worker_with(url: &str, name: &str, extra: &[&str]) -> Worker {
    Worker(
        Command::new(env!("CARGO_BIN_EXE_raytree"))
            .args(["worker", "--redis", url, "--threads", "1"])
            .args(["--consumer", name, "--claim-idle-ms", "500"])
            .args(extra)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
    )
}

/// Whitted's scene, adaptive: tiles need their neighbours' corners to give the same bytes.
fn scene_text(width: u32, height: u32) -> String {
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("scenes/whitted.json").unwrap()).unwrap();
    v["camera"]["width"] = width.into();
    v["camera"]["height"] = height.into();
    v["render"]["adaptive"] = serde_json::json!({"threshold": 0.02, "max_samples": 16});
    v.to_string()
}

fn embedded_png(text: &str) -> Vec<u8> {
    let scene = Scene::from_json(text).unwrap();
    let img = render(&scene.world, Default::default()).unwrap();
    encode_png(&img.pixels, img.width, img.height, BitDepth::Eight).unwrap()
}

/// The scene queued as `render --redis` and the API nodes queue it (`jobs::submit`), with no
/// bound on the queue: its id, or why the scene was refused.
fn submit(url: &str, text: &str, tile: u32) -> Result<String, raytree::scene::SceneError> {
    use raytree::formats::assets::Assets;
    use raytree::formats::load::{Loaded, Overrides, Source, load};
    use raytree::jobs::redis::{Queueing, RedisConfig, RedisJobs};
    use raytree::jobs::submit::{Submission, submit};
    let limits = Limits::default();
    let queueing = Queueing::unbounded(tile, TTL);
    let jobs = RedisJobs::new(RedisConfig {
        url: url.to_owned(),
        queueing,
        limits: limits.clone(),
    })
    .unwrap();
    let loaded = load(
        Source::Json(text),
        &Assets::none(),
        &limits,
        &Overrides::default(),
    )
    .map_err(|e| match e {
        raytree::formats::load::LoadError::Scene(e) => e,
        other => panic!("{other}"),
    })?;
    let job = Submission::new(loaded, Some(text.to_owned()), None, true).unwrap();
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    #[derive(Debug)]
    enum Refused {
        Scene(raytree::scene::SceneError),
        Job(raytree::jobs::JobError),
    }
    impl From<raytree::jobs::JobError> for Refused {
        fn from(e: raytree::jobs::JobError) -> Self {
            Refused::Job(e)
        }
    }
    let compile = async |l: Loaded| l.compile(&limits).map_err(Refused::Scene);
    match runtime.block_on(submit(&jobs, job, false, compile)) {
        Ok(s) => Ok(s.snapshot().id.to_string()),
        Err(Refused::Scene(e)) => Err(e),
        Err(Refused::Job(e)) => panic!("{e}"),
    }
}

fn wait_until(
    con: &mut redis::Connection,
    id: &str,
    limit: Duration,
    done: impl Fn(&distributed::JobInfo) -> bool,
) -> distributed::JobInfo {
    let start = Instant::now();
    loop {
        let job = distributed::job(con, id).unwrap();
        if done(&job) {
            return job;
        }
        assert!(start.elapsed() < limit, "timed out: {job:?}");
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Entries of the stream the group has not read yet (XINFO GROUPS' `lag`).
fn group_lag(con: &mut redis::Connection) -> Option<i64> {
    let v: redis::Value = redis::cmd("XINFO")
        .arg("GROUPS")
        .arg(STREAM)
        .query(con)
        .ok()?;
    let redis::Value::Array(groups) = v else {
        return None;
    };
    let redis::Value::Array(fields) = groups.first()? else {
        return None;
    };
    fields.chunks(2).find_map(|kv| match kv {
        [redis::Value::BulkString(k), redis::Value::Int(n)] if k == b"lag" => Some(*n),
        _ => None,
    })
}

/// Until every entry of the stream is read and acknowledged (30 s at most).
fn wait_drained(con: &mut redis::Connection) {
    let start = Instant::now();
    while group_lag(con) != Some(0) || pending(con) != 0 {
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "the stream did not drain"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Entries read by a worker and not yet acknowledged.
fn pending(con: &mut redis::Connection) -> i64 {
    let v: redis::Value = redis::cmd("XPENDING")
        .arg(STREAM)
        .arg(distributed::GROUP)
        .query(con)
        .unwrap();
    match v {
        redis::Value::Array(p) => match p.first() {
            Some(redis::Value::Int(n)) => *n,
            _ => -1,
        },
        _ => -1,
    }
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn a_worker_killed_mid_frame_leaves_its_tiles_to_the_others_and_the_bytes_match() {
    let redis = start_redis();
    let mut con = redis.connect();
    let text = scene_text(320, 240);
    let id = submit(&redis.url, &text, 32).unwrap();
    // One tile enqueued twice, as after a reclaim whose first worker had stored it: harmless.
    let _: String = redis::cmd("XADD")
        .arg(STREAM)
        .arg("*")
        .arg("job")
        .arg(&id)
        .arg("index")
        .arg(0)
        .query(&mut con)
        .unwrap();
    let mut doomed = worker(&redis.url, "doomed");
    let _others = [worker(&redis.url, "a"), worker(&redis.url, "b")];
    wait_until(&mut con, &id, Duration::from_secs(60), |j| j.done >= 6);
    // Mid-frame, most likely mid-tile: SIGKILL, nothing said to Redis.
    doomed.0.kill().unwrap();
    let _ = doomed.0.wait();
    let job = wait_until(&mut con, &id, Duration::from_secs(120), |j| {
        j.status == "done"
    });
    assert_eq!((job.done, job.tiles), (80, 80), "each tile counted once");
    let png = distributed::assemble_png(&mut con, &id).unwrap();
    assert!(png == embedded_png(&text), "the assembled PNG differs");
    // Nothing left pending: the dead worker's tile was claimed and acknowledged.
    let start = Instant::now();
    while pending(&mut con) != 0 {
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "tiles left pending"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn a_cancelled_job_is_dropped_by_the_workers_within_a_tile() {
    let redis = start_redis();
    let mut con = redis.connect();
    let text = scene_text(320, 240);
    let id = submit(&redis.url, &text, 16).unwrap();
    let _w = worker(&redis.url, "only");
    wait_until(&mut con, &id, Duration::from_secs(60), |j| j.done >= 2);
    distributed::cancel(&mut con, &id).unwrap();
    let at_cancel = distributed::job(&mut con, &id).unwrap().done;
    // Every remaining entry is read and dropped: the stream drains.
    wait_drained(&mut con);
    let job = distributed::job(&mut con, &id).unwrap();
    assert_eq!(job.status, "cancelled");
    assert!(
        job.done <= at_cancel + 1,
        "{} tiles done after the cancel (at most the one in hand)",
        job.done - at_cancel
    );
    assert!(job.done < job.tiles);
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn a_scene_that_fails_to_validate_is_refused_at_submit_with_its_path() {
    let redis = start_redis();
    let mut con = redis.connect();
    let bad = scene_text(32, 24).replace("\"fov_y\":42", "\"fov_y\":-42");
    match submit(&redis.url, &bad, 16) {
        Err(e) => assert_eq!(e.path, "camera.fov_y"),
        other => panic!("{other:?}"),
    }
    let len: u64 = redis::cmd("XLEN").arg(STREAM).query(&mut con).unwrap_or(0);
    assert_eq!(len, 0, "nothing queued");
}

#[test]
fn an_unreachable_redis_is_a_clear_error_not_a_hang() {
    let port = free_port();
    let url = format!("redis://127.0.0.1:{port}/");
    let out = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["render", "scenes/whitted.json", "--redis", &url, "-o"])
        .arg(std::env::temp_dir().join("raytree-unreachable.png"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains(&format!("redis at {url}")), "{err}");
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn with_aof_a_redis_killed_mid_job_loses_nothing_and_the_worker_carries_on() {
    let dir = aof_dir("aof");
    let port = free_port();
    let aof = aof_args(&dir);
    let aof: Vec<&str> = aof.iter().map(String::as_str).collect();
    let mut redis = start_redis_with(port, &aof);
    let mut con = redis.connect();
    let text = scene_text(320, 240);
    let id = submit(&redis.url, &text, 32).unwrap();
    let metrics_port = free_port();
    let metrics = format!("127.0.0.1:{metrics_port}");
    let _w = worker_with(&redis.url, "survivor", &["--metrics-addr", &metrics]);
    wait_until(&mut con, &id, Duration::from_secs(60), |j| j.done >= 4);
    // A crash, not a shutdown: nothing flushed on the way out but what `always` wrote.
    redis.child.kill().unwrap();
    let _ = redis.child.wait();
    std::thread::sleep(Duration::from_millis(300));
    let redis = start_redis_with(port, &aof);
    let mut con = redis.connect();
    let job = wait_until(&mut con, &id, Duration::from_secs(120), |j| {
        j.status == "done"
    });
    assert_eq!(job.done, job.tiles);
    let png = distributed::assemble_png(&mut con, &id).unwrap();
    assert!(png == embedded_png(&text), "the assembled PNG differs");
    // The worker's /metrics counts what it did.
    let mut s = std::net::TcpStream::connect(&metrics).unwrap();
    use std::io::{Read, Write};
    s.write_all(b"GET /metrics HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
        .unwrap();
    let mut body = String::new();
    s.read_to_string(&mut body).unwrap();
    let metric = |name: &str| -> f64 {
        body.lines()
            .find_map(|l| l.strip_prefix(name)?.strip_prefix(' '))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("{name} in {body}"))
    };
    // A tile stored just as Redis died, its reply lost, is rendered again and then found
    // stored: a duplicate.
    let done = metric("raytree_worker_tiles_done_total");
    assert!(body.contains("raytree_traversal_isa{isa=\""), "{body}");
    assert!(
        done + metric("raytree_worker_tiles_duplicate_total") >= 80.0,
        "{body}"
    );
    drop(redis);
    let _ = std::fs::remove_dir_all(&dir);
}

#[path = "api_nodes.rs"]
mod api_nodes;

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn render_on_workers_reads_a_scenes_mesh_files_and_overrides_and_gives_the_local_bytes() {
    let redis = start_redis();
    let _w = worker(&redis.url, "only");
    let dir = std::env::temp_dir().join(format!("raytree-cli-redis-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (here, there) = (dir.join("here.png"), dir.join("there.png"));
    // An OBJ read beside the scene, and the size given on the command line.
    let size = ["--width", "64", "--height", "48"];
    let local = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["render", "scenes/obj.json"])
        .args(size)
        .arg("-o")
        .arg(&here)
        .output()
        .unwrap();
    assert!(local.status.success(), "{local:?}");
    let remote = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args([
            "render",
            "scenes/obj.json",
            "--redis",
            &redis.url,
            "--tile",
            "16",
        ])
        .args(size)
        .arg("-o")
        .arg(&there)
        .output()
        .unwrap();
    assert!(remote.status.success(), "{remote:?}");
    let (a, b) = (
        std::fs::read(&here).unwrap(),
        std::fs::read(&there).unwrap(),
    );
    let _ = std::fs::remove_dir_all(&dir);
    assert!(a == b, "the workers' PNG differs from the local one");
}
