//! Bounded work per request: the ray budget of renders and traces, and a short job that does
//! not wait behind a heavy one.

use crate::helpers::{config, error_of, scene, spawn_with, tiny_scene};
use raytree::server::ServerConfig;
use serde_json::{Value, json};
use std::time::{Duration, Instant};

/// Nested glass balls, no weight cutoff, a deep tree: the ray tree doubles per level, so a
/// pixel through the balls casts up to 2^17 rays. Small in JSON, huge in work.
fn nested_glass(depth: u32) -> Value {
    let glass = |ior: f64| json!({"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0.5, "transmission": 0.5, "ior": ior, "fresnel": true});
    json!({
        "camera": {"eye": [0, 0, -4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "width": 320, "height": 240},
        "render": {"max_depth": depth, "min_weight": 0},
        "lights": [{"type": "point", "position": [2, 3, -4]}],
        "materials": {"a": glass(1.5), "b": glass(1.8), "c": glass(1.3)},
        "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": 1.2, "material": "a"},
            {"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "b"},
            {"type": "sphere", "center": [0, 0, 0], "radius": 0.4, "material": "c"}
        ]
    })
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_render_past_its_ray_budget_fails_with_budget_exceeded() {
    let app = spawn_with(ServerConfig {
        max_rays_per_job: 20_000_000,
        ..config()
    })
    .await;
    // The server's budget stops the nested balls (they would cast about 10^9 rays) quickly.
    let start = Instant::now();
    let id = app.submit(&nested_glass(16)).await;
    let job = app.wait_for_job(&id, Duration::from_secs(60)).await;
    assert_eq!(job["status"], "failed", "{job}");
    assert_eq!(job["error_code"], "budget_exceeded", "{job}");
    assert!(
        job["error"].as_str().unwrap().contains("20000000 rays"),
        "{job}"
    );
    assert!(job["estimated_max_rays"].as_f64().unwrap() > 1e9, "{job}");
    assert!(
        start.elapsed() < Duration::from_secs(30),
        "{:?}",
        start.elapsed()
    );
    // A scene's own budget, lower, and a client that waits: 422 budget_exceeded.
    let mut s = scene(40, 30);
    s["render"]["max_rays"] = json!(1000);
    let r = app.post_json("/v1/renders?wait=true", &s).await;
    let (status, err) = error_of(r).await;
    assert_eq!(
        (status, err["code"].as_str()),
        (422, Some("budget_exceeded")),
        "{err}"
    );
    // Above the server's: refused at submit, at its path.
    s["render"]["max_rays"] = json!(30_000_000);
    let (status, err) = error_of(app.post_scene(&s).await).await;
    assert_eq!(status, 422);
    assert_eq!(err["path"], "render.max_rays");
    assert_eq!(err["code"], "limit_exceeded");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_trace_endpoint_applies_the_same_budget() {
    let app = spawn_with(config()).await;
    let mut s = nested_glass(12);
    s["render"]["max_rays"] = json!(500);
    let r = app
        .post_json("/v1/trace", &json!({"scene": s, "pixel": [160, 120]}))
        .await;
    let (status, err) = error_of(r).await;
    assert_eq!(
        (status, err["code"].as_str()),
        (422, Some("budget_exceeded")),
        "{err}"
    );
    s["render"]["max_rays"] = json!(100_000_000);
    let r = app
        .post_json("/v1/trace", &json!({"scene": s, "pixel": [160, 120]}))
        .await;
    assert_eq!(r.status(), 200);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_small_job_submitted_after_a_heavy_one_finishes_within_seconds() {
    let app = spawn_with(config()).await;
    let heavy = app.submit(&nested_glass(16)).await;
    app.wait_for_status(&heavy, "running", Duration::from_secs(10))
        .await;
    let start = Instant::now();
    let small = app.submit(&tiny_scene()).await;
    let job = app.wait_for_job(&small, Duration::from_secs(10)).await;
    assert_eq!(job["status"], "done", "{job}");
    let took = start.elapsed();
    let (_, h) = app.get_json(&format!("/v1/renders/{heavy}")).await;
    assert_eq!(
        h["status"], "running",
        "the heavy job is still at work: {h}"
    );
    assert!(took < Duration::from_secs(5), "the small job took {took:?}");
    app.delete(&heavy).await;
}

/// Within a lane the job that waited longest for its size goes first: a small job queued
/// behind three heavy ones of the same lane starts as soon as the first heavy one is done,
/// not after all three.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_small_job_overtakes_heavy_ones_queued_before_it_in_its_lane() {
    let app = spawn_with(ServerConfig {
        max_concurrent: 1,
        // Every job in the short lane, heavy ones included.
        short_job_rays: 1e15,
        ..config()
    })
    .await;
    let heavy = |seed: u64| {
        let mut s = scene(480, 360);
        s["render"]["samples"] = json!(16);
        s["render"]["seed"] = json!(seed);
        s
    };
    let mut ids = Vec::new();
    for seed in 1..=3 {
        ids.push(app.submit(&heavy(seed)).await);
    }
    let small = app.submit(&tiny_scene()).await;
    let (_, v) = app.get_json(&format!("/v1/renders/{small}")).await;
    assert_eq!(
        v["queue_position"], 1,
        "next to start once the lane is free: {v}"
    );
    app.wait_for_job(&small, Duration::from_secs(120)).await;
    let (_, last) = app.get_json(&format!("/v1/renders/{}", ids[2])).await;
    assert_eq!(
        last["status"], "queued",
        "the small job did not wait for all three heavy ones: {last}"
    );
    for id in &ids {
        app.client
            .delete(app.url(&format!("/v1/renders/{id}")))
            .send()
            .await
            .unwrap();
    }
    app.stop().await;
}
