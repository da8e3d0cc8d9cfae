use axum::http::header;
use axum::response::IntoResponse;
use std::sync::OnceLock;

/// Liveness: the process answers (also while it drains on shutdown).
pub async fn health_get() -> impl IntoResponse {
    axum::Json(serde_json::json!({"status": "ok", "version": env!("CARGO_PKG_VERSION")}))
}

/// Readiness: whether new jobs are taken (503 while the server drains on shutdown, or reads
/// back its stored jobs at start).
pub async fn ready_get(
    axum::extract::State(state): axum::extract::State<crate::server::AppState>,
) -> Result<impl IntoResponse, crate::server::ApiError> {
    if state.jobs.is_shutting_down() {
        return Err(crate::jobs::JobError::ShuttingDown.into());
    }
    if state.jobs.is_recovering() {
        return Err(crate::jobs::JobError::Recovering.into());
    }
    Ok(axum::Json(serde_json::json!({"status": "ready"})))
}

/// `api/openapi.yaml`, converted to JSON once.
pub fn openapi_json() -> &'static str {
    static SPEC: OnceLock<String> = OnceLock::new();
    SPEC.get_or_init(|| {
        let v: serde_json::Value = serde_yaml::from_str(include_str!("../../../api/openapi.yaml"))
            .unwrap_or_else(
                |e| serde_json::json!({"error": format!("api/openapi.yaml does not parse: {e}")}),
            );
        v.to_string()
    })
}

pub async fn openapi_get() -> impl IntoResponse {
    ([(header::CONTENT_TYPE, "application/json")], openapi_json())
}
