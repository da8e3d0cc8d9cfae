//! The result cache: a submit of a scene a done job holds is answered with that job's result.

use super::*;

impl JobManager {
    /// A job answered from the result cache, if a done job holds the scene of `key`: it is
    /// created done, sharing that job's image and compiled scene (so it can be traced), and
    /// owned by `owner`. None (a miss) when no such result is stored.
    pub async fn submit_cached(
        &self,
        key: ContentKey,
        text: Option<Arc<str>>,
        owner: Owner,
    ) -> Result<Option<JobSnapshot>, JobError> {
        let Some((snap, ack)) = self.take_from_cache(key, text, owner)? else {
            return Ok(None);
        };
        self.kept(snap, ack).await.map(Some)
    }

    /// Kept whole: the lookup, the checks on the found job and the new job's record happen
    /// under one lock.
    pub(super) fn take_from_cache(
        &self,
        key: ContentKey,
        text: Option<Arc<str>>,
        owner: Owner,
    ) -> Result<Option<(JobSnapshot, Option<Written>)>, JobError> {
        let mut g = self.lock();
        if g.shutting_down {
            return Err(JobError::ShuttingDown);
        }
        if g.recovering {
            return Err(JobError::Recovering);
        }
        let source = g
            .by_key
            .get(&key)
            .and_then(|id| g.jobs.get(id))
            .and_then(|j| {
                // A deleted job's result is gone for good, even while it lingers for listeners.
                let png = j
                    .png
                    .clone()
                    .filter(|_| j.state == JobState::Done && !j.deleted)?;
                Some((
                    j.scene.clone()?,
                    (png, j.classes.clone()),
                    j.stats,
                    j.width,
                    j.height,
                    j.max_rays,
                    j.lane,
                    j.bytes,
                ))
            });
        let Some((scene, (png, classes), stats, width, height, max_rays, lane, bytes)) = source
        else {
            g.totals.cache_misses += 1;
            return Ok(None);
        };
        let id = Uuid::new_v4();
        let (notify, _) = watch::channel(JobState::Done);
        let now = Instant::now();
        g.jobs.insert(
            id,
            Job {
                scene: Some(scene),
                width,
                height,
                owner: owner.clone(),
                max_rays,
                lane,
                state: JobState::Done,
                submitted: now,
                submitted_ms: unix_ms(SystemTime::now()),
                started: None,
                finished: Some(now),
                control: Arc::new(Control {
                    cancel: AtomicBool::new(false),
                    progress: AtomicU64::new(1f64.to_bits()),
                    live: Mutex::new(Stats::default()),
                }),
                png: Some(png.clone()),
                classes,
                stats,
                error: None,
                error_code: None,
                // Its source's image and scene: charged once for both (`charge`), for as long
                // as either holds them.
                bytes,
                notify,
                deleted: false,
                key: Some(key),
                cached: true,
            },
        );
        charge(&mut g, &owner, bytes, Some(&png));
        g.finished.push_back(id);
        g.by_key.insert(key, id);
        g.totals.submitted += 1;
        g.totals.completed += 1;
        g.totals.cache_hits += 1;
        let snap = snapshot(&g, id).ok_or(JobError::NotFound(id))?;
        let ack = match (&g.store, g.jobs.get(&id)) {
            (Some(store), Some(j)) => {
                let text = text.unwrap_or_else(|| Arc::from(""));
                store.submit(record_of(id, j), text);
                let mut r = record_of(id, j);
                r.finished_ms = Some(unix_ms(SystemTime::now()));
                store.finish(r, j.png.clone());
                // Acknowledged once both writes before it are on disk.
                Some(store.flush())
            }
            _ => None,
        };
        self.enforce_memory(&mut g, id);
        Ok(Some((snap, ack)))
    }

    /// Waits until the store has the job (when there is one); withdraws it if it could not.
    pub(super) async fn kept(
        &self,
        snap: JobSnapshot,
        ack: Option<Written>,
    ) -> Result<JobSnapshot, JobError> {
        let Some(ack) = ack else { return Ok(snap) };
        let written = match ack.await {
            Ok(r) => r,
            Err(_) => Err("the store's writer stopped".to_owned()),
        };
        if let Err(e) = written {
            // Not kept, so not taken: withdraw it (it may have started already).
            self.withdraw(snap.id);
            return Err(JobError::Storage(e));
        }
        Ok(snap)
    }
}
