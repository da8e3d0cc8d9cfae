use crate::jobs::JobConfig;
use crate::scene::Limits;
use std::time::Duration;

/// Service configuration: every option is a flag and a `RAYTREE_*` environment variable.
#[derive(Clone, Debug, clap::Args)]
pub struct ServerConfig {
    /// Address to listen on.
    #[arg(long, env = "RAYTREE_ADDR", default_value = "127.0.0.1:8080")]
    pub addr: String,
    /// Jobs that may wait in the queue; beyond this a submit gets 429.
    #[arg(long, env = "RAYTREE_QUEUE_CAPACITY", default_value_t = 64)]
    pub queue_capacity: usize,
    /// Jobs rendering at once (one render already uses every core).
    #[arg(long, env = "RAYTREE_MAX_CONCURRENT", default_value_t = 1)]
    pub max_concurrent: usize,
    /// Render threads (0 = one per core).
    #[arg(long, env = "RAYTREE_THREADS", default_value_t = 0)]
    pub threads: usize,
    /// Seconds a finished job's result is kept.
    #[arg(long, env = "RAYTREE_RESULT_TTL_SECS", default_value_t = 3600.0)]
    pub result_ttl_secs: f64,
    /// Memory for finished jobs' results and scenes, in MiB; the oldest are evicted first (never
    /// the newest), and a scene larger than this on its own is refused. The scenes of queued
    /// and running jobs get as much again (beyond it a submit gets 429).
    #[arg(long, env = "RAYTREE_RESULT_MEMORY_MB", default_value_t = 512)]
    pub result_memory_mb: usize,
    /// A file of API keys, one `NAME SHA256-OF-KEY` a line (`raytree api-key NAME` makes
    /// one): requests to /v1/ then need `Authorization: Bearer KEY`, and each key sees only its
    /// own jobs. Without it the server binds to loopback unless told otherwise.
    #[arg(long, env = "RAYTREE_API_KEYS")]
    pub api_keys: Option<std::path::PathBuf>,
    /// Keep jobs in this Redis instead of this process (e.g. redis://127.0.0.1:6379/):
    /// `raytree worker` processes render them, and any number of API nodes on the same
    /// Redis serve the same jobs. Queue capacity, result memory and TTL apply across nodes.
    #[arg(long, env = "RAYTREE_REDIS_URL", conflicts_with = "data_dir")]
    pub redis: Option<String>,
    /// With --redis: the side of a job's tiles, in pixels (the unit a worker takes).
    #[arg(long, env = "RAYTREE_TILE", default_value_t = 64, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub tile: u32,
    /// Keep jobs (queued ones, their scenes, finished results) in DIR/jobs.redb, so that a
    /// restarted server resumes the queued and interrupted ones and serves the finished ones.
    #[arg(long, env = "RAYTREE_DATA_DIR")]
    pub data_dir: Option<std::path::PathBuf>,
    /// With --data-dir: if DIR/jobs.redb cannot be read (damaged, or an empty file), rename
    /// it to jobs.redb.damaged-<time> and start with an empty store, instead of refusing to
    /// start. Its jobs are lost (the moved file is kept for inspection).
    #[arg(long, env = "RAYTREE_MOVE_DAMAGED_STORE", requires = "data_dir")]
    pub move_damaged_store: bool,
    /// Mesh files (`"file"` in a scene) are read from this folder and nowhere else: paths
    /// relative to it, no `..`, no symlink out of it. Without it the server reads no file
    /// (a mesh file can still be sent as a multipart part beside the scene).
    #[arg(long, env = "RAYTREE_ASSETS")]
    pub assets: Option<std::path::PathBuf>,
    /// Requests per second each key (or, without keys, all clients together) may make to
    /// /v1/ (0 = no limit); past it 429 with Retry-After.
    #[arg(long, env = "RAYTREE_KEY_RATE", default_value_t = 0.0)]
    pub key_rate: f64,
    /// Requests a key may make at once beyond its rate.
    #[arg(long, env = "RAYTREE_KEY_BURST", default_value_t = 50.0)]
    pub key_burst: f64,
    /// Jobs a key may have queued or running at once (429 beyond).
    #[arg(long, env = "RAYTREE_KEY_MAX_JOBS", default_value_t = 16)]
    pub key_max_jobs: usize,
    /// Memory a key's finished jobs may hold, in MiB; past it its own oldest results are
    /// evicted first, never another key's.
    #[arg(long, env = "RAYTREE_KEY_RESULT_MEMORY_MB", default_value_t = 256)]
    pub key_result_memory_mb: usize,
    /// Origins a browser page may call the API from (comma-separated; `*` for any): CORS.
    #[arg(long, env = "RAYTREE_CORS_ORIGINS", value_delimiter = ',')]
    pub cors_origins: Vec<String>,
    /// Connections open at once; past it a new one gets 503 and is closed.
    #[arg(long, env = "RAYTREE_MAX_CONNECTIONS", default_value_t = 1024)]
    pub max_connections: usize,
    /// Connections open at once from one client address; past it a new one from there gets
    /// 503 (so one host cannot hold every connection). 0: a quarter of --max-connections.
    #[arg(long, env = "RAYTREE_MAX_CONNECTIONS_PER_PEER", default_value_t = 0)]
    pub max_connections_per_peer: usize,
    /// Seconds a connection has to send a complete request head, counted from when it opens
    /// or its previous response was sent: also the keep-alive idle timeout.
    #[arg(long, env = "RAYTREE_HEADER_TIMEOUT_SECS", default_value_t = 15.0)]
    pub header_timeout_secs: f64,
    /// Largest request head (request line and headers), in bytes (431 beyond).
    #[arg(long, env = "RAYTREE_MAX_HEAD_BYTES", default_value_t = 65536)]
    pub max_head_bytes: usize,
    /// Longest request target (path and query), in bytes (414 beyond).
    #[arg(long, env = "RAYTREE_MAX_TARGET_BYTES", default_value_t = 8192)]
    pub max_target_bytes: usize,
    /// A request body must arrive within this many seconds plus its size over
    /// --body-min-rate (408 otherwise): a client trickling a body cannot hold a connection.
    #[arg(long, env = "RAYTREE_BODY_TIMEOUT_SECS", default_value_t = 10.0)]
    pub body_timeout_secs: f64,
    /// Slowest body upload rate allowed past --body-timeout-secs, in bytes per second.
    #[arg(long, env = "RAYTREE_BODY_MIN_RATE", default_value_t = 65536.0)]
    pub body_min_rate: f64,
    /// Largest request body, in bytes.
    #[arg(long, env = "RAYTREE_MAX_BODY_BYTES", default_value_t = 64 << 20)]
    pub max_body_bytes: usize,
    /// Largest width or height.
    #[arg(long, env = "RAYTREE_MAX_DIMENSION", default_value_t = 8192)]
    pub max_dimension: u32,
    /// Largest width × height.
    #[arg(long, env = "RAYTREE_MAX_PIXELS", default_value_t = 16_777_216)]
    pub max_pixels: u64,
    /// Most samples per pixel.
    #[arg(long, env = "RAYTREE_MAX_SAMPLES", default_value_t = 256)]
    pub max_samples: u32,
    /// Most wavelengths per sample of a spectral scene (render.wavelengths).
    #[arg(long, env = "RAYTREE_MAX_WAVELENGTHS", default_value_t = 256)]
    pub max_wavelengths: u32,
    /// Most rays one render may cast, of every kind (a scene's render.max_rays can only lower
    /// it); past it the job fails with budget_exceeded.
    #[arg(
        long,
        env = "RAYTREE_MAX_RAYS_PER_JOB",
        default_value_t = 4_000_000_000,
        value_parser = ray_count
    )]
    pub max_rays_per_job: u64,
    /// Jobs whose ray bound (estimated_max_rays) is at most this are short: they wait and
    /// render in a lane of their own, beside the long ones.
    #[arg(long, env = "RAYTREE_SHORT_JOB_RAYS", default_value_t = 2e8)]
    pub short_job_rays: f64,
    /// Deepest render.max_depth.
    #[arg(long, env = "RAYTREE_MAX_DEPTH", default_value_t = 16)]
    pub max_depth: u32,
    /// Most objects in a scene.
    #[arg(long, env = "RAYTREE_MAX_OBJECTS", default_value_t = 100_000)]
    pub max_objects: usize,
    /// Most triangles in a scene, over all meshes.
    #[arg(long, env = "RAYTREE_MAX_TRIANGLES", default_value_t = 2_000_000)]
    pub max_triangles: usize,
    /// Most lights in a scene.
    #[arg(long, env = "RAYTREE_MAX_LIGHTS", default_value_t = 256)]
    pub max_lights: usize,
    /// Wall-time limit of one render, in seconds.
    #[arg(long, env = "RAYTREE_MAX_RENDER_SECS", default_value_t = 300.0)]
    pub max_render_secs: f64,
    /// Longest a `?wait=true` request waits before answering 202 instead.
    #[arg(long, env = "RAYTREE_WAIT_SECS", default_value_t = 120.0)]
    pub wait_secs: f64,
    /// Most nodes in one ray-tree response.
    #[arg(long, env = "RAYTREE_MAX_TREE_NODES", default_value_t = 200_000)]
    pub max_tree_nodes: usize,
    /// On shutdown, how long running jobs may take to finish before they are cancelled (the
    /// server answers meanwhile; new jobs get 503).
    #[arg(long, env = "RAYTREE_SHUTDOWN_SECS", default_value_t = 10.0)]
    pub shutdown_secs: f64,
}

