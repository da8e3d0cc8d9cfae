//! Request extractors whose rejections use the service's error format.

use super::AppState;
use super::error::ApiError;
use super::offload::blocking;
use crate::formats::assets::Assets;
use crate::formats::load::{Loaded, Overrides, Source, load};
use crate::scene::Limits;
use axum::extract::{FromRequest, Request};
use axum::http::header;
use futures_util::StreamExt;
use std::collections::HashMap;
use std::time::{Duration, Instant};

/// A JSON request body as text: a JSON content type required, read (gzip decoded by the
/// router's layer) up to the configured size, at the configured minimum rate.
pub struct JsonText(pub String);

impl FromRequest<AppState> for JsonText {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, ApiError> {
        match req.headers().get(header::CONTENT_TYPE) {
            Some(ct) if is_json(ct.to_str().unwrap_or("")) => {}
            _ => return Err(ApiError::UnsupportedMediaType),
        }
        read_limited(req, state).await.map(JsonText)
    }
}

/// A scene body as scene v1 JSON text: JSON as sent, or NFF (`application/x-nff` or
/// `text/plain`) converted, with the NFF line of each object for its errors. A
/// `multipart/form-data` body carries the scene in a part named `scene` and mesh files in
/// the other parts, by their file name (what a mesh's `"file"` names).
pub struct SceneBody {
    /// The JSON text, for a JSON body (empty for NFF).
    pub text: String,
    /// An NFF body, already read into its description (and its objects' lines).
    pub nff: Option<crate::formats::nff::NffScene>,
    pub uploads: HashMap<String, Vec<u8>>,
}

impl SceneBody {
    /// The body's scene description (`formats::load`), its mesh sources read from the
    /// uploads first, then the server's `--assets`; and the JSON text, for keeping.
    pub fn load(self, assets: &Assets, limits: &Limits) -> Result<(Loaded, String), ApiError> {
        let source = match self.nff {
            Some(nff) => Source::Nff(Box::new(nff)),
            None => Source::Json(&self.text),
        };
        let with_uploads;
        let assets = if self.uploads.is_empty() {
            assets
        } else {
            with_uploads = assets.clone().with_uploads(self.uploads);
            &with_uploads
        };
        let loaded = load(source, assets, limits, &Overrides::default())?;
        Ok((loaded, self.text))
    }
}

/// The query string's parameters, each at most once: `?x=1&y=1&x=2` is refused, not read as
/// one of its two `x`.
pub struct QueryParams(pub HashMap<String, String>);

impl<S: Send + Sync> axum::extract::FromRequestParts<S> for QueryParams {
    type Rejection = ApiError;

    async fn from_request_parts(
        parts: &mut axum::http::request::Parts,
        _: &S,
    ) -> Result<Self, ApiError> {
        let mut q = HashMap::new();
        let query = parts.uri.query().unwrap_or("");
        for (name, value) in form_urlencoded::parse(query.as_bytes()) {
            if q.contains_key(name.as_ref()) {
                return Err(ApiError::BadRequest {
                    message: format!(
                        "the query parameter {} is given more than once",
                        crate::scene::quoted(&name)
                    ),
                    path: None,
                });
            }
            q.insert(name.into_owned(), value.into_owned());
        }
        Ok(QueryParams(q))
    }
}

/// The most parts a multipart scene body may have.
const MAX_PARTS: usize = 64;

fn bad_multipart(message: impl Into<String>) -> ApiError {
    ApiError::BadRequest {
        message: message.into(),
        path: None,
    }
}

/// The `scene` part and the files of a multipart body.
async fn multipart(
    bytes: Vec<u8>,
    boundary: String,
) -> Result<(String, bool, HashMap<String, Vec<u8>>), ApiError> {
    let body = axum::body::Bytes::from(bytes);
    let stream = futures_util::stream::once(async move { Ok::<_, std::io::Error>(body) });
    let mut parts = multer::Multipart::new(stream, boundary);
    let mut scene = None;
    let mut uploads = HashMap::new();
    let mut count = 0;
    while let Some(field) = parts
        .next_field()
        .await
        .map_err(|e| bad_multipart(format!("the multipart body does not read: {e}")))?
    {
        count += 1;
        if count > MAX_PARTS {
            return Err(bad_multipart(format!(
                "the multipart body has more than {MAX_PARTS} parts"
            )));
        }
        let name = field.name().map(str::to_owned);
        let file = field.file_name().map(str::to_owned);
        let nff = field
            .content_type()
            .is_some_and(|m| crate::formats::is_nff_media_type(m.as_ref()))
            || file
                .as_deref()
                .is_some_and(|f| f.to_ascii_lowercase().ends_with(".nff"));
        let data = field
            .bytes()
            .await
            .map_err(|e| bad_multipart(format!("a multipart part does not read: {e}")))?;
        if name.as_deref() == Some("scene") {
            if scene.is_some() {
                return Err(bad_multipart(
                    "the multipart body has two parts named \"scene\": send one scene",
                ));
            }
            let text = String::from_utf8(data.to_vec())
                .map_err(|_| bad_multipart("the scene part is not UTF-8"))?;
            scene = Some((text, nff));
            continue;
        }
        let Some(key) = file.or(name) else {
            return Err(bad_multipart(
                "a multipart part has neither a name nor a file name",
            ));
        };
        if uploads.insert(key.clone(), data.to_vec()).is_some() {
            return Err(bad_multipart(format!(
                "two parts are named {}",
                crate::scene::quoted(&key)
            )));
        }
    }
    let Some((text, nff)) = scene else {
        return Err(bad_multipart(
            "the multipart body has no part named \"scene\" (the scene JSON or NFF)",
        ));
    };
    Ok((text, nff, uploads))
}

