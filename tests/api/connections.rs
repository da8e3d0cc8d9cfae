//! Connection hygiene, from raw sockets: partial heads and trickled bodies are cut off in
//! time while the service keeps answering, the connection cap refuses cleanly, and errors
//! raised below the router come in the one error shape.

use crate::helpers::{config, spawn_with, tiny_scene};
use raytree::server::ServerConfig;
use serde_json::Value;
use std::time::{Duration, Instant};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

fn tight() -> ServerConfig {
    ServerConfig {
        header_timeout_secs: 1.0,
        body_timeout_secs: 1.0,
        body_min_rate: 1000.0,
        max_target_bytes: 1024,
        max_head_bytes: 16384,
        ..config()
    }
}

async fn connect(base: &str) -> TcpStream {
    TcpStream::connect(base.trim_start_matches("http://"))
        .await
        .expect("connect")
}

/// Read until the peer closes (or `limit` passes); the bytes read.
async fn read_to_close(s: &mut TcpStream, limit: Duration) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    let mut buf = [0u8; 4096];
    let deadline = Instant::now() + limit;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match tokio::time::timeout(left, s.read(&mut buf)).await {
            Ok(Ok(0)) | Ok(Err(_)) => return Some(out),
            Ok(Ok(n)) => out.extend_from_slice(&buf[..n]),
            Err(_) => return None,
        }
    }
}

/// Status and JSON body of a raw HTTP/1.1 response.
fn parse(resp: &[u8]) -> (u16, Value) {
    let text = String::from_utf8_lossy(resp);
    let status = text
        .split(' ')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let body = text.split("\r\n\r\n").nth(1).unwrap_or("");
    (status, serde_json::from_str(body).unwrap_or(Value::Null))
}

#[tokio::test]
async fn partial_requests_are_closed_in_time_while_healthz_keeps_answering() {
    let app = spawn_with(tight()).await;
    let partial: [&[u8]; 4] = [
        b"",
        b"GET /hea",
        b"GET /healthz HTTP/1.1\r\nHost: x\r\n",
        b"POST /v1/renders HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 1000\r\n\r\n{\"camera\"",
    ];
    let mut held = Vec::new();
    for k in 0..40 {
        let mut s = connect(&app.base).await;
        s.write_all(partial[k % partial.len()]).await.unwrap();
        held.push((k % partial.len(), s));
    }
    let start = Instant::now();
    for _ in 0..5 {
        let t = Instant::now();
        let r = app.client.get(app.url("/healthz")).send().await.unwrap();
        assert_eq!(r.status(), 200);
        assert!(
            t.elapsed() < Duration::from_millis(500),
            "healthz took {:?}",
            t.elapsed()
        );
    }
    for (kind, mut s) in held {
        let got = read_to_close(&mut s, Duration::from_secs(4)).await;
        let got = got.unwrap_or_else(|| {
            panic!(
                "connection of kind {kind} still open after {:?}",
                start.elapsed()
            )
        });
        if kind == 3 {
            // A trickled body: answered 408 in the error shape, then closed.
            let (status, v) = parse(&got);
            assert_eq!(status, 408, "{}", String::from_utf8_lossy(&got));
            assert_eq!(v["error"]["code"], "body_timeout");
        }
    }
    assert!(start.elapsed() < Duration::from_secs(4));
}

