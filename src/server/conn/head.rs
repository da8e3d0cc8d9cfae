//! A request head judged before hyper sees it: whole, within its limits, and free of what
//! hyper would refuse with an empty body; and how the body after it is framed, so the next
//! head on the connection can be found and judged in turn.

use super::ConnLimits;
use axum::http::StatusCode;

/// Why a head is not passed on.
pub(super) enum Head {
    Closed,
    Bad(StatusCode, String),
}

/// What follows the bytes passed so far: a head, or so much of a body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Framing {
    Head,
    /// This many bytes of a `Content-Length` body left.
    Length(u64),
    Chunked(Chunk),
    /// Past what is understood here (a chunk size line that does not parse): the rest of
    /// the connection goes to hyper as it comes, for hyper to refuse.
    Opaque,
}

impl Framing {
    /// The bytes of a counted run left here: the rest of a `Content-Length` body or of a
    /// chunk's data; None elsewhere.
    pub(super) fn counted(self) -> Option<u64> {
        match self {
            Framing::Length(n) | Framing::Chunked(Chunk::Data(n)) => Some(n),
            _ => None,
        }
    }

    /// The framing once `k` bytes (at most `counted()`) of a counted run have passed: the
    /// run's end is a head after a body, the CRLF after a chunk's data.
    pub(super) fn after(self, k: u64) -> Framing {
        match self {
            Framing::Length(n) if k >= n => Framing::Head,
            Framing::Length(n) => Framing::Length(n - k),
            Framing::Chunked(Chunk::Data(n)) if k >= n => Framing::Chunked(Chunk::DataEnd),
            Framing::Chunked(Chunk::Data(n)) => Framing::Chunked(Chunk::Data(n - k)),
            other => other,
        }
    }
}

/// Where a chunked body is (RFC 9112 §7.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Chunk {
    /// A `size[;ext]` line next.
    Size,
    /// This many bytes of a chunk's data left.
    Data(u64),
    /// The CRLF after a chunk's data.
    DataEnd,
    /// Trailer lines, up to the empty line that ends the message.
    Trailer,
}

/// The longest chunk size or trailer line followed here; a longer one is left to hyper.
const MAX_CHUNK_LINE: usize = 4096;

/// Where the head at the start of `buf` ends and how its body is framed, once the head is
/// whole and passes; `None` while it is still coming.
pub(super) fn judge(buf: &[u8], limits: &ConnLimits) -> Result<Option<(usize, Framing)>, Head> {
    let too_large = || {
        Head::Bad(
            StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
            format!(
                "the request head is larger than the limit of {} bytes",
                limits.max_head_bytes
            ),
        )
    };
    let head_end = find(buf, b"\r\n\r\n");
    if bare_lf(&buf[..head_end.map_or(buf.len(), |e| e + 4)]) {
        // Left to hyper, such a head waits for a CRLF that never comes, to the timeout.
        return Err(Head::Bad(
            StatusCode::BAD_REQUEST,
            "a line of the request head ends in a bare LF: lines end in CRLF (RFC 9112 §2.2)"
                .into(),
        ));
    }
    if let Some(line_end) = find(buf, b"\r\n") {
        check_request_line(&buf[..line_end], limits)?;
        if let Some(end) = head_end {
            if end + 4 > limits.max_head_bytes {
                return Err(too_large());
            }
            let framing = check_fields(&buf[..end + 4])?;
            return Ok(Some((end + 4, framing)));
        }
    } else if buf.len() > limits.max_target_bytes + 64 {
        // The request line alone is past any valid one's length.
        return Err(Head::Bad(
            StatusCode::URI_TOO_LONG,
            format!(
                "the request target is longer than the limit of {} bytes",
                limits.max_target_bytes
            ),
        ));
    }
    if buf.len() > limits.max_head_bytes {
        return Err(too_large());
    }
    Ok(None)
}

/// The empty lines a client may send before a request line (RFC 9112 §2.2: a server
/// ignores at least one), as a count of bytes.
pub(super) fn leading_empty_lines(buf: &[u8]) -> usize {
    let mut n = 0;
    while buf[n..].starts_with(b"\r\n") {
        n += 2;
    }
    n
}

/// Step a chunked body over the start of `buf`: how many bytes of it may pass, and the
/// framing after them; `None` when more bytes are needed to say.
pub(super) fn step_chunked(chunk: Chunk, buf: &[u8]) -> Option<(usize, Framing)> {
    match chunk {
        Chunk::Data(n) => {
            let k = (buf.len() as u64).min(n);
            (k > 0).then(|| (k as usize, Framing::Chunked(chunk).after(k)))
        }
        Chunk::DataEnd => {
            if buf.starts_with(b"\r\n") {
                Some((2, Framing::Chunked(Chunk::Size)))
            } else if buf.is_empty() || buf == b"\r" {
                None
            } else {
                Some((0, Framing::Opaque))
            }
        }
        Chunk::Size | Chunk::Trailer => {
            let Some(end) = find(buf, b"\r\n") else {
                return (buf.len() > MAX_CHUNK_LINE).then_some((0, Framing::Opaque));
            };
            let line = &buf[..end];
            let next = match chunk {
                Chunk::Trailer if line.is_empty() => Framing::Head,
                Chunk::Trailer => Framing::Chunked(Chunk::Trailer),
                _ => match chunk_size(line) {
                    Some(0) => Framing::Chunked(Chunk::Trailer),
                    Some(n) => Framing::Chunked(Chunk::Data(n)),
                    None => return Some((0, Framing::Opaque)),
                },
            };
            Some((end + 2, next))
        }
    }
}

