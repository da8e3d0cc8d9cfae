//! Jobs in and out of the queue: submitted, finished, forgotten; what a client sees of one.

use super::*;

impl JobManager {
    /// Queue a job. With a store, `text` (the scene as submitted) is kept with it, and this
    /// returns once the job is on disk: a 202 is never lost to a restart.
    /// With a `key`, the job's result joins the cache when it is done.
    pub async fn submit(
        &self,
        scene: Scene,
        text: Option<Arc<str>>,
        key: Option<ContentKey>,
        owner: Owner,
    ) -> Result<JobSnapshot, JobError> {
        let (snap, ack) = self.enqueue(scene, text, key, owner)?;
        self.kept(snap, ack).await
    }

    /// Kept whole: the limits, the lane and the new job's record are decided under one lock.
    pub(super) fn enqueue(
        &self,
        scene: Scene,
        text: Option<Arc<str>>,
        key: Option<ContentKey>,
        owner: Owner,
    ) -> Result<(JobSnapshot, Option<Written>), JobError> {
        let mut g = self.lock();
        if g.shutting_down {
            return Err(JobError::ShuttingDown);
        }
        if g.recovering {
            return Err(JobError::Recovering);
        }
        if owner.is_some()
            && g.active.get(&owner).copied().unwrap_or(0) >= self.config.tenant_max_jobs
        {
            return Err(JobError::TenantBusy {
                limit: self.config.tenant_max_jobs,
            });
        }
        if g.queue[0].len() + g.queue[1].len() >= self.config.queue_capacity {
            return Err(JobError::QueueFull {
                capacity: self.config.queue_capacity,
            });
        }
        // A scene that alone overflows the store could not be kept once done.
        let bytes = scene.approx_bytes();
        if bytes > self.config.result_memory {
            return Err(JobError::TooLarge {
                need: bytes,
                limit: self.config.result_memory,
            });
        }
        if g.pending_bytes + bytes > self.config.result_memory {
            return Err(JobError::QueueMemoryFull {
                limit: self.config.result_memory,
            });
        }
        g.pending_bytes += bytes;
        let id = Uuid::new_v4();
        let (notify, _) = watch::channel(JobState::Queued);
        let max_rays = crate::render::cost::max_rays(&scene.world);
        let lane = if max_rays <= self.config.short_job_rays {
            Lane::Short
        } else {
            Lane::Long
        };
        *g.active.entry(owner.clone()).or_default() += 1;
        let (width, height) = (scene.world.camera.width, scene.world.camera.height);
        g.jobs.insert(
            id,
            Job {
                scene: Some(Arc::new(scene)),
                width,
                height,
                owner,
                max_rays,
                lane,
                state: JobState::Queued,
                submitted: Instant::now(),
                submitted_ms: unix_ms(SystemTime::now()),
                started: None,
                finished: None,
                control: Arc::new(Control {
                    cancel: AtomicBool::new(false),
                    progress: AtomicU64::new(0f64.to_bits()),
                    live: Mutex::new(Stats::default()),
                }),
                png: None,
                classes: None,
                stats: Stats::default(),
                error: None,
                error_code: None,
                bytes,
                notify,
                deleted: false,
                key,
                cached: false,
            },
        );
        g.queue[lane as usize].push_back(id);
        g.totals.submitted += 1;
        let snap = snapshot(&g, id).ok_or(JobError::NotFound(id))?;
        // Sent under the lock, so the store sees a job's writes in the order they happen.
        let ack = match (&g.store, g.jobs.get(&id)) {
            (Some(store), Some(j)) => {
                let text = text.unwrap_or_else(|| Arc::from(""));
                Some(store.submit(record_of(id, j), text))
            }
            _ => None,
        };
        drop(g);
        self.wake.notify_one();
        Ok((snap, ack))
    }
}

/// Job `id` unless it is unknown, evicted or deleted.
pub(super) fn visible(g: &Inner, id: Uuid) -> Result<&Job, JobError> {
    match g.jobs.get(&id) {
        Some(j) if !j.deleted => Ok(j),
        Some(_) => Err(JobError::NotFound(id)),
        None => Err(missing(g, id)),
    }
}

pub(super) fn missing(g: &Inner, id: Uuid) -> JobError {
    if g.recovering {
        // It may be among the stored jobs not yet read back.
        JobError::Recovering
    } else if g.gone.contains(&id) {
        JobError::Gone(id)
    } else {
        JobError::NotFound(id)
    }
}

/// How a job ended.
pub(super) enum Outcome {
    Done(Arc<Vec<u8>>, Option<Vec<u8>>, Stats),
    Failed(ErrorCode, String),
    Cancelled(Option<String>),
}

impl Outcome {
    /// The state, error and error code it leaves the job in.
    fn ending(&self) -> (JobState, Option<String>, Option<ErrorCode>) {
        match self {
            Outcome::Done(..) => (JobState::Done, None, None),
            Outcome::Failed(code, msg) => (JobState::Failed, Some(msg.clone()), Some(*code)),
            Outcome::Cancelled(why) => {
                let code = why.as_ref().map(|_| ErrorCode::ShuttingDown);
                (JobState::Cancelled, why.clone(), code)
            }
        }
    }

