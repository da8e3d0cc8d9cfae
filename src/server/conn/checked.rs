//! The connection's stream as hyper reads it: every request head on it held back until it is
//! whole and judged (`head::judge`), bodies passed through as their framing says. A head
//! that fails is never shown to hyper, which would refuse it with an empty body: once the
//! requests before it are answered whole (`answers`), hyper reads the end of the stream
//! there, and as it closes the connection the refusal is written in the service's error
//! shape. (Shown the end sooner, hyper would drop a response still being written.)

use super::answers::Answers;
use super::head::{self, Framing, Head};
use super::{ConnLimits, ConnStats, head_refusal};
use axum::http::StatusCode;
use std::future::Future;
use std::io;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::task::{Context, Poll, Waker, ready};
use std::time::Duration;
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::TcpStream;

/// How long a refused connection reads what the client still sends after the refusal:
/// closing with unread data would reset the connection before the client reads the answer.
const LINGER: Duration = Duration::from_millis(200);

pub(super) struct Checked {
    inner: TcpStream,
    limits: ConnLimits,
    stats: Arc<ConnStats>,
    /// Read from the socket, not yet judged.
    unread: Vec<u8>,
    /// Judged, for hyper; `passed` of it already given.
    ready: Vec<u8>,
    passed: usize,
    framing: Framing,
    /// The socket's end was read.
    eof: bool,
    refusal: Option<Refusal>,
    /// The requests passed to hyper, and how far their answers are written.
    answers: Answers,
    /// hyper's read, waiting (after a refusal) for the answers before it to be written.
    waiting: Option<Waker>,
}

struct Refusal {
    response: Vec<u8>,
    written: usize,
    /// Set once the response is written and the writing side shut.
    linger: Option<Pin<Box<tokio::time::Sleep>>>,
}

impl Checked {
    /// `read` is what was read of the connection already: its first head, judged and
    /// passed, and what came with it.
    pub(super) fn new(
        inner: TcpStream,
        read: Vec<u8>,
        limits: ConnLimits,
        stats: Arc<ConnStats>,
    ) -> Checked {
        let mut c = Checked {
            inner,
            limits,
            stats,
            unread: read,
            ready: Vec::new(),
            passed: 0,
            framing: Framing::Head,
            eof: false,
            refusal: None,
            answers: Answers::default(),
            waiting: None,
        };
        c.judge();
        c
    }

    /// Move what may pass from `unread` to `ready`; stop at a head still coming, or refuse.
    fn judge(&mut self) {
        let mut at = 0;
        while at < self.unread.len() && self.refusal.is_none() {
            let rest = &self.unread[at..];
            let step = match self.framing {
                Framing::Head => {
                    let blank = head::leading_empty_lines(rest);
                    if blank > 0 {
                        // Dropped, not passed: hyper need not see them.
                        at += blank;
                        continue;
                    }
                    match head::judge(rest, &self.limits) {
                        Ok(step) => step,
                        Err(Head::Bad(status, message)) => {
                            self.refuse(status, &message);
                            break;
                        }
                        Err(Head::Closed) => None,
                    }
                }
                Framing::Length(n) => {
                    let k = (rest.len() as u64).min(n);
                    Some((k as usize, self.framing.after(k)))
                }
                Framing::Chunked(c) => head::step_chunked(c, rest),
                Framing::Opaque => Some((rest.len(), Framing::Opaque)),
            };
            let Some((n, next)) = step else { break };
            if self.framing == Framing::Head {
                self.answers.asked(rest.starts_with(b"HEAD "));
            }
            self.ready.extend_from_slice(&rest[..n]);
            at += n;
            self.framing = next;
        }
        if self.refusal.is_some() {
            // Nothing after a refused head is read.
            self.unread.clear();
        } else {
            self.unread.drain(..at);
        }
    }

    fn refuse(&mut self, status: StatusCode, message: &str) {
        self.stats.bad_heads.fetch_add(1, Ordering::Relaxed);
        self.refusal = Some(Refusal {
            response: head_refusal(status, message),
            written: 0,
            linger: None,
        });
    }

