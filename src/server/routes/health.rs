use axum::http::header;
use axum::response::IntoResponse;

/// Liveness: the process answers (also while it drains on shutdown).
pub async fn health_get() -> impl IntoResponse {
    axum::Json(serde_json::json!({"status": "ok", "version": env!("CARGO_PKG_VERSION")}))
}

/// Readiness: whether new jobs are taken (503 while the server drains on shutdown, or reads
/// back its stored jobs at start, or cannot reach its Redis).
pub async fn ready_get(
    axum::extract::State(state): axum::extract::State<crate::server::AppState>,
) -> Result<impl IntoResponse, crate::server::ApiError> {
    state.jobs.readiness().await?;
    Ok(axum::Json(serde_json::json!({"status": "ready"})))
}

/// The OpenAPI document with this server's limits (`server::openapi`).
pub async fn openapi_get(
    axum::extract::State(state): axum::extract::State<crate::server::AppState>,
) -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "application/json")],
        state.openapi.to_string(),
    )
}
