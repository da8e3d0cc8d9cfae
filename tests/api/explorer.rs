//! What the explorer page stands on: the page and its files, the examples, validation
//! without a job, and an adaptive job's pixel classes.

use crate::helpers::*;
use serde_json::{Value, json};
use std::time::Duration;

fn whitted(width: u32, height: u32) -> Value {
    let mut v: Value =
        serde_json::from_str(&std::fs::read_to_string("scenes/whitted.json").unwrap()).unwrap();
    v["camera"]["width"] = width.into();
    v["camera"]["height"] = height.into();
    v
}

#[tokio::test]
async fn the_page_and_its_files_come_from_the_binary_with_a_same_origin_policy() {
    let app = spawn_app().await;
    let page = app.client.get(app.url("/")).send().await.unwrap();
    assert_eq!(page.status(), 200);
    let csp = page.headers()["content-security-policy"]
        .to_str()
        .unwrap()
        .to_owned();
    assert!(csp.contains("default-src 'self'"), "{csp}");
    assert!(
        page.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/html")
    );
    let html = page.text().await.unwrap();
    // Every file the page names is served, and nothing is fetched from elsewhere.
    for file in [
        "app.js",
        "tree.js",
        "view3d.js",
        "geometry.js",
        "style.css",
        "docs.js",
        "docs.css",
    ] {
        let r = app
            .client
            .get(app.url(&format!("/explorer/{file}")))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 200, "{file}");
        let body = r.text().await.unwrap();
        assert!(
            !body.contains("http://") && !body.contains("https://"),
            "{file} names another site"
        );
    }
    assert!(!html.contains("https://") && !html.contains("http://"));
    let docs = app.client.get(app.url("/docs")).send().await.unwrap();
    assert_eq!(docs.status(), 200);
    assert!(docs.headers().contains_key("content-security-policy"));
    assert!(docs.text().await.unwrap().contains("/explorer/docs.js"));
    let (status, err) = app.get_json("/explorer/nothing.js").await;
    assert_eq!(
        (status, err["error"]["code"].as_str()),
        (404, Some("not_found"))
    );
}

#[tokio::test]
async fn every_example_is_listed_and_served_as_in_scenes() {
    let app = spawn_app().await;
    let (status, list) = app.get_json("/v1/examples").await;
    assert_eq!(status, 200);
    let names: Vec<&str> = list["examples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["name"].as_str().unwrap())
        .collect();
    assert!(names.contains(&"whitted"), "{names:?}");
    for name in names {
        let r = app
            .client
            .get(app.url(&format!("/v1/examples/{name}")))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 200);
        let served = r.text().await.unwrap();
        let file = std::fs::read_to_string(format!("scenes/{name}.json")).unwrap();
        assert_eq!(served, file, "{name}");
    }
    assert_eq!(app.get_json("/v1/examples/nope").await.0, 404);
}

#[tokio::test]
async fn validate_says_what_a_submit_would_and_queues_nothing() {
    let app = spawn_app().await;
    let r = app.post_json("/v1/validate", &whitted(64, 48)).await;
    assert_eq!(r.status(), 200);
    let v: Value = r.json().await.unwrap();
    assert_eq!(
        (v["valid"].as_bool(), v["width"].as_u64()),
        (Some(true), Some(64))
    );
    assert!(v["estimated_max_rays"].as_f64().unwrap() > 0.0);
    let mut bad = whitted(64, 48);
    bad["objects"][1]["radius"] = json!(-1);
    let r = app.post_json("/v1/validate", &bad).await;
    assert_eq!(r.status(), 422);
    let err: Value = r.json().await.unwrap();
    assert_eq!(err["error"]["path"], "objects[1].radius");
    let r = app
        .client
        .post(app.url("/v1/validate"))
        .header("content-type", "application/json")
        .body("{\"camera\": ")
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 400);
    assert_eq!(app.metric("raytree_jobs_submitted_total").await, 0.0);
}

#[tokio::test]
async fn an_adaptive_job_keeps_its_pixel_classes_and_a_uniform_one_has_none() {
    let app = spawn_app().await;
    let mut scene = whitted(48, 36);
    scene["render"]["adaptive"] = json!({"threshold": 0.02, "max_samples": 16});
    let id = app.submit(&scene).await;
    let job = app.wait_for_job(&id, Duration::from_secs(60)).await;
    let r = app
        .client
        .get(app.url(&format!("/v1/renders/{id}/classes")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    let png = r.bytes().await.unwrap();
    let img = image::load_from_memory(&png).unwrap().into_luma8();
    assert_eq!(img.dimensions(), (48, 36));
    // The map counts what the job's stats count.
    let count = |v: u8| img.pixels().filter(|p| p.0[0] == v).count() as u64;
    let px = &job["stats"]["pixels"];
    assert_eq!(count(85), px["smooth"].as_u64().unwrap());
    assert_eq!(count(170), px["checked"].as_u64().unwrap());
    assert_eq!(count(255), px["refined"].as_u64().unwrap());
    assert_eq!(count(85) + count(170) + count(255), 48 * 36);
    let uniform = app.submit(&whitted(16, 12)).await;
    app.wait_for_job(&uniform, Duration::from_secs(60)).await;
    let (status, err) = app
        .get_json(&format!("/v1/renders/{uniform}/classes"))
        .await;
    assert_eq!(
        (status, err["error"]["code"].as_str()),
        (409, Some("no_pixel_classes")),
        "{err}"
    );
    assert!(
        err["error"]["message"]
            .as_str()
            .unwrap()
            .contains("not rendered adaptively")
    );
}
