//! The typed client (`raytree::client`, feature `client`) against the real server: the way
//! another Rust program drives raytree.

use crate::helpers::*;
use futures_util::StreamExt;
use raytree::client::{Client, ClientError, JobEvent};
use raytree::jobs::JobState;
use raytree::render::RayKind;
use raytree::scene::desc::SceneDesc;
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
    assert_eq!(tree.pixel, [20, 15]);
    // The typed tree is the one the server wrote: its first sample's root is a primary ray
    // of depth 0, and the pixel is the mean of its samples.
    let root = &tree.samples[0].ray;
    assert_eq!((root.kind, root.depth), (RayKind::Primary, 0));
    assert_eq!(tree.color, tree.samples[0].color);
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

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_scene_built_in_code_is_validated_submitted_and_followed_with_typed_events() {
    let app = spawn_app().await;
    let rt = Client::new(app.base.clone());
    let mut desc: SceneDesc = serde_json::from_value(scene(80, 60)).unwrap();
    desc.camera.width = 96;
    let checked = rt.validate_scene(&desc).await.unwrap();
    assert!(checked.valid);
    assert_eq!((checked.width, checked.height), (96, 60));
    assert!(checked.estimated_max_rays >= 96.0 * 60.0);
    let job = rt.submit_scene(&desc).await.unwrap();
    let mut events = Box::pin(rt.events(job.id).await.unwrap());
    let mut last = None;
    while let Some(ev) = events.next().await {
        match ev.unwrap() {
            JobEvent::Progress(p) => {
                assert_eq!(p.id, job.id);
                assert!((0.0..=1.0).contains(&p.progress));
            }
            JobEvent::Status(j) => last = Some(j),
        }
    }
    let last = last.expect("a final status");
    assert_eq!((last.status, last.width), (JobState::Done, 96));
    // The text form of an invalid scene: the server's error, at its path.
    let mut bad = scene(40, 30);
    bad["camera"]["width"] = serde_json::json!(0);
    match rt.validate(&bad.to_string()).await {
        Err(ClientError::Api { status, path, .. }) => {
            assert_eq!((status, path.as_deref()), (422, Some("camera.width")));
        }
        other => panic!("{other:?}"),
    }
}