impl Default for ServerConfig {
    fn default() -> Self {
        use clap::Parser;
        #[derive(clap::Parser)]
        struct Wrap {
            #[command(flatten)]
            c: ServerConfig,
        }
        // Defaults only: no arguments, and no environment unless the caller set it.
        Wrap::parse_from(["raytree"]).c
    }
}

impl ServerConfig {
    pub fn conn_limits(&self) -> super::conn::ConnLimits {
        super::conn::ConnLimits {
            header_timeout: secs(self.header_timeout_secs),
            max_head_bytes: self.max_head_bytes,
            max_target_bytes: self.max_target_bytes,
            max_connections: self.max_connections,
            max_connections_per_peer: match self.max_connections_per_peer {
                0 => (self.max_connections / 4).max(1),
                n => n,
            },
        }
    }

    pub fn limits(&self) -> Limits {
        Limits {
            max_dimension: self.max_dimension,
            max_pixels: self.max_pixels,
            max_samples: self.max_samples,
            max_wavelengths: self.max_wavelengths,
            max_rays: self.max_rays_per_job,
            max_depth: self.max_depth,
            max_objects: self.max_objects,
            max_triangles: self.max_triangles,
            max_lights: self.max_lights,
        }
    }

    /// The Redis backend's settings, with --redis.
    pub fn redis_config(&self) -> Option<crate::jobs::redis::RedisConfig> {
        let url = self.redis.clone()?;
        Some(crate::jobs::redis::RedisConfig {
            url,
            queueing: crate::jobs::redis::Queueing {
                tile: self.tile,
                ttl: secs(self.result_ttl_secs),
                // The embedded queue's capacity counts waiting jobs beside the running
                // ones; here every accepted job not yet finished counts.
                capacity: self.queue_capacity.max(1),
                owner_capacity: if self.api_keys.is_some() {
                    self.key_max_jobs.max(1)
                } else {
                    0
                },
                result_memory: self.result_memory_mb.saturating_mul(1 << 20),
                max_render: Some(secs(self.max_render_secs)),
            },
            limits: self.limits(),
        })
    }

