//! The explorer page (`web`), its example scenes, and what the page needs beside the render
//! API: scene validation without a job, and a done job's adaptive pixel classes.

use crate::server::error::ApiError;
use crate::server::extract::SceneBody;
use crate::server::offload::compiling;
use crate::server::{AppState, Tenant};
use crate::web::{self, Asset};
use axum::extract::{Extension, Path, State};
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde_json::json;

/// Everything the page loads comes from this server: no request leaves the machine.
const CSP: &str = "default-src 'self'; img-src 'self' blob: data:; style-src 'self'; \
                   script-src 'self'; connect-src 'self'; base-uri 'none'; form-action 'none'";

fn serve(asset: &Asset) -> Response {
    let mut resp = ([(header::CONTENT_TYPE, asset.content_type)], asset.body).into_response();
    let h = resp.headers_mut();
    h.insert(
        header::CONTENT_SECURITY_POLICY,
        HeaderValue::from_static(CSP),
    );
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    h.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    resp
}

pub async fn index_get() -> Response {
    serve(&web::INDEX)
}

pub async fn docs_get() -> Response {
    serve(&web::DOCS)
}

pub async fn asset_get(Path(file): Path<String>) -> Result<Response, ApiError> {
    web::asset(&file).map(serve).ok_or(ApiError::RouteNotFound)
}

/// `GET /favicon.ico`: the explorer's icon (an SVG), for the browsers that ask for it there.
pub async fn favicon_get() -> Result<Response, ApiError> {
    web::asset("favicon.svg")
        .map(serve)
        .ok_or(ApiError::RouteNotFound)
}

/// `GET /v1/examples`: the example scenes, by name, with a line on each.
pub async fn examples_get() -> impl IntoResponse {
    let list: Vec<_> = web::examples::EXAMPLES
        .iter()
        .map(|e| json!({"name": e.name, "title": e.title, "href": format!("/v1/examples/{}", e.name)}))
        .collect();
    axum::Json(json!({ "examples": list }))
}

/// `GET /v1/examples/{name}`: that scene's JSON, as in `scenes/`.
pub async fn example_get(Path(name): Path<String>) -> Result<Response, ApiError> {
    let e = web::examples::example(&name).ok_or(ApiError::RouteNotFound)?;
    Ok(([(header::CONTENT_TYPE, "application/json")], e.text).into_response())
}

/// `POST /v1/validate`: the checks a submit makes, without queueing anything: 200 with what
/// the scene is, or the error a submit would get (at its JSON path).
pub async fn validate_create(
    State(state): State<AppState>,
    body: SceneBody,
) -> Result<Response, ApiError> {
    let limits = state.limits.clone();
    let assets = state.assets.clone();
    let summary = compiling(&state, move || {
        let (loaded, _) = body.load(&assets, &limits)?;
        let scene = loaded.compile(&limits)?;
        let world = &scene.world;
        Ok::<_, ApiError>(crate::jobs::Validation {
            valid: true,
            width: world.camera.width,
            height: world.camera.height,
            estimated_max_rays: crate::render::cost::max_rays(world),
            warnings: scene.warnings.clone(),
        })
    })
    .await??;
    Ok(axum::Json(summary).into_response())
}

/// `GET /v1/renders/{id}/classes`: what adaptive sampling did with each pixel, as a grey PNG
/// (85 smooth, 170 checked, 255 refined).
pub async fn classes_get(
    State(state): State<AppState>,
    Extension(tenant): Extension<Tenant>,
    Path(id): Path<String>,
) -> Result<Response, ApiError> {
    let id = uuid::Uuid::parse_str(&id).map_err(|_| ApiError::RouteNotFound)?;
    state.jobs.check_owner(id, &tenant.0).await?;
    let png = state.jobs.pixel_classes(id).await?;
    Ok(([(header::CONTENT_TYPE, "image/png")], png.to_vec()).into_response())
}
