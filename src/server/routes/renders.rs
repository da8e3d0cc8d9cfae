use super::trace::trace_response;
use crate::formats::load::Loaded;
use crate::jobs::submit::{Submission, Submitted, submit};
use crate::jobs::{
    ErrorCode, JobError, JobSnapshot, JobState, Progress, SHUTDOWN_CANCELLED, wait_terminal,
};
use crate::server::error::ApiError;
use crate::server::extract::{QueryParams, SceneBody};
use crate::server::offload::compiling;
use crate::server::{AppState, Tenant};
use axum::extract::{Extension, Path, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use serde_json::{Value, json};
use std::collections::HashMap;
use std::convert::Infallible;
use std::time::Duration;
use uuid::Uuid;

/// How long an event stream waits for a job store out of reach before it ends with an `error`
/// event.
const STORE_GRACE: Duration = Duration::from_secs(10);

fn job_json(s: &JobSnapshot) -> Value {
    let mut v = serde_json::to_value(s).unwrap_or_else(|_| json!({}));
    let base = format!("/v1/renders/{}", s.id);
    v["links"] = json!({"self": base, "image": format!("{base}/image"), "trace": format!("{base}/trace?x={{x}}&y={{y}}"), "events": format!("{base}/events")});
    v
}

fn parse_id(id: &str) -> Result<Uuid, ApiError> {
    // An id that is not a UUID names no job.
    Uuid::parse_str(id).map_err(|_| ApiError::RouteNotFound)
}

/// The job `id`, if it is the tenant's (another key's job is unknown to this one: 404).
async fn owned(state: &AppState, tenant: &Tenant, id: &str) -> Result<Uuid, ApiError> {
    let id = parse_id(id)?;
    state.jobs.check_owner(id, &tenant.0).await?;
    Ok(id)
}

fn flag(q: &HashMap<String, String>, name: &str) -> Result<bool, ApiError> {
    match q.get(name).map(String::as_str) {
        None | Some("false") | Some("0") => Ok(false),
        Some("true") | Some("1") => Ok(true),
        Some(other) => Err(ApiError::BadRequest {
            message: format!("query parameter {name} must be true or false (got {other:?})"),
            path: Some(name.into()),
        }),
    }
}

pub async fn renders_create(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    QueryParams(q): QueryParams,
    body: SceneBody,
) -> Result<Response, ApiError> {
    let wait = flag(&q, "wait")?;
    // On by default: the same scene (by its content key) is answered from a stored result.
    let use_cache = !q.contains_key("cache") || flag(&q, "cache")?;
    let limits = state.limits.clone();
    let keep = state.jobs.wants_text();
    let assets = state.assets.clone();
    let read_limits = limits.clone();
    let owner = tenant.0.clone();
    let job = compiling(&state, move || {
        // The text goes before the compile (unless kept for the store): a large mesh body
        // then never sits beside its compiled world.
        let (loaded, body) = body.load(&assets, &read_limits)?;
        Submission::new(loaded, Some(body), owner, keep)
            .map_err(|e| ApiError::Internal(e.to_string()))
    })
    .await??;
    let compile = async |loaded: Loaded| {
        compiling(&state, move || loaded.compile(&limits))
            .await?
            .map_err(ApiError::from)
    };
    let snap = match submit(state.jobs.as_ref(), job, use_cache, compile).await? {
        Submitted::Cached(snap) => {
            tracing::info!(job = %snap.id, "job answered from the cache");
            snap
        }
        Submitted::Queued(snap) => {
            tracing::info!(job = %snap.id, width = snap.width, height = snap.height, "job queued");
            snap
        }
    };
    if wait {
        let limit = Duration::from_secs_f64(state.config.wait_secs.max(0.0));
        let done = wait_terminal(state.jobs.as_ref(), snap.id, limit).await?;
        if done.status.is_terminal() {
            return match done.status {
                JobState::Done => {
                    let png = state.jobs.image(snap.id).await?;
                    Ok(png_response(&png, snap.id))
                }
                JobState::Failed => Err(ApiError::JobFailed {
                    code: done.error_code.unwrap_or(ErrorCode::RenderFailed),
                    message: done.error.unwrap_or_default(),
                }),
                JobState::Cancelled if done.error.as_deref() == Some(SHUTDOWN_CANCELLED) => {
                    Err(ApiError::Job(JobError::ShuttingDown))
                }
                _ => Err(ApiError::Job(JobError::NotFinished {
                    id: snap.id,
                    state: done.status.as_str(),
                })),
            };
        }
    }
    let snap = state.jobs.status(snap.id).await?;
    let mut resp = (StatusCode::ACCEPTED, axum::Json(job_json(&snap))).into_response();
    if let Ok(loc) = HeaderValue::from_str(&format!("/v1/renders/{}", snap.id)) {
        resp.headers_mut().insert(header::LOCATION, loc);
    }
    Ok(resp)
}

fn png_response(png: &[u8], id: Uuid) -> Response {
    let mut resp = ([(header::CONTENT_TYPE, "image/png")], png.to_vec()).into_response();
    if let Ok(v) = HeaderValue::from_str(&id.to_string()) {
        resp.headers_mut().insert("x-raytree-job", v);
    }
    resp
}

pub async fn renders_get(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    Path(id): Path<String>,
) -> Result<impl IntoResponse, ApiError> {
    let id = owned(&state, &tenant, &id).await?;
    let snap = state.jobs.status(id).await?;
    Ok(axum::Json(job_json(&snap)))
}

pub async fn renders_image(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let id = owned(&state, &tenant, &id).await?;
    let png = state.jobs.image(id).await?;
    Ok(png_response(&png, id))
}

/// How long a DELETE waits for a running render to stop before answering.
const CANCEL_WAIT: Duration = Duration::from_secs(2);

pub async fn renders_delete(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let id = owned(&state, &tenant, &id).await?;
    let Some((mut snap, mut watch)) = state.jobs.delete(id).await? else {
        return Ok(StatusCode::NO_CONTENT.into_response());
    };
    if snap.status == JobState::Running {
        // A running render stops within a sample's time (a tile's on workers): answer with
        // the job after it, as documented, unless it takes longer than CANCEL_WAIT.
        let until = tokio::time::Instant::now() + CANCEL_WAIT;
        while let Ok(now) = state.jobs.follow(id).await {
            snap = now;
            let left = until.saturating_duration_since(tokio::time::Instant::now());
            if snap.status.is_terminal() || left.is_zero() {
                break;
            }
            watch.changed(left).await;
        }
    }
    Ok((StatusCode::OK, axum::Json(job_json(&snap))).into_response())
}

/// A pixel coordinate from the query string.
fn coord(q: &HashMap<String, String>, name: &str, size: u32) -> Result<u32, ApiError> {
    let raw = q.get(name).ok_or_else(|| ApiError::BadRequest {
        message: format!("query parameter {name} is required"),
        path: Some(name.into()),
    })?;
    let v: u32 = raw.parse().map_err(|_| ApiError::BadRequest {
        message: format!("query parameter {name} must be a non-negative integer (got {raw:?})"),
        path: Some(name.into()),
    })?;
    if v >= size {
        return Err(ApiError::Unprocessable {
            message: format!("{name} must be < {size}, the image's size (got {v})"),
            path: Some(name.into()),
        });
    }
    Ok(v)
}

pub async fn renders_trace(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams,
) -> Result<Response, ApiError> {
    let scene = state.jobs.scene(owned(&state, &tenant, &id).await?).await?;
    let cam = &scene.world.camera;
    let x = coord(&q, "x", cam.width)?;
    let y = coord(&q, "y", cam.height)?;
    trace_response(&state, &tenant.0, scene, x, y).await
}

/// Server-sent events: `progress` while the job runs (at most every 100 ms, when it
/// changes), then one `status` event with the final job and the stream ends.
pub async fn renders_events(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    Path(id): Path<String>,
) -> Result<impl IntoResponse, ApiError> {
    let id = owned(&state, &tenant, &id).await?;
    let mut watch = state.jobs.watch(id).await?;
    let jobs = state.jobs.clone();
    let stream = async_stream(move |tx| async move {
        let mut last: Option<(JobState, u64)> = None;
        let mut unreachable_since = None;
        loop {
            let snap = match jobs.follow(id).await {
                Ok(snap) => snap,
                // The store out of reach for a moment (Redis restarting): looked at again,
                // the stream kept open by its keep-alives, for up to STORE_GRACE.
                Err(JobError::Unavailable(_))
                    if unreachable_since
                        .get_or_insert_with(std::time::Instant::now)
                        .elapsed()
                        < STORE_GRACE =>
                {
                    tokio::time::sleep(Duration::from_secs(1)).await;
                    continue;
                }
                // Otherwise the stream ends with what went wrong, as an error response says
                // it, rather than with no final event.
                Err(e) => {
                    let ev = Event::default()
                        .event("error")
                        .json_data(ApiError::from(e).body());
                    let _ = tx.send(ev.unwrap_or_default()).await;
                    break;
                }
            };
            unreachable_since = None;
            let key = (snap.status, (snap.progress * 1000.0) as u64);
            if snap.status.is_terminal() {
                let _ = tx
                    .send(
                        Event::default()
                            .event("status")
                            .json_data(job_json(&snap))
                            .unwrap_or_default(),
                    )
                    .await;
                break;
            }
            if last != Some(key) {
                last = Some(key);
                let ev = Event::default().event("progress").json_data(Progress {
                    id,
                    status: snap.status,
                    progress: snap.progress,
                    queue_position: snap.queue_position,
                    stats: snap.stats,
                });
                if tx.send(ev.unwrap_or_default()).await.is_err() {
                    break;
                }
            }
            watch.changed(Duration::from_millis(100)).await;
        }
    });
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()))
}

/// A stream fed by a task through a small channel (the task ends when the client goes).
fn async_stream<F, Fut>(f: F) -> impl futures_util::Stream<Item = Result<Event, Infallible>>
where
    F: FnOnce(tokio::sync::mpsc::Sender<Event>) -> Fut,
    Fut: std::future::Future<Output = ()> + Send + 'static,
{
    let (tx, rx) = tokio::sync::mpsc::channel(16);
    tokio::spawn(f(tx));
    futures_util::StreamExt::map(tokio_stream::wrappers::ReceiverStream::new(rx), Ok)
}
