use axum::http::header;
use axum::response::IntoResponse;
use std::sync::OnceLock;

pub async fn health_get() -> impl IntoResponse {
    axum::Json(serde_json::json!({"status": "ok", "version": env!("CARGO_PKG_VERSION")}))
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
