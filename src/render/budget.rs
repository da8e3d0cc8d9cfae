//! A render's ray budget (`Settings::max_rays`), shared by the threads of one render: the
//! frame loop makes it, the tracer charges it.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// Rays cast so far against the render's budget (`Settings::max_rays`), charged per pixel
/// (per band of a tile, 4 rows, when camera rays go in packets).
pub(super) struct Budget {
    pub(super) limit: u64,
    used: AtomicU64,
    over: AtomicBool,
}

impl Budget {
    pub(super) fn new(limit: u64) -> Self {
        Budget {
            limit,
            used: AtomicU64::new(0),
            over: AtomicBool::new(false),
        }
    }

    /// Whether there is a budget to keep (no render is asked for u64::MAX rays).
    pub(super) fn limited(&self) -> bool {
        self.limit != u64::MAX
    }

    /// Add `n` rays; false once the budget is spent (and from then on for every row).
    #[inline]
    pub(super) fn charge(&self, n: u64) -> bool {
        if self.limit == u64::MAX {
            return true;
        }
        let used = self.used.fetch_add(n, Ordering::Relaxed).saturating_add(n);
        if used > self.limit {
            self.over.store(true, Ordering::Relaxed);
        }
        !self.over.load(Ordering::Relaxed)
    }
}
