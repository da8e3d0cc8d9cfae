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

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn jobs_render_one_at_a_time_as_max_concurrent_says() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let (now, most) = (Arc::new(AtomicUsize::new(0)), Arc::new(AtomicUsize::new(0)));
    let (n, m) = (now.clone(), most.clone());
    let renderer: raytree::jobs::Renderer = Arc::new(move |w, ctl| {
        let k = n.fetch_add(1, Ordering::SeqCst) + 1;
        m.fetch_max(k, Ordering::SeqCst);
        std::thread::sleep(Duration::from_millis(30));
        let r = raytree::render(w, ctl);
        n.fetch_sub(1, Ordering::SeqCst);
        r
    });
    let app = spawn_state(AppState::with_renderer(config(), renderer).unwrap()).await;
    let mut ids = Vec::new();
    for _ in 0..6 {
        ids.push(app.submit(&scene(8, 6)).await);
    }
    for id in &ids {
        let v = app.wait_for_job(id, Duration::from_secs(20)).await;
        assert_eq!(v["status"], "done", "{v}");
    }
    assert_eq!(most.load(Ordering::SeqCst), 1, "renders ran at once");
    app.stop().await;
}

/// Seconds of work in an 8 × 8 image: 256 samples a pixel, each a deep tree of dispersive
/// glass in a mirror box (a row of it takes longer than a cancel may).
fn heavy_pixels() -> serde_json::Value {
    let mut objects = vec![serde_json::json!(
        {"type": "box", "min": [-10, -10, -10], "max": [10, 10, 10], "material": "mirror"}
    )];
    for x in [-4, 0, 4] {
        for y in [-4, 0, 4] {
            for z in [-4, 0, 4] {
                objects.push(serde_json::json!(
                    {"type": "sphere", "center": [x, y, z], "radius": 1.6, "material": "glass"}
                ));
            }
        }
    }
    serde_json::json!({
        "camera": {"eye": [-2, -2, -8], "look_at": [0, 0, 0], "fov_y": 60, "width": 8, "height": 8},
        "render": {"max_depth": 16, "min_weight": 0.0, "samples": 256, "seed": 1},
        "lights": [{"type": "point", "position": [2, 9, -2]}],
        "materials": {
            "mirror": {"ambient": 0.05, "diffuse": 0.1, "specular": 0.9},
            "glass": {"ambient": 0, "diffuse": 0, "specular": 0.1, "transmission": 0.9,
                      "ior": [1.5, 1.6, 1.7], "fresnel": true}
        },
        "objects": objects
    })
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_cancel_stops_heavy_pixels_within_a_sample_not_a_row() {
    let app = spawn_app().await;
    let id = app.submit(&heavy_pixels()).await;
    app.wait_for_status(&id, "running", Duration::from_secs(10))
        .await;
    tokio::time::sleep(Duration::from_millis(200)).await;
    let start = std::time::Instant::now();
    let r = app.delete(&id).await;
    assert_eq!(r.status().as_u16(), 200);
    let v: serde_json::Value = r.json().await.unwrap();
    assert_eq!(
        v["status"],
        "cancelled",
        "answered {:?} after {:?}",
        v["status"],
        start.elapsed()
    );
    assert!(
        start.elapsed() < Duration::from_secs(1),
        "{:?}",
        start.elapsed()
    );
    app.stop().await;
}
