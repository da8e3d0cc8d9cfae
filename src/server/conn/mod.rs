//! Connections, below the router: the accept loop with a cap on open connections (past it a
//! connection gets 503 in the service's error shape and is closed), the first request head of
//! each connection read here with a deadline and refused in the error shape when it is
//! malformed (400), its target too long (414) or the head too large (431), and hyper's HTTP/1
//! server for the rest, whose header timeout starts whenever the connection waits for a
//! request: it bounds a slow head and an idle keep-alive connection alike.
//!
//! Every later request head on a kept-alive connection is judged the same way before hyper
//! reads it (`checked`): a bad one is answered in the error shape once the responses before it
//! are written, and the connection closed.

mod answers;
mod checked;
mod head;

use super::error::ApiError;
use checked::Checked;
use head::Head;
use axum::Router;
use axum::http::StatusCode;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use std::io;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::Semaphore;

/// Bounds on a connection, from the configuration.
#[derive(Clone, Copy, Debug)]
pub struct ConnLimits {
    /// Time a connection has to send a complete request head, from when it opens or its
    /// previous response was sent: the header-read and the keep-alive idle timeout.
    pub header_timeout: Duration,
    pub max_head_bytes: usize,
    pub max_target_bytes: usize,
    pub max_connections: usize,
    pub max_connections_per_peer: usize,
}

/// Connections past the cap that may still be read, to answer a liveness or readiness probe
/// (`GET /healthz`, `GET /readyz`): a server full of idle connections is not dead.
const PROBE_RESERVE: usize = 16;

/// How long a connection past the cap has to send its request head.
const PROBE_HEAD_TIMEOUT: Duration = Duration::from_secs(2);

/// Open connections per client address.
#[derive(Default)]
struct Peers(std::sync::Mutex<std::collections::HashMap<std::net::IpAddr, usize>>);

/// One open connection of a peer, counted while it lives.
struct PeerSlot {
    peers: Arc<Peers>,
    ip: std::net::IpAddr,
}

impl Peers {
    fn take(self: &Arc<Self>, ip: std::net::IpAddr, cap: usize) -> Option<PeerSlot> {
        let mut m = self.0.lock().ok()?;
        let n = m.entry(ip).or_default();
        if *n >= cap {
            return None;
        }
        *n += 1;
        Some(PeerSlot {
            peers: self.clone(),
            ip,
        })
    }
}

impl Drop for PeerSlot {
    fn drop(&mut self) {
        if let Ok(mut m) = self.peers.0.lock()
            && let Some(n) = m.get_mut(&self.ip)
        {
            *n -= 1;
            if *n == 0 {
                m.remove(&self.ip);
            }
        }
    }
}

/// Counters for `/metrics`.
#[derive(Debug, Default)]
pub struct ConnStats {
    pub open: AtomicU64,
    pub accepted: AtomicU64,
    pub refused: AtomicU64,
    pub bad_heads: AtomicU64,
    pub timed_out: AtomicU64,
}

