//! `raytree serve --redis`: API nodes that keep no job state, over real processes: nodes,
//! workers and a Redis of the test's own, driven over HTTP as a client would.

use super::*;
use reqwest::blocking::Client;
use serde_json::Value;

/// An API node process on a free loopback port.
struct Node {
    child: Child,
    base: String,
    port: u16,
}

impl Drop for Node {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn node(url: &str, extra: &[&str]) -> Node {
    node_on(url, free_port(), extra)
}

fn node_on(url: &str, port: u16, extra: &[&str]) -> Node {
    let child = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args([
            "serve",
            "--redis",
            url,
            "--addr",
            &format!("127.0.0.1:{port}"),
        ])
        .args(["--tile", "32"])
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let base = format!("http://127.0.0.1:{port}");
    let start = Instant::now();
    while Client::new().get(format!("{base}/healthz")).send().is_err() {
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "node did not start"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    Node { child, base, port }
}

impl Node {
    fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    /// POST a scene; the status and the JSON answer.
    fn submit(&self, text: &str, query: &str) -> (u16, Value) {
        let r = Client::new()
            .post(self.url(&format!("/v1/renders{query}")))
            .header("content-type", "application/json")
            .body(text.to_owned())
            .send()
            .unwrap();
        (r.status().as_u16(), r.json().unwrap_or(Value::Null))
    }

    fn job(&self, id: &str) -> (u16, Value) {
        let r = Client::new()
            .get(self.url(&format!("/v1/renders/{id}")))
            .send()
            .unwrap();
        (r.status().as_u16(), r.json().unwrap_or(Value::Null))
    }

    fn image(&self, id: &str) -> (u16, Vec<u8>) {
        let r = Client::new()
            .get(self.url(&format!("/v1/renders/{id}/image")))
            .send()
            .unwrap();
        (r.status().as_u16(), r.bytes().unwrap().to_vec())
    }

    /// Polls until `done` holds for the job (as this node answers).
    fn wait(&self, id: &str, limit: Duration, done: impl Fn(&Value) -> bool) -> Value {
        let start = Instant::now();
        loop {
            if let Ok(r) = Client::new()
                .get(self.url(&format!("/v1/renders/{id}")))
                .send()
                && let Ok(v) = r.json::<Value>()
                && done(&v)
            {
                return v;
            }
            assert!(start.elapsed() < limit, "timed out waiting for job {id}");
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

fn id_of(v: &Value) -> String {
    v["id"].as_str().expect("a job id").to_owned()
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn one_node_and_three_workers_one_killed_mid_frame_give_the_embedded_bytes() {
    let redis = start_redis();
    let api = node(&redis.url, &[]);
    let text = scene_text(320, 240);
    let (status, job) = api.submit(&text, "");
    assert_eq!(status, 202, "{job}");
    let id = id_of(&job);
    let mut doomed = worker(&redis.url, "doomed");
    let _others = [worker(&redis.url, "a"), worker(&redis.url, "b")];
    api.wait(&id, Duration::from_secs(60), |j| {
        j["progress"].as_f64().unwrap_or(0.0) >= 0.05
    });
    doomed.0.kill().unwrap();
    let _ = doomed.0.wait();
    let done = api.wait(&id, Duration::from_secs(120), |j| j["status"] == "done");
    assert_eq!(done["progress"], 1.0);
    // Counted once per tile, however often a tile was rendered: the pixels' classes as the
    // embedded render has them; the rays a few percent more (each tile traces the corner
    // rays on its edges, which the whole frame traces once).
    let embedded = render(&Scene::from_json(&text).unwrap().world, Default::default()).unwrap();
    let expect = serde_json::to_value(embedded.stats).unwrap();
    assert_eq!(done["stats"]["pixels"], expect["pixels"], "pixel classes");
    for kind in ["primary", "shadow", "reflection", "refraction"] {
        let (got, whole) = (
            done["stats"]["rays"][kind].as_f64().unwrap(),
            expect["rays"][kind].as_f64().unwrap(),
        );
        assert!(
            got >= whole && got <= whole * 1.05,
            "{kind} rays: {got} against {whole} for the whole frame"
        );
    }
    let (status, png) = api.image(&id);
    assert_eq!(status, 200);
    assert!(
        png == embedded_png(&text),
        "the PNG differs from the embedded render"
    );
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn two_nodes_share_jobs_polls_events_traces_and_deletes() {
    let redis = start_redis();
    let (a, b) = (node(&redis.url, &[]), node(&redis.url, &[]));
    let text = scene_text(96, 72);
    let (status, job) = a.submit(&text, "");
    assert_eq!(status, 202, "{job}");
    let id = id_of(&job);
    // No worker yet: B sees it queued.
    let (status, seen) = b.job(&id);
    assert_eq!((status, seen["status"].as_str()), (200, Some("queued")));
    let _w = worker(&redis.url, "w");
    // B's event stream follows it to the end.
    let events = Client::builder()
        .timeout(Duration::from_secs(60))
        .build()
        .unwrap()
        .get(b.url(&format!("/v1/renders/{id}/events")))
        .send()
        .unwrap()
        .text()
        .unwrap();
    assert!(events.contains("event: status"), "{events}");
    assert!(events.contains("\"status\":\"done\""), "{events}");
    let (_, png) = b.image(&id);
    assert!(png == embedded_png(&text), "the PNG differs");
    // A pixel's ray tree from B is the one a one-off trace on A gives.
    let job_tree: Value = Client::new()
        .get(b.url(&format!("/v1/renders/{id}/trace?x=40&y=30")))
        .send()
        .unwrap()
        .json()
        .unwrap();
    let scene: Value = serde_json::from_str(&text).unwrap();
    let direct: Value = Client::new()
        .post(a.url("/v1/trace"))
        .json(&serde_json::json!({"scene": scene, "pixel": [40, 30]}))
        .send()
        .unwrap()
        .json()
        .unwrap();
    assert_eq!(job_tree, direct);
    // Submitted again on B: the cache answers, B's metrics count it.
    let (status, again) = b.submit(&text, "");
    assert_eq!((status, again["cached"].as_bool()), (202, Some(true)));
    let metrics = Client::new()
        .get(b.url("/metrics"))
        .send()
        .unwrap()
        .text()
        .unwrap();
    assert!(metrics.contains("raytree_cache_hits_total 1"), "{metrics}");
    // Deleted on B: A no longer knows it.
    let r = Client::new()
        .delete(b.url(&format!("/v1/renders/{id}")))
        .send()
        .unwrap();
    assert_eq!(r.status().as_u16(), 204);
    assert_eq!(a.job(&id).0, 404);
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn an_api_node_killed_mid_job_loses_nothing_and_the_restarted_one_serves_it() {
    let redis = start_redis();
    let mut api = node(&redis.url, &[]);
    let text = scene_text(320, 240);
    let (_, job) = api.submit(&text, "");
    let id = id_of(&job);
    let _w = worker(&redis.url, "w");
    api.wait(&id, Duration::from_secs(60), |j| j["status"] == "running");
    let port = api.port;
    api.child.kill().unwrap();
    let _ = api.child.wait();
    drop(api);
    let api = node_on(&redis.url, port, &[]);
    api.wait(&id, Duration::from_secs(120), |j| j["status"] == "done");
    let (status, png) = api.image(&id);
    assert_eq!(status, 200);
    assert!(png == embedded_png(&text), "the PNG differs");
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn a_cancel_on_one_node_stops_the_workers_and_the_other_node_sees_it() {
    let redis = start_redis();
    let (a, b) = (node(&redis.url, &[]), node(&redis.url, &[]));
    let text = scene_text(320, 240);
    let (_, job) = a.submit(&text, "");
    let id = id_of(&job);
    let _w = worker(&redis.url, "only");
    a.wait(&id, Duration::from_secs(60), |j| {
        j["progress"].as_f64().unwrap_or(0.0) > 0.0
    });
    let r = Client::new()
        .delete(b.url(&format!("/v1/renders/{id}")))
        .send()
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    let cancelled: Value = r.json().unwrap();
    assert_eq!(cancelled["status"], "cancelled");
    // Deleted: unknown to both nodes from now on.
    assert_eq!(a.job(&id).0, 404);
    // The workers drop the rest: the stream drains with the frame unfinished.
    let mut con = redis.connect();
    wait_drained(&mut con);
    let job = distributed::job(&mut con, &id).unwrap();
    assert_eq!(job.status, "cancelled");
    assert!(job.done < job.tiles, "{} of {} tiles", job.done, job.tiles);
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn redis_unreachable_is_a_503_naming_it_and_the_node_recovers_when_it_returns() {
    let port = free_port();
    let url = format!("redis://127.0.0.1:{port}/");
    let api = node(&url, &[]);
    let text = scene_text(32, 24);
    let (status, body) = api.submit(&text, "");
    assert_eq!(status, 503, "{body}");
    assert_eq!(body["error"]["code"], "unavailable");
    let message = body["error"]["message"].as_str().unwrap_or("");
    assert!(message.contains(&url), "{message}");
    let ready = Client::new().get(api.url("/readyz")).send().unwrap();
    assert_eq!(ready.status().as_u16(), 503);
    assert!(ready.headers().contains_key("retry-after"));
    // Redis comes up on that port, but no worker yet: not ready, and it says why.
    let redis = start_redis_with(port, &[]);
    let ready = Client::new().get(api.url("/readyz")).send().unwrap();
    assert_eq!(ready.status().as_u16(), 503);
    let why = ready.text().unwrap();
    assert!(why.contains("no raytree worker"), "{why}");
    // A worker starts: ready within its first heartbeat; the same node takes and finishes jobs.
    let _w = worker(&redis.url, "w");
    let start = std::time::Instant::now();
    while Client::new()
        .get(api.url("/readyz"))
        .send()
        .unwrap()
        .status()
        != 200
    {
        assert!(start.elapsed() < Duration::from_secs(10), "never ready");
        std::thread::sleep(Duration::from_millis(100));
    }
    let (status, job) = api.submit(&text, "");
    assert_eq!(status, 202, "{job}");
    let id = id_of(&job);
    api.wait(&id, Duration::from_secs(60), |j| j["status"] == "done");
    assert!(api.image(&id).1 == embedded_png(&text));
    // Redis goes away again: a poll is a 503, not a hang or a 500.
    drop(redis);
    let (status, body) = api.job(&id);
    assert_eq!(
        (status, body["error"]["code"].as_str()),
        (503, Some("unavailable"))
    );
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn the_queue_bound_holds_across_nodes_and_old_results_are_evicted_past_the_memory_bound() {
    let redis = start_redis();
    let bound = ["--queue-capacity", "2", "--result-memory-mb", "1"];
    let (a, b) = (node(&redis.url, &bound), node(&redis.url, &bound));
    // Three different scenes (no cache), no worker yet: the third is refused wherever it
    // goes.
    let scenes: Vec<String> = [(400, 300), (401, 300), (402, 300)]
        .iter()
        .map(|&(w, h)| scene_text(w, h))
        .collect();
    let first = id_of(&a.submit(&scenes[0], "").1);
    let second = id_of(&b.submit(&scenes[1], "").1);
    for n in [&a, &b] {
        let r = Client::new()
            .post(n.url("/v1/renders"))
            .header("content-type", "application/json")
            .body(scenes[2].clone())
            .send()
            .unwrap();
        assert_eq!(r.status().as_u16(), 429);
        assert!(r.headers().contains_key("retry-after"));
        let body: Value = r.json().unwrap();
        assert_eq!(body["error"]["code"], "queue_full");
    }
    // Rendered: each result takes 0.35 MiB of tiles, so the first is evicted when the
    // third lands past the 1 MiB bound.
    let _w = worker(&redis.url, "w");
    a.wait(&first, Duration::from_secs(120), |j| j["status"] == "done");
    b.wait(&second, Duration::from_secs(120), |j| j["status"] == "done");
    let third = id_of(&a.submit(&scenes[2], "").1);
    a.wait(&third, Duration::from_secs(120), |j| j["status"] == "done");
    let bigger = scene_text(420, 300);
    let fourth = id_of(&b.submit(&bigger, "").1);
    b.wait(&fourth, Duration::from_secs(120), |j| j["status"] == "done");
    assert_eq!(b.image(&first).0, 410, "the oldest result is evicted");
    assert_eq!(a.image(&fourth).0, 200, "the newest is kept");
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn a_job_over_its_ray_budget_or_wall_time_fails_on_the_workers_with_its_code() {
    let redis = start_redis();
    let api = node(&redis.url, &["--max-render-secs", "0.3"]);
    let _w = worker(&redis.url, "w");
    // The budget is the job's, shared by its tiles: it ends within a few tiles of it.
    let mut s: Value = serde_json::from_str(&scene_text(320, 240)).unwrap();
    s["render"]["max_rays"] = 20_000.into();
    let (_, job) = api.submit(&s.to_string(), "");
    let id = id_of(&job);
    let failed = api.wait(&id, Duration::from_secs(60), |j| j["status"] == "failed");
    assert_eq!(failed["error_code"], "budget_exceeded", "{failed}");
    assert!(failed["progress"].as_f64().unwrap() < 0.5, "{failed}");
    // Wall time runs from the first tile on any worker; 1 thread takes seconds here.
    let mut s: Value = serde_json::from_str(&scene_text(640, 480)).unwrap();
    s["render"]["adaptive"] = serde_json::json!({"threshold": 0.0001, "max_samples": 64});
    let (_, job) = api.submit(&s.to_string(), "");
    let id = id_of(&job);
    let failed = api.wait(&id, Duration::from_secs(60), |j| j["status"] == "failed");
    assert_eq!(failed["error_code"], "wall_time_exceeded", "{failed}");
    assert!(
        failed["error"].as_str().unwrap().contains("0.3 s"),
        "{failed}"
    );
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn with_aof_every_job_a_node_accepted_survives_a_redis_crash() {
    let dir = aof_dir("aof-node");
    let port = free_port();
    let aof = aof_args(&dir);
    let aof: Vec<&str> = aof.iter().map(String::as_str).collect();
    let mut redis = start_redis_with(port, &aof);
    let api = node(&redis.url, &[]);
    // Accepted (202) while no worker runs, then Redis dies at once, SIGKILL.
    let texts = [scene_text(64, 48), scene_text(72, 54)];
    let ids: Vec<String> = texts
        .iter()
        .map(|t| {
            let (status, job) = api.submit(t, "");
            assert_eq!(status, 202, "{job}");
            id_of(&job)
        })
        .collect();
    redis.child.kill().unwrap();
    let _ = redis.child.wait();
    let redis = start_redis_with(port, &aof);
    let _w = worker(&redis.url, "w");
    for (id, text) in ids.iter().zip(&texts) {
        api.wait(id, Duration::from_secs(60), |j| j["status"] == "done");
        assert!(api.image(id).1 == embedded_png(text), "job {id}'s PNG");
    }
    drop(redis);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn without_aof_a_job_redis_lost_is_410_lost_and_an_unknown_id_still_404() {
    let port = free_port();
    let mut redis = start_redis_with(port, &[]);
    let api = node(&redis.url, &[]);
    let (status, job) = api.submit(&scene_text(32, 24), "");
    assert_eq!(status, 202, "{job}");
    let lost = id_of(&job);
    // Redis dies and comes back empty: no AOF, no RDB.
    redis.child.kill().unwrap();
    let _ = redis.child.wait();
    let redis = start_redis_with(port, &[]);
    let never = "8c0c5a4e-3f0e-4d8e-9a51-6a1f0c2b7d11";
    for round in ["before any new job", "after a new job marked the data set"] {
        let (status, body) = api.job(&lost);
        assert_eq!(
            (status, body["error"]["code"].as_str()),
            (410, Some("lost")),
            "{round}: {body}"
        );
        assert!(
            body["error"]["message"]
                .as_str()
                .unwrap_or("")
                .contains(&lost)
        );
        assert_eq!(api.image(&lost).0, 410, "{round}");
        let r = Client::new()
            .delete(api.url(&format!("/v1/renders/{lost}")))
            .send()
            .unwrap();
        assert_eq!(r.status().as_u16(), 410, "{round}");
        let (status, body) = api.job(never);
        assert_eq!(
            (status, body["error"]["code"].as_str()),
            (404, Some("not_found")),
            "{round}: {body}"
        );
        let (status, job) = api.submit(&scene_text(24, 16), "");
        assert_eq!(status, 202, "{job}");
    }
    // A job of the new data set, deleted, is unknown (404), not lost.
    let (_, job) = api.submit(&scene_text(16, 12), "");
    let fresh = id_of(&job);
    let r = Client::new()
        .delete(api.url(&format!("/v1/renders/{fresh}")))
        .send()
        .unwrap();
    assert!(r.status().is_success(), "{}", r.status());
    let r = Client::new()
        .delete(api.url(&format!("/v1/renders/{fresh}")))
        .send()
        .unwrap();
    assert_eq!(r.status().as_u16(), 404);
    drop(redis);
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn a_jobs_warnings_are_kept_in_redis_and_seen_from_every_node() {
    let redis = start_redis();
    let (a, b) = (node(&redis.url, &[]), node(&redis.url, &[]));
    // Line 10: a polygon of three points on a line, skipped with a warning.
    let nff = "v\nfrom 0 1 -6\nat 0 1 0\nup 0 1 0\nangle 40\nhither 1\nresolution 16 12\n\
               l -4 8 -6\nf 0.8 0.3 0.2 0.7 0.3 30 0 0\np 3\n0 0 0\n1 0 0\n2 0 0\ns 0 1 0 1\n";
    let r = Client::new()
        .post(a.url("/v1/renders"))
        .header("content-type", "application/x-nff")
        .body(nff)
        .send()
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
    let job: Value = r.json().unwrap();
    let (status, seen) = b.job(&id_of(&job));
    assert_eq!(status, 200);
    assert_eq!(seen["warnings"], job["warnings"], "{seen}");
    assert_eq!(seen["warnings"][0]["line"], 10, "{seen}");
}

#[test]
#[ignore = "needs redis-server: run with --include-ignored"]
fn an_event_stream_ends_with_an_error_event_when_redis_stays_away() {
    let redis = start_redis();
    let api = node(&redis.url, &[]);
    // No worker: the job stays queued, and its stream open.
    let (status, job) = api.submit(&scene_text(32, 24), "");
    assert_eq!(status, 202, "{job}");
    let id = id_of(&job);
    let url = api.url(&format!("/v1/renders/{id}/events"));
    let reader = std::thread::spawn(move || {
        let start = Instant::now();
        let body = Client::builder()
            .timeout(Duration::from_secs(60))
            .build()
            .unwrap()
            .get(url)
            .send()
            .unwrap()
            .text()
            .unwrap_or_default();
        (body, start.elapsed())
    });
    std::thread::sleep(Duration::from_millis(500));
    drop(redis);
    let (events, took) = reader.join().unwrap();
    assert!(events.contains("event: progress"), "{events}");
    assert!(events.contains("event: error"), "{events}");
    assert!(events.contains("\"code\":\"unavailable\""), "{events}");
    assert!(took < Duration::from_secs(30), "ended after {took:?}");
}
