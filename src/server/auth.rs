//! Optional API keys: `--api-keys FILE` lists `NAME SHA256-OF-KEY` lines (keys are stored
//! hashed, never in the clear; `raytree api-key NAME` makes one). A request to `/v1/...` then
//! needs `Authorization: Bearer KEY`; each key sees and deletes only its own jobs, and is held
//! to its own request rate (a token bucket) besides the per-key job limits of `jobs`. Without
//! keys every client is the same anonymous tenant. `/healthz`, `/readyz`, `/metrics` and
//! `/openapi.json` need no key.

use super::AppState;
use super::error::ApiError;
use axum::extract::{Request, State};
use axum::http::header;
use axum::middleware::Next;
use axum::response::Response;
use sha2::{Digest, Sha256};
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Who a request acts for: a key's name, or nobody in particular when no keys are set.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Default)]
pub struct Tenant(pub Option<Arc<str>>);

/// The keys a server accepts, by the SHA-256 of the key.
#[derive(Debug, Default)]
pub struct ApiKeys {
    by_hash: HashMap<[u8; 32], Arc<str>>,
}

/// A new key: 256 random bits (two v4 UUIDs' worth of the OS's randomness), as hex.
pub fn new_key() -> String {
    let a = uuid::Uuid::new_v4();
    let b = uuid::Uuid::new_v4();
    format!("rt_{}{}", a.simple(), b.simple())
}

pub fn hash_hex(key: &str) -> String {
    Sha256::digest(key.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

impl ApiKeys {
    /// Read `NAME SHA256HEX` lines (blank lines and `#` comments skipped).
    pub fn load(path: &Path) -> Result<ApiKeys, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut keys = ApiKeys::default();
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut parts = line.split_whitespace();
            let (Some(name), Some(hex), None) = (parts.next(), parts.next(), parts.next()) else {
                return Err(format!(
                    "{}:{}: expected NAME SHA256-OF-KEY (64 hex digits)",
                    path.display(),
                    n + 1
                ));
            };
            let hash = parse_hex(hex).ok_or_else(|| {
                format!(
                    "{}:{}: {hex:?} is not 64 hex digits (a SHA-256, as `raytree api-key` prints)",
                    path.display(),
                    n + 1
                )
            })?;
            keys.by_hash.insert(hash, Arc::from(name));
        }
        if keys.by_hash.is_empty() {
            return Err(format!("{}: no keys", path.display()));
        }
        Ok(keys)
    }

    pub fn is_empty(&self) -> bool {
        self.by_hash.is_empty()
    }

    fn tenant_of(&self, key: &str) -> Option<Arc<str>> {
        let hash: [u8; 32] = Sha256::digest(key.as_bytes()).into();
        self.by_hash.get(&hash).cloned()
    }
}

fn parse_hex(s: &str) -> Option<[u8; 32]> {
    if s.len() != 64 {
        return None;
    }
    let mut out = [0u8; 32];
    for (i, b) in out.iter_mut().enumerate() {
        *b = u8::from_str_radix(s.get(2 * i..2 * i + 2)?, 16).ok()?;
    }
    Some(out)
}

/// Ray trees being built, per tenant: a trace is a job of its own while it runs, under the
/// tenant's quota of jobs (`--key-max-jobs`) with its queued and running renders.
#[derive(Debug, Default)]
pub struct Traces {
    running: Mutex<HashMap<crate::jobs::Owner, usize>>,
}

/// One trace counted for its tenant until dropped.
pub struct TraceSlot<'a> {
    traces: &'a Traces,
    owner: crate::jobs::Owner,
}

impl Traces {
    /// A slot for a trace of `owner`, unless its jobs (`active`, from the backend) and traces
    /// already fill its quota of `limit`. The anonymous tenant of a server without keys has
    /// no quota.
    pub fn start(
        &self,
        owner: &crate::jobs::Owner,
        active: usize,
        limit: usize,
    ) -> Option<TraceSlot<'_>> {
        let mut g = self.running.lock().unwrap_or_else(|e| e.into_inner());
        let n = g.entry(owner.clone()).or_default();
        if owner.is_some() && active + *n >= limit {
            return None;
        }
        *n += 1;
        Some(TraceSlot {
            traces: self,
            owner: owner.clone(),
        })
    }
}

