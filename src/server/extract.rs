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

/// The `scene` part and the files of a multipart body, read as the body arrives: each part
/// is kept once, in a buffer of its own, and the body is never held whole beside it.
async fn multipart(
    req: Request,
    state: &AppState,
    boundary: String,
) -> Result<(String, bool, HashMap<String, Vec<u8>>), ApiError> {
    let (chunks, fault, declared) = limited_chunks(req, state)?;
    let mut parts = multer::Multipart::new(chunks, boundary);
    let read_fault = |e: multer::Error, what: &str| {
        fault.take().unwrap_or_else(|| bad_multipart(format!("{what} does not read: {e}")))
    };
    let mut scene = None;
    let mut uploads = HashMap::new();
    let mut count = 0;
    // What the parts before this one took of the declared length: the most this one can be.
    let mut taken = 0;
    while let Some(mut field) = parts
        .next_field()
        .await
        .map_err(|e| read_fault(e, "the multipart body"))?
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
        // Reserved from the declared length, so a large part is not grown by doubling (which
        // holds the old and the new buffer at once); handed back if the part was small.
        let mut data = Vec::with_capacity(declared.map_or(0, |n| n.saturating_sub(taken)));
        while let Some(chunk) = field
            .chunk()
            .await
            .map_err(|e| read_fault(e, "a multipart part"))?
        {
            data.extend_from_slice(&chunk);
        }
        taken += data.len();
        if data.capacity() > 2 * data.len() {
            data.shrink_to_fit();
        }
        if name.as_deref() == Some("scene") {
            if scene.is_some() {
                return Err(bad_multipart(
                    "the multipart body has two parts named \"scene\": send one scene",
                ));
            }
            let text =
                String::from_utf8(data).map_err(|_| bad_multipart("the scene part is not UTF-8"))?;
            scene = Some((text, nff));
            continue;
        }
        let Some(key) = file.or(name) else {
            return Err(bad_multipart(
                "a multipart part has neither a name nor a file name",
            ));
        };
        if uploads.insert(key.clone(), data).is_some() {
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
                multipart(req, state, b).await?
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
    let (mut chunks, fault, declared) = limited_chunks(req, state)?;
    // Reserved up front from the declared length: growing by doubling would hold the old and
    // the new buffer at once, up to 3× the body.
    let mut bytes = Vec::with_capacity(declared.unwrap_or(0));
    while let Some(chunk) = chunks.next().await {
        match chunk {
            Ok(chunk) => bytes.extend_from_slice(&chunk),
            Err(e) => {
                return Err(fault.take().unwrap_or_else(|| ApiError::BadRequest {
                    message: format!("could not read the request body: {e}"),
                    path: None,
                }));
            }
        }
    }
    Ok(bytes)
}

/// Where a body stream leaves the fault that ended it, for the caller to answer as itself
/// (413, 408) rather than as whatever read the stream (multer's error).
#[derive(Clone, Default)]
struct Fault(std::sync::Arc<std::sync::Mutex<Option<ApiError>>>);

impl Fault {
    fn set(&self, e: ApiError) {
        if let Ok(mut f) = self.0.lock() {
            *f = Some(e);
        }
    }
    fn take(&self) -> Option<ApiError> {
        self.0.lock().ok()?.take()
    }
}

type Chunks = std::pin::Pin<
    Box<dyn futures_util::Stream<Item = Result<axum::body::Bytes, std::io::Error>> + Send>,
>;

/// The body's chunks as they arrive, held to the configured size and to arriving within the
/// grace period plus its size at the minimum rate; and the declared length (at most the
/// limit). A declared length over the limit is refused unread, unless the body is
/// compressed (decoded bodies carry no length). A fault ends the stream with an I/O error
/// and is left in the `Fault`.
fn limited_chunks(
    req: Request,
    state: &AppState,
) -> Result<(Chunks, Fault, Option<usize>), ApiError> {
    let cfg = &state.config;
    let limit = cfg.max_body_bytes;
    let declared = req
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok()?.parse::<u64>().ok());
    if declared.is_some_and(|n| n > limit as u64)
        && !req.headers().contains_key(header::CONTENT_ENCODING)
    {
        return Err(ApiError::BodyTooLarge { limit });
    }
    let declared = declared.map(|n| n.min(limit as u64) as usize);
    let grace = Duration::from_secs_f64(cfg.body_timeout_secs.max(0.0));
    let min_rate = cfg.body_min_rate.max(1.0);
    let fault = Fault::default();
    let start = Instant::now();
    let state = (req.into_body().into_data_stream(), 0usize, Some(fault.clone()));
    let chunks = futures_util::stream::unfold(state, move |(mut body, received, fault)| {
        async move {
            // After a fault the stream has ended.
            let fault = fault?;
            let allowed = grace + Duration::from_secs_f64(received as f64 / min_rate);
            let left = allowed.saturating_sub(start.elapsed());
            let failure = match tokio::time::timeout(left, body.next()).await {
                Err(_) => ApiError::BodyTimeout {
                    received,
                    seconds: start.elapsed().as_secs_f64(),
                },
                Ok(None) => return None,
                Ok(Some(Ok(chunk))) if received + chunk.len() <= limit => {
                    let received = received + chunk.len();
                    return Some((Ok(chunk), (body, received, Some(fault))));
                }
                Ok(Some(Ok(_))) => ApiError::BodyTooLarge { limit },
                Ok(Some(Err(e))) => ApiError::BadRequest {
                    message: format!("could not read the request body: {e}"),
                    path: None,
                },
            };
            let message = failure.to_string();
            fault.set(failure);
            Some((Err(std::io::Error::other(message)), (body, received, None)))
        }
    });
    Ok((Box::pin(chunks), fault, declared))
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
