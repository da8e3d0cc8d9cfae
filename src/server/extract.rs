//! Request extractors whose rejections use the service's error format.

use super::error::ApiError;
use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::header;

/// A JSON request body as text, under the configured size limit (the layer set in `routes`).
pub struct JsonText(pub String);

impl<S: Send + Sync> FromRequest<S> for JsonText {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, ApiError> {
        if let Some(ct) = req.headers().get(header::CONTENT_TYPE)
            && !is_json(ct.to_str().unwrap_or(""))
        {
            return Err(ApiError::UnsupportedMediaType);
        }
        let bytes = Bytes::from_request(req, state).await.map_err(|e| {
            if e.status() == axum::http::StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::BodyTooLarge { limit: 0 }
            } else {
                ApiError::BadRequest {
                    message: format!("could not read the request body: {e}"),
                    path: None,
                }
            }
        })?;
        let text = String::from_utf8(bytes.to_vec()).map_err(|_| ApiError::BadRequest {
            message: "the request body is not UTF-8".into(),
            path: None,
        })?;
        Ok(JsonText(text))
    }
}

/// `application/json` or a `+json` type, parameters (`; charset=utf-8`) aside.
fn is_json(content_type: &str) -> bool {
    let essence = content_type
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    essence == "application/json"
        || essence
            .strip_suffix("+json")
            .is_some_and(|t| t.starts_with("application/") && t.len() > "application/".len())
}

#[cfg(test)]
mod tests {
    use super::is_json;

    #[test]
    fn json_content_types_by_their_essence() {
        for ok in [
            "application/json",
            "Application/JSON; charset=utf-8",
            "application/scene+json",
        ] {
            assert!(is_json(ok), "{ok}");
        }
        for bad in [
            "application/jsonx",
            "text/json",
            "application/+json",
            "text/plain",
        ] {
            assert!(!is_json(bad), "{bad}");
        }
    }
}
