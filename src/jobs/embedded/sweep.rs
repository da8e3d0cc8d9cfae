//! The bounds on what finished jobs keep: memory (oldest first) and time (the TTL).

use super::*;

impl JobManager {
    /// Evict the oldest finished jobs until the store fits, but never the newest: a result
    /// larger than the bound on its own (its image, as a scene that large is refused) is kept
    /// until the next one finishes rather than lost as it is made.
    ///
    /// With API keys, memory is shared fairly: a key over its own bound loses its own oldest
    /// results, and when the store as a whole is over, the key holding the most loses first.
    pub(super) fn enforce_memory(&self, g: &mut Inner, just_finished: Uuid) {
        let newest = g.finished.back().copied();
        // The oldest finished job of `owner` other than the newest of all.
        let oldest_of = |g: &Inner, owner: &Owner| {
            g.finished
                .iter()
                .find(|id| {
                    Some(**id) != newest && g.jobs.get(id).is_some_and(|j| &j.owner == owner)
                })
                .copied()
        };
        if let Some(owner) = g.jobs.get(&just_finished).map(|j| j.owner.clone())
            && owner.is_some()
        {
            while g.stored_by.get(&owner).copied().unwrap_or(0) > self.config.tenant_result_memory {
                let Some(old) = oldest_of(g, &owner) else {
                    break;
                };
                forget(g, old, true);
            }
        }
        while g.stored_bytes > self.config.result_memory && g.finished.len() > 1 {
            let heaviest = g
                .stored_by
                .iter()
                .filter(|(o, _)| oldest_of(g, o).is_some())
                .max_by_key(|(_, b)| **b)
                .map(|(o, _)| o.clone());
            let Some(old) = heaviest.and_then(|o| oldest_of(g, &o)) else {
                break;
            };
            forget(g, old, true);
        }
    }

    pub(super) async fn sweep(self) {
        let mut tick = tokio::time::interval(Duration::from_millis(500));
        loop {
            tick.tick().await;
            let mut g = self.lock();
            let ttl = self.config.result_ttl;
            while let Some(&old) = g.finished.front() {
                let expired = g
                    .jobs
                    .get(&old)
                    .and_then(|j| j.finished)
                    .is_none_or(|t| t.elapsed() >= ttl);
                if !expired {
                    break;
                }
                g.finished.pop_front();
                forget(&mut g, old, true);
            }
            let lapsed: Vec<Uuid> = g
                .finished
                .iter()
                .filter(|id| {
                    g.jobs.get(id).is_some_and(|j| {
                        j.deleted && j.finished.is_some_and(|t| t.elapsed() >= DELETED_GRACE)
                    })
                })
                .copied()
                .collect();
            for id in lapsed {
                forget(&mut g, id, false);
            }
        }
    }
}
