use crate::formats::load::{LoadError, Overrides, Source, load};
use crate::jobs::{ErrorCode, JobError, Owner};
use crate::render::{TreeTooLarge, trace_pixel_limited};
use crate::scene::Scene;
use crate::server::error::ApiError;
use crate::server::extract::JsonText;
use crate::server::offload::compiling;
use crate::server::{AppState, Tenant};
use axum::extract::{Extension, State};
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde_json::Value;
use std::sync::Arc;

/// `POST /v1/trace` with `{"scene": SCENE, "pixel": [x, y]}`: the ray tree of that pixel.
pub async fn trace_create(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    JsonText(body): JsonText,
) -> Result<Response, ApiError> {
    // (Behind the key check and rate of every /v1/ route; while it is built, a trace counts
    // as one of its key's jobs: see `trace_response`.)
    let limits = state.limits.clone();
    let assets = state.assets.clone();
    let (scene, x, y) = compiling(&state, move || -> Result<(Scene, u32, u32), ApiError> {
        // Read as a scene body is: malformed JSON is a 400, a repeated key or a number
        // beyond f64 a 422 at its path.
        let v = Scene::read_json(&body, &limits)?;
        let Value::Object(mut map) = v else {
            return Err(ApiError::Unprocessable {
                message: "the body must be an object {\"scene\": ..., \"pixel\": [x, y]}".into(),
                path: Some(String::new()),
            });
        };
        if let Some(k) = map.keys().find(|k| *k != "scene" && *k != "pixel") {
            return Err(ApiError::Unprocessable {
                message: format!("{k}: unknown field (expected scene, pixel)"),
                path: Some(k.clone()),
            });
        }
        let pixel = map.remove("pixel").ok_or_else(|| ApiError::Unprocessable {
            message: "pixel: is required".into(),
            path: Some("pixel".into()),
        })?;
        let scene = map.remove("scene").ok_or_else(|| ApiError::Unprocessable {
            message: "scene: is required".into(),
            path: Some("scene".into()),
        })?;
        let (x, y) = pixel_of(&pixel)?;
        let scene = load(
            Source::Value(scene),
            &assets,
            &limits,
            &Overrides::default(),
        )
        .map_err(|e| match e {
            LoadError::Scene(e) => ApiError::Scene(e, "scene"),
            e => ApiError::from(e),
        })
        .and_then(|l| l.compile(&limits).map_err(|e| ApiError::Scene(e, "scene")))?;
        let cam = &scene.world.camera;
        for (i, (v, size)) in [(x, cam.width), (y, cam.height)].into_iter().enumerate() {
            if v >= size {
                return Err(ApiError::Unprocessable {
                    message: format!(
                        "pixel[{i}]: must be < {size}, the image's {} (got {v})",
                        if i == 0 { "width" } else { "height" }
                    ),
                    path: Some(format!("pixel[{i}]")),
                });
            }
        }
        Ok((scene, x, y))
    })
    .await??;
    trace_response(&state, &tenant.0, Arc::new(scene), x, y).await
}

fn pixel_of(v: &Value) -> Result<(u32, u32), ApiError> {
    let bad = |path: String| ApiError::Unprocessable {
        message: format!("{path}: must be [x, y], two non-negative integers"),
        path: Some(path),
    };
    let arr = v
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| bad("pixel".into()))?;
    let get = |i: usize| {
        arr[i]
            .as_u64()
            .and_then(|n| u32::try_from(n).ok())
            .ok_or_else(|| bad(format!("pixel[{i}]")))
    };
    Ok((get(0)?, get(1)?))
}

pub(crate) async fn trace_response(
    state: &AppState,
    owner: &Owner,
    scene: std::sync::Arc<Scene>,
    x: u32,
    y: u32,
) -> Result<Response, ApiError> {
    let max = state.config.max_tree_nodes;
    // A key at its quota of jobs (`--key-max-jobs`) gets no tree built either: a trace is a
    // job of its own while it runs.
    let limit = state.config.key_max_jobs;
    let active = state.jobs.active_jobs(owner).await;
    let _slot = state
        .traces
        .start(owner, active, limit)
        .ok_or(ApiError::Job(JobError::TenantBusy { limit }))?;
    // In the compile slots: a tree near the node limit and its JSON take a few hundred MB,
    // so trace requests, like scene compiles, are bounded in how many build at once.
    let body = compiling(state, move || {
        let tree = trace_pixel_limited(&scene.world, x, y, max).map_err(|e| match e {
            TreeTooLarge::Budget { .. } => ApiError::JobFailed {
                code: ErrorCode::BudgetExceeded,
                message: e.to_string(),
            },
            TreeTooLarge::Nodes { .. } => ApiError::Unprocessable {
                message: e.to_string(),
                path: None,
            },
        })?;
        serde_json::to_vec(&tree).map_err(|e| ApiError::Internal(e.to_string()))
    })
    .await??;
    Ok(([(header::CONTENT_TYPE, "application/json")], body).into_response())
}