#[tokio::test]
async fn past_the_connection_cap_a_connection_gets_503_in_the_error_shape() {
    let app = spawn_with(ServerConfig {
        max_connections: 4,
        max_connections_per_peer: 4,
        header_timeout_secs: 5.0,
        ..config()
    })
    .await;
    let mut idle = Vec::new();
    for _ in 0..4 {
        idle.push(connect(&app.base).await);
    }
    // Let the server take the four before the fifth arrives.
    tokio::time::sleep(Duration::from_millis(100)).await;
    let mut fifth = connect(&app.base).await;
    let _ = fifth
        .write_all(b"GET /v1/renders/x HTTP/1.1\r\nHost: x\r\n\r\n")
        .await;
    let got = read_to_close(&mut fifth, Duration::from_secs(2))
        .await
        .expect("answered and closed");
    let (status, v) = parse(&got);
    assert_eq!(status, 503, "{}", String::from_utf8_lossy(&got));
    assert_eq!(v["error"]["code"], "too_many_connections");
    assert!(
        String::from_utf8_lossy(&got)
            .to_ascii_lowercase()
            .contains("retry-after: 1")
    );
    // A liveness probe is still answered past the cap, its connection closed after it.
    let mut probe = connect(&app.base).await;
    let _ = probe
        .write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
        .await;
    let got = read_to_close(&mut probe, Duration::from_secs(3))
        .await
        .expect("answered and closed");
    assert_eq!(parse(&got).0, 200, "{}", String::from_utf8_lossy(&got));
    drop(idle);
    // Once they are gone the server takes connections again.
    tokio::time::sleep(Duration::from_millis(100)).await;
    let r = app.client.get(app.url("/healthz")).send().await.unwrap();
    assert_eq!(r.status(), 200);
    let m = app.metrics_text().await;
    assert!(m.contains("raytree_connections_refused_total 2"), "{m}");
}

/// One address cannot hold every connection: past its own cap it is refused while others
/// are still taken.
#[tokio::test]
async fn one_address_is_held_to_its_share_of_the_connections() {
    let app = spawn_with(ServerConfig {
        max_connections: 8,
        max_connections_per_peer: 2,
        header_timeout_secs: 5.0,
        ..config()
    })
    .await;
    let idle = [connect(&app.base).await, connect(&app.base).await];
    tokio::time::sleep(Duration::from_millis(100)).await;
    let mut third = connect(&app.base).await;
    let _ = third
        .write_all(b"GET /v1/renders/x HTTP/1.1\r\nHost: x\r\n\r\n")
        .await;
    let got = read_to_close(&mut third, Duration::from_secs(3))
        .await
        .expect("answered and closed");
    let (status, v) = parse(&got);
    assert_eq!(status, 503, "{}", String::from_utf8_lossy(&got));
    assert!(
        v["error"]["message"]
            .as_str()
            .unwrap()
            .contains("this address"),
        "{v}"
    );
    drop(idle);
    tokio::time::sleep(Duration::from_millis(100)).await;
    let r = app.client.get(app.url("/healthz")).send().await.unwrap();
    assert_eq!(r.status(), 200);
}