    /// The rays it reports: a job that did not finish reports those it cast until it stopped.
    fn stats(&self, j: &Job) -> Stats {
        match self {
            Outcome::Done(_, _, stats) => *stats,
            _ => j.control.live.lock().map(|l| *l).unwrap_or_default(),
        }
    }

    /// A job the shutdown stops stays queued (or running) in the store: the next start
    /// resumes it.
    fn resumable(&self) -> bool {
        matches!(self, Outcome::Cancelled(Some(why)) if why == SHUTDOWN_CANCELLED)
    }
}

/// Write how job `id` ended to the store before anyone is told (`finish_written` then):
/// a job seen done is never rendered again after a restart. None without a store, for a
/// deleted job, and for one the shutdown stops (it stays resumable).
pub(super) fn write_ending(g: &Inner, id: Uuid, outcome: &Outcome) -> Option<Written> {
    let store = g.store.as_ref()?;
    let j = g.jobs.get(&id).filter(|j| !j.deleted)?;
    if outcome.resumable() {
        return None;
    }
    let (state, error, error_code) = outcome.ending();
    let record = JobRecord {
        state,
        error,
        error_code,
        stats: outcome.stats(j),
        finished_ms: Some(unix_ms(SystemTime::now())),
        ..record_of(id, j)
    };
    let png = match outcome {
        Outcome::Done(png, ..) => Some(png.clone()),
        _ => None,
    };
    Some(store.finish_acked(record, png))
}

/// End job `id` and tell its listeners; the store is written as well.
pub(super) fn finish(g: &mut Inner, id: Uuid, outcome: Outcome) {
    if let Some(written) = write_ending(g, id, &outcome) {
        // Not awaited: the callers hold the lock (a queued job cancelled, the run that found
        // no scene); the writer keeps the order.
        drop(written);
    }
    finish_written(g, id, outcome);
}

/// End job `id` and tell its listeners; its ending is on disk already (`write_ending`).
pub(super) fn finish_written(g: &mut Inner, id: Uuid, outcome: Outcome) {
    let (state, error, code) = outcome.ending();
    let Some(j) = g.jobs.get_mut(&id) else { return };
    let stats = outcome.stats(j);
    let (png, classes) = match outcome {
        Outcome::Done(png, classes, _) => (Some(png), classes),
        _ => (None, None),
    };
    let scene_bytes = j.bytes;
    j.state = state;
    j.finished = Some(Instant::now());
    j.error = error;
    j.error_code = code;
    j.stats = stats;
    if let Some(png) = png {
        j.bytes += png.len();
        j.png = Some(png);
    }
    if let Some(classes) = classes {
        j.bytes += classes.len();
        j.classes = Some(Arc::new(classes));
    }
    let render_s = j.started.map(|s| s.elapsed().as_secs_f64()).unwrap_or(0.0);
    let bytes = j.bytes;
    let owner = j.owner.clone();
    let cache_key = j.key.filter(|_| state == JobState::Done && !j.deleted);
    j.notify.send_replace(state);
    let png = j.png.clone();
    g.pending_bytes = g.pending_bytes.saturating_sub(scene_bytes);
    if let Some(n) = g.active.get_mut(&owner) {
        *n = n.saturating_sub(1);
    }
    charge(g, &owner, bytes, png.as_ref());
    g.finished.push_back(id);
    if let Some(key) = cache_key {
        g.by_key.insert(key, id);
    }
    match state {
        JobState::Done => {
            g.totals.completed += 1;
            g.totals.render_seconds += render_s;
            g.totals.stats += stats;
            if render_s > 0.0 {
                g.totals.last_rays_per_second = stats.rays.total() as f64 / render_s;
            }
        }
        JobState::Failed => g.totals.failed += 1,
        JobState::Cancelled => g.totals.cancelled += 1,
        _ => {}
    }
}

/// A finished job's `bytes` counted against the memory bounds, unless another finished job
/// holds the same image (and with it the same scene: a cached result) and so already has.
pub(super) fn charge(g: &mut Inner, owner: &Owner, bytes: usize, png: Option<&Arc<Vec<u8>>>) {
    if let Some(png) = png {
        let n = g.holders.entry(Arc::as_ptr(png) as usize).or_default();
        *n += 1;
        if *n > 1 {
            return;
        }
    }
    g.stored_bytes += bytes;
    *g.stored_by.entry(owner.clone()).or_default() += bytes;
}

/// The inverse of `charge`: the bytes come off once the last job holding them goes.
fn release(g: &mut Inner, owner: &Owner, bytes: usize, png: Option<&Arc<Vec<u8>>>) {
    if let Some(png) = png {
        let at = Arc::as_ptr(png) as usize;
        match g.holders.get_mut(&at) {
            Some(n) if *n > 1 => {
                *n -= 1;
                return;
            }
            Some(_) => {
                g.holders.remove(&at);
            }
            None => {}
        }
    }
    g.stored_bytes = g.stored_bytes.saturating_sub(bytes);
    if let Some(b) = g.stored_by.get_mut(owner) {
        *b = b.saturating_sub(bytes);
    }
}

