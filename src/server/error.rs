//! The one place HTTP status codes are decided.

use crate::jobs::JobError;
use crate::scene::{SceneError, SceneErrorKind};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde_json::json;

#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// A scene that does not parse or breaks a rule; `prefix` locates the scene in the body.
    #[error("{0}")]
    Scene(SceneError, &'static str),
    #[error("{0}")]
    Job(#[from] JobError),
    /// An NFF body that does not read (its line and column in the message).
    #[error("NFF {0}")]
    Nff(crate::formats::nff::NffError),
    #[error("{message}")]
    BadRequest {
        message: String,
        path: Option<String>,
    },
    #[error("{message}")]
    Unprocessable {
        message: String,
        path: Option<String>,
    },
    #[error("the request body is larger than the limit of {limit} bytes")]
    BodyTooLarge { limit: usize },
    #[error(
        "the request body arrived too slowly: {received} bytes in {seconds:.1} s (see \
         --body-timeout-secs and --body-min-rate)"
    )]
    BodyTimeout { received: usize, seconds: f64 },
    #[error(
        "the request body must be JSON (Content-Type: application/json), sent as is or with \
         Content-Encoding: gzip"
    )]
    UnsupportedMediaType,
    #[error("{0}")]
    RenderFailed(String),
    /// A job that ended failed, for a client that waited for it.
    #[error("{message}")]
    JobFailed {
        code: crate::jobs::ErrorCode,
        message: String,
    },
    #[error("not found")]
    RouteNotFound,
    #[error("this method is not allowed on this path (the Allow header lists those that are)")]
    MethodNotAllowed,
    #[error("internal error: {0}")]
    Internal(String),
    #[error("this server needs an API key: send Authorization: Bearer KEY")]
    Unauthorized,
    #[error("too many requests for this key; retry in {retry_after} s")]
    RateLimited { retry_after: u64 },
}

impl From<SceneError> for ApiError {
    fn from(e: SceneError) -> Self {
        ApiError::Scene(e, "")
    }
}

impl From<crate::formats::load::LoadError> for ApiError {
    fn from(e: crate::formats::load::LoadError) -> Self {
        use crate::formats::load::LoadError;
        match e {
            LoadError::Scene(e) => ApiError::Scene(e, ""),
            LoadError::Nff(e) => ApiError::Nff(e),
            LoadError::Io { path, source } => ApiError::Internal(format!("{path}: {source}")),
        }
    }
}

impl ApiError {
    /// The one table of HTTP status and code per error, as a match.
    fn parts(&self) -> (StatusCode, &'static str, Option<String>) {
        match self {
            ApiError::Scene(e, prefix) => {
                let path = Some(join_path(prefix, &e.path));
                match e.kind {
                    // Not JSON at all: the position is in the message, there is no path.
                    SceneErrorKind::Syntax => (StatusCode::BAD_REQUEST, "malformed_json", None),
                    SceneErrorKind::Invalid => {
                        (StatusCode::UNPROCESSABLE_ENTITY, "invalid_scene", path)
                    }
                    SceneErrorKind::Limit => {
                        (StatusCode::UNPROCESSABLE_ENTITY, "limit_exceeded", path)
                    }
                }
            }
            ApiError::Job(JobError::QueueFull { .. } | JobError::QueueMemoryFull { .. }) => {
                (StatusCode::TOO_MANY_REQUESTS, "queue_full", None)
            }
            ApiError::Job(JobError::TenantBusy { .. }) => {
                (StatusCode::TOO_MANY_REQUESTS, "too_many_jobs", None)
            }
            ApiError::Job(JobError::ShuttingDown) => {
                (StatusCode::SERVICE_UNAVAILABLE, "shutting_down", None)
            }
            ApiError::Job(JobError::Recovering) => {
                (StatusCode::SERVICE_UNAVAILABLE, "recovering", None)
            }
            ApiError::Job(JobError::Unavailable(_)) => {
                (StatusCode::SERVICE_UNAVAILABLE, "unavailable", None)
            }
            ApiError::Job(JobError::Storage(_)) => {
                (StatusCode::INTERNAL_SERVER_ERROR, "storage_failed", None)
            }
            ApiError::Job(JobError::NotFound(_)) => (StatusCode::NOT_FOUND, "not_found", None),
            // The job is there; this view of it is not.
            ApiError::Job(JobError::NoPixelClasses(_)) => {
                (StatusCode::CONFLICT, "no_pixel_classes", None)
            }
            ApiError::Job(JobError::Gone(_)) => (StatusCode::GONE, "expired", None),
            ApiError::Job(JobError::Lost(_)) => (StatusCode::GONE, "lost", None),
            ApiError::Job(JobError::TooLarge { .. }) => {
                (StatusCode::UNPROCESSABLE_ENTITY, "limit_exceeded", None)
            }
            ApiError::Job(JobError::NotFinished { .. }) => {
                (StatusCode::CONFLICT, "not_finished", None)
            }
            ApiError::Nff(_) => (StatusCode::BAD_REQUEST, "malformed_nff", None),
            ApiError::BadRequest { path, .. } => {
                (StatusCode::BAD_REQUEST, "bad_request", path.clone())
            }
            ApiError::Unprocessable { path, .. } => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid_request",
                path.clone(),
            ),
            ApiError::BodyTooLarge { .. } => {
                (StatusCode::PAYLOAD_TOO_LARGE, "body_too_large", None)
            }
            ApiError::BodyTimeout { .. } => (StatusCode::REQUEST_TIMEOUT, "body_timeout", None),
            ApiError::UnsupportedMediaType => (
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported_media_type",
                None,
            ),
            ApiError::RenderFailed(_) => (StatusCode::INTERNAL_SERVER_ERROR, "render_failed", None),
            ApiError::JobFailed { code, .. } => {
                use crate::jobs::ErrorCode as C;
                let status = match code {
                    C::BudgetExceeded | C::WallTimeExceeded | C::LimitExceeded => {
                        StatusCode::UNPROCESSABLE_ENTITY
                    }
                    C::ShuttingDown => StatusCode::SERVICE_UNAVAILABLE,
                    C::RenderFailed => StatusCode::INTERNAL_SERVER_ERROR,
                };
                (status, code.as_str(), None)
            }
            ApiError::RouteNotFound => (StatusCode::NOT_FOUND, "not_found", None),
            ApiError::MethodNotAllowed => {
                (StatusCode::METHOD_NOT_ALLOWED, "method_not_allowed", None)
            }
            ApiError::Internal(_) => (StatusCode::INTERNAL_SERVER_ERROR, "internal", None),
            ApiError::Unauthorized => (StatusCode::UNAUTHORIZED, "unauthorized", None),
            ApiError::RateLimited { .. } => (StatusCode::TOO_MANY_REQUESTS, "rate_limited", None),
        }
    }

    pub fn status(&self) -> StatusCode {
        self.parts().0
    }
}

