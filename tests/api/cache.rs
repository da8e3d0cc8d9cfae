//! The result cache: the same scene submitted again is answered from a stored result.

use crate::helpers::{assert_valid, scene, spawn_app};
use serde_json::Value;
use std::time::Duration;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_same_scene_again_is_answered_from_the_cache_and_traces_the_same() {
    let app = spawn_app().await;
    let s = scene(16, 12);
    let first = app.submit(&s).await;
    let done = app.wait_for_job(&first, Duration::from_secs(20)).await;
    assert_eq!(
        (done["status"].as_str(), &done["cached"]),
        (Some("done"), &Value::Bool(false))
    );
    assert_eq!(app.metric("raytree_cache_misses_total").await, 1.0);

    // The same scene written differently: keys reordered, numbers respelled, a default spelled
    // out. It is a new job, created done.
    let mut respelled: Value = serde_json::from_str(&s.to_string()).unwrap();
    respelled["render"]["samples"] = Value::from(1);
    let r = app.post_scene(&respelled).await;
    assert_eq!(r.status(), 202);
    let job: Value = r.json().await.unwrap();
    assert_valid("Job", &job);
    assert_eq!(
        (job["status"].as_str(), &job["cached"]),
        (Some("done"), &Value::Bool(true))
    );
    let second = job["id"].as_str().unwrap().to_owned();
    assert_ne!(second, first);
    assert_eq!(app.metric("raytree_cache_hits_total").await, 1.0);
    assert_eq!(
        job["stats"], done["stats"],
        "the stats of the render it reuses"
    );

    let bytes = |id: String| {
        let client = app.client.clone();
        let url = app.url(&format!("/v1/renders/{id}/image"));
        async move { client.get(url).send().await.unwrap().bytes().await.unwrap() }
    };
    assert_eq!(bytes(first.clone()).await, bytes(second.clone()).await);
    let (_, t1) = app
        .get_json(&format!("/v1/renders/{first}/trace?x=8&y=6"))
        .await;
    let (_, t2) = app
        .get_json(&format!("/v1/renders/{second}/trace?x=8&y=6"))
        .await;
    assert_eq!(t1, t2);

    // ?wait=true on a hit answers the image at once.
    let r = app.post_json("/v1/renders?wait=true", &s).await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.bytes().await.unwrap(), bytes(first.clone()).await);
    assert_eq!(app.metric("raytree_cache_hits_total").await, 2.0);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_changed_scene_a_bypass_or_a_deleted_result_renders_anew() {
    let app = spawn_app().await;
    let s = scene(16, 12);
    let first = app.submit(&s).await;
    app.wait_for_job(&first, Duration::from_secs(20)).await;

    // One value that changes a pixel: a miss.
    let mut moved = s.clone();
    moved["camera"]["eye"][0] = Value::from(0.25);
    let job: Value = app.post_scene(&moved).await.json().await.unwrap();
    assert_eq!(job["cached"], false);
    app.wait_for_job(job["id"].as_str().unwrap(), Duration::from_secs(20))
        .await;

    // cache=false renders again (and does not count as a lookup).
    let misses = app.metric("raytree_cache_misses_total").await;
    let r = app.post_json("/v1/renders?cache=false", &s).await;
    let job: Value = r.json().await.unwrap();
    assert_eq!(job["cached"], false);
    assert_eq!(app.metric("raytree_cache_misses_total").await, misses);
    let again = job["id"].as_str().unwrap().to_owned();
    app.wait_for_job(&again, Duration::from_secs(20)).await;

    // Once every job holding the result is deleted, it is gone for good.
    for id in [&first, &again] {
        assert_eq!(app.delete(id).await.status(), 204);
    }
    let job: Value = app.post_scene(&s).await.json().await.unwrap();
    assert_eq!(job["cached"], false, "{job}");
    let r = app.post_json("/v1/renders?cache=maybe", &s).await;
    let (status, err) = crate::helpers::error_of(r).await;
    assert_eq!(status, 400, "{err}");
    app.stop().await;
}

/// A result shared by cached jobs is charged to `--result-memory-mb` once: re-submitting the
/// same scene any number of times evicts nobody else's result.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cached_resubmits_share_one_charge_and_evict_no_other_result() {
    let app = crate::helpers::spawn_with(raytree::server::ServerConfig {
        result_memory_mb: 1,
        ..crate::helpers::config()
    })
    .await;
    let other = app.submit(&scene(24, 18)).await;
    app.wait_for_job(&other, Duration::from_secs(20)).await;
    let s = scene(160, 120);
    let first = app.submit(&s).await;
    app.wait_for_job(&first, Duration::from_secs(20)).await;
    let charged = app.metric("raytree_stored_bytes").await;
    let png = app
        .client
        .get(app.url(&format!("/v1/renders/{first}/image")))
        .send()
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap()
        .len() as f64;
    // Enough copies that charging each would pass the 1 MiB bound several times over.
    let copies = (3.0 * f64::from(1 << 20) / png).ceil() as usize;
    for _ in 0..copies {
        let job: Value = app.post_scene(&s).await.json().await.unwrap();
        assert_eq!(job["cached"], true, "{job}");
    }
    assert_eq!(
        app.metric("raytree_stored_bytes").await,
        charged,
        "{copies} cached copies of a {png}-byte image charged nothing more"
    );
    let (status, v) = app.get_json(&format!("/v1/renders/{other}")).await;
    assert_eq!((status, v["status"].as_str()), (200, Some("done")), "{v}");
    let (status, _) = app.get_json(&format!("/v1/renders/{first}")).await;
    assert_eq!(status, 200, "the source of the copies is kept too");
    app.stop().await;
}
