use crate::helpers::*;
use raytree::server::ServerConfig;
use serde_json::{Value, json};
use std::time::Duration;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn scenes_over_a_limit_get_422_naming_the_limit_and_its_value() {
    let app = spawn_with(ServerConfig {
        max_pixels: 10_000,
        max_samples: 8,
        max_depth: 6,
        max_objects: 3,
        max_dimension: 500,
        ..config()
    })
    .await;
    let cases: Vec<(serde_json::Value, &str, &str)> = vec![
        (scene(200, 100), "camera", "10000"),
        (scene(600, 1), "camera.width", "500"),
        (
            {
                let mut s = scene(8, 6);
                s["render"]["samples"] = json!(9);
                s
            },
            "render.samples",
            "8",
        ),
        (
            {
                let mut s = scene(8, 6);
                s["render"]["max_depth"] = json!(7);
                s
            },
            "render.max_depth",
            "6",
        ),
        (
            {
                let mut s = scene(8, 6);
                let extra = s["objects"][1].clone();
                s["objects"].as_array_mut().unwrap().push(extra);
                s
            },
            "objects",
            "3",
        ),
    ];
    for (s, path, value) in cases {
        let (status, err) = error_of(app.post_scene(&s).await).await;
        assert_eq!(status, 422, "{err}");
        assert_eq!(err["code"], "limit_exceeded");
        assert_eq!(err["path"], path);
        assert!(err["message"].as_str().unwrap().contains(value), "{err}");
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_over_the_size_limit_gets_413() {
    let app = spawn_with(ServerConfig {
        max_body_bytes: 1000,
        ..config()
    })
    .await;
    let mut s = scene(8, 6);
    s["padding"] = json!("x".repeat(2000));
    let (status, err) = error_of(app.post_scene(&s).await).await;
    assert_eq!(status, 413);
    assert!(err["message"].as_str().unwrap().contains("1000"), "{err}");
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_render_over_the_wall_time_limit_fails_with_a_message() {
    let app = spawn_with(ServerConfig {
        max_render_secs: 0.2,
        ..config()
    })
    .await;
    let id = app.submit(&slow_scene()).await;
    let v = app.wait_for_job(&id, Duration::from_secs(10)).await;
    assert_eq!(v["status"], "failed");
    assert!(
        v["error"].as_str().unwrap().contains("wall-time limit"),
        "{v}"
    );
    // And with wait=true the client hears it as a 422.
    let r = app.post_json("/v1/renders?wait=true", &slow_scene()).await;
    let (status, _) = error_of(r).await;
    assert_eq!(status, 422);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn finished_results_are_evicted_oldest_first_under_the_memory_bound() {
    let app = spawn_with(ServerConfig {
        result_memory_mb: 1,
        ..config()
    })
    .await;
    // Each job keeps its PNG and scene; 1 MiB holds only a handful of 800×600 results (each
    // of a scene of its own: the same scene again would share one result).
    let mut ids = Vec::new();
    loop {
        let mut s = scene(800, 600);
        s["render"]["seed"] = json!(ids.len() + 1);
        let id = app.submit(&s).await;
        app.wait_for_job(&id, Duration::from_secs(30)).await;
        ids.push(id);
        let (first, _) = app.get_json(&format!("/v1/renders/{}", ids[0])).await;
        if first == 410 {
            break;
        }
        assert!(ids.len() < 40, "nothing was ever evicted");
    }
    assert!(ids.len() >= 2);
    let (last, _) = app
        .get_json(&format!("/v1/renders/{}", ids.last().unwrap()))
        .await;
    assert_eq!(last, 200, "the newest result is kept");
    let stored = app.metric("raytree_stored_bytes").await;
    assert!(stored <= (1 << 20) as f64, "{stored}");
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_ray_tree_over_the_node_budget_is_refused() {
    let app = spawn_with(ServerConfig {
        max_tree_nodes: 50,
        ..config()
    })
    .await;
    let mut s = scene(8, 6);
    s["render"]["samples"] = json!(64);
    let r = app
        .post_json("/v1/trace", &json!({"scene": s, "pixel": [4, 3]}))
        .await;
    let (status, err) = error_of(r).await;
    assert_eq!(status, 422);
    assert!(err["message"].as_str().unwrap().contains("50"), "{err}");
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_scene_that_could_never_be_kept_is_refused_at_submit_and_names_count() {
    let app = spawn_with(ServerConfig {
        result_memory_mb: 1,
        ..config()
    })
    .await;
    // A scene that alone is over the bound: refused up front, rather than accepted and
    // evicted the moment it finished.
    let mut s = scene(8, 6);
    s["objects"][1]["name"] = json!("n".repeat(1 << 20));
    let (status, err) = error_of(app.post_scene(&s).await).await;
    assert_eq!(
        (status, err["code"].as_str()),
        (422, Some("limit_exceeded")),
        "{err}"
    );
    let r = app.post_json("/v1/renders?wait=true", &s).await;
    assert_eq!(r.status().as_u16(), 422);
    // Names count toward the stored bytes of a job that fits.
    s["objects"][1]["name"] = json!("n".repeat(100_000));
    let id = app.submit(&s).await;
    app.wait_for_job(&id, Duration::from_secs(10)).await;
    let stored = app.metric("raytree_stored_bytes").await;
    assert!(
        stored >= 100_000.0,
        "stored bytes {stored} leave out the name"
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn queued_scenes_are_bounded_in_memory_too() {
    let app = spawn_with(ServerConfig {
        result_memory_mb: 1,
        ..config()
    })
    .await;
    // Each scene carries 400 KB of names: two fit in 1 MiB, a third waits for room.
    let mut heavy = slow_scene();
    heavy["objects"][1]["name"] = json!("n".repeat(400_000));
    let running = app.submit(&heavy).await;
    let queued = app.submit(&heavy).await;
    let r = app.post_scene(&heavy).await;
    assert!(r.headers().contains_key("retry-after"));
    let (status, err) = error_of(r).await;
    assert_eq!(
        (status, err["code"].as_str()),
        (429, Some("queue_full")),
        "{err}"
    );
    assert!(err["message"].as_str().unwrap().contains("scenes"), "{err}");
    assert!(app.metric("raytree_pending_bytes").await >= 800_000.0);
    // A small scene still fits beside them.
    let small = app.submit(&scene(8, 6)).await;
    for id in [&running, &queued] {
        let v: Value = app.delete(id).await.json().await.unwrap();
        assert_eq!(v["status"], "cancelled", "{v}");
    }
    app.wait_for_job(&small, Duration::from_secs(10)).await;
    // Room again once they ended.
    let again = app.submit(&heavy).await;
    let v: Value = app.delete(&again).await.json().await.unwrap();
    assert_eq!(v["status"], "cancelled", "{v}");
    assert_eq!(app.metric("raytree_pending_bytes").await, 0.0);
    app.stop().await;
}

/// The server's resident memory, and its peak since it started, in bytes.
fn memory_of(pid: u32) -> (u64, u64) {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|kb| kb.parse::<u64>().ok())
            .map_or(0, |kb| kb * 1024)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

/// A body far past `--max-objects` (a million instances, 58 MB) is refused as it is read:
/// the server's peak memory stays within a few bytes per byte of body, where reading it
/// whole and checking after took 1.16 GB (16 per byte). docs/operations.md states the bound.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_far_past_the_object_limit_is_refused_before_its_tree_is_built() {
    let dir = crate::persistence::data_dir("counted-lists");
    let server = crate::persistence::start_with(&dir, &["--max-body-bytes", "100000000"]).await;
    let n = 1_000_000;
    let mut body = String::with_capacity(60 * n);
    body.push_str(
        r#"{"camera": {"eye": [0, 1.5, -2], "look_at": [0, 0, 0], "width": 64, "height": 48},
            "materials": {"m": {}},
            "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.01, "material": "m", "name": "s"}],
            "instances": ["#,
    );
    for i in 0..n {
        let sep = if i == 0 { "" } else { "," };
        let (x, z) = (
            (i % 100) as f64 / 50.0 - 1.0,
            (i / 100 % 100) as f64 / 50.0 - 1.0,
        );
        body.push_str(&format!(
            r#"{sep}{{"of":"s","transform":{{"translate":[{x},0,{z}]}}}}"#
        ));
    }
    body.push_str("]}");
    let size = body.len();
    let (idle, _) = memory_of(server.child.id());
    let r = server
        .app
        .client
        .post(server.app.url("/v1/renders"))
        .header("content-type", "application/json")
        .body(body)
        .send()
        .await
        .unwrap();
    let (status, v) = error_of(r).await;
    assert_eq!(status, 422, "{v}");
    assert_eq!(v["code"], "limit_exceeded", "{v}");
    assert_eq!(v["path"], "instances", "{v}");
    let message = v["message"].as_str().unwrap_or_default();
    assert!(message.contains("at most 100000 instances"), "{message}");
    assert!(message.contains("got 1000000"), "{message}");
    let (_, peak) = memory_of(server.child.id());
    let per_byte = peak.saturating_sub(idle) as f64 / size as f64;
    assert!(
        per_byte < 5.0,
        "peak {peak} bytes from {idle} idle: {per_byte:.1} bytes per byte of a {size} byte body"
    );
    drop(server);
    let _ = std::fs::remove_dir_all(&dir);
}
