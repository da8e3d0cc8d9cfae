//! Running the queued jobs: one lane at a time, on the lane's pool, results back through a oneshot channel.

use super::*;

impl JobManager {
    pub(super) async fn dispatch(self) {
        loop {
            let next = {
                let mut g = self.lock();
                let mut next = None;
                // Each lane runs up to max_concurrent jobs: the short one beside the long.
                for lane in [Lane::Short, Lane::Long] {
                    let l = lane as usize;
                    if g.running[l] < self.config.max_concurrent.max(1) {
                        // Counted here, under the lock that pops it: counted in the spawned
                        // task, the loop would pop the whole queue before the first count.
                        let now = Instant::now();
                        if let Some(id) =
                            next_in_lane(&g, l, now).and_then(|i| g.queue[l].remove(i))
                        {
                            g.running[l] += 1;
                            next = Some((id, lane));
                            break;
                        }
                    }
                }
                next
            };
            match next {
                Some((id, lane)) => {
                    let m = self.clone();
                    tokio::spawn(async move { m.run(id, lane).await });
                }
                None => self.wake.notified().await,
            }
        }
    }

    /// Kept whole: a job's start, render and end under the queue's lock, each step reading
    /// what the one before left.
    pub(super) async fn run(&self, id: Uuid, lane: Lane) {
        let (scene, control) = {
            let mut g = self.lock();
            let Some(j) = g.jobs.get_mut(&id) else {
                g.running[lane as usize] -= 1;
                drop(g);
                self.wake.notify_one();
                return;
            };
            let Some(scene) = j.scene.clone() else {
                // Never queued without a scene; should it happen, it fails rather than hangs.
                g.running[lane as usize] -= 1;
                finish(
                    &mut g,
                    id,
                    Outcome::Failed(ErrorCode::RenderFailed, "the job has no scene".into()),
                );
                drop(g);
                self.wake.notify_one();
                return;
            };
            j.state = JobState::Running;
            j.started = Some(Instant::now());
            j.notify.send_replace(JobState::Running);
            let ctl = (scene, j.control.clone());
            if let Some(store) = &g.store
                && let Some(j) = g.jobs.get(&id)
            {
                store.update(record_of(id, j));
            }
            ctl
        };
        let started = Instant::now();
        let (tx, rx) = oneshot::channel();
        let ctl = control.clone();
        let renderer = self.renderer.clone();
        self.pools[lane as usize].spawn(move || {
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                let progress = |f: f64| ctl.progress.store(f.to_bits(), Ordering::Relaxed);
                let counted = |s: &Stats| {
                    if let Ok(mut live) = ctl.live.lock() {
                        *live += *s;
                    }
                };
                let control = RenderControl {
                    cancel: Some(&ctl.cancel),
                    progress: Some(&progress),
                    stats: Some(&counted),
                    ..Default::default()
                };
                let img = renderer(&scene.world, control)?;
                let png = encode_png(&img.pixels, img.width, img.height, BitDepth::Eight)
                    .map_err(|e| RunError::Failed(e.to_string()))?;
                let classes = match img.classes.is_empty() {
                    true => None,
                    false => Some(
                        encode_classes_png(&img.classes, img.width, img.height)
                            .map_err(|e| RunError::Failed(e.to_string()))?,
                    ),
                };
                Ok::<_, RunError>(((png, classes), img.stats))
            }));
            let _ = tx.send(match outcome {
                Ok(r) => r,
                Err(panic) => Err(RunError::Failed(format!(
                    "render panicked: {}",
                    panic_message(&panic)
                ))),
            });
        });
        let limit = self.config.max_render_time;
        let mut timed_out = false;
        let mut rx = rx;
        let result = match tokio::time::timeout(limit, &mut rx).await {
            Ok(r) => r,
            Err(_) => {
                timed_out = true;
                control.cancel.store(true, Ordering::Relaxed);
                rx.await
            }
        };
        match &result {
            Ok(Ok(((png, _), stats))) => {
                tracing::info!(job = %id, bytes = png.len(), render_ms = started.elapsed().as_millis() as u64, rays = stats.rays.total(), "job done")
            }
            Ok(Err(RunError::Cancelled)) => tracing::info!(job = %id, timed_out, "job stopped"),
            Ok(Err(RunError::Failed(msg) | RunError::Budget(msg))) => {
                tracing::warn!(job = %id, error = %msg, "job failed")
            }
            Err(_) => tracing::warn!(job = %id, "job worker vanished"),
        }
        let shutting_down = self.lock().shutting_down;
        let outcome = match result {
            Ok(Ok(((png, classes), stats))) => Outcome::Done(Arc::new(png), classes, stats),
            Ok(Err(RunError::Cancelled)) if timed_out => Outcome::Failed(
                ErrorCode::WallTimeExceeded,
                format!("{WALL_TIME_EXCEEDED} of {} s", limit.as_secs_f64()),
            ),
            Ok(Err(RunError::Budget(msg))) => Outcome::Failed(ErrorCode::BudgetExceeded, msg),
            Ok(Err(RunError::Cancelled)) => {
                Outcome::Cancelled(shutting_down.then(|| SHUTDOWN_CANCELLED.to_owned()))
            }
            Ok(Err(RunError::Failed(msg))) => Outcome::Failed(ErrorCode::RenderFailed, msg),
            Err(_) => Outcome::Failed(ErrorCode::RenderFailed, "the render worker stopped".into()),
        };
        // On disk before anyone sees it: a client told "done" (and a shutdown waiting for
        // the job to end) is never contradicted by a restart that renders it again. Should
        // the write fail, the job still ends here; on disk it stays as it was, and a restart
        // renders it again.
        let written = write_ending(&self.lock(), id, &outcome);
        if let Some(written) = written {
            let _ = written.await;
        }
        let mut g = self.lock();
        g.running[lane as usize] -= 1;
        finish_written(&mut g, id, outcome);
        self.enforce_memory(&mut g, id);
        drop(g);
        self.wake.notify_one();
    }
}

pub(super) enum RunError {
    Cancelled,
    Budget(String),
    Failed(String),
}

impl From<Stopped> for RunError {
    fn from(s: Stopped) -> Self {
        match s {
            Stopped::Cancelled => RunError::Cancelled,
            b @ Stopped::BudgetExceeded { .. } => RunError::Budget(b.to_string()),
        }
    }
}

pub(super) fn panic_message(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}
