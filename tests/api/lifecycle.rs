use crate::helpers::*;
use serde_json::{Value, json};
use std::time::{Duration, Instant};

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn submit_poll_and_fetch_gives_a_decodable_png() {
    let app = spawn_app().await;
    let r = app.post_scene(&scene(40, 30)).await;
    assert_eq!(r.status().as_u16(), 202);
    let loc = r
        .headers()
        .get("location")
        .expect("Location")
        .to_str()
        .unwrap()
        .to_owned();
    let job: Value = r.json().await.unwrap();
    assert_valid("Job", &job);
    assert_eq!(loc, format!("/v1/renders/{}", job["id"].as_str().unwrap()));
    assert_eq!(job["links"]["self"], loc);
    let done = app
        .wait_for_job(job["id"].as_str().unwrap(), Duration::from_secs(30))
        .await;
    assert_eq!(done["status"], "done");
    assert_eq!(done["progress"], 1.0);
    assert!(done["stats"]["rays"]["primary"].as_u64().unwrap() == 1200);
    assert!(done["timings"]["render_ms"].is_u64());
    assert_valid("Job", &done);
    let img = app
        .client
        .get(app.url(done["links"]["image"].as_str().unwrap()))
        .send()
        .await
        .unwrap();
    assert_eq!(img.headers()["content-type"], "image/png");
    let png = image::load_from_memory(&img.bytes().await.unwrap()).unwrap();
    assert_eq!((png.width(), png.height()), (40, 30));
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn wait_true_answers_with_the_png() {
    let app = spawn_app().await;
    let r = app.post_json("/v1/renders?wait=true", &scene(32, 24)).await;
    assert_eq!(r.status().as_u16(), 200);
    assert_eq!(r.headers()["content-type"], "image/png");
    let png = image::load_from_memory(&r.bytes().await.unwrap())
        .unwrap()
        .to_rgb8();
    assert_eq!(png.dimensions(), (32, 24));
    // The same scene rendered by the library gives the same bytes.
    let s = raytree::Scene::from_json(&scene(32, 24).to_string()).unwrap();
    let img = raytree::render(&s.world, Default::default()).unwrap();
    assert_eq!(png.as_raw(), &raytree::film::to_srgb8(&img.pixels));
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn server_sent_events_report_progress_then_the_final_status() {
    let app = spawn_app().await;
    let mut s = scene(400, 300);
    s["render"]["samples"] = serde_json::json!(4);
    let id = app.submit(&s).await;
    let r = app
        .client
        .get(app.url(&format!("/v1/renders/{id}/events")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    assert!(
        r.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/event-stream")
    );
    let text = tokio::time::timeout(Duration::from_secs(60), r.text())
        .await
        .expect("stream ends")
        .unwrap();
    let events: Vec<(&str, Value)> = text
        .split("\n\n")
        .filter_map(|block| {
            let ev = block.lines().find_map(|l| l.strip_prefix("event: "))?;
            let data = block.lines().find_map(|l| l.strip_prefix("data: "))?;
            Some((ev, serde_json::from_str(data).ok()?))
        })
        .collect();
    let (last_ev, last) = events.last().expect("some events");
    assert_eq!(*last_ev, "status");
    assert_eq!(last["status"], "done");
    let progress: Vec<f64> = events
        .iter()
        .filter(|(e, _)| *e == "progress")
        .map(|(_, v)| v["progress"].as_f64().unwrap())
        .collect();
    assert!(!progress.is_empty());
    assert!(
        progress.windows(2).all(|w| w[0] <= w[1]),
        "progress never goes back: {progress:?}"
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn deleting_a_running_job_stops_it_within_a_fraction_of_a_second() {
    let app = spawn_app().await;
    let id = app.submit(&slow_scene()).await;
    app.wait_for_status(&id, "running", Duration::from_secs(10))
        .await;
    tokio::time::sleep(Duration::from_millis(200)).await;
    let t = Instant::now();
    let r = app.delete(&id).await;
    assert_eq!(r.status().as_u16(), 200);
    // The answer is the job once stopped.
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["status"], "cancelled", "{v}");
    // The contract says about 100 ms; allow scheduling noise on a loaded CI machine.
    assert!(
        t.elapsed() < Duration::from_millis(1000),
        "took {:?}",
        t.elapsed()
    );
    // Deleted: unknown from now on, its status, image and trace alike.
    for path in ["", "/image", "/trace?x=0&y=0"] {
        let (status, err) = error_of(
            app.client
                .get(app.url(&format!("/v1/renders/{id}{path}")))
                .send()
                .await
                .unwrap(),
        )
        .await;
        assert_eq!(
            (status, err["code"].as_str()),
            (404, Some("not_found")),
            "{path}"
        );
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_event_stream_of_a_job_deleted_while_running_ends_with_its_cancelled_status() {
    let app = spawn_app().await;
    let id = app.submit(&slow_scene()).await;
    app.wait_for_status(&id, "running", Duration::from_secs(10))
        .await;
    let events = app
        .client
        .get(app.url(&format!("/v1/renders/{id}/events")))
        .send()
        .await
        .unwrap();
    assert_eq!(events.status().as_u16(), 200);
    assert_eq!(app.delete(&id).await.status().as_u16(), 200);
    let body = tokio::time::timeout(Duration::from_secs(10), events.text())
        .await
        .expect("the stream ends")
        .unwrap();
    let last = body
        .split("\n\n")
        .filter(|e| e.contains("event: status"))
        .last()
        .expect("a status event");
    assert!(last.contains("\"status\":\"cancelled\""), "{last}");
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_queue_answers_429_with_retry_after_and_queued_jobs_can_be_cancelled() {
    let app = spawn_with(raytree::server::ServerConfig {
        queue_capacity: 1,
        ..config()
    })
    .await;
    let running = app.submit(&slow_scene()).await;
    app.wait_for_status(&running, "running", Duration::from_secs(10))
        .await;
    let queued = app.submit(&slow_scene()).await;
    let (_, q) = app.get_json(&format!("/v1/renders/{queued}")).await;
    assert_eq!(q["status"], "queued");
    assert_eq!(q["queue_position"], 1);
    let r = app.post_scene(&slow_scene()).await;
    assert_eq!(
        r.headers()
            .get("retry-after")
            .map(|v| v.to_str().unwrap().to_owned()),
        Some("1".into())
    );
    let (status, err) = error_of(r).await;
    assert_eq!(status, 429);
    assert_eq!(err["code"], "queue_full");
    // Cancel the queued job: it never runs.
    let r = app.delete(&queued).await;
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["status"], "cancelled");
    assert!(v["timings"]["render_ms"].is_null());
    let v: Value = app.delete(&running).await.json().await.unwrap();
    assert_eq!(v["status"], "cancelled");
    // Room again.
    let r = app.post_scene(&scene(8, 6)).await;
    assert_eq!(r.status().as_u16(), 202);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn deleting_a_finished_job_forgets_it() {
    let app = spawn_app().await;
    let id = app.submit(&scene(8, 6)).await;
    app.wait_for_job(&id, Duration::from_secs(10)).await;
    let r = app.delete(&id).await;
    assert_eq!(r.status().as_u16(), 204);
    // Deleted, not expired: the job is unknown from now on, and deleting it again is too.
    for _ in 0..2 {
        let (status, err) = error_of(app.delete(&id).await).await;
        assert_eq!((status, err["code"].as_str()), (404, Some("not_found")));
    }
    let (status, v) = app.get_json(&format!("/v1/renders/{id}")).await;
    assert_eq!(
        (status, v["error"]["code"].as_str()),
        (404, Some("not_found"))
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn graceful_shutdown_cancels_queued_work_and_returns_within_the_deadline() {
    let app = spawn_with(raytree::server::ServerConfig {
        shutdown_secs: 0.3,
        ..config()
    })
    .await;
    let running = app.submit(&slow_scene()).await;
    app.wait_for_status(&running, "running", Duration::from_secs(10))
        .await;
    let _queued = app.submit(&slow_scene()).await;
    let took = app.stop().await;
    assert!(took < Duration::from_secs(5), "shutdown took {took:?}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn while_shutting_down_new_jobs_get_503_and_running_ones_can_be_followed() {
    let mut app = spawn_with(raytree::server::ServerConfig {
        shutdown_secs: 1.0,
        ..config()
    })
    .await;
    let (status, _) = app.get_json("/readyz").await;
    assert_eq!(status, 200);
    let running = app.submit(&slow_scene()).await;
    app.wait_for_status(&running, "running", Duration::from_secs(10))
        .await;
    let queued = app.submit(&slow_scene()).await;
    app.signal_stop();
    // The queued job is cancelled at once; the server still answers.
    let job = app
        .wait_for_status(&queued, "cancelled", Duration::from_secs(5))
        .await;
    assert!(
        job["error"].as_str().unwrap().contains("shutting down"),
        "{job}"
    );
    let r = app.post_scene(&scene(8, 6)).await;
    assert!(r.headers().contains_key("retry-after"));
    let (status, err) = error_of(r).await;
    assert_eq!((status, err["code"].as_str()), (503, Some("shutting_down")));
    let (status, _) = app.get_json(&format!("/v1/renders/{running}")).await;
    assert_eq!(status, 200);
    // Alive, but not ready for work.
    let (status, _) = app.get_json("/healthz").await;
    assert_eq!(status, 200);
    let (status, v) = app.get_json("/readyz").await;
    assert_eq!(
        (status, v["error"]["code"].as_str()),
        (503, Some("shutting_down"))
    );
    let took = app.stop().await;
    assert!(took < Duration::from_secs(5), "shutdown took {took:?}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn metrics_count_jobs_and_rays() {
    let app = spawn_app().await;
    let id = app.submit(&scene(16, 12)).await;
    let job = app.wait_for_job(&id, Duration::from_secs(10)).await;
    assert_eq!(
        job["stats"]["pixels"]["smooth"], 0,
        "uniform sampling: {job}"
    );
    let mut adaptive = scene(20, 10);
    adaptive["render"]["adaptive"] = serde_json::json!({"threshold": 0.05, "max_samples": 16});
    let id = app.submit(&adaptive).await;
    let job = app.wait_for_job(&id, Duration::from_secs(10)).await;
    let p = &job["stats"]["pixels"];
    let counts: Vec<u64> = ["smooth", "checked", "refined"]
        .iter()
        .map(|k| p[k].as_u64().unwrap())
        .collect();
    assert_eq!(counts.iter().sum::<u64>(), 200, "{job}");
    assert!(counts[2] > 0, "the sphere edges are refined: {job}");
    let text = app.metrics_text().await;
    for needle in [
        "raytree_queue_depth 0".to_string(),
        "# TYPE raytree_traversal_isa gauge".to_string(),
        "raytree_jobs{state=\"done\"} 2".to_string(),
        "raytree_rays_total{kind=\"primary\"}".to_string(),
        format!(
            "raytree_adaptive_pixels_total{{treatment=\"smooth\"}} {}",
            counts[0]
        ),
        format!(
            "raytree_adaptive_pixels_total{{treatment=\"refined\"}} {}",
            counts[2]
        ),
        "# TYPE raytree_render_seconds_total counter".to_string(),
        "raytree_rays_per_second".to_string(),
        "raytree_branches_terminated_total{reason=\"miss\"}".to_string(),
    ] {
        assert!(text.contains(needle.as_str()), "{needle} in\n{text}");
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn health_and_openapi_are_served() {
    let app = spawn_app().await;
    let (status, v) = app.get_json("/healthz").await;
    assert_eq!((status, v["status"].as_str()), (200, Some("ok")));
    let (status, spec) = app.get_json("/openapi.json").await;
    assert_eq!(status, 200);
    let yaml: Value =
        serde_yaml_ng::from_str(&std::fs::read_to_string("api/openapi.yaml").unwrap()).unwrap();
    // The file, with the scene schema inlined and bounded by this server's limits.
    assert_eq!(
        spec["paths"].as_object().map(|p| p.len()),
        yaml["paths"].as_object().map(|p| p.len())
    );
    let mut responses = yaml["components"]["responses"].clone();
    responses.as_object_mut().unwrap().remove("Unauthorized");
    assert_eq!(spec["components"]["responses"], responses);
    // A server without --api-keys asks for none: no bearer scheme, no 401 anywhere.
    assert!(spec.get("security").is_none(), "{}", spec["security"]);
    assert!(spec["components"].get("securitySchemes").is_none());
    let text = spec.to_string();
    assert!(!text.contains("\"401\"") && !text.contains("Unauthorized"));
    // Otherwise, with the default limits, what is served is api/openapi.json.
    let file: Value =
        serde_json::from_str(&std::fs::read_to_string("api/openapi.json").unwrap()).unwrap();
    assert_eq!(
        spec["paths"].as_object().map(|p| p.len()),
        file["paths"].as_object().map(|p| p.len())
    );
    assert!(
        spec["components"]["schemas"] == file["components"]["schemas"],
        "the served schemas differ from api/openapi.json's"
    );
    let camera = &spec["components"]["schemas"]["CameraDesc"]["properties"];
    assert_eq!(camera["width"]["maximum"], config().max_dimension);
    assert_eq!(
        spec["components"]["schemas"]["Scene"]["properties"]["camera"]["$ref"],
        "#/components/schemas/CameraDesc"
    );
    app.stop().await;
}

#[tokio::test]
async fn a_running_job_shows_the_rays_counted_so_far_in_its_status_and_events() {
    let app = spawn_app().await;
    let mut s = scene(640, 480);
    s["render"]["adaptive"] = serde_json::json!({"threshold": 0.0001, "max_samples": 64});
    let id = app.submit(&s).await;
    let start = std::time::Instant::now();
    let mut seen = None;
    while start.elapsed() < Duration::from_secs(60) {
        let (_, v) = app.get_json(&format!("/v1/renders/{id}")).await;
        if v["status"] == "running" && v["stats"]["rays"]["primary"].as_u64().unwrap_or(0) > 0 {
            seen = Some(v);
            break;
        }
        assert_ne!(
            v["status"], "done",
            "finished before it was seen running: {v}"
        );
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    let v = seen.expect("a running job with rays counted");
    assert!(v["progress"].as_f64().unwrap() < 1.0);
    // The event stream's progress events carry them too.
    let r = app
        .client
        .get(app.url(&format!("/v1/renders/{id}/events")))
        .send()
        .await
        .unwrap();
    let mut body = r.bytes_stream();
    let mut text = String::new();
    while let Some(Ok(chunk)) = futures_util::StreamExt::next(&mut body).await {
        text.push_str(&String::from_utf8_lossy(&chunk));
        if text.contains("\"stats\"") {
            break;
        }
    }
    assert!(
        text.contains("event: progress") && text.contains("\"primary\""),
        "{text}"
    );
    app.delete(&id).await;
}

/// Under lower limits the served document's defaults stay within its maxima: a default past
/// a limit is dropped and its field required, which is what the server does with a scene
/// that leaves it out.
#[tokio::test]
async fn the_served_document_describes_a_server_with_lower_limits() {
    let app = spawn_with(raytree::server::ServerConfig {
        max_dimension: 256,
        max_samples: 4,
        ..config()
    })
    .await;
    let (_, spec) = app.get_json("/openapi.json").await;
    let schemas = &spec["components"]["schemas"];
    fn check(v: &Value, at: &str) {
        if let Some(o) = v.as_object() {
            if let (Some(d), Some(m)) = (
                o.get("default").and_then(Value::as_f64),
                o.get("maximum").and_then(Value::as_f64),
            ) {
                assert!(d <= m, "{at}: default {d} past its maximum {m}");
            }
            for (k, x) in o {
                check(x, &format!("{at}/{k}"));
            }
        }
    }
    check(schemas, "components/schemas");
    let camera = &schemas["CameraDesc"];
    assert!(
        camera["required"]
            .as_array()
            .unwrap()
            .contains(&json!("width")),
        "{camera}"
    );
    let mut scene = tiny_scene();
    scene["camera"].as_object_mut().unwrap().remove("width");
    let (status, e) = error_of(app.post_scene(&scene).await).await;
    assert_eq!(
        (status, e["path"].as_str()),
        (422, Some("camera.width")),
        "{e}"
    );
    app.stop().await;
}