/// Accept connections until `stop` resolves, then stop accepting, ask the open connections to
/// finish (their requests in flight are answered) and wait for them, at most `grace`.
///
/// Kept whole: the accept loop and the shutdown share the connection bounds and the watch
/// that tells the connections to close.
pub async fn serve(
    listener: TcpListener,
    app: Router,
    limits: ConnLimits,
    stats: Arc<ConnStats>,
    stop: impl std::future::Future<Output = ()>,
    grace: Duration,
) -> io::Result<()> {
    let slots = Arc::new(Semaphore::new(limits.max_connections.max(1)));
    let reserve = Arc::new(Semaphore::new(PROBE_RESERVE));
    let peers = Arc::new(Peers::default());
    let graceful = GracefulShutdown::new();
    // Connections still reading their first head are told separately (hyper's graceful
    // shutdown only reaches those it serves).
    let (closing_tx, closing) = tokio::sync::watch::channel(false);
    let mut stop = std::pin::pin!(stop);
    loop {
        let (stream, peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(s) => s,
                Err(e) => {
                    // Out of file descriptors, or a connection reset before it was taken: not
                    // a reason to stop serving the others.
                    tracing::warn!(error = %e, "accept failed");
                    tokio::time::sleep(Duration::from_millis(20)).await;
                    continue;
                }
            },
            _ = &mut stop => break,
        };
        let _ = stream.set_nodelay(true);
        let slot = peers.take(peer.ip(), limits.max_connections_per_peer);
        let permit = slots.clone().try_acquire_owned();
        let (slot, permit) = match (slot, permit) {
            (Some(slot), Ok(permit)) => (slot, permit),
            (_, permit) => {
                stats.refused.fetch_add(1, Ordering::Relaxed);
                let why = match permit {
                    Ok(_) => format!(
                        "this address has {} connections open, its limit; retry shortly",
                        limits.max_connections_per_peer
                    ),
                    Err(_) => format!(
                        "the server has {} connections open, its limit; retry shortly",
                        limits.max_connections
                    ),
                };
                // A probe is still answered, on a few connections set aside for it.
                match reserve.clone().try_acquire_owned() {
                    Ok(r) => {
                        let (app, stats) = (app.clone(), stats.clone());
                        tokio::spawn(async move {
                            probe_or_refuse(stream, app, limits, stats, why).await;
                            drop(r);
                        });
                    }
                    Err(_) => {
                        tokio::spawn(refuse(stream, why));
                    }
                }
                continue;
            }
        };
        stats.accepted.fetch_add(1, Ordering::Relaxed);
        stats.open.fetch_add(1, Ordering::Relaxed);
        let (app, stats, watcher) = (app.clone(), stats.clone(), graceful.watcher());
        let closing = closing.clone();
        tokio::spawn(async move {
            connection(stream, app, limits, stats.clone(), watcher, closing).await;
            stats.open.fetch_sub(1, Ordering::Relaxed);
            drop((permit, slot));
        });
    }
    drop(listener);
    let _ = closing_tx.send(true);
    if tokio::time::timeout(grace, graceful.shutdown())
        .await
        .is_err()
    {
        tracing::warn!("connections still open after the shutdown grace time");
    }
    Ok(())
}

async fn connection(
    mut stream: TcpStream,
    app: Router,
    limits: ConnLimits,
    stats: Arc<ConnStats>,
    watcher: hyper_util::server::graceful::Watcher,
    mut closing: tokio::sync::watch::Receiver<bool>,
) {
    let read = tokio::time::timeout(limits.header_timeout, read_head(&mut stream, &limits));
    let head = match tokio::select! {
        r = read => r,
        // Shutting down before a request came: nothing is lost by closing.
        _ = closing.wait_for(|c| *c) => return,
    } {
        Ok(Ok(head)) => head,
        Ok(Err(Head::Closed)) => return,
        Ok(Err(Head::Bad(status, message))) => {
            stats.bad_heads.fetch_add(1, Ordering::Relaxed);
            let _ = respond_and_close(stream, status, &message).await;
            return;
        }
        Err(_) => {
            // A client that never finished its request head gets no answer: it is not
            // listening (and waiting on it is what the timeout prevents).
            stats.timed_out.fetch_add(1, Ordering::Relaxed);
            return;
        }
    };
    let io = TokioIo::new(Checked::new(stream, head, limits, stats.clone()));
    let conn = hyper::server::conn::http1::Builder::new()
        .timer(TokioTimer::new())
        .header_read_timeout(limits.header_timeout)
        .max_buf_size(limits.max_head_bytes.max(8192))
        .serve_connection(io, TowerToHyperService::new(app));
    if let Err(e) = watcher.watch(conn).await
        && e.is_timeout()
    {
        stats.timed_out.fetch_add(1, Ordering::Relaxed);
    }
}

/// Read until the end of the first request head, judging it as it comes (`head::judge`).
/// Returns every byte read (the head and whatever of the body came with it) for hyper.
async fn read_head(stream: &mut TcpStream, limits: &ConnLimits) -> Result<Vec<u8>, Head> {
    let mut buf = Vec::with_capacity(4096);
    let mut chunk = [0u8; 4096];
    loop {
        let blank = head::leading_empty_lines(&buf);
        if head::judge(&buf[blank..], limits)?.is_some() {
            return Ok(buf);
        }
        let n = stream.read(&mut chunk).await.map_err(|_| Head::Closed)?;
        if n == 0 {
            return Err(Head::Closed);
        }
        buf.extend_from_slice(&chunk[..n]);
    }
}