    pub fn job_config(&self) -> JobConfig {
        JobConfig {
            queue_capacity: self.queue_capacity,
            max_concurrent: self.max_concurrent,
            threads: self.threads,
            result_ttl: secs(self.result_ttl_secs),
            result_memory: self.result_memory_mb.saturating_mul(1 << 20),
            max_render_time: secs(self.max_render_secs),
            short_job_rays: self.short_job_rays,
            tenant_max_jobs: self.key_max_jobs,
            tenant_result_memory: self.key_result_memory_mb.saturating_mul(1 << 20),
            data_dir: self.data_dir.clone(),
            move_damaged_store: self.move_damaged_store,
        }
    }
}

/// A count of rays, also written like `4e9`.
fn ray_count(s: &str) -> Result<u64, String> {
    if let Ok(n) = s.parse::<u64>() {
        return Ok(n);
    }
    match s.parse::<f64>() {
        Ok(v) if v >= 1.0 && v <= u64::MAX as f64 && v.fract() == 0.0 => Ok(v as u64),
        _ => Err(format!(
            "{s:?} is not a whole number of rays >= 1 (e.g. 4000000000 or 4e9)"
        )),
    }
}

fn secs(s: f64) -> Duration {
    Duration::try_from_secs_f64(s.max(0.0)).unwrap_or(Duration::MAX)
}
