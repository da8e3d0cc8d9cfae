//! The typed client (`raytree::client`, feature `client`) against the real server: the way
//! another Rust program drives raytree.

use crate::helpers::*;
use futures_util::StreamExt;
use raytree::client::{Client, ClientError, JobEvent};
use raytree::jobs::JobState;
use std::time::Duration;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn submit_wait_image_trace_events_and_cancel_through_the_client() {
    let app = spawn_app().await;
    let rt = Client::new(app.base.clone());
    let text = scene(40, 30).to_string();
    let job = rt.submit(&text).await.unwrap();
    assert_eq!((job.width, job.height), (40, 30));
    let done = rt.wait(job.id, Duration::from_secs(60)).await.unwrap();
    assert_eq!(done.status, JobState::Done);
    assert_eq!(done.stats.rays.primary, 40 * 30);
    let png = rt.image(done.id).await.unwrap();
    let img = image::load_from_memory(&png).unwrap();
    assert_eq!((img.width(), img.height()), (40, 30));
    let tree = rt.trace(done.id, 20, 15).await.unwrap();
    assert_eq!(tree["pixel"], serde_json::json!([20, 15]));
    // A done job's events: just its status.
    let events: Vec<_> = rt.events(done.id).await.unwrap().collect().await;
    assert!(matches!(events.last(), Some(Ok(JobEvent::Status(j))) if j.status == JobState::Done));
    // Cancelling a running one gives it back stopped; a finished one is forgotten.
    let mut big = scene(640, 480);
    big["render"]["adaptive"] = serde_json::json!({"threshold": 0.0001, "max_samples": 64});
    let running = rt.submit(&big.to_string()).await.unwrap();
    app.wait_for_status(&running.id.to_string(), "running", Duration::from_secs(30))
        .await;
    let stopped = rt
        .cancel(running.id)
        .await
        .unwrap()
        .expect("it was running");
    assert_eq!(stopped.status, JobState::Cancelled);
    assert!(rt.cancel(done.id).await.unwrap().is_none());
    match rt.job(done.id).await {
        Err(ClientError::Api {
            status: 404, code, ..
        }) => assert_eq!(code, "not_found"),
        other => panic!("{other:?}"),
    }
}

#[tokio::test]
async fn a_refused_scene_comes_back_as_the_servers_error_with_its_path() {
    let app = spawn_app().await;
    let rt = Client::new(app.base.clone());
    let mut bad = scene(40, 30);
    bad["camera"]["fov_y"] = serde_json::json!(200);
    match rt.submit(&bad.to_string()).await {
        Err(ClientError::Api {
            status, code, path, ..
        }) => {
            assert_eq!((status, code.as_str()), (422, "invalid_scene"));
            assert_eq!(path.as_deref(), Some("camera.fov_y"));
        }
        other => panic!("{other:?}"),
    }
}
