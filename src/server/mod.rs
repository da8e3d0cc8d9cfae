//! The HTTP layer: a thin axum router over `jobs` and the library. `router()` is separate
//! from `serve()` so tests can mount it on any listener.

mod auth;
mod config;
mod conn;
mod error;
mod extract;
mod offload;
mod openapi;
mod routes;

pub use auth::{Tenant, hash_hex, new_key};
pub use config::ServerConfig;
pub use error::ApiError;

/// The OpenAPI document a server with `config` serves at `/openapi.json`: its limits, and
/// the bearer scheme only where it asks for API keys.
pub fn openapi_document(config: &ServerConfig) -> String {
    openapi::document(&config.limits(), config.api_keys.is_some())
}

/// The whole OpenAPI document, `api/openapi.json`: the default limits and the API keys'
/// bearer scheme (what clients are generated from; `raytree openapi` prints it).
pub fn reference_openapi_document() -> String {
    openapi::document(&ServerConfig::default().limits(), true)
}

use crate::jobs::{JobBackend, JobManager};
use crate::scene::{Limits, Scene};
use axum::Router;
use std::sync::Arc;
use std::time::Duration;
use tokio::net::TcpListener;

/// Shared by every handler: cheap to clone.
#[derive(Clone)]
pub struct AppState {
    /// Where jobs live: this process's queue, or Redis (`--redis`).
    pub jobs: Arc<dyn JobBackend>,
    pub limits: Arc<Limits>,
    pub config: Arc<ServerConfig>,
    /// Scenes being parsed and compiled, and ray trees being built, at once: each may take a
    /// few times its body size (a tree near the node limit, a few hundred MB) in memory, so
    /// this bounds the memory of a burst of large requests.
    pub compile_slots: Arc<tokio::sync::Semaphore>,
    /// Connections open, accepted, refused, timed out (for `/metrics`).
    pub connections: Arc<conn::ConnStats>,
    /// The accepted API keys (`--api-keys`); None: every client is the anonymous tenant.
    pub api_keys: Option<Arc<auth::ApiKeys>>,
    pub rates: Arc<auth::RateLimits>,
    /// Ray trees being built, per tenant (under its quota of jobs).
    pub traces: Arc<auth::Traces>,
    /// `/openapi.json`, with this server's limits.
    pub openapi: Arc<str>,
    /// Where scenes' mesh files may be read from (`--assets`).
    pub assets: Arc<crate::formats::assets::Assets>,
}

/// Concurrent scene compilations (see `AppState::compile_slots`).
const COMPILE_SLOTS: usize = 2;

impl AppState {
    /// Start the job manager on the current runtime.
    pub fn new(config: ServerConfig) -> std::io::Result<Self> {
        if let Some(redis) = config.redis_config() {
            let jobs = crate::jobs::redis::RedisJobs::new(redis).map_err(std::io::Error::other)?;
            return AppState::with_backend(Arc::new(jobs), config);
        }
        let jobs = JobManager::start(config.job_config())?;
        AppState::from_parts(jobs, config)
    }

    fn from_parts(jobs: JobManager, config: ServerConfig) -> std::io::Result<Self> {
        if jobs.is_recovering() {
            // Compiled with today's limits, off the async workers; meanwhile /readyz and
            // submits and lookups of jobs not yet read back answer 503
            // `recovering`.
            let (jobs, limits) = (jobs.clone(), config.limits());
            tokio::task::spawn_blocking(move || {
                jobs.recover(|text| {
                    let code = |e: &crate::scene::SceneError| match e.kind {
                        crate::scene::SceneErrorKind::Limit => {
                            crate::jobs::ErrorCode::LimitExceeded
                        }
                        _ => crate::jobs::ErrorCode::RenderFailed,
                    };
                    let desc = Scene::parse_within(text, &limits).map_err(|e| (code(&e), e.to_string()))?;
                    let key = desc.content_key();
                    let scene =
                        Scene::from_desc(desc, &limits).map_err(|e| (code(&e), e.to_string()))?;
                    Ok((scene, key))
                })
            });
        }
        AppState::with_backend(Arc::new(jobs), config)
    }