/// An HTTP/1.1 response carrying the error shape, and `Connection: close`.
fn error_response(status: StatusCode, code: &str, message: &str, retry: bool) -> Vec<u8> {
    let body = ApiError::shape(code, message, None).to_string();
    let mut head = format!(
        "HTTP/1.1 {} {}\r\ncontent-type: application/json\r\ncontent-length: {}\r\nconnection: close\r\n",
        status.as_u16(),
        status.canonical_reason().unwrap_or(""),
        body.len()
    );
    if retry {
        head.push_str("retry-after: 1\r\n");
    }
    head.push_str("\r\n");
    let mut out = head.into_bytes();
    out.extend_from_slice(body.as_bytes());
    out
}

/// The answer to a refused request head (`Head::Bad`), in the error shape.
fn head_refusal(status: StatusCode, message: &str) -> Vec<u8> {
    let code = match status {
        StatusCode::URI_TOO_LONG => "uri_too_long",
        StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE => "header_too_large",
        _ => "bad_request",
    };
    error_response(status, code, message, false)
}

async fn respond_and_close(
    mut stream: TcpStream,
    status: StatusCode,
    message: &str,
) -> io::Result<()> {
    stream.write_all(&head_refusal(status, message)).await?;
    linger(stream).await
}

/// Past a connection cap: a liveness or readiness probe answered (one request, then the
/// connection closed), anything else refused with 503.
async fn probe_or_refuse(
    mut stream: TcpStream,
    app: Router,
    limits: ConnLimits,
    stats: Arc<ConnStats>,
    why: String,
) {
    let head = tokio::time::timeout(PROBE_HEAD_TIMEOUT, read_head(&mut stream, &limits)).await;
    let Ok(Ok(head)) = head else {
        return refuse(stream, why).await;
    };
    let line = head.split(|&b| b == b'\r').next().unwrap_or_default();
    let probe = [&b"GET /healthz "[..], b"GET /readyz "]
        .iter()
        .any(|p| line.starts_with(p));
    if !probe {
        return refuse(stream, why).await;
    }
    let io = TokioIo::new(Checked::new(stream, head, limits, stats));
    let conn = hyper::server::conn::http1::Builder::new()
        .timer(TokioTimer::new())
        .header_read_timeout(PROBE_HEAD_TIMEOUT)
        .keep_alive(false)
        .serve_connection(io, TowerToHyperService::new(app));
    let _ = tokio::time::timeout(limits.header_timeout, conn).await;
}

/// Past a connection cap: 503 in the error shape, saying `why`.
async fn refuse(stream: TcpStream, why: String) {
    let mut stream = stream;
    let msg = why;
    if stream
        .write_all(&error_response(
            StatusCode::SERVICE_UNAVAILABLE,
            "too_many_connections",
            &msg,
            true,
        ))
        .await
        .is_ok()
    {
        let _ = linger(stream).await;
    }
}

/// Close the writing side, then read and drop what the client still sends for a moment:
/// closing with unread data would reset the connection before the client reads the answer.
async fn linger(mut stream: TcpStream) -> io::Result<()> {
    stream.shutdown().await?;
    let mut sink = [0u8; 4096];
    let _ = tokio::time::timeout(Duration::from_millis(200), async {
        while let Ok(n) = stream.read(&mut sink).await {
            if n == 0 {
                break;
            }
        }
    })
    .await;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_responses_carry_the_error_shape() {
        let r = String::from_utf8(error_response(
            StatusCode::URI_TOO_LONG,
            "uri_too_long",
            "too long",
            false,
        ))
        .unwrap();
        assert!(r.starts_with("HTTP/1.1 414 URI Too Long\r\n"));
        let body = r.split("\r\n\r\n").nth(1).unwrap();
        let v: serde_json::Value = serde_json::from_str(body).unwrap();
        assert_eq!(v["error"]["code"], "uri_too_long");
        assert!(r.contains(&format!("content-length: {}\r\n", body.len())));
    }
}
