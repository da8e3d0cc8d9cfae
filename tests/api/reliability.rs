//! Bounds that hold before the work (the ray tree's elements, the ray budget, a key's quota),
//! the store against its disk, and the drain at shutdown.

use crate::helpers::{config, error_of, scene, slow_scene, spawn_with};
use raytree::server::{ServerConfig, hash_hex};
use serde_json::{Value, json};

/// A scene of `lights` lights over a mirror floor and a mirror ball: every node of its tree
/// holds a feeler per light.
fn many_lights(lights: usize, depth: u32) -> Value {
    let mut s = scene(8, 8);
    s["render"]["max_depth"] = json!(depth);
    s["materials"]["floor"]["specular"] = json!(0.8);
    s["lights"] = json!(
        (0..lights)
            .map(|i| json!({"type": "point", "position": [i as f64 * 0.1 - 2.0, 6, -4]}))
            .collect::<Vec<_>>()
    );
    s
}

fn count(n: &Value) -> usize {
    1 + n["shadow_rays"].as_array().map_or(0, Vec::len)
        + n["children"]
            .as_array()
            .map_or(0, |c| c.iter().map(count).sum())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_ray_trees_shadow_feelers_count_against_its_limit() {
    let app = spawn_with(ServerConfig {
        max_tree_nodes: 400,
        ..config()
    })
    .await;
    // Few nodes (11, through the glass ball), many feelers: 150 lights a node.
    let r = app
        .post_json(
            "/v1/trace",
            &json!({"scene": many_lights(150, 3), "pixel": [2, 5]}),
        )
        .await;
    let (status, err) = error_of(r).await;
    assert_eq!(status, 422, "{err}");
    assert!(
        err["message"].as_str().unwrap().contains("shadow feelers"),
        "{err}"
    );
    // Under the limit, the tree holds its feelers and is within it.
    let r = app
        .post_json(
            "/v1/trace",
            &json!({"scene": many_lights(3, 2), "pixel": [4, 4]}),
        )
        .await;
    assert_eq!(r.status(), 200);
    let tree: Value = r.json().await.unwrap();
    let n: usize = tree["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| count(&s["ray"]))
        .sum();
    assert!(n > 3 && n <= 400, "{n} elements");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_ray_tree_past_the_ray_budget_is_refused_as_budget_exceeded() {
    let app = spawn_with(ServerConfig {
        max_rays_per_job: 20,
        ..config()
    })
    .await;
    let r = app
        .post_json(
            "/v1/trace",
            &json!({"scene": many_lights(40, 4), "pixel": [4, 4]}),
        )
        .await;
    let (status, err) = error_of(r).await;
    assert_eq!(
        (status, err["code"].as_str()),
        (422, Some("budget_exceeded")),
        "{err}"
    );
    // The library stops the tree where the budget is spent.
    let mut s = many_lights(40, 4);
    s["render"]["max_rays"] = json!(20);
    let s = raytree::Scene::from_json(&s.to_string()).unwrap();
    let e = raytree::render::trace_pixel_limited(&s.world, 4, 4, 1_000_000).unwrap_err();
    assert_eq!(e, raytree::render::TreeTooLarge::Budget { limit: 20 });
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_key_at_its_quota_of_jobs_gets_no_ray_tree_built() {
    let (alice, bob) = (raytree::server::new_key(), raytree::server::new_key());
    let file = std::env::temp_dir().join(format!("raytree-keys-traces-{}", std::process::id()));
    std::fs::write(
        &file,
        format!("alice {}\nbob {}\n", hash_hex(&alice), hash_hex(&bob)),
    )
    .unwrap();
    let app = spawn_with(ServerConfig {
        api_keys: Some(file.clone()),
        key_max_jobs: 1,
        ..config()
    })
    .await;
    let r = app
        .client
        .post(app.url("/v1/renders"))
        .bearer_auth(&alice)
        .json(&slow_scene())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 202);
    let trace = |key: &str| {
        app.client
            .post(app.url("/v1/trace"))
            .bearer_auth(key)
            .json(&json!({"scene": scene(16, 12), "pixel": [8, 6]}))
            .send()
    };
    let (status, err) = error_of(trace(&alice).await.unwrap()).await;
    assert_eq!((status, err["code"].as_str()), (429, Some("too_many_jobs")));
    assert_eq!(trace(&bob).await.unwrap().status(), 200, "another key");
    let _ = std::fs::remove_file(&file);
}

/// A scene whose pixels cast thousands of rays each: glass spheres with an index per channel
/// (each refraction splits in three) in a box of mirrors, deep.
fn deep_scene(width: u32, height: u32) -> Value {
    let mut s = scene(width, height);
    s["render"]["max_depth"] = json!(12);
    s["render"]["min_weight"] = json!(0.0);
    s["render"]["samples"] = json!(4);
    s["materials"]["glass"]["ior"] = json!([1.4, 1.5, 1.6]);
    s["materials"]["floor"]["specular"] = json!(0.9);
    s["materials"]["mirror"]["specular"] = json!(0.9);
    // Inside a box of mirrors: no ray leaves before the depth limit.
    s["objects"].as_array_mut().unwrap().push(
        json!({"type": "box", "min": [-10, -1, -10], "max": [10, 10, 10], "material": "mirror"}),
    );
    s
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_render_stops_at_its_ray_budget_and_reports_the_rays_it_cast() {
    // The scene casts about 390,000 rays.
    let budget = 100_000u64;
    let app = spawn_with(ServerConfig {
        max_rays_per_job: budget,
        ..config()
    })
    .await;
    for adaptive in [false, true] {
        let mut s = deep_scene(32, 24);
        if adaptive {
            s["render"]["adaptive"] = json!({"threshold": 0.01, "max_samples": 16});
        }
        let id = app.submit(&s).await;
        let job = app
            .wait_for_job(&id, std::time::Duration::from_secs(120))
            .await;
        assert_eq!(job["status"], "failed", "{job}");
        assert_eq!(job["error_code"], "budget_exceeded", "{job}");
        let r = &job["stats"]["rays"];
        let cast: u64 = ["primary", "shadow", "reflection", "refraction"]
            .iter()
            .map(|k| r[k].as_u64().unwrap())
            .sum();
        // Past the budget by at most what each render thread casts between two charges and
        // one sample's worth: far from the band of pixels it once ran on.
        assert!(
            cast > budget / 2 && cast < 2 * budget,
            "adaptive {adaptive}: {cast} rays reported for a budget of {budget}"
        );
    }
}

/// A keys file with alice and bob, and their keys.
fn two_keys(tag: &str) -> (String, String, std::path::PathBuf) {
    let (alice, bob) = (raytree::server::new_key(), raytree::server::new_key());
    let file = std::env::temp_dir().join(format!("raytree-keys-{tag}-{}", std::process::id()));
    std::fs::write(
        &file,
        format!("alice {}\nbob {}\n", hash_hex(&alice), hash_hex(&bob)),
    )
    .unwrap();
    (alice, bob, file)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn each_key_has_a_result_cache_of_its_own() {
    let (alice, bob, file) = two_keys("cache");
    let app = spawn_with(ServerConfig {
        api_keys: Some(file.clone()),
        ..config()
    })
    .await;
    let submit = |key: &str| {
        app.client
            .post(app.url("/v1/renders?wait=true"))
            .bearer_auth(key)
            .json(&scene(24, 18))
            .send()
    };
    let status = |key: &str| {
        let key = key.to_owned();
        let app = &app;
        async move {
            let r = app
                .client
                .post(app.url("/v1/renders"))
                .bearer_auth(&key)
                .json(&scene(24, 18))
                .send()
                .await
                .unwrap();
            r.json::<Value>().await.unwrap()
        }
    };
    assert_eq!(submit(&alice).await.unwrap().status(), 200);
    // Bob sending the scene Alice rendered learns nothing of it: his is rendered anew.
    assert_eq!(status(&bob).await["cached"], false);
    assert_eq!(status(&alice).await["cached"], true);
    let _ = std::fs::remove_file(&file);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_bearer_scheme_is_case_insensitive() {
    let (alice, _, file) = two_keys("scheme");
    let app = spawn_with(ServerConfig {
        api_keys: Some(file.clone()),
        ..config()
    })
    .await;
    for scheme in ["Bearer", "bearer", "BEARER", "bEaReR"] {
        let r = app
            .client
            .get(app.url("/v1/renders/00000000-0000-0000-0000-000000000000"))
            .header("authorization", format!("{scheme} {alice}"))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 404, "{scheme}: known key, unknown job");
    }
    let r = app
        .client
        .get(app.url("/v1/renders/00000000-0000-0000-0000-000000000000"))
        .header("authorization", format!("Basic {alice}"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 401);
    let _ = std::fs::remove_file(&file);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_key_sent_in_the_query_string_is_not_logged() {
    let port = {
        let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        l.local_addr().unwrap().port()
    };
    let log = std::env::temp_dir().join(format!("raytree-log-{}", std::process::id()));
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args([
            "serve",
            "--addr",
            &format!("127.0.0.1:{port}"),
            "--threads",
            "1",
        ])
        .env("RAYTREE_LOG", "info")
        .stdout(std::process::Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .unwrap();
    let base = format!("http://127.0.0.1:{port}");
    let client = reqwest::Client::new();
    let secret = raytree::server::new_key();
    let mut answered = false;
    for _ in 0..200 {
        if let Ok(r) = client
            .get(format!(
                "{base}/v1/renders/00000000-0000-0000-0000-000000000000?api_key={secret}&x=1"
            ))
            .send()
            .await
        {
            answered = r.status() == 404;
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    }
    let _ = child.kill();
    let _ = child.wait();
    let text = std::fs::read_to_string(&log).unwrap();
    let _ = std::fs::remove_file(&log);
    assert!(answered, "{text}");
    assert!(!text.contains(&secret), "the key is in the log:\n{text}");
    assert!(text.contains("api_key=[redacted]&x=1"), "{text}");
}
