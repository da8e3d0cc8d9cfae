//! A typed client of the HTTP API (cargo feature `client`, on reqwest): validate and submit a
//! scene (its text, or a `SceneDesc` built in code), wait for it, fetch its image and any
//! pixel's ray tree, follow its events, cancel it. It knows nothing of the server but the wire
//! types, the very ones the server writes (`scene::desc::SceneDesc`, `jobs::JobSnapshot`,
//! `jobs::Progress`, `jobs::Validation`, `render::PixelTree` and its `Node`s, the error shape).
//!
//! ```no_run
//! # async fn demo() -> Result<(), raytree::client::ClientError> {
//! let rt = raytree::client::Client::new("http://127.0.0.1:8080");
//! let text = std::fs::read_to_string("scenes/whitted.json").unwrap();
//! let mut scene: raytree::scene::desc::SceneDesc = serde_json::from_str(&text).unwrap();
//! scene.camera.width = 320;
//! scene.camera.height = 240;
//! let checked = rt.validate_scene(&scene).await?;
//! let job = rt.submit_scene(&scene).await?;
//! let done = rt.wait(job.id, std::time::Duration::from_secs(60)).await?;
//! let png = rt.image(done.id).await?;
//! let tree = rt.trace(done.id, 160, 120).await?;
//! println!("{} rays at most; pixel colour {:?}", checked.estimated_max_rays, tree.color);
//! # let _ = png; Ok(()) }
//! ```

use crate::jobs::{JobSnapshot, JobState, Progress, Validation};
use crate::render::PixelTree;
use crate::scene::desc::SceneDesc;
use futures_util::StreamExt;
use std::time::Duration;
use uuid::Uuid;

/// What a call can end in besides its answer.
#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    /// The server answered with its error shape.
    #[error("{status} {code}: {message}")]
    Api {
        /// The HTTP status; 0 for the `error` event that ended an event stream (whose
        /// response had begun with 200).
        status: u16,
        code: String,
        message: String,
        /// The JSON path of the offending value, for scene errors.
        path: Option<String>,
    },
    #[error("http: {0}")]
    Http(#[from] reqwest::Error),
    #[error("job {id} is still {state} after {waited:?}")]
    Timeout {
        id: Uuid,
        state: &'static str,
        waited: Duration,
    },
    #[error("the event stream sent something unreadable: {0}")]
    Events(String),
}

/// One server-sent event of a job.
#[derive(Clone, Debug, PartialEq)]
pub enum JobEvent {
    /// While it waits and renders: the fraction done and the stats so far (as in the job).
    Progress(Progress),
    /// Its end: the final job; the stream ends after it.
    Status(JobSnapshot),
}

#[derive(Clone, Debug)]
pub struct Client {
    base: String,
    http: reqwest::Client,
    key: Option<String>,
}

impl Client {
    /// A client of the server at `base` (e.g. `http://127.0.0.1:8080`).
    pub fn new(base: impl Into<String>) -> Self {
        Client {
            base: base.into().trim_end_matches('/').to_owned(),
            http: reqwest::Client::new(),
            key: None,
        }
    }

    /// Send `Authorization: Bearer KEY` (servers started with `--api-keys`).
    pub fn with_key(mut self, key: impl Into<String>) -> Self {
        self.key = Some(key.into());
        self
    }

    fn request(&self, method: reqwest::Method, path: &str) -> reqwest::RequestBuilder {
        let r = self.http.request(method, format!("{}{path}", self.base));
        match &self.key {
            Some(k) => r.bearer_auth(k),
            None => r,
        }
    }

    /// The answer, or the server's error as `ClientError::Api`.
    async fn send(&self, req: reqwest::RequestBuilder) -> Result<reqwest::Response, ClientError> {
        let resp = req.send().await?;
        if resp.status().is_success() {
            return Ok(resp);
        }
        let status = resp.status().as_u16();
        let body: serde_json::Value = resp.json().await.unwrap_or_default();
        Err(api_error(status, &body))
    }

    /// Queue a scene (its JSON text); the job as accepted (it may be done already, from the
    /// result cache).
    pub async fn submit(&self, scene: &str) -> Result<JobSnapshot, ClientError> {
        let req = self
            .request(reqwest::Method::POST, "/v1/renders")
            .header("content-type", "application/json")
            .body(scene.to_owned());
        Ok(self.send(req).await?.json().await?)
    }

    /// `submit` of a scene built in code (written out as the JSON the server reads).
    pub async fn submit_scene(&self, scene: &SceneDesc) -> Result<JobSnapshot, ClientError> {
        let req = self
            .request(reqwest::Method::POST, "/v1/renders")
            .json(scene);
        Ok(self.send(req).await?.json().await?)
    }

    /// Check a scene (its JSON text) without rendering it: its size, ray bound and warnings;
    /// an invalid one is `ClientError::Api` with code `invalid_scene` and the JSON path.
    pub async fn validate(&self, scene: &str) -> Result<Validation, ClientError> {
        let req = self
            .request(reqwest::Method::POST, "/v1/validate")
            .header("content-type", "application/json")
            .body(scene.to_owned());
        Ok(self.send(req).await?.json().await?)
    }