/// The size of a `chunk-size [chunk-ext]` line, in hex.
fn chunk_size(line: &[u8]) -> Option<u64> {
    let digits = line
        .iter()
        .position(|b| !b.is_ascii_hexdigit())
        .unwrap_or(line.len());
    if digits == 0 || digits > 16 {
        return None;
    }
    let rest = &line[digits..];
    let rest_ok = rest.is_empty() || matches!(rest[0], b';' | b' ' | b'\t');
    let text = std::str::from_utf8(&line[..digits]).ok()?;
    rest_ok.then(|| u64::from_str_radix(text, 16).ok())?
}

/// An LF not preceded by CR.
fn bare_lf(head: &[u8]) -> bool {
    head.iter()
        .enumerate()
        .any(|(i, &b)| b == b'\n' && (i == 0 || head[i - 1] != b'\r'))
}

/// The header fields hyper would refuse with an empty body, refused here in the error shape:
/// one that does not parse (a NUL in a value), more than hyper's 100, two different
/// `Content-Length`s, or `Content-Length` beside `Transfer-Encoding` (RFC 9112 §6.3: a
/// request smuggling vector, refused rather than served on a kept-alive connection); and the
/// body's framing.
fn check_fields(head: &[u8]) -> Result<Framing, Head> {
    const MAX_FIELDS: usize = 100;
    let bad = |m: String| Head::Bad(StatusCode::BAD_REQUEST, m);
    let mut fields = [httparse::EMPTY_HEADER; MAX_FIELDS];
    let mut req = httparse::Request::new(&mut fields);
    match req.parse(head) {
        Ok(_) => {}
        Err(httparse::Error::TooManyHeaders) => {
            return Err(Head::Bad(
                StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
                format!("the request has more than {MAX_FIELDS} header fields"),
            ));
        }
        Err(e) => return Err(bad(format!("the request head does not parse: {e}"))),
    }
    let mut length: Option<&[u8]> = None;
    let mut last_coding: Option<&[u8]> = None;
    for f in req.headers.iter() {
        if f.name.eq_ignore_ascii_case("content-length") {
            if length.is_some_and(|l| l != f.value) {
                return Err(bad("two different Content-Length values".into()));
            }
            length = Some(f.value);
        } else if f.name.eq_ignore_ascii_case("transfer-encoding") {
            last_coding = f.value.rsplit(|&b| b == b',').next().or(last_coding);
        }
    }
    match (length, last_coding) {
        (Some(_), Some(_)) => Err(bad(
            "Content-Length together with Transfer-Encoding: send one or the other \
             (RFC 9112 §6.3)"
                .into(),
        )),
        (None, Some(coding)) if coding.trim_ascii().eq_ignore_ascii_case(b"chunked") => {
            Ok(Framing::Chunked(Chunk::Size))
        }
        (None, Some(_)) => Err(bad(
            "the request's Transfer-Encoding does not end in chunked, so its length is \
             unknown (RFC 9112 §6.3)"
                .into(),
        )),
        (Some(l), None) => match std::str::from_utf8(l.trim_ascii()).ok() {
            Some(t) if !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit()) => t
                .parse()
                .map(|n| if n == 0 { Framing::Head } else { Framing::Length(n) })
                .map_err(|_| bad("Content-Length is too large a number".into())),
            _ => Err(bad("Content-Length is not a number".into())),
        },
        (None, None) => Ok(Framing::Head),
    }
}

pub(super) fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

