use crate::helpers::*;
use raytree::server::AppState;
use std::sync::Arc;
use std::time::Duration;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_panic_inside_a_render_fails_that_job_only() {
    let calls = Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let c = calls.clone();
    let renderer: raytree::jobs::Renderer = Arc::new(move |w, ctl| {
        if c.fetch_add(1, std::sync::atomic::Ordering::SeqCst) == 0 {
            panic!("boom in the tracer");
        }
        raytree::render(w, ctl)
    });
    let app = spawn_state(AppState::with_renderer(config(), renderer).unwrap()).await;
    let bad = app.submit(&scene(8, 6)).await;
    let v = app.wait_for_job(&bad, Duration::from_secs(10)).await;
    assert_eq!(v["status"], "failed");
    assert!(
        v["error"].as_str().unwrap().contains("boom in the tracer"),
        "{v}"
    );
    let good = app.submit(&scene(8, 6)).await;
    let v = app.wait_for_job(&good, Duration::from_secs(10)).await;
    assert_eq!(v["status"], "done");
    let (status, _) = app.get_json("/healthz").await;
    assert_eq!(status, 200);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn many_concurrent_clients_all_get_answers() {
    let app = Arc::new(spawn_app().await);
    let mut tasks = Vec::new();
    for i in 0..16 {
        let app = app.clone();
        tasks.push(tokio::spawn(async move {
            let mut s = scene(16, 12);
            s["render"]["seed"] = serde_json::json!(i);
            let id = app.submit(&s).await;
            app.wait_for_job(&id, Duration::from_secs(60)).await["status"]
                .as_str()
                .unwrap()
                .to_owned()
        }));
    }
    for t in tasks {
        assert_eq!(t.await.unwrap(), "done");
    }
    if let Ok(app) = Arc::try_unwrap(app) {
        app.stop().await;
    }
}