#[tokio::test]
async fn malformed_and_oversized_request_heads_get_the_error_shape() {
    let app = spawn_with(tight()).await;
    let long_target = format!("GET /{} HTTP/1.1\r\nHost: x\r\n\r\n", "a".repeat(2000));
    let big_head = format!(
        "GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: {}\r\n\r\n",
        "b".repeat(20000)
    );
    for (req, want, code) in [
        (
            "\u{16}\u{3}\u{1}\u{2}garbage\r\n\r\n".to_string(),
            400,
            "bad_request",
        ),
        (
            "GET /healthz HTTP/9.9\r\n\r\n".to_string(),
            400,
            "bad_request",
        ),
        (long_target, 414, "uri_too_long"),
        (big_head, 431, "header_too_large"),
        // What hyper would hang on (a bare LF) or refuse with an empty body.
        (
            "GET /healthz HTTP/1.1\nHost: x\n\n".to_string(),
            400,
            "bad_request",
        ),
        (
            "GET /healthz HTTP/1.1\r\nHost: x\r\nX: a\u{0}b\r\n\r\n".to_string(),
            400,
            "bad_request",
        ),
        (
            "GET /healthz HTTP/1.1\r\nHost: x\r\nContent-Length: 1\r\nContent-Length: 2\r\n\r\n"
                .to_string(),
            400,
            "bad_request",
        ),
        (
            "POST /v1/validate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n\
             Content-Length: 5\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n"
                .to_string(),
            400,
            "bad_request",
        ),
        (
            format!(
                "GET /healthz HTTP/1.1\r\nHost: x\r\n{}\r\n",
                (0..120)
                    .map(|i| format!("X-{i}: v\r\n"))
                    .collect::<String>()
            ),
            431,
            "header_too_large",
        ),
    ] {
        // Alone; after a request answered on the same kept-alive connection (its body
        // chunked, so the head after it is found by its framing); and sent with it at once.
        let good = format!(
            "POST /v1/validate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n\
             Transfer-Encoding: chunked\r\n\r\n{:x}\r\n{}\r\n0\r\n\r\n",
            tiny_scene().to_string().len(),
            tiny_scene()
        );
        let mut s = connect(&app.base).await;
        s.write_all(good.as_bytes()).await.unwrap();
        let first = read_response(&mut s).await;
        assert_eq!(parse(&first).0, 200, "{}", String::from_utf8_lossy(&first));
        s.write_all(req.as_bytes()).await.unwrap();
        let after = read_to_close(&mut s, Duration::from_secs(3))
            .await
            .expect("answered");
        let mut s = connect(&app.base).await;
        s.write_all(format!("{good}{good}{req}").as_bytes())
            .await
            .unwrap();
        let both = read_to_close(&mut s, Duration::from_secs(3))
            .await
            .expect("answered");
        let text = String::from_utf8_lossy(&both);
        assert_eq!(text.matches("HTTP/1.1 200 OK").count(), 2, "{text}");
        let refused = &both[text.rfind("HTTP/1.1 ").unwrap_or(0)..];
        let mut s = connect(&app.base).await;
        s.write_all(req.as_bytes()).await.unwrap();
        let alone = read_to_close(&mut s, Duration::from_secs(3))
            .await
            .expect("answered");
        for got in [&alone[..], &after, refused] {
            let (status, v) = parse(got);
            assert_eq!(status, want, "{}", String::from_utf8_lossy(got));
            assert_eq!(v["error"]["code"], code, "{}", String::from_utf8_lossy(got));
            assert!(
                v["error"]["message"]
                    .as_str()
                    .is_some_and(|m| !m.is_empty())
            );
        }
    }
}

/// One response with a `content-length`, read whole, the connection left open.
async fn read_response(s: &mut TcpStream) -> Vec<u8> {
    let mut out = Vec::new();
    let mut buf = [0u8; 4096];
    loop {
        let n = tokio::time::timeout(Duration::from_secs(3), s.read(&mut buf))
            .await
            .expect("a response in time")
            .expect("read");
        assert!(n > 0, "closed before a whole response");
        out.extend_from_slice(&buf[..n]);
        let text = String::from_utf8_lossy(&out);
        if let Some(end) = text.find("\r\n\r\n") {
            let length: usize = text[..end]
                .lines()
                .find_map(|l| {
                    l.to_ascii_lowercase()
                        .strip_prefix("content-length: ")?
                        .parse()
                        .ok()
                })
                .expect("a content-length");
            if out.len() >= end + 4 + length {
                return out;
            }
        }
    }
}

#[tokio::test]
async fn bodies_need_a_json_content_type_and_may_be_gzipped() {
    use std::io::Write;
    let app = spawn_with(config()).await;
    let body = tiny_scene().to_string();
    let r = app
        .client
        .post(app.url("/v1/renders"))
        .body(body.clone())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 415, "no Content-Type");
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["error"]["code"], "unsupported_media_type");
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    gz.write_all(body.as_bytes()).unwrap();
    let r = app
        .client
        .post(app.url("/v1/renders"))
        .header("content-type", "application/json")
        .header("content-encoding", "gzip")
        .body(gz.finish().unwrap())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 202, "{}", r.text().await.unwrap());
    let r = app
        .client
        .post(app.url("/v1/renders"))
        .header("content-type", "application/json")
        .header("content-encoding", "br")
        .body(body.clone())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 415);
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["error"]["code"], "unsupported_media_type");
    let r = app
        .client
        .post(app.url("/v1/renders?wait="))
        .header("content-type", "application/json")
        .body(body)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 400, "an empty wait is not a yes");
}