impl FromRequest<AppState> for SceneBody {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, ApiError> {
        let ct = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|c| c.to_str().ok())
            .unwrap_or("")
            .to_owned();
        let nff = crate::formats::is_nff_media_type(&ct);
        let boundary = is_multipart(&ct).then(|| multer::parse_boundary(&ct));
        if !nff && !is_json(&ct) && boundary.is_none() {
            return Err(ApiError::UnsupportedMediaType);
        }
        let (text, nff, uploads) = match boundary {
            Some(b) => {
                let b = b.map_err(|e| bad_multipart(format!("Content-Type: {e}")))?;
                let bytes = read_limited_bytes(req, state).await?;
                multipart(bytes, b).await?
            }
            None => (read_limited(req, state).await?, nff, HashMap::new()),
        };
        if !nff {
            return Ok(SceneBody {
                text,
                nff: None,
                uploads,
            });
        }
        // A large file is a moment's work: off the async workers.
        let nff = blocking(move || crate::formats::nff::read_scene(&text))
            .await?
            .map_err(ApiError::Nff)?;
        Ok(SceneBody {
            text: String::new(),
            nff: Some(nff),
            uploads,
        })
    }
}

/// The body as UTF-8 text, up to the configured size, at the configured minimum rate.
async fn read_limited(req: Request, state: &AppState) -> Result<String, ApiError> {
    String::from_utf8(read_limited_bytes(req, state).await?).map_err(|_| ApiError::BadRequest {
        message: "the request body is not UTF-8".into(),
        path: None,
    })
}

/// The body, up to the configured size, at the configured minimum rate.
async fn read_limited_bytes(req: Request, state: &AppState) -> Result<Vec<u8>, ApiError> {
    {
        let cfg = &state.config;
        let limit = cfg.max_body_bytes;
        let declared = req
            .headers()
            .get(header::CONTENT_LENGTH)
            .and_then(|v| v.to_str().ok()?.parse::<u64>().ok());
        // Decompressed bodies carry no length; a declared one over the limit is refused unread.
        if declared.is_some_and(|n| n > limit as u64)
            && !req.headers().contains_key(header::CONTENT_ENCODING)
        {
            return Err(ApiError::BodyTooLarge { limit });
        }
        // Reserved up front from the declared length: growing by doubling would hold the
        // old and the new buffer at once, up to 3× the body.
        let capacity = declared.map_or(0, |n| n.min(limit as u64) as usize);
        read_body(
            req.into_body(),
            limit,
            capacity,
            Duration::from_secs_f64(cfg.body_timeout_secs.max(0.0)),
            cfg.body_min_rate.max(1.0),
        )
        .await
    }
}

/// The body, which must arrive within `grace` plus its size at `min_rate` bytes per second.
async fn read_body(
    body: axum::body::Body,
    limit: usize,
    capacity: usize,
    grace: Duration,
    min_rate: f64,
) -> Result<Vec<u8>, ApiError> {
    let start = Instant::now();
    let mut stream = body.into_data_stream();
    let mut bytes: Vec<u8> = Vec::with_capacity(capacity);
    loop {
        let allowed = grace + Duration::from_secs_f64(bytes.len() as f64 / min_rate);
        let left = allowed.saturating_sub(start.elapsed());
        let next = match tokio::time::timeout(left, stream.next()).await {
            Ok(next) => next,
            Err(_) => {
                return Err(ApiError::BodyTimeout {
                    received: bytes.len(),
                    seconds: start.elapsed().as_secs_f64(),
                });
            }
        };
        match next {
            None => break,
            Some(Ok(chunk)) => {
                if bytes.len() + chunk.len() > limit {
                    return Err(ApiError::BodyTooLarge { limit });
                }
                bytes.extend_from_slice(&chunk);
            }
            Some(Err(e)) => {
                return Err(ApiError::BadRequest {
                    message: format!("could not read the request body: {e}"),
                    path: None,
                });
            }
        }
    }
    Ok(bytes)
}

fn is_multipart(content_type: &str) -> bool {
    content_type
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .eq_ignore_ascii_case("multipart/form-data")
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
