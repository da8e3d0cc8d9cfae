//! Optional API keys: `--api-keys FILE` lists `NAME SHA256-OF-KEY` lines (keys are stored
//! hashed, never in the clear; `raytree api-key NAME` makes one). A request to `/v1/...` then
//! needs `Authorization: Bearer KEY`; each key sees and deletes only its own jobs, and is held
//! to its own request rate (governor's GCRA, a token bucket in effect) besides the per-key job
//! limits of `jobs`. Without keys every client is the same anonymous tenant. `/healthz`, `/readyz`, `/metrics` and
//! `/openapi.json` need no key.

use super::AppState;
use super::error::ApiError;
use axum::extract::{Request, State};
use axum::http::header;
use axum::middleware::Next;
use axum::response::Response;
use sha2::{Digest, Sha256};
use std::collections::HashMap;
use std::num::NonZeroU32;
use std::path::Path;
use std::sync::{Arc, Mutex};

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

/// Each tenant's request rate (governor's GCRA, one cell a tenant; tenants are the keys of
/// the keys file, or the one anonymous tenant, so the map is bounded).
type Limiter = governor::RateLimiter<
    Tenant,
    governor::state::keyed::HashMapStateStore<Tenant>,
    governor::clock::DefaultClock,
>;

/// Per-tenant request rates: `rate` a second, `burst` at once beyond it.
pub struct RateLimits(Option<Limiter>);

impl RateLimits {
    /// No limit for a rate that is not a positive number of requests a second (0, the
    /// default) or is too large to state as a period (under a nanosecond); one request a
    /// year at the least (governor keeps nanoseconds in a u64: 584 years).
    pub fn new(rate: f64, burst: f64) -> RateLimits {
        const YEAR: std::time::Duration = std::time::Duration::from_secs(365 * 24 * 3600);
        let period = (rate > 0.0).then(|| {
            std::time::Duration::try_from_secs_f64(1.0 / rate).map_or(YEAR, |p| p.min(YEAR))
        });
        let quota = period.and_then(governor::Quota::with_period).map(|q| {
            // `as` saturates: a burst past u32 is u32::MAX, NaN is 0 and then 1.
            q.allow_burst(NonZeroU32::new(burst as u32).unwrap_or(NonZeroU32::MIN))
        });
        RateLimits(quota.map(Limiter::hashmap))
    }

    /// Take a request for `t`: None if granted, else the seconds until one is.
    fn take(&self, t: &Tenant) -> Option<f64> {
        use governor::clock::Clock;
        let limiter = self.0.as_ref()?;
        let refused = limiter.check_key(t).err()?;
        Some(refused.wait_time_from(limiter.clock().now()).as_secs_f64())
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
    if let Some(wait) = state.rates.take(&tenant) {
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
    fn a_tenants_rate_refills_and_names_the_wait() {
        let r = RateLimits::new(1.0, 2.0);
        let t = Tenant(Some(Arc::from("a")));
        assert!(r.take(&t).is_none());
        assert!(r.take(&t).is_none());
        let wait = r.take(&t).expect("empty");
        assert!(wait > 0.0 && wait <= 1.0, "{wait}");
        assert!(r.take(&Tenant(None)).is_none(), "rates are per tenant");
        std::thread::sleep(std::time::Duration::from_secs_f64(wait + 0.001));
        assert!(r.take(&t).is_none(), "one more after the wait it named");
    }

    #[test]
    fn rates_that_are_not_a_period_mean_no_limit() {
        for rate in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e300] {
            let r = RateLimits::new(rate, f64::NAN);
            let t = Tenant(None);
            assert!((0..100).all(|_| r.take(&t).is_none()), "{rate}");
        }
        // A rate too small to state is one request a year, not no limit.
        let r = RateLimits::new(1e-300, f64::NAN);
        assert!(r.take(&Tenant(None)).is_none());
        let wait = r.take(&Tenant(None)).expect("refused");
        assert!(wait > 364.0 * 24.0 * 3600.0, "{wait}");
    }
}