    /// `validate` of a scene built in code.
    pub async fn validate_scene(&self, scene: &SceneDesc) -> Result<Validation, ClientError> {
        let req = self
            .request(reqwest::Method::POST, "/v1/validate")
            .json(scene);
        Ok(self.send(req).await?.json().await?)
    }

    pub async fn job(&self, id: Uuid) -> Result<JobSnapshot, ClientError> {
        let req = self.request(reqwest::Method::GET, &format!("/v1/renders/{id}"));
        Ok(self.send(req).await?.json().await?)
    }

    /// The job once it has ended (done, failed or cancelled), following its event stream;
    /// `Timeout` after `limit`.
    pub async fn wait(&self, id: Uuid, limit: Duration) -> Result<JobSnapshot, ClientError> {
        let follow = async {
            let mut events = Box::pin(self.events(id).await?);
            while let Some(ev) = events.next().await {
                if let JobEvent::Status(job) = ev? {
                    return Ok(job);
                }
            }
            // The stream ended without its status (the server stopped): ask once more.
            self.job(id).await
        };
        match tokio::time::timeout(limit, follow).await {
            Ok(r) => r,
            Err(_) => {
                let state = self
                    .job(id)
                    .await
                    .map(|j| j.status)
                    .unwrap_or(JobState::Running);
                Err(ClientError::Timeout {
                    id,
                    state: state.as_str(),
                    waited: limit,
                })
            }
        }
    }

    /// The PNG of a done job.
    pub async fn image(&self, id: Uuid) -> Result<Vec<u8>, ClientError> {
        let req = self.request(reqwest::Method::GET, &format!("/v1/renders/{id}/image"));
        Ok(self.send(req).await?.bytes().await?.to_vec())
    }

    /// The ray tree of pixel (x, y) of the job's scene (`docs/ray-tree.md`).
    pub async fn trace(&self, id: Uuid, x: u32, y: u32) -> Result<PixelTree, ClientError> {
        let req = self.request(
            reqwest::Method::GET,
            &format!("/v1/renders/{id}/trace?x={x}&y={y}"),
        );
        Ok(self.send(req).await?.json().await?)
    }

    /// Delete a job: the job as it stopped if it was queued or running, None if it had
    /// finished (and is now forgotten).
    pub async fn cancel(&self, id: Uuid) -> Result<Option<JobSnapshot>, ClientError> {
        let req = self.request(reqwest::Method::DELETE, &format!("/v1/renders/{id}"));
        let resp = self.send(req).await?;
        if resp.status() == reqwest::StatusCode::NO_CONTENT {
            return Ok(None);
        }
        Ok(Some(resp.json().await?))
    }

    /// The job's server-sent events, parsed, as they come.
    pub async fn events(
        &self,
        id: Uuid,
    ) -> Result<impl futures_util::Stream<Item = Result<JobEvent, ClientError>>, ClientError> {
        let req = self.request(reqwest::Method::GET, &format!("/v1/renders/{id}/events"));
        let body = self.send(req).await?.bytes_stream();
        Ok(futures_util::stream::unfold(
            (body, String::new(), false),
            |(mut body, mut buf, ended)| async move {
                if ended {
                    return None;
                }
                loop {
                    if let Some(cut) = buf.find("\n\n") {
                        let chunk: String = buf.drain(..cut + 2).collect();
                        match parse_event(&chunk) {
                            Ok(Some(ev)) => {
                                let last = matches!(ev, JobEvent::Status(_));
                                return Some((Ok(ev), (body, buf, last)));
                            }
                            Ok(None) => continue,
                            Err(e) => return Some((Err(e), (body, buf, true))),
                        }
                    }
                    match body.next().await {
                        Some(Ok(bytes)) => buf.push_str(&String::from_utf8_lossy(&bytes)),
                        Some(Err(e)) => return Some((Err(e.into()), (body, buf, true))),
                        None => return None,
                    }
                }
            },
        ))
    }
}

/// The server's error shape (`{"error": {"code", "message", "path"}}`) as a `ClientError`.
fn api_error(status: u16, body: &serde_json::Value) -> ClientError {
    let e = &body["error"];
    ClientError::Api {
        status,
        code: e["code"].as_str().unwrap_or("unknown").to_owned(),
        message: e["message"].as_str().unwrap_or("").to_owned(),
        path: e["path"].as_str().map(str::to_owned),
    }
}

/// One event block (`event: NAME`, `data: JSON`); None for a keep-alive comment.
fn parse_event(chunk: &str) -> Result<Option<JobEvent>, ClientError> {
    let mut name = "message";
    let mut data = String::new();
    for line in chunk.lines() {
        if let Some(v) = line.strip_prefix("event:") {
            name = v.trim();
        } else if let Some(v) = line.strip_prefix("data:") {
            data.push_str(v.trim());
        }
    }
    if data.is_empty() {
        return Ok(None);
    }
    let bad = |e: serde_json::Error| ClientError::Events(format!("{name}: {e}"));
    match name {
        "progress" => Ok(Some(JobEvent::Progress(
            serde_json::from_str(&data).map_err(bad)?,
        ))),
        "status" => Ok(Some(JobEvent::Status(
            serde_json::from_str(&data).map_err(bad)?,
        ))),
        // The stream's end with what went wrong (the job store out of reach, the job gone).
        "error" => Err(api_error(0, &serde_json::from_str(&data).map_err(bad)?)),
        _ => Ok(None),
    }
}
