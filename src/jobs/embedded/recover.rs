//! Reading the stored jobs back at start (`--data-dir`).

use super::*;

impl JobManager {
    /// Read back the jobs the store kept, compiling each scene with `compile` (the server's
    /// current limits): finished ones are served again, queued ones and those a stop
    /// interrupted are queued again in the order they were submitted. A scene that no longer
    /// compiles (the limits have changed) fails its job with the reason. Blocking: run it off
    /// the async workers.
    ///
    /// Kept whole: every stored job is sorted into its state under one lock, the branches
    /// sharing that state.
    pub fn recover(
        &self,
        compile: impl Fn(&str) -> Result<(Scene, ContentKey), (ErrorCode, String)>,
    ) {
        let stored = std::mem::take(&mut self.lock().to_recover);
        let (mut requeued, mut kept, mut failed) = (0usize, 0usize, 0usize);
        let now = SystemTime::now();
        let now_ms = unix_ms(now);
        let instant = |ms: u64| {
            let ago = Duration::from_millis(now_ms.saturating_sub(ms));
            Instant::now().checked_sub(ago).unwrap_or_else(Instant::now)
        };
        for Stored { record, scene, png } in stored {
            let compiled = compile(&scene);
            let mut g = self.lock();
            let id = record.id;
            let owner: Owner = record.owner.as_deref().map(Arc::from);
            let resume =
                !record.state.is_terminal() || (record.state == JobState::Done && png.is_none());
            // The cache is each owner's own (`ContentKey::for_owner`), as at submit.
            let key = compiled
                .as_ref()
                .ok()
                .map(|(_, k)| k.for_owner(owner.as_deref()));
            let (scene, state, error, error_code, png) = match compiled {
                Ok((sc, _)) if resume => (Some(sc), JobState::Queued, None, None, None),
                Ok((sc, _)) => (Some(sc), record.state, record.error, record.error_code, png),
                Err((code, e)) => {
                    // Kept as a failed job that says why (the limits have changed).
                    failed += 1;
                    let msg = format!("the stored scene no longer compiles: {e}");
                    (None, JobState::Failed, Some(msg), Some(code), None)
                }
            };
            let max_rays = scene
                .as_ref()
                .map_or(0.0, |sc| crate::render::cost::max_rays(&sc.world));
            let lane = if max_rays <= self.config.short_job_rays {
                Lane::Short
            } else {
                Lane::Long
            };
            let scene_bytes = scene.as_ref().map_or(0, Scene::approx_bytes);
            let png_bytes = png.as_ref().map_or(0, Vec::len);
            let (notify, _) = watch::channel(state);
            let finished = state
                .is_terminal()
                .then(|| instant(record.finished_ms.unwrap_or(now_ms)));
            let rewrite = scene.is_none();
            g.jobs.insert(
                id,
                Job {
                    scene: scene.map(Arc::new),
                    width: record.width,
                    height: record.height,
                    owner: owner.clone(),
                    max_rays,
                    lane,
                    state,
                    submitted: instant(record.submitted_ms),
                    submitted_ms: record.submitted_ms,
                    // A finished job keeps its timings; a requeued one starts anew.
                    started: record
                        .started_ms
                        .filter(|_| state.is_terminal())
                        .map(instant),
                    finished,
                    control: Arc::new(Control {
                        cancel: AtomicBool::new(false),
                        progress: AtomicU64::new(0f64.to_bits()),
                        live: Mutex::new(Stats::default()),
                    }),
                    png: png.map(Arc::new),
                    classes: None,
                    stats: if state == JobState::Done {
                        record.stats
                    } else {
                        Stats::default()
                    },
                    error,
                    error_code,
                    bytes: scene_bytes + png_bytes,
                    notify,
                    deleted: false,
                    key,
                    cached: false,
                },
            );
            if let Some(key) = key
                && state == JobState::Done
            {
                g.by_key.insert(key, id);
            }
            if rewrite && let (Some(store), Some(j)) = (&g.store, g.jobs.get(&id)) {
                let mut r = record_of(id, j);
                r.finished_ms = Some(now_ms);
                store.finish(r, None);
            }
            if state.is_terminal() {
                kept += 1;
                let png = g.jobs.get(&id).and_then(|j| j.png.clone());
                charge(&mut g, &owner, scene_bytes + png_bytes, png.as_ref());
                g.finished.push_back(id);
            } else {
                requeued += 1;
                g.pending_bytes += scene_bytes;
                *g.active.entry(owner).or_default() += 1;
                g.queue[lane as usize].push_back(id);
                if let Some(store) = &g.store
                    && let Some(j) = g.jobs.get(&id)
                {
                    store.update(record_of(id, j));
                }
            }
        }
        let mut g = self.lock();
        // Finished in the order they finished, for the TTL and the memory bound.
        let mut finished: Vec<Uuid> = g.finished.drain(..).collect();
        finished.sort_by_key(|id| g.jobs.get(id).and_then(|j| j.finished));
        g.finished = finished.into();
        while g.stored_bytes > self.config.result_memory && g.finished.len() > 1 {
            let Some(old) = g.finished.front().copied() else {
                break;
            };
            forget(&mut g, old, true);
        }
        g.recovering = false;
        drop(g);
        tracing::info!(requeued, kept, failed, "stored jobs read back");
        self.wake.notify_one();
    }
}
