//! The embedded queue behind the `JobBackend` seam.

use super::*;
use crate::jobs::backend::{BoxFuture, JobBackend, Watch};

impl JobBackend for JobManager {
    fn active_jobs<'a>(&'a self, owner: &'a Owner) -> BoxFuture<'a, usize> {
        Box::pin(async move { JobManager::active_jobs(self, owner) })
    }

    fn wants_text(&self) -> bool {
        self.is_persistent()
    }

    fn submit_cached(
        &self,
        key: ContentKey,
        text: Option<Arc<str>>,
        owner: Owner,
    ) -> BoxFuture<'_, Result<Option<JobSnapshot>, JobError>> {
        Box::pin(JobManager::submit_cached(self, key, text, owner))
    }

    fn submit(
        &self,
        scene: Scene,
        text: Option<Arc<str>>,
        key: ContentKey,
        owner: Owner,
    ) -> BoxFuture<'_, Result<JobSnapshot, JobError>> {
        Box::pin(JobManager::submit(self, scene, text, Some(key), owner))
    }

    fn check_owner<'a>(
        &'a self,
        id: Uuid,
        owner: &'a Owner,
    ) -> BoxFuture<'a, Result<(), JobError>> {
        Box::pin(async move { JobManager::check_owner(self, id, owner) })
    }

    fn status(&self, id: Uuid) -> BoxFuture<'_, Result<JobSnapshot, JobError>> {
        Box::pin(async move { JobManager::status(self, id) })
    }

    fn follow(&self, id: Uuid) -> BoxFuture<'_, Result<JobSnapshot, JobError>> {
        Box::pin(async move { JobManager::follow(self, id) })
    }

    fn watch(&self, id: Uuid) -> BoxFuture<'_, Result<Watch, JobError>> {
        Box::pin(async move { self.subscribe(id).map(Watch::notified) })
    }

    fn image(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Vec<u8>>, JobError>> {
        Box::pin(async move { JobManager::image(self, id) })
    }

    fn pixel_classes(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Vec<u8>>, JobError>> {
        Box::pin(async move { JobManager::pixel_classes(self, id) })
    }

    fn scene(&self, id: Uuid) -> BoxFuture<'_, Result<Arc<Scene>, JobError>> {
        Box::pin(async move { JobManager::scene(self, id) })
    }

    fn delete(&self, id: Uuid) -> BoxFuture<'_, Result<Option<(JobSnapshot, Watch)>, JobError>> {
        Box::pin(async move {
            let deleted = JobManager::delete(self, id).await?;
            Ok(deleted.map(|(snap, rx)| (snap, Watch::notified(rx))))
        })
    }

    fn metrics(&self) -> BoxFuture<'_, Result<Metrics, JobError>> {
        Box::pin(async move { Ok(JobManager::metrics(self)) })
    }

    fn readiness(&self) -> BoxFuture<'_, Result<(), JobError>> {
        Box::pin(async move {
            if self.is_shutting_down() {
                return Err(JobError::ShuttingDown);
            }
            if self.is_recovering() {
                return Err(JobError::Recovering);
            }
            if let Some(why) = self.store_failing() {
                return Err(JobError::Unavailable(format!(
                    "writing jobs to disk fails: {why}"
                )));
            }
            Ok(())
        })
    }

    fn shutdown(&self, deadline: Duration) -> BoxFuture<'_, ()> {
        Box::pin(JobManager::shutdown(self, deadline))
    }
}
