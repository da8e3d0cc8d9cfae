//! The one way a loaded scene becomes a job, for every client of a backend (the HTTP routes,
//! `raytree render --redis`): its content key for its owner, the result cache looked at before
//! anything is compiled, the compile only on a miss, then the backend's queue.

use super::backend::JobBackend;
use super::state::JobSnapshot;
use super::types::{JobError, Owner};
use crate::formats::load::Loaded;
use crate::scene::{ContentKey, Scene};
use std::future::Future;
use std::sync::Arc;

/// A loaded scene with what its job is known by: the content key (for its owner) and, where
/// the backend keeps it, the text.
pub struct Submission {
    pub loaded: Loaded,
    pub key: ContentKey,
    pub text: Option<Arc<str>>,
    pub owner: Owner,
}

impl Submission {
    /// `body` is the text the scene was read from (None: not at hand). It is kept only if
    /// `keep_text` (the backend stores it), and then as the description written out when the
    /// text no longer says it all (mesh sources read in, NFF, values overridden) or is not at
    /// hand: the store, and workers elsewhere, need nothing but the text.
    pub fn new(
        loaded: Loaded,
        body: Option<String>,
        owner: Owner,
        keep_text: bool,
    ) -> Result<Self, serde_json::Error> {
        // Each owner's results are its own: no key learns from `cached` what another rendered.
        let key = loaded.desc.content_key().for_owner(owner.as_deref());
        let text = match (keep_text, body) {
            (false, _) => None,
            (true, Some(body)) if !loaded.read_in => Some(Arc::from(body)),
            (true, body) => {
                drop(body);
                Some(Arc::from(serde_json::to_string(&loaded.desc)?))
            }
        };
        Ok(Submission {
            loaded,
            key,
            text,
            owner,
        })
    }
}

/// How a submission was answered.
pub enum Submitted {
    /// From a stored result of the same scene and owner.
    Cached(JobSnapshot),
    /// As a new job, queued.
    Queued(JobSnapshot),
}

impl Submitted {
    pub fn snapshot(&self) -> &JobSnapshot {
        match self {
            Submitted::Cached(s) | Submitted::Queued(s) => s,
        }
    }
}

/// Submit `job` to `jobs`: answered from the cache if `use_cache` and a done job holds the
/// same scene, otherwise compiled by `compile` (the caller decides where the CPU work runs:
/// the server bounds how many compile at once) and queued.
pub async fn submit<E, F, Fut>(
    jobs: &dyn JobBackend,
    job: Submission,
    use_cache: bool,
    compile: F,
) -> Result<Submitted, E>
where
    E: From<JobError>,
    F: FnOnce(Loaded) -> Fut,
    Fut: Future<Output = Result<Scene, E>>,
{
    let Submission {
        loaded,
        key,
        text,
        owner,
    } = job;
    if use_cache && let Some(snap) = jobs.submit_cached(key, text.clone(), owner.clone()).await? {
        return Ok(Submitted::Cached(snap));
    }
    let scene = compile(loaded).await?;
    Ok(Submitted::Queued(
        jobs.submit(scene, text, key, owner).await?,
    ))
}
