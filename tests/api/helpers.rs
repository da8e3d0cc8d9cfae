use raytree::server::{AppState, ServerConfig, serve_on};
use serde_json::{Value, json};
use std::time::{Duration, Instant};
use tokio::sync::oneshot;

pub struct TestApp {
    pub base: String,
    pub client: reqwest::Client,
    shutdown: Option<oneshot::Sender<()>>,
    pub server: Option<tokio::task::JoinHandle<std::io::Result<()>>>,
}

/// The defaults with a small pool, so tests leave a core for the client.
pub fn config() -> ServerConfig {
    ServerConfig {
        threads: 2,
        ..ServerConfig::default()
    }
}

pub async fn spawn_app() -> TestApp {
    spawn_with(config()).await
}

pub async fn spawn_with(config: ServerConfig) -> TestApp {
    let state = AppState::new(config).expect("state");
    spawn_state(state).await
}

pub async fn spawn_state(state: AppState) -> TestApp {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let addr = listener.local_addr().unwrap();
    let (tx, rx) = oneshot::channel::<()>();
    let server = tokio::spawn(serve_on(listener, state, async {
        let _ = rx.await;
    }));
    TestApp {
        base: format!("http://{addr}"),
        client: reqwest::Client::new(),
        shutdown: Some(tx),
        server: Some(server),
    }
}

impl TestApp {
    /// A client of a server started elsewhere (another process).
    pub fn external(base: String) -> TestApp {
        TestApp {
            base,
            client: reqwest::Client::new(),
            shutdown: None,
            server: None,
        }
    }

    pub fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    pub async fn post_scene(&self, scene: &Value) -> reqwest::Response {
        self.post_json("/v1/renders", scene).await
    }

    /// POST a JSON body to `path` (e.g. `/v1/renders?wait=true`, `/v1/trace`).
    pub async fn post_json(&self, path: &str, body: &impl serde::Serialize) -> reqwest::Response {
        self.client
            .post(self.url(path))
            .json(body)
            .send()
            .await
            .expect("request")
    }

    pub async fn get_json(&self, path: &str) -> (u16, Value) {
        let r = self
            .client
            .get(self.url(path))
            .send()
            .await
            .expect("request");
        let status = r.status().as_u16();
        (status, r.json().await.unwrap_or(Value::Null))
    }

    pub async fn delete(&self, id: &str) -> reqwest::Response {
        self.client
            .delete(self.url(&format!("/v1/renders/{id}")))
            .send()
            .await
            .expect("request")
    }

    /// Submit and return the job id.
    pub async fn submit(&self, scene: &Value) -> String {
        let r = self.post_scene(scene).await;
        assert_eq!(r.status().as_u16(), 202, "submit");
        let v: Value = r.json().await.unwrap();
        v["id"].as_str().unwrap().to_owned()
    }

    /// Poll until the job reaches a final state (or panic after `limit`).
    pub async fn wait_for_job(&self, id: &str, limit: Duration) -> Value {
        let start = Instant::now();
        loop {
            let (status, v) = self.get_json(&format!("/v1/renders/{id}")).await;
            assert_eq!(status, 200, "{v}");
            if matches!(v["status"].as_str(), Some("done" | "failed" | "cancelled")) {
                return v;
            }
            assert!(
                start.elapsed() < limit,
                "job {id} did not finish in {limit:?}: {v}"
            );
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    }

    pub async fn wait_for_status(&self, id: &str, want: &str, limit: Duration) -> Value {
        let start = Instant::now();
        loop {
            let (_, v) = self.get_json(&format!("/v1/renders/{id}")).await;
            if v["status"] == want {
                return v;
            }
            assert!(start.elapsed() < limit, "job {id} never became {want}: {v}");
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    }

    /// The text of `/metrics`.
    pub async fn metrics_text(&self) -> String {
        let r = self.client.get(self.url("/metrics")).send().await.unwrap();
        r.text().await.unwrap()
    }

    /// The value of one unlabelled metric.
    pub async fn metric(&self, name: &str) -> f64 {
        let text = self.metrics_text().await;
        text.lines()
            .find_map(|l| l.strip_prefix(name)?.strip_prefix(' '))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("{name} in /metrics:\n{text}"))
    }

    /// Send the shutdown signal without waiting for the server to stop.
    pub fn signal_stop(&mut self) {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
    }

    /// Stop the server gracefully and wait for it (bounded).
    pub async fn stop(mut self) -> Duration {
        let start = Instant::now();
        self.signal_stop();
        if let Some(h) = self.server.take() {
            tokio::time::timeout(Duration::from_secs(30), h)
                .await
                .expect("server stops")
                .expect("join")
                .expect("serve ok");
        }
        start.elapsed()
    }
}

/// A small scene with a glass and a mirror sphere over a checkered floor.
pub fn scene(width: u32, height: u32) -> Value {
    json!({
        "camera": {"eye": [0, 1.5, -6], "look_at": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45, "width": width, "height": height},
        "render": {"max_depth": 4, "samples": 1, "seed": 1},
        "background": [0.3, 0.5, 0.9],
        "lights": [{"type": "point", "position": [-3, 5, -4]}],
        "materials": {
            "floor": {"ambient": 0.2, "diffuse": 0.8, "texture": {"type": "checker", "size": 1, "colors": [[0.8, 0.1, 0.1], [0.9, 0.9, 0.1]]}},
            "glass": {"ambient": 0, "diffuse": 0, "specular": 0.1, "shininess": 100, "transmission": 0.9, "ior": 1.5},
            "mirror": {"color": [0.8, 0.8, 0.8], "ambient": 0.05, "diffuse": 0.2, "specular": 0.7}
        },
        "objects": [
            {"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "floor"},
            {"type": "sphere", "center": [0.8, 1, 0], "radius": 1, "material": "glass"},
            {"type": "sphere", "center": [-1.4, 0.7, 1], "radius": 0.7, "material": "mirror"}
        ]
    })
}

/// A render that takes seconds: large, supersampled.
pub fn slow_scene() -> Value {
    let mut s = scene(1600, 1200);
    s["render"]["samples"] = json!(64);
    s
}

/// The OpenAPI document with `$ref` set to one of its component schemas, as a validator.
pub fn spec_validator(component: &str) -> jsonschema::Validator {
    let mut spec: Value =
        serde_yaml_ng::from_str(&std::fs::read_to_string("api/openapi.yaml").unwrap()).unwrap();
    spec["$ref"] = json!(format!("#/components/schemas/{component}"));
    jsonschema::validator_for(&spec).unwrap()
}

pub fn assert_valid(component: &str, v: &Value) {
    let val = spec_validator(component);
    let errs: Vec<String> = val
        .iter_errors(v)
        .map(|e| format!("{e} at {}", e.instance_path))
        .collect();
    assert!(errs.is_empty(), "{component}: {errs:?} in {v}");
}

/// An error response: status, and the body in the one error shape.
pub async fn error_of(r: reqwest::Response) -> (u16, Value) {
    let status = r.status().as_u16();
    let v: Value = r.json().await.expect("error body is JSON");
    assert_valid("Error", &v);
    (status, v["error"].clone())
}

/// The paths of a refused scene's `errors` (of `error_of`'s error), in their order.
pub fn error_paths(e: &Value) -> Vec<&str> {
    let errors = e["errors"].as_array().expect("errors");
    errors
        .iter()
        .map(|f| f["path"].as_str().expect("a path"))
        .collect()
}

/// A scene that renders in a few milliseconds.
pub fn tiny_scene() -> Value {
    scene(8, 6)
}