impl Drop for TraceSlot<'_> {
    fn drop(&mut self) {
        let mut g = self
            .traces
            .running
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        if let Some(n) = g.get_mut(&self.owner) {
            *n = n.saturating_sub(1);
            if *n == 0 {
                g.remove(&self.owner);
            }
        }
    }
}

/// Per-tenant token buckets for the request rate.
#[derive(Debug, Default)]
pub struct RateLimits {
    buckets: Mutex<HashMap<Tenant, (f64, Instant)>>,
}

impl RateLimits {
    /// Take a token for `t`: None if granted, else the seconds until one is free.
    fn take(&self, t: &Tenant, rate: f64, burst: f64) -> Option<f64> {
        if !(rate > 0.0) {
            return None;
        }
        let mut g = self.buckets.lock().unwrap_or_else(|e| e.into_inner());
        let now = Instant::now();
        let (tokens, at) = g.entry(t.clone()).or_insert((burst, now));
        *tokens = (*tokens + now.duration_since(*at).as_secs_f64() * rate).min(burst);
        *at = now;
        if *tokens >= 1.0 {
            *tokens -= 1.0;
            None
        } else {
            Some((1.0 - *tokens) / rate)
        }
    }
}

/// The token of an `Authorization: Bearer TOKEN` header; the scheme's name is
/// case-insensitive (RFC 9110, 11.1).
fn bearer_token(value: &str) -> Option<&str> {
    let (scheme, token) = value.trim_start().split_once(' ')?;
    scheme
        .eq_ignore_ascii_case("bearer")
        .then(|| token.trim())
        .filter(|t| !t.is_empty())
}

/// The middleware of `/v1/...`: who the request is for (401 without a valid key when keys are
/// set), and that tenant's request rate (429 with Retry-After past it).
pub async fn authenticate(
    State(state): State<AppState>,
    mut req: Request,
    next: Next,
) -> Result<Response, ApiError> {
    let tenant = match &state.api_keys {
        None => Tenant(None),
        Some(keys) => {
            let key = req
                .headers()
                .get(header::AUTHORIZATION)
                .and_then(|v| v.to_str().ok())
                .and_then(bearer_token);
            match key.and_then(|k| keys.tenant_of(k)) {
                Some(name) => Tenant(Some(name)),
                None => return Err(ApiError::Unauthorized),
            }
        }
    };
    let cfg = &state.config;
    if let Some(wait) = state
        .rates
        .take(&tenant, cfg.key_rate, cfg.key_burst.max(1.0))
    {
        return Err(ApiError::RateLimited {
            retry_after: wait.ceil().max(1.0) as u64,
        });
    }
    req.extensions_mut().insert(tenant);
    Ok(next.run(req).await)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_kept_hashed_and_found_by_their_hash() {
        let key = new_key();
        assert!(key.starts_with("rt_") && key.len() == 67);
        let dir = std::env::temp_dir().join(format!("raytree-keys-{}", std::process::id()));
        std::fs::write(&dir, format!("# keys\nalice {}\n\n", hash_hex(&key))).unwrap();
        let keys = ApiKeys::load(&dir).unwrap();
        assert_eq!(keys.tenant_of(&key).as_deref(), Some("alice"));
        assert_eq!(keys.tenant_of("rt_nope"), None);
        std::fs::write(&dir, "alice 1234\n").unwrap();
        assert!(ApiKeys::load(&dir).unwrap_err().contains(":1:"));
        let _ = std::fs::remove_file(&dir);
    }

    #[test]
    fn a_bucket_refills_at_its_rate() {
        let r = RateLimits::default();
        let t = Tenant(Some(Arc::from("a")));
        assert!(r.take(&t, 1.0, 2.0).is_none());
        assert!(r.take(&t, 1.0, 2.0).is_none());
        let wait = r.take(&t, 1.0, 2.0).expect("empty");
        assert!(wait > 0.0 && wait <= 1.0);
        assert!(
            r.take(&Tenant(None), 1.0, 2.0).is_none(),
            "buckets are per tenant"
        );
    }
}