/// A multipart body is read as it arrives, part by part: its faults of size and pace are
/// still answered as themselves (413, 408), not as a multipart that does not read.
#[tokio::test]
async fn a_multipart_body_is_held_to_the_body_limits_as_it_streams() {
    let app = spawn_with(ServerConfig {
        max_body_bytes: 4000,
        ..tight()
    })
    .await;
    let scene = tiny_scene().to_string();
    let part = |name: &str, data: &str| {
        format!(
            "--b\r\nContent-Disposition: form-data; name=\"{name}\"; filename=\"{name}\"\r\n\r\n{data}\r\n"
        )
    };
    // Chunked, so no declared length gives it away before it is read.
    let body = part("scene", &scene) + &part("big.ply", &"x".repeat(8000)) + "--b--\r\n";
    let mut s = connect(&app.base).await;
    let head = "POST /v1/renders HTTP/1.1\r\nHost: x\r\nContent-Type: multipart/form-data; boundary=b\r\nTransfer-Encoding: chunked\r\n\r\n";
    s.write_all(head.as_bytes()).await.unwrap();
    for piece in body.as_bytes().chunks(1000) {
        let chunk = [format!("{:x}\r\n", piece.len()).as_bytes(), piece, b"\r\n"].concat();
        if s.write_all(&chunk).await.is_err() {
            break;
        }
    }
    let _ = s.write_all(b"0\r\n\r\n").await;
    let got = read_to_close(&mut s, Duration::from_secs(4)).await.unwrap();
    let (status, v) = parse(&got);
    assert_eq!(status, 413, "{}", String::from_utf8_lossy(&got));
    assert_eq!(v["error"]["code"], "body_too_large");

    // Its scene part sent, then the rest trickled: cut off in time with 408.
    let start = Instant::now();
    let mut s = connect(&app.base).await;
    let first = part("scene", &scene);
    let head = format!(
        "POST /v1/renders HTTP/1.1\r\nHost: x\r\nContent-Type: multipart/form-data; boundary=b\r\nContent-Length: 3900\r\n\r\n{first}"
    );
    s.write_all(head.as_bytes()).await.unwrap();
    let got = read_to_close(&mut s, Duration::from_secs(4)).await.unwrap();
    let (status, v) = parse(&got);
    assert_eq!(status, 408, "{}", String::from_utf8_lossy(&got));
    assert_eq!(v["error"]["code"], "body_timeout");
    assert!(start.elapsed() < Duration::from_secs(4));
}

/// A bad head sent right behind a request whose answer takes a while (a render waited for):
/// the answer comes whole first, then the refusal, then the close.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_refused_head_behind_a_slow_answer_waits_for_it() {
    let app = spawn_with(tight()).await;
    let mut scene = tiny_scene();
    scene["render"] = serde_json::json!({"samples": 16});
    let body = scene.to_string();
    let req = format!(
        "POST /v1/renders?wait=true HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n\
         Content-Length: {}\r\n\r\n{body}GET /healthz HTTP/1.1\r\nX: a\0b\r\n\r\n",
        body.len()
    );
    let mut s = connect(&app.base).await;
    s.write_all(req.as_bytes()).await.unwrap();
    let got = read_to_close(&mut s, Duration::from_secs(10))
        .await
        .expect("answered and closed");
    let head_end = got
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a head");
    let head = String::from_utf8_lossy(&got[..head_end]).to_ascii_lowercase();
    assert!(head.starts_with("http/1.1 200"), "{head}");
    assert!(head.contains("content-type: image/png"), "{head}");
    let length: usize = head
        .lines()
        .find_map(|l| l.strip_prefix("content-length: ")?.parse().ok())
        .expect("a content-length");
    let png = &got[head_end + 4..head_end + 4 + length];
    assert!(png.starts_with(b"\x89PNG"), "the PNG whole");
    let (status, v) = parse(&got[head_end + 4 + length..]);
    assert_eq!(status, 400);
    assert_eq!(v["error"]["code"], "bad_request");
}