    fn with_backend(jobs: Arc<dyn JobBackend>, config: ServerConfig) -> std::io::Result<Self> {
        let api_keys = match &config.api_keys {
            Some(path) => Some(Arc::new(
                auth::ApiKeys::load(path).map_err(std::io::Error::other)?,
            )),
            None => None,
        };
        let limits = config.limits();
        let rates = Arc::new(auth::RateLimits::new(config.key_rate, config.key_burst));
        let assets = match &config.assets {
            Some(dir) => crate::formats::assets::Assets::confined(dir)
                .map_err(|e| std::io::Error::other(format!("--assets {}: {e}", dir.display())))?,
            None => crate::formats::assets::Assets::none(),
        }
        .with_builtin(crate::web::examples::MODELS);
        Ok(AppState {
            assets: Arc::new(assets),
            jobs,
            openapi: Arc::from(openapi_document(&config)),
            limits: Arc::new(limits),
            config: Arc::new(config),
            compile_slots: Arc::new(tokio::sync::Semaphore::new(COMPILE_SLOTS)),
            connections: Default::default(),
            api_keys,
            rates,
            traces: Default::default(),
        })
    }

    /// With another renderer in place of `render::render` (for tests of failure handling).
    pub fn with_renderer(
        config: ServerConfig,
        renderer: crate::jobs::Renderer,
    ) -> std::io::Result<Self> {
        let jobs = JobManager::start_with_renderer(config.job_config(), renderer)?;
        AppState::from_parts(jobs, config)
    }
}

pub fn router(state: AppState) -> Router {
    routes::router(state)
}

/// Serve on `listener` until `shutdown` resolves; then refuse new jobs (503) and cancel the
/// queued ones while still answering, so clients can follow the running jobs as they finish
/// or are cancelled at the configured deadline; then stop accepting and return once the
/// requests in flight are answered.
pub async fn serve_on(
    listener: TcpListener,
    state: AppState,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let jobs = state.jobs.clone();
    let deadline = Duration::from_secs_f64(state.config.shutdown_secs.max(0.0));
    let (drained_tx, drained_rx) = tokio::sync::oneshot::channel::<()>();
    let drain = tokio::spawn(async move {
        shutdown.await;
        jobs.shutdown(deadline).await;
        let _ = drained_tx.send(());
    });
    let limits = state.config.conn_limits();
    let stats = state.connections.clone();
    let app = router(state);
    let served = conn::serve(
        listener,
        app,
        limits,
        stats,
        async {
            let _ = drained_rx.await;
        },
        // Requests in flight when the jobs are drained: answered quickly (a wait=true is
        // woken by its job ending), SSE streams end with their job.
        Duration::from_secs(10),
    )
    .await;
    drain.abort();
    served
}

/// `raytree serve`: bind, log, serve until SIGTERM or Ctrl-C.
pub async fn serve(config: ServerConfig) -> std::io::Result<()> {
    let listener = TcpListener::bind(&config.addr).await.map_err(|e| {
        std::io::Error::new(e.kind(), format!("cannot listen on {}: {e}", config.addr))
    })?;
    let addr = listener.local_addr()?;
    if config.api_keys.is_none() && !addr.ip().is_loopback() {
        tracing::warn!(
            %addr,
            "listening beyond this machine without API keys: anyone who can reach it can submit \
             and delete every job (see --api-keys)"
        );
    }
    // Opened (the store read) before "listening" is logged: a server that cannot start
    // says why and never looked ready.
    let state = AppState::new(config)?;
    tracing::info!(%addr, "raytree listening");
    serve_on(listener, state, shutdown_signal()).await?;
    tracing::info!("raytree stopped");
    Ok(())
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = term => {},
    }
    tracing::info!("shutdown signal received");
}

/// A server of `/metrics` alone (a Redis worker's): `text()` at each request, in Prometheus
/// text format.
pub async fn serve_metrics(
    listener: tokio::net::TcpListener,
    text: impl Fn() -> String + Clone + Send + Sync + 'static,
) -> std::io::Result<()> {
    let app = axum::Router::new().route(
        "/metrics",
        axum::routing::get(move || {
            let body = text();
            async move {
                (
                    [(
                        axum::http::header::CONTENT_TYPE,
                        crate::prometheus::CONTENT_TYPE,
                    )],
                    body,
                )
            }
        }),
    );
    axum::serve(listener, app).await
}