impl ApiError {
    /// The body of every error answer: `{"error": {"code", "message", "path"}}`.
    pub(crate) fn shape(code: &str, message: &str, path: Option<&str>) -> serde_json::Value {
        json!({"error": {"code": code, "message": message, "path": path}})
    }
}

fn join_path(prefix: &str, path: &str) -> String {
    match (prefix.is_empty(), path.is_empty()) {
        (true, _) => path.to_owned(),
        (false, true) => prefix.to_owned(),
        (false, false) if path.starts_with('[') => format!("{prefix}{path}"),
        (false, false) => format!("{prefix}.{path}"),
    }
}

/// The most characters of a message or path an error answer echoes: a 10 MB material name
/// (or key, or part name) sent by a client is not sent back whole.
const MAX_ECHO: usize = 2048;

/// `text` cut to `max` characters, saying how long it was.
fn clipped(text: String, max: usize) -> String {
    match text.char_indices().nth(max) {
        None => text,
        Some((at, _)) => format!("{}… ({} bytes in all)", &text[..at], text.len()),
    }
}

impl ApiError {
    /// The error's JSON body alone: for an error inside a response already under way (the
    /// last event of an event stream).
    pub fn body(&self) -> serde_json::Value {
        let (_, code, path) = self.parts();
        ApiError::shape(code, &clipped(self.to_string(), MAX_ECHO), path.as_deref())
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let (status, code, path) = self.parts();
        let message = match (&self, &path) {
            (ApiError::Scene(e, _), Some(p)) if !p.is_empty() => format!("{p}: {}", e.message),
            (ApiError::Scene(e, _), _) => e.message.clone(),
            (other, _) => other.to_string(),
        };
        let message = clipped(message, MAX_ECHO);
        let path = path.map(|p| clipped(p, MAX_ECHO));
        // A fault of the server; 503 (shutting down) is not one.
        if status.is_server_error() && status != StatusCode::SERVICE_UNAVAILABLE {
            tracing::error!(%status, code, %message, "request failed");
        }
        let mut body = ApiError::shape(code, &message, path.as_deref());
        if let ApiError::Scene(e, prefix) = &self
            && e.kind != SceneErrorKind::Syntax
        {
            let all: Vec<serde_json::Value> = e
                .all()
                .map(|f| {
                    json!({
                        "path": clipped(join_path(prefix, &f.path), MAX_ECHO),
                        "message": clipped(f.message.clone(), MAX_ECHO),
                    })
                })
                .collect();
            body["error"]["errors"] = json!(all);
        }
        let mut resp = (status, axum::Json(body)).into_response();
        if status == StatusCode::TOO_MANY_REQUESTS || status == StatusCode::SERVICE_UNAVAILABLE {
            let after = match &self {
                ApiError::RateLimited { retry_after } => HeaderValue::from(*retry_after),
                _ => HeaderValue::from_static("1"),
            };
            resp.headers_mut().insert(header::RETRY_AFTER, after);
        }
        if status == StatusCode::UNAUTHORIZED {
            resp.headers_mut()
                .insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
        }
        // The rest of a body that came too slowly is not waited for.
        if status == StatusCode::REQUEST_TIMEOUT {
            resp.headers_mut()
                .insert(header::CONNECTION, HeaderValue::from_static("close"));
        }
        resp
    }
}
