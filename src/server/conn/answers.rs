//! The responses hyper writes on a connection, followed to their ends by their framing:
//! whether every request passed to hyper has been answered whole. A refused head waits for
//! that (`checked`) before hyper is shown the end of the stream, which, mid-response, would
//! have it drop the response.

use super::head::{self, Chunk, Framing};
use std::collections::VecDeque;

/// The longest response head followed; a longer one ends the following (`Lost`).
const MAX_HEAD: usize = 64 << 10;

#[derive(Default)]
pub(super) struct Answers {
    /// A request passed to hyper and not yet answered whole: whether it was a HEAD (its
    /// answer has no body).
    waiting: VecDeque<bool>,
    at: Out,
    /// A response head, or a chunk's size or trailer line, still being written.
    partial: Vec<u8>,
}

#[derive(Clone, Copy, Default, PartialEq, Debug)]
enum Out {
    #[default]
    Head,
    Body(Framing),
    /// Past what is followed here (a body until the connection closes, a head too long):
    /// no answer is known to end from here on.
    Lost,
}

impl Answers {
    /// A request head passed to hyper.
    pub(super) fn asked(&mut self, head_request: bool) {
        self.waiting.push_back(head_request);
    }

    /// Every request passed has been answered whole; or the following was lost, and then
    /// nothing is waited for (the end is shown at once, as before there was following).
    pub(super) fn all_answered(&self) -> bool {
        self.waiting.is_empty() || self.at == Out::Lost
    }

    /// `bytes` were written to the client, after those before.
    pub(super) fn wrote(&mut self, mut bytes: &[u8]) {
        while !bytes.is_empty() {
            match self.at {
                Out::Lost => return,
                Out::Head => {
                    let before = self.partial.len();
                    self.partial.extend_from_slice(bytes);
                    let Some(end) = head::find(&self.partial, b"\r\n\r\n") else {
                        if self.partial.len() > MAX_HEAD {
                            self.at = Out::Lost;
                        }
                        return;
                    };
                    bytes = &bytes[end + 4 - before..];
                    self.at = self.after_head(end + 4);
                    self.partial.clear();
                }
                Out::Body(f) if let Some(n) = f.counted() => {
                    let k = (bytes.len() as u64).min(n);
                    bytes = &bytes[k as usize..];
                    self.at = match f.after(k) {
                        Framing::Head => self.answered(),
                        next => Out::Body(next),
                    };
                }
                Out::Body(Framing::Chunked(c)) => {
                    // A size line, a data end or a trailer line: taken whole, so gathered
                    // first where a write splits it.
                    let before = self.partial.len();
                    self.partial.extend_from_slice(bytes);
                    match head::step_chunked(c, &self.partial) {
                        None => return,
                        Some((_, Framing::Opaque)) => {
                            self.at = Out::Lost;
                            return;
                        }
                        Some((n, next)) => {
                            bytes = &bytes[n.saturating_sub(before).min(bytes.len())..];
                            self.partial.clear();
                            self.at = match next {
                                Framing::Head => self.answered(),
                                other => Out::Body(other),
                            };
                        }
                    }
                }
                Out::Body(_) => self.at = Out::Lost,
            }
        }
    }

    /// What follows the response head `self.partial[..end]`.
    fn after_head(&mut self, end: usize) -> Out {
        let mut fields = [httparse::EMPTY_HEADER; 64];
        let mut r = httparse::Response::new(&mut fields);
        let Ok(httparse::Status::Complete(_)) = r.parse(&self.partial[..end]) else {
            return Out::Lost;
        };
        let code = r.code.unwrap_or(0);
        if (100..200).contains(&code) {
            // An interim answer (100 Continue): the final one is still to come.
            return Out::Head;
        }
        let bodiless = self.waiting.front().copied().unwrap_or(false) || code == 204 || code == 304;
        let field = |name: &str| {
            r.headers
                .iter()
                .find(|h| h.name.eq_ignore_ascii_case(name))
                .map(|h| h.value)
        };
        let chunked = field("transfer-encoding")
            .is_some_and(|v| v.trim_ascii().eq_ignore_ascii_case(b"chunked"));
        let length = field("content-length")
            .and_then(|v| std::str::from_utf8(v).ok()?.trim().parse::<u64>().ok());
        match (bodiless, chunked, length) {
            (true, _, _) | (false, false, Some(0)) => self.answered(),
            (false, true, _) => Out::Body(Framing::Chunked(Chunk::Size)),
            (false, false, Some(n)) => Out::Body(Framing::Length(n)),
            // Ended by the connection's close.
            (false, false, None) => Out::Lost,
        }
    }

    fn answered(&mut self) -> Out {
        self.waiting.pop_front();
        Out::Head
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same answers followed whatever the writes' sizes.
    #[test]
    fn answers_are_followed_to_their_ends_however_they_are_written() {
        let out = b"HTTP/1.1 100 Continue\r\n\r\n\
            HTTP/1.1 200 OK\r\ncontent-length: 5\r\n\r\nhello\
            HTTP/1.1 200 OK\r\ncontent-length: 12\r\n\r\n\
            HTTP/1.1 200 OK\r\ntransfer-encoding: chunked\r\n\r\n4\r\nwiki\r\n5\r\npedia\r\n0\r\n\r\n\
            HTTP/1.1 204 No Content\r\n\r\n";
        for split in 1..out.len() {
            let mut a = Answers::default();
            for head_request in [false, true, false, false] {
                a.asked(head_request);
            }
            let mut answered = Vec::new();
            for piece in out.chunks(split) {
                a.wrote(piece);
                answered.push(a.waiting.len());
            }
            assert!(a.all_answered(), "split {split}: {:?}", a.at);
            assert!(answered.windows(2).all(|w| w[0] >= w[1]), "split {split}");
        }
        // A response still being written is not answered.
        let mut a = Answers::default();
        a.asked(false);
        a.wrote(b"HTTP/1.1 200 OK\r\ncontent-length: 5\r\n\r\nhel");
        assert!(!a.all_answered());
        a.wrote(b"lo");
        assert!(a.all_answered());
    }
}
