mod health;
mod metrics;
mod renders;
mod trace;
mod web;

use super::AppState;
use super::error::ApiError;
use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::routing::{get, post};
use tower_http::trace::{DefaultOnResponse, TraceLayer};
use tracing::Level;

pub fn router(state: AppState) -> Router {
    let limit = state.config.max_body_bytes;
    // The API proper: behind the key check (when keys are set) and the per-key rate.
    let api = Router::new()
        .route("/v1/renders", post(renders::renders_create))
        .route(
            "/v1/renders/{id}",
            get(renders::renders_get).delete(renders::renders_delete),
        )
        .route("/v1/renders/{id}/image", get(renders::renders_image))
        .route("/v1/renders/{id}/trace", get(renders::renders_trace))
        .route("/v1/renders/{id}/events", get(renders::renders_events))
        .route("/v1/renders/{id}/classes", get(web::classes_get))
        .route("/v1/trace", post(trace::trace_create))
        .route("/v1/validate", post(web::validate_create))
        .route_layer(axum::middleware::from_fn_with_state(
            state.clone(),
            crate::server::auth::authenticate,
        ));
    let cors = cors(&state.config.cors_origins);
    Router::new()
        .merge(api)
        // The explorer and its examples: public, like the page they make up.
        .route("/", get(web::index_get))
        .route("/docs", get(web::docs_get))
        .route("/explorer/{file}", get(web::asset_get))
        .route("/favicon.ico", get(web::favicon_get))
        .route("/v1/examples", get(web::examples_get))
        .route("/v1/examples/{name}", get(web::example_get))
        .route("/healthz", get(health::health_get))
        .route("/readyz", get(health::ready_get))
        .route("/metrics", get(metrics::metrics_get))
        .route("/openapi.json", get(health::openapi_get))
        .fallback(|| async { ApiError::RouteNotFound })
        .layer(DefaultBodyLimit::max(limit))
        // gzip bodies are decoded as they are read (the size limit applies to what they
        // decode to); other encodings get 415.
        .layer(tower_http::decompression::RequestDecompressionLayer::new())
        .layer(axum::middleware::map_response_with_state(
            limit,
            error_bodies,
        ))
        // One line per request at the default level (tower-http's default is debug).
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(request_span)
                .on_response(DefaultOnResponse::new().level(Level::INFO)),
        )
        .layer(cors)
        .with_state(state)
}

/// CORS for a web page on another origin (`--cors-origins`; none by default: same origin only).
fn cors(origins: &[String]) -> tower_http::cors::CorsLayer {
    use axum::http::{HeaderValue, Method, header};
    use tower_http::cors::{AllowOrigin, CorsLayer};
    if origins.is_empty() {
        return CorsLayer::new();
    }
    let allow = if origins.iter().any(|o| o == "*") {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(
            origins
                .iter()
                .filter_map(|o| HeaderValue::from_str(o.trim()).ok()),
        )
    };
    CorsLayer::new()
        .allow_origin(allow)
        .allow_methods([Method::GET, Method::POST, Method::DELETE])
        .allow_headers([
            header::CONTENT_TYPE,
            header::AUTHORIZATION,
            header::CONTENT_ENCODING,
        ])
        .expose_headers([header::LOCATION, header::RETRY_AFTER])
}

/// Give the answers axum makes itself the service's error shape: 413 with the configured
/// limit (the extractor does not know it), 405, and a 400 in plain text (a path segment
/// that does not decode: `/v1/renders/%ff%fe`) with its text.
async fn error_bodies(
    axum::extract::State(limit): axum::extract::State<usize>,
    resp: axum::response::Response,
) -> axum::response::Response {
    use axum::http::StatusCode;
    use axum::response::IntoResponse;
    let plain = resp
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .is_some_and(|t| t.starts_with("text/plain"));
    match resp.status() {
        StatusCode::BAD_REQUEST if plain => {
            let text = axum::body::to_bytes(resp.into_body(), 4096)
                .await
                .map(|b| String::from_utf8_lossy(&b).into_owned())
                .unwrap_or_default();
            ApiError::BadRequest {
                message: if text.is_empty() {
                    "the request does not read".into()
                } else {
                    text
                },
                path: None,
            }
            .into_response()
        }
        StatusCode::PAYLOAD_TOO_LARGE => ApiError::BodyTooLarge { limit }.into_response(),
        // The decompression layer's answer to an encoding it does not know.
        StatusCode::UNSUPPORTED_MEDIA_TYPE if resp.headers().get("content-type").is_none() => {
            ApiError::UnsupportedMediaType.into_response()
        }
        // axum adds the Allow header outside this layer.
        StatusCode::METHOD_NOT_ALLOWED => ApiError::MethodNotAllowed.into_response(),
        _ => resp,
    }
}

/// The span of a request's log lines: its method, path and query, with the value of any
/// parameter that could be a secret (an API key sent where it does not belong: a name with
/// `key`, `token` or `auth` in it, or a value like one of this server's keys) left out.
fn request_span<B>(req: &axum::http::Request<B>) -> tracing::Span {
    let query = req.uri().query().map(redacted_query).unwrap_or_default();
    tracing::info_span!(
        "request",
        method = %req.method(),
        path = %req.uri().path(),
        query = %query,
        version = ?req.version(),
    )
}

fn redacted_query(q: &str) -> String {
    q.split('&')
        .map(|pair| {
            let (name, value) = pair.split_once('=').unwrap_or((pair, ""));
            let lower = name.to_ascii_lowercase();
            let secret = ["key", "token", "auth"].iter().any(|w| lower.contains(w))
                || value.starts_with("rt_");
            if secret && !value.is_empty() {
                format!("{name}=[redacted]")
            } else {
                pair.to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join("&")
}