/// How urgent a waiting job is: its response ratio (Brinch Hansen's highest-response-ratio-
/// next), time waited over estimated cost, the estimate being its ray bound. Among jobs that
/// waited alike the smallest goes first, and a small job overtakes large ones queued before
/// it (its ratio grows the faster the smaller it is); yet none waits forever, as its ratio
/// grows with its wait while a newcomer's starts near 0. The millisecond added to the wait
/// orders jobs queued in the same instant by cost rather than leaving them all at 0.
fn urgency(j: &Job, now: Instant) -> f64 {
    let waited = now.saturating_duration_since(j.submitted).as_secs_f64() + 1e-3;
    waited / j.max_rays.max(1.0)
}

/// The index in lane `lane`'s queue of the job to start next (`urgency`; the earliest queued
/// of equals).
pub(super) fn next_in_lane(g: &Inner, lane: usize, now: Instant) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, id) in g.queue[lane].iter().enumerate() {
        let u = g.jobs.get(id).map_or(f64::INFINITY, |j| urgency(j, now));
        if best.is_none_or(|(_, b)| u > b) {
            best = Some((i, u));
        }
    }
    best.map(|(i, _)| i)
}

/// Lane `lane`'s queued jobs in the order they would start now.
fn lane_order(g: &Inner, lane: usize, now: Instant) -> Vec<Uuid> {
    let mut ids: Vec<(usize, Uuid, f64)> = g.queue[lane]
        .iter()
        .enumerate()
        .map(|(i, id)| {
            let u = g.jobs.get(id).map_or(f64::INFINITY, |j| urgency(j, now));
            (i, *id, u)
        })
        .collect();
    ids.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)));
    ids.into_iter().map(|(_, id, _)| id).collect()
}

/// Drop a finished job and its memory. Evicted ones (TTL, memory bound) answer 410 from now
/// on; a deleted one is simply unknown (404), as the client asked.
pub(super) fn forget(g: &mut Inner, id: Uuid, evicted: bool) {
    if let Some(store) = &g.store {
        store.remove(id);
    }
    drop_job(g, id, evicted);
}

/// `forget` once the store no longer holds the job.
pub(super) fn drop_job(g: &mut Inner, id: Uuid, evicted: bool) {
    if let Some(j) = g.jobs.remove(&id) {
        if let Some(key) = j.key
            && g.by_key.get(&key) == Some(&id)
        {
            g.by_key.remove(&key);
        }
        release(g, &j.owner, j.bytes, j.png.as_ref());
    }
    g.finished.retain(|f| *f != id);
    if !evicted {
        return;
    }
    g.totals.evicted += 1;
    g.gone.insert(id);
    g.gone_order.push_back(id);
    while g.gone_order.len() > GONE_MEMORY {
        if let Some(old) = g.gone_order.pop_front() {
            g.gone.remove(&old);
        }
    }
}

/// What the store keeps of job `id` (its finish time is set by `finish`).
pub(super) fn record_of(id: Uuid, j: &Job) -> JobRecord {
    JobRecord {
        id,
        owner: j.owner.as_deref().map(str::to_owned),
        state: j.state,
        submitted_ms: j.submitted_ms,
        // Wall-clock time of the instant it started, for its timings after a restart.
        started_ms: j
            .started
            .map(|s| unix_ms(SystemTime::now()).saturating_sub(s.elapsed().as_millis() as u64)),
        finished_ms: None,
        width: j.width,
        height: j.height,
        error: j.error.clone(),
        error_code: j.error_code,
        stats: j.stats,
    }
}

pub(super) fn snapshot(g: &Inner, id: Uuid) -> Option<JobSnapshot> {
    let j = g.jobs.get(&id)?;
    let now = Instant::now();
    let queued_until = j.started.or(j.finished).unwrap_or(now);
    let render_ms = j
        .started
        .map(|s| j.finished.unwrap_or(now).duration_since(s).as_millis() as u64);
    let progress = match j.state {
        JobState::Done => 1.0,
        _ => f64::from_bits(j.control.progress.load(Ordering::Relaxed)),
    };
    Some(JobSnapshot {
        id,
        status: j.state,
        progress,
        queue_position: (j.state == JobState::Queued)
            .then(|| {
                lane_order(g, j.lane as usize, now)
                    .iter()
                    .position(|q| *q == id)
                    .map(|p| p + 1)
            })
            .flatten(),
        estimated_max_rays: j.max_rays,
        timings: Timings {
            queued_ms: queued_until.duration_since(j.submitted).as_millis() as u64,
            render_ms,
        },
        // While it renders, the rays counted so far.
        stats: match j.state {
            JobState::Running => j.control.live.lock().map(|l| *l).unwrap_or(j.stats),
            _ => j.stats,
        },
        error: j.error.clone(),
        error_code: j.error_code,
        width: j.width,
        height: j.height,
        cached: j.cached,
        warnings: j
            .scene
            .as_ref()
            .map_or_else(Vec::new, |s| s.warnings.clone()),
    })
}
