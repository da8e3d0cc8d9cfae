//! `--data-dir`: jobs survive a restart. These run the real binary, so that a restart is a
//! new process opening the same store (after a crash: SIGKILL; or a graceful SIGTERM).

use crate::helpers::{TestApp, scene};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

pub struct Server {
    pub child: Child,
    pub app: TestApp,
}

/// A test that fails midway leaves no server running behind it.
impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn free_port() -> u16 {
    let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    l.local_addr().expect("addr").port()
}

pub fn data_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("raytree-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Start `raytree serve` on a free port with `dir` as its store; returns once it is ready.
async fn start(dir: &Path) -> Server {
    start_with(dir, &[]).await
}

/// `start` with more arguments (`--shutdown-secs` among them replaces the default 0).
pub async fn start_with(dir: &Path, extra: &[&str]) -> Server {
    let port = free_port();
    let drain = match extra.contains(&"--shutdown-secs") {
        true => &[][..],
        false => &["--shutdown-secs", "0"][..],
    };
    let child = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args([
            "serve",
            "--addr",
            &format!("127.0.0.1:{port}"),
            "--threads",
            "1",
            "--short-job-rays",
            "0",
        ])
        .args(drain)
        .arg("--data-dir")
        .arg(dir)
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start raytree");
    let app = TestApp::external(format!("http://127.0.0.1:{port}"));
    let start = Instant::now();
    loop {
        if let Ok(r) = app.client.get(app.url("/readyz")).send().await
            && r.status() == 200
        {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "server never ready"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    Server { child, app }
}

/// A render of a second or so on one thread.
fn medium_scene() -> Value {
    let mut s = scene(480, 360);
    s["render"]["samples"] = json!(16);
    s
}

pub async fn image(app: &TestApp, id: &str) -> Vec<u8> {
    let r = app
        .client
        .get(app.url(&format!("/v1/renders/{id}/image")))
        .send()
        .await
        .expect("request");
    assert_eq!(r.status(), 200);
    r.bytes().await.expect("body").to_vec()
}

/// SIGTERM, then wait (bounded) for the process to exit.
pub async fn terminate(s: &mut Server) {
    let pid = s.child.id().to_string();
    let term = Command::new("kill").args(["-TERM", &pid]).status();
    assert!(term.is_ok_and(|t| t.success()));
    let start_wait = Instant::now();
    while s.child.try_wait().ok().flatten().is_none() {
        assert!(start_wait.elapsed() < Duration::from_secs(30), "no stop");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

#[tokio::test]
async fn after_a_crash_finished_jobs_are_served_and_interrupted_ones_resume() {
    let dir = data_dir("crash");
    let mut s = start(&dir).await;
    let done = s.app.submit(&scene(32, 24)).await;
    s.app.wait_for_job(&done, Duration::from_secs(30)).await;
    let png = image(&s.app, &done).await;
    let running = s.app.submit(&medium_scene()).await;
    let queued = s.app.submit(&medium_scene()).await;
    s.app
        .wait_for_status(&running, "running", Duration::from_secs(30))
        .await;
    let (_, q) = s.app.get_json(&format!("/v1/renders/{queued}")).await;
    assert_eq!(q["status"], "queued", "{q}");
    s.child.kill().expect("kill");
    let _ = s.child.wait();

    let mut s = start(&dir).await;
    let (status, v) = s.app.get_json(&format!("/v1/renders/{done}")).await;
    assert_eq!((status, v["status"].as_str()), (200, Some("done")), "{v}");
    assert_eq!(
        image(&s.app, &done).await,
        png,
        "the same image after the restart"
    );
    // The result cache is read back with the jobs.
    let r: Value = s.app.post_scene(&scene(32, 24)).await.json().await.unwrap();
    assert_eq!(
        (r["status"].as_str(), &r["cached"]),
        (Some("done"), &Value::Bool(true)),
        "{r}"
    );
    let hit = r["id"].as_str().unwrap().to_owned();
    assert_eq!(image(&s.app, &hit).await, png);
    for id in [&running, &queued] {
        let v = s.app.wait_for_job(id, Duration::from_secs(120)).await;
        assert_eq!(v["status"], "done", "{v}");
        assert!(image(&s.app, id).await.len() > 1000);
    }
    // A deleted job stays deleted across a restart.
    assert_eq!(s.app.delete(&done).await.status(), 204);
    s.child.kill().expect("kill");
    let _ = s.child.wait();
    let mut s = start(&dir).await;
    let (status, _) = s.app.get_json(&format!("/v1/renders/{done}")).await;
    assert_eq!(status, 404);
    let (status, _) = s.app.get_json(&format!("/v1/renders/{queued}")).await;
    assert_eq!(status, 200);
    s.child.kill().expect("kill");
    let _ = s.child.wait();
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test]
async fn a_graceful_stop_keeps_the_queue_for_the_next_start() {
    let dir = data_dir("stop");
    let mut s = start(&dir).await;
    let running = s.app.submit(&medium_scene()).await;
    let queued = s.app.submit(&medium_scene()).await;
    s.app
        .wait_for_status(&running, "running", Duration::from_secs(30))
        .await;
    terminate(&mut s).await;

    let mut s = start(&dir).await;
    for id in [&running, &queued] {
        let v = s.app.wait_for_job(id, Duration::from_secs(120)).await;
        assert_eq!(v["status"], "done", "{v}");
    }
    s.child.kill().expect("kill");
    let _ = s.child.wait();
    let _ = std::fs::remove_dir_all(&dir);
}