    /// The first `n` bytes of `bufs` were written: followed, and a read waiting on their
    /// answers woken once they are whole.
    fn written(&mut self, bufs: &[io::IoSlice<'_>], mut n: usize) {
        for b in bufs {
            let k = b.len().min(n);
            self.answers.wrote(&b[..k]);
            n -= k;
            if n == 0 {
                break;
            }
        }
        if self.answers.all_answered()
            && let Some(w) = self.waiting.take()
        {
            w.wake();
        }
    }

    /// How many bytes may go from the socket straight to hyper, unjudged: the rest of a body
    /// of known length, once nothing is waiting before it.
    fn straight(&self) -> Option<u64> {
        if !self.unread.is_empty() || self.passed < self.ready.len() {
            return None;
        }
        match self.framing {
            Framing::Opaque => Some(u64::MAX),
            f => f.counted(),
        }
    }
}

impl AsyncRead for Checked {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        let this = &mut *self;
        if buf.remaining() == 0 {
            return Poll::Ready(Ok(()));
        }
        loop {
            if this.passed < this.ready.len() {
                let n = (this.ready.len() - this.passed).min(buf.remaining());
                buf.put_slice(&this.ready[this.passed..this.passed + n]);
                this.passed += n;
                if this.passed == this.ready.len() {
                    this.ready.clear();
                    this.passed = 0;
                }
                return Poll::Ready(Ok(()));
            }
            if this.eof {
                return Poll::Ready(Ok(()));
            }
            // A refused head is the end of the stream for hyper, once the requests before it
            // are answered.
            if this.refusal.is_some() {
                if this.answers.all_answered() {
                    return Poll::Ready(Ok(()));
                }
                this.waiting = Some(cx.waker().clone());
                return Poll::Pending;
            }
            // Not zeroed on every read: `ReadBuf` tracks what the socket filled.
            let mut chunk = [std::mem::MaybeUninit::<u8>::uninit(); 16384];
            if let Some(n) = this.straight() {
                let room = buf.remaining().min(usize::try_from(n).unwrap_or(usize::MAX));
                let mut raw = ReadBuf::uninit(&mut chunk[..room.min(16384)]);
                ready!(Pin::new(&mut this.inner).poll_read(cx, &mut raw))?;
                let got = raw.filled().len();
                buf.put_slice(raw.filled());
                if got == 0 {
                    this.eof = true;
                }
                this.framing = this.framing.after(got as u64);
                return Poll::Ready(Ok(()));
            }
            let mut raw = ReadBuf::uninit(&mut chunk);
            ready!(Pin::new(&mut this.inner).poll_read(cx, &mut raw))?;
            if raw.filled().is_empty() {
                this.eof = true;
                continue;
            }
            this.unread.extend_from_slice(raw.filled());
            this.judge();
        }
    }
}

impl AsyncWrite for Checked {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let n = ready!(Pin::new(&mut self.inner).poll_write(cx, buf))?;
        self.written(&[io::IoSlice::new(&buf[..n])], n);
        Poll::Ready(Ok(n))
    }
    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_flush(cx)
    }
    /// hyper closing the connection: a refusal is written first, and read past for a moment.
    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        let this = &mut *self;
        let Some(r) = this.refusal.as_mut() else {
            return Pin::new(&mut this.inner).poll_shutdown(cx);
        };
        while r.written < r.response.len() {
            let n = ready!(Pin::new(&mut this.inner).poll_write(cx, &r.response[r.written..]))?;
            if n == 0 {
                return Poll::Ready(Err(io::ErrorKind::WriteZero.into()));
            }
            r.written += n;
        }
        if r.linger.is_none() {
            ready!(Pin::new(&mut this.inner).poll_shutdown(cx))?;
            r.linger = Some(Box::pin(tokio::time::sleep(LINGER)));
        }
        let mut sink = [0u8; 4096];
        loop {
            let mut raw = ReadBuf::new(&mut sink);
            match Pin::new(&mut this.inner).poll_read(cx, &mut raw) {
                Poll::Ready(Ok(())) if !raw.filled().is_empty() => continue,
                Poll::Ready(_) => return Poll::Ready(Ok(())),
                Poll::Pending => break,
            }
        }
        match r.linger.as_mut() {
            Some(sleep) => sleep.as_mut().poll(cx).map(Ok),
            None => Poll::Ready(Ok(())),
        }
    }
    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let n = ready!(Pin::new(&mut self.inner).poll_write_vectored(cx, bufs))?;
        self.written(bufs, n);
        Poll::Ready(Ok(n))
    }
    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }
}
