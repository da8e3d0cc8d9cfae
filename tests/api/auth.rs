//! API keys: who may call, who sees which jobs, and each key's own limits.

use crate::helpers::{config, error_of, scene, slow_scene, spawn_with, tiny_scene};
use raytree::server::{ServerConfig, hash_hex};
use std::time::Duration;

struct Keys {
    alice: String,
    bob: String,
    file: std::path::PathBuf,
}

fn keys(tag: &str) -> Keys {
    let (alice, bob) = (raytree::server::new_key(), raytree::server::new_key());
    let file = std::env::temp_dir().join(format!("raytree-keys-{tag}-{}", std::process::id()));
    std::fs::write(
        &file,
        format!(
            "# test keys\nalice {}\nbob {}\n",
            hash_hex(&alice),
            hash_hex(&bob)
        ),
    )
    .unwrap();
    Keys { alice, bob, file }
}

fn with_keys(k: &Keys) -> ServerConfig {
    ServerConfig {
        api_keys: Some(k.file.clone()),
        ..config()
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_keys_each_key_sees_and_deletes_only_its_own_jobs() {
    let k = keys("own");
    let app = spawn_with(with_keys(&k)).await;
    let post = |key: Option<&str>| {
        let r = app.client.post(app.url("/v1/renders")).json(&tiny_scene());
        match key {
            Some(key) => r.bearer_auth(key),
            None => r,
        }
    };
    let r = post(None).send().await.unwrap();
    assert_eq!(r.headers()["www-authenticate"], "Bearer");
    let (status, err) = error_of(r).await;
    assert_eq!((status, err["code"].as_str()), (401, Some("unauthorized")));
    let (status, _) = error_of(post(Some("rt_not_a_key")).send().await.unwrap()).await;
    assert_eq!(status, 401);
    let r = post(Some(&k.alice)).send().await.unwrap();
    assert_eq!(r.status(), 202);
    let id = r.json::<serde_json::Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_owned();
    let get = |key: &str, path: String| app.client.get(app.url(&path)).bearer_auth(key).send();
    assert_eq!(
        get(&k.alice, format!("/v1/renders/{id}"))
            .await
            .unwrap()
            .status(),
        200
    );
    for path in [
        format!("/v1/renders/{id}"),
        format!("/v1/renders/{id}/image"),
        format!("/v1/renders/{id}/trace?x=1&y=1"),
    ] {
        assert_eq!(
            get(&k.bob, path).await.unwrap().status(),
            404,
            "bob cannot see alice's job"
        );
    }
    let r = app
        .client
        .delete(app.url(&format!("/v1/renders/{id}")))
        .bearer_auth(&k.bob)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 404, "nor delete it");
    assert_eq!(
        get(&k.alice, format!("/v1/renders/{id}"))
            .await
            .unwrap()
            .status(),
        200
    );
    // The service's own endpoints need no key.
    for path in ["/healthz", "/readyz", "/metrics", "/openapi.json"] {
        assert_eq!(
            app.client.get(app.url(path)).send().await.unwrap().status(),
            200,
            "{path}"
        );
    }
    // Its document says a key is needed, and where a request without one gets 401.
    let (_, spec) = app.get_json("/openapi.json").await;
    assert_eq!(spec["security"], serde_json::json!([{"bearer": []}]));
    assert_eq!(
        spec["components"]["securitySchemes"]["bearer"]["scheme"],
        "bearer"
    );
    assert_eq!(
        spec["paths"]["/v1/renders"]["post"]["responses"]["401"]["$ref"],
        "#/components/responses/Unauthorized"
    );
    let _ = std::fs::remove_file(&k.file);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_key_is_held_to_its_own_jobs_and_request_rate() {
    let k = keys("quota");
    let app = spawn_with(ServerConfig {
        key_max_jobs: 2,
        ..with_keys(&k)
    })
    .await;
    let submit = |key: &str| {
        app.client
            .post(app.url("/v1/renders"))
            .bearer_auth(key)
            .json(&slow_scene())
            .send()
    };
    assert_eq!(submit(&k.alice).await.unwrap().status(), 202);
    assert_eq!(submit(&k.alice).await.unwrap().status(), 202);
    let r = submit(&k.alice).await.unwrap();
    assert!(r.headers().contains_key("retry-after"));
    let (status, err) = error_of(r).await;
    assert_eq!((status, err["code"].as_str()), (429, Some("too_many_jobs")));
    assert_eq!(
        submit(&k.bob).await.unwrap().status(),
        202,
        "another key is not held back"
    );
    drop(app);

    let app = spawn_with(ServerConfig {
        key_rate: 1.0,
        key_burst: 3.0,
        ..with_keys(&k)
    })
    .await;
    let lookup = |key: &str| {
        app.client
            .get(app.url("/v1/renders/00000000-0000-0000-0000-000000000000"))
            .bearer_auth(key)
            .send()
    };
    let mut codes = Vec::new();
    for _ in 0..5 {
        let r = lookup(&k.alice).await.unwrap();
        codes.push(r.status().as_u16());
        if r.status() == 429 {
            assert!(
                r.headers()["retry-after"]
                    .to_str()
                    .unwrap()
                    .parse::<u64>()
                    .unwrap()
                    >= 1
            );
            let (_, err) = error_of(r).await;
            assert_eq!(err["code"], "rate_limited");
        }
    }
    assert_eq!(&codes[..3], &[404, 404, 404], "{codes:?}");
    assert_eq!(codes[4], 429, "{codes:?}");
    let r = lookup(&k.bob).await.unwrap();
    assert_eq!(r.status(), 404, "bob has a bucket of his own");
    let _ = std::fs::remove_file(&k.file);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_key_over_its_result_memory_loses_its_own_oldest_results_not_another_keys() {
    let k = keys("memory");
    let app = spawn_with(ServerConfig {
        key_result_memory_mb: 1,
        ..with_keys(&k)
    })
    .await;
    // Each render a scene of its own (its seed): the same scene again would share one result.
    let seed = std::sync::atomic::AtomicU64::new(1);
    let run = |key: String| {
        let app = &app;
        let mut s = scene(1024, 768);
        s["render"]["seed"] =
            serde_json::json!(seed.fetch_add(1, std::sync::atomic::Ordering::Relaxed));
        async move {
            let r = app
                .client
                .post(app.url("/v1/renders"))
                .bearer_auth(&key)
                .json(&s)
                .send()
                .await
                .unwrap();
            let id = r.json::<serde_json::Value>().await.unwrap()["id"]
                .as_str()
                .unwrap()
                .to_owned();
            for _ in 0..500 {
                let v: serde_json::Value = app
                    .client
                    .get(app.url(&format!("/v1/renders/{id}")))
                    .bearer_auth(&key)
                    .send()
                    .await
                    .unwrap()
                    .json()
                    .await
                    .unwrap();
                if v["status"] == "done" {
                    break;
                }
                tokio::time::sleep(Duration::from_millis(20)).await;
            }
            id
        }
    };
    let bobs = run(k.bob.clone()).await;
    let mut alices = Vec::new();
    for _ in 0..12 {
        alices.push(run(k.alice.clone()).await);
    }
    let status = |key: &str, id: &str| {
        let (app, key, id) = (&app, key.to_owned(), id.to_owned());
        async move {
            app.client
                .get(app.url(&format!("/v1/renders/{id}/image")))
                .bearer_auth(&key)
                .send()
                .await
                .unwrap()
                .status()
                .as_u16()
        }
    };
    assert_eq!(
        status(&k.alice, &alices[0]).await,
        410,
        "alice's oldest result was evicted"
    );
    assert_eq!(
        status(&k.alice, &alices[11]).await,
        200,
        "her newest is kept"
    );
    assert_eq!(
        status(&k.bob, &bobs).await,
        200,
        "bob's result is not hers to evict"
    );
    let _ = std::fs::remove_file(&k.file);
}

#[tokio::test]
async fn cors_answers_a_preflight_from_a_configured_origin() {
    let app = spawn_with(ServerConfig {
        cors_origins: vec!["http://viewer.example".into()],
        ..config()
    })
    .await;
    let r = app
        .client
        .request(reqwest::Method::OPTIONS, app.url("/v1/renders"))
        .header("origin", "http://viewer.example")
        .header("access-control-request-method", "POST")
        .header("access-control-request-headers", "content-type")
        .send()
        .await
        .unwrap();
    assert_eq!(
        r.headers()["access-control-allow-origin"],
        "http://viewer.example"
    );
    let r = app
        .client
        .get(app.url("/healthz"))
        .header("origin", "http://other.example")
        .send()
        .await
        .unwrap();
    assert!(!r.headers().contains_key("access-control-allow-origin"));
}