/// `METHOD SP target SP HTTP/1.x`, the method a token, the target within the limit.
fn check_request_line(line: &[u8], limits: &ConnLimits) -> Result<(), Head> {
    let bad = |why: &str| {
        Head::Bad(
            StatusCode::BAD_REQUEST,
            format!("malformed request line: {why}"),
        )
    };
    let mut parts = line.split(|&b| b == b' ');
    let (Some(method), Some(target), Some(version), None) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return Err(bad("expected METHOD TARGET HTTP/1.1"));
    };
    let token = |b: &u8| b.is_ascii_alphanumeric() || b"!#$%&'*+-.^_`|~".contains(b);
    if method.is_empty() || !method.iter().all(token) {
        return Err(bad("the method is not a token"));
    }
    if target.is_empty() || target.iter().any(|b| b.is_ascii_control() || *b >= 0x7f) {
        return Err(bad("the target is empty or has control characters"));
    }
    if target.len() > limits.max_target_bytes {
        return Err(Head::Bad(
            StatusCode::URI_TOO_LONG,
            format!(
                "the request target is {} bytes, longer than the limit of {}",
                target.len(),
                limits.max_target_bytes
            ),
        ));
    }
    if version != b"HTTP/1.1" && version != b"HTTP/1.0" {
        return Err(bad("the version is not HTTP/1.0 or HTTP/1.1"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    fn limits() -> ConnLimits {
        ConnLimits {
            header_timeout: Duration::from_secs(1),
            max_head_bytes: 1024,
            max_target_bytes: 64,
            max_connections: 4,
            max_connections_per_peer: 4,
        }
    }

    fn status(line: &str) -> Option<StatusCode> {
        match check_request_line(line.as_bytes(), &limits()) {
            Ok(()) => None,
            Err(Head::Bad(s, _)) => Some(s),
            Err(Head::Closed) => Some(StatusCode::IM_A_TEAPOT),
        }
    }

    #[test]
    fn request_lines_are_checked_before_hyper_sees_them() {
        assert_eq!(status("GET /healthz HTTP/1.1"), None);
        assert_eq!(status("POST /v1/renders?wait=true HTTP/1.0"), None);
        assert_eq!(status("GET /healthz"), Some(StatusCode::BAD_REQUEST));
        assert_eq!(status("G(T / HTTP/1.1"), Some(StatusCode::BAD_REQUEST));
        assert_eq!(status("GET / HTTP/2.0"), Some(StatusCode::BAD_REQUEST));
        assert_eq!(
            status("\u{16}\u{3}\u{1} x y"),
            Some(StatusCode::BAD_REQUEST)
        );
        assert_eq!(
            status(&format!("GET /{} HTTP/1.1", "a".repeat(100))),
            Some(StatusCode::URI_TOO_LONG)
        );
    }

    fn framing(head: &str) -> Result<Option<(usize, Framing)>, StatusCode> {
        judge(head.as_bytes(), &limits()).map_err(|e| match e {
            Head::Bad(s, _) => s,
            Head::Closed => StatusCode::IM_A_TEAPOT,
        })
    }

    #[test]
    fn a_head_tells_how_its_body_is_framed() {
        let get = "GET / HTTP/1.1\r\nHost: x\r\n\r\n";
        assert_eq!(framing(get), Ok(Some((get.len(), Framing::Head))));
        assert_eq!(framing(&get[..get.len() - 2]), Ok(None));
        let post = "POST / HTTP/1.1\r\nContent-Length: 12\r\n\r\nbody";
        assert_eq!(framing(post), Ok(Some((post.len() - 4, Framing::Length(12)))));
        let chunked = "POST / HTTP/1.1\r\nTransfer-Encoding: gzip, chunked\r\n\r\n";
        assert_eq!(
            framing(chunked),
            Ok(Some((chunked.len(), Framing::Chunked(Chunk::Size))))
        );
        for bad in [
            "POST / HTTP/1.1\r\nTransfer-Encoding: gzip\r\n\r\n",
            "POST / HTTP/1.1\r\nContent-Length: 1\r\nTransfer-Encoding: chunked\r\n\r\n",
            "POST / HTTP/1.1\r\nContent-Length: 1\r\nContent-Length: 2\r\n\r\n",
            "POST / HTTP/1.1\r\nContent-Length: -1\r\n\r\n",
            "POST / HTTP/1.1\r\nContent-Length: 99999999999999999999999\r\n\r\n",
            "GET / HTTP/1.1\r\nX: a\0b\r\n\r\n",
            "GET / HTTP/1.1\nHost: x\r\n\r\n",
        ] {
            assert_eq!(framing(bad), Err(StatusCode::BAD_REQUEST), "{bad:?}");
        }
    }

    /// Every byte of a chunked body passes, and the framing comes back to a head after its
    /// trailer, however the bytes are split.
    #[test]
    fn a_chunked_body_is_followed_to_its_end() {
        let body = b"4;ext=1\r\nwiki\r\n5\r\npedia\r\n0\r\nTrailer: x\r\n\r\nGET";
        for split in 1..body.len() {
            let mut framing = Framing::Chunked(Chunk::Size);
            let mut passed = 0;
            // The bytes arrive `split` at a time.
            for seen in (split..body.len() + split).step_by(split) {
                let seen = seen.min(body.len());
                while let Framing::Chunked(c) = framing
                    && let Some((n, next)) = step_chunked(c, &body[passed..seen])
                {
                    passed += n;
                    framing = next;
                }
            }
            assert_eq!(framing, Framing::Head, "split {split}");
            assert_eq!(&body[passed..], b"GET", "split {split}");
        }
        assert_eq!(
            step_chunked(Chunk::Size, b"zz\r\n"),
            Some((0, Framing::Opaque))
        );
        assert_eq!(
            step_chunked(Chunk::DataEnd, b"xy"),
            Some((0, Framing::Opaque))
        );
        assert_eq!(step_chunked(Chunk::DataEnd, b"\r"), None);
    }
}
