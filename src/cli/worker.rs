//! `raytree worker`: render tiles queued on Redis until stopped.

use super::CliError;
use std::sync::atomic::Ordering;

#[derive(clap::Args)]
pub struct WorkerArgs {
    /// The Redis to take tiles from, e.g. redis://127.0.0.1:6379/.
    #[arg(long, env = "RAYTREE_REDIS_URL")]
    pub redis: String,
    /// Render threads (0 = one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// This worker's name in the consumer group (default: host and process id).
    #[arg(long)]
    pub consumer: Option<String>,
    /// Claim a tile another worker has held this long without finishing (it died).
    #[arg(long, default_value_t = 5000)]
    pub claim_idle_ms: u64,
    /// How long tiles' pixels stay in Redis, in seconds.
    #[arg(long, default_value_t = 3600)]
    pub tile_ttl_secs: u64,
    /// Serve Prometheus metrics (tiles done, duplicates, skipped, reclaimed, tile time)
    /// at http://ADDR/metrics.
    #[arg(long)]
    pub metrics_addr: Option<String>,
}

impl WorkerArgs {
    pub fn run(self) -> Result<(), CliError> {
        super::threads(self.threads);
        let host = std::fs::read_to_string("/proc/sys/kernel/hostname").unwrap_or_default();
        worker_command(
            crate::jobs::redis::worker::WorkerConfig {
                redis_url: self.redis,
                consumer: self
                    .consumer
                    .unwrap_or_else(|| format!("{}-{}", host.trim(), std::process::id())),
                claim_idle: std::time::Duration::from_millis(self.claim_idle_ms),
                tile_ttl: std::time::Duration::from_secs(self.tile_ttl_secs),
                scene_cache: 8,
            },
            self.metrics_addr.as_deref(),
        )
    }
}

/// `raytree worker`: renders tiles from Redis until interrupted (Ctrl-C, SIGTERM), then
/// prints what it did.
pub fn worker_command(
    config: crate::jobs::redis::worker::WorkerConfig,
    metrics_addr: Option<&str>,
) -> Result<(), CliError> {
    use crate::jobs::redis::worker::{WorkerStats, run};
    let stats = std::sync::Arc::new(WorkerStats::default());
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    // Bound here, so that a taken address is an error at once.
    let listener = match metrics_addr {
        Some(addr) => {
            let l = std::net::TcpListener::bind(addr)
                .map_err(|e| CliError::Usage(format!("--metrics-addr {addr}: {e}")))?;
            l.set_nonblocking(true)
                .map_err(|e| CliError::Other(e.to_string()))?;
            Some(l)
        }
        None => None,
    };
    // Ctrl-C or SIGTERM: finish the tile in hand, then stop (its tile is acknowledged).
    let flag = stop.clone();
    let shown = stats.clone();
    std::thread::spawn(move || {
        let Ok(rt) = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
        else {
            return;
        };
        rt.block_on(async {
            if let Some(l) = listener
                && let Ok(l) = tokio::net::TcpListener::from_std(l)
            {
                tokio::spawn(crate::server::serve_metrics(l, move || shown.prometheus()));
            }
            #[cfg(unix)]
            {
                use tokio::signal::unix::{SignalKind, signal};
                if let Ok(mut term) = signal(SignalKind::terminate()) {
                    tokio::select! {
                        _ = tokio::signal::ctrl_c() => {}
                        _ = term.recv() => {}
                    }
                    return;
                }
            }
            let _ = tokio::signal::ctrl_c().await;
        });
        flag.store(true, Ordering::Relaxed);
    });
    eprintln!(
        "worker {} on {} ({} threads)",
        config.consumer,
        config.redis_url,
        rayon::current_num_threads()
    );
    // Redis may be restarting: try again after a pause rather than exit.
    while !stop.load(Ordering::Relaxed) {
        match run(&config, &stats, &stop) {
            Ok(()) => break,
            Err(e) => {
                eprintln!("worker: {e}; retrying in 1 s");
                std::thread::sleep(std::time::Duration::from_secs(1));
            }
        }
    }
    let n = stats.tiles_done.load(Ordering::Relaxed);
    eprintln!(
        "tiles done {n}, duplicates {}, skipped {}, reclaimed {}",
        stats.tiles_duplicate.load(Ordering::Relaxed),
        stats.tiles_skipped.load(Ordering::Relaxed),
        stats.tiles_reclaimed.load(Ordering::Relaxed)
    );
    Ok(())
}
