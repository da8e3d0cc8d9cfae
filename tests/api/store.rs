//! The store on disk (`--data-dir`) under trouble: a disk that fills and frees, a shutdown
//! that drains a job as it ends, a damaged or empty store file. These run the real binary.

use crate::helpers::{TestApp, error_of, scene};
use crate::persistence::{data_dir, image, start_with, terminate};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A render of about 0.4 s on one thread; each `n` a scene of its own (not a cached result).
fn short_render(n: u32) -> Value {
    let mut s = scene(480 + n, 360);
    s["render"]["samples"] = json!(6);
    s
}

#[tokio::test]
async fn a_job_that_ends_while_the_server_drains_is_done_after_the_restart() {
    // Before, the store's last write could be cut off by the exit: 4 of 12 such jobs came
    // back `running` and rendered again.
    let dir = data_dir("drain");
    let rounds = 12;
    let mut s = start_with(&dir, &["--shutdown-secs", "30"]).await;
    for round in 0..rounds {
        let id = s.app.submit(&short_render(round)).await;
        s.app
            .wait_for_status(&id, "running", Duration::from_secs(30))
            .await;
        terminate(&mut s).await;
        s = start_with(&dir, &["--shutdown-secs", "30"]).await;
        let (status, v) = s.app.get_json(&format!("/v1/renders/{id}")).await;
        assert_eq!(
            (status, v["status"].as_str()),
            (200, Some("done")),
            "round {round} of {rounds}: the job ended in the drain, so it is done after the \
             restart (not rendered again): {v}"
        );
        assert!(
            v["timings"]["render_ms"].is_u64(),
            "its render time is kept: {v}"
        );
        assert!(image(&s.app, &id).await.len() > 1000);
    }
    s.child.kill().expect("kill");
    let _ = s.child.wait();
    let _ = std::fs::remove_dir_all(&dir);
}

/// A tmpfs of `mb` MiB mounted at a new folder, unmounted when dropped. Needs root (or
/// CAP_SYS_ADMIN), as the CI machine has: a disk that really fills is the point.
struct Tmpfs(PathBuf);

impl Tmpfs {
    fn mount(name: &str, mb: u32) -> Tmpfs {
        let dir = data_dir(name);
        std::fs::create_dir_all(&dir).expect("mount point");
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={mb}m"), "tmpfs"])
            .arg(&dir)
            .status()
            .is_ok_and(|s| s.success());
        assert!(
            ok,
            "mounting a tmpfs at {} failed: this test fills a real disk and needs root (or \
             CAP_SYS_ADMIN)",
            dir.display()
        );
        Tmpfs(dir)
    }

    /// Write zeros until the disk is full.
    fn fill(&self) -> PathBuf {
        use std::io::Write;
        let path = self.0.join("filler");
        let mut f = std::fs::File::create(&path).expect("filler");
        let block = vec![0u8; 64 << 10];
        while f.write_all(&block).is_ok() {}
        let _ = f.sync_all();
        path
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg("-l").arg(&self.0).status();
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

async fn ready(app: &TestApp) -> (u16, Value) {
    app.get_json("/readyz").await
}

#[tokio::test]
async fn a_full_disk_fails_writes_then_the_store_recovers_when_space_is_back() {
    // Larger than the 16 MiB of free space a store that failed waits for before it is ready.
    let disk = Tmpfs::mount("full-disk", 64);
    let dir = disk.0.join("data");
    let mut s = start_with(&dir, &[]).await;
    let kept = s.app.submit(&scene(32, 24)).await;
    s.app.wait_for_job(&kept, Duration::from_secs(30)).await;

    let filler = disk.fill();
    // The store may still have room in pages it had; a few submits use it up.
    let mut refused = None;
    for i in 0..200 {
        let r = s.app.post_scene(&scene(32 + i, 24)).await;
        if r.status() != 202 {
            refused = Some(error_of(r).await);
            break;
        }
    }
    let (status, e) = refused.expect("a submit is refused once the disk is full");
    assert_eq!(
        (status, e["code"].as_str()),
        (500, Some("storage_failed")),
        "{e}"
    );

    let (status, v) = ready(&s.app).await;
    assert_eq!(status, 503, "not ready while writes fail: {v}");
    // A DELETE on a full disk either reaches the file (redb may reuse pages the file already
    // has) and is answered 204, or is refused and the job kept: never 204 for a removal that
    // did not reach the disk (checked after the restart below).
    let r = s.app.delete(&kept).await;
    let deleted_while_full = if r.status() == 204 {
        true
    } else {
        let (status, e) = error_of(r).await;
        assert_eq!(
            (status, e["code"].as_str()),
            (500, Some("storage_failed")),
            "a refused DELETE says why: {e}"
        );
        let (status, v) = s.app.get_json(&format!("/v1/renders/{kept}")).await;
        assert_eq!(
            (status, v["status"].as_str()),
            (200, Some("done")),
            "kept: {v}"
        );
        false
    };

    std::fs::remove_file(&filler).expect("free the disk");
    // The store reopens by itself: ready again without any request writing.
    let t = Instant::now();
    while ready(&s.app).await.0 != 200 {
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "ready again once the disk has room: {:?}",
            ready(&s.app).await
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    let later = s.app.submit(&scene(40, 30)).await;
    s.app.wait_for_job(&later, Duration::from_secs(30)).await;
    if !deleted_while_full {
        assert_eq!(s.app.delete(&kept).await.status(), 204);
    }

    s.child.kill().expect("kill");
    let _ = s.child.wait();
    let mut s = start_with(&dir, &[]).await;
    let (status, _) = s.app.get_json(&format!("/v1/renders/{kept}")).await;
    assert_eq!(status, 404, "the DELETE answered 204 holds after a restart");
    let (status, v) = s.app.get_json(&format!("/v1/renders/{later}")).await;
    assert_eq!((status, v["status"].as_str()), (200, Some("done")), "{v}");
    s.child.kill().expect("kill");
    let _ = s.child.wait();
}

/// `raytree serve --data-dir dir` that is expected to refuse to start: its exit code and
/// what it wrote to stderr.
fn refused_start(dir: &Path, extra: &[&str]) -> (Option<i32>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["serve", "--addr", "127.0.0.1:0", "--data-dir"])
        .arg(dir)
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start raytree");
    let t = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        if t.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            panic!("the server started on a damaged store instead of refusing");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    if let Some(mut e) = child.stderr.take() {
        use std::io::Read;
        let _ = e.read_to_string(&mut err);
    }
    (status.code(), err)
}

/// A store with one finished job, cut to a third of its length (what a disk that filled
/// under a copy, or a crash of the filesystem, leaves): redb asserts on it.
async fn damaged_store(name: &str) -> PathBuf {
    let dir = data_dir(name);
    let mut s = start_with(&dir, &[]).await;
    let id = s.app.submit(&scene(32, 24)).await;
    s.app.wait_for_job(&id, Duration::from_secs(30)).await;
    terminate(&mut s).await;
    let file = dir.join("jobs.redb");
    let bytes = std::fs::read(&file).expect("store file");
    std::fs::write(&file, &bytes[..bytes.len() / 3]).expect("cut");
    dir
}

#[tokio::test]
async fn a_damaged_or_empty_store_file_is_refused_by_name_without_a_panic() {
    let damaged = damaged_store("damaged").await;
    let empty = data_dir("empty-store");
    std::fs::create_dir_all(&empty).expect("dir");
    std::fs::write(empty.join("jobs.redb"), b"").expect("empty file");
    for dir in [&damaged, &empty] {
        let (code, err) = refused_start(dir, &[]);
        let file = dir.join("jobs.redb");
        assert_eq!(code, Some(1), "a clear refusal, not a panic (101): {err}");
        assert!(
            err.contains(&file.display().to_string()) && err.contains("--move-damaged-store"),
            "names the file and what to do: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
        assert!(!err.contains("listening"), "never looked ready: {err}");
        assert!(file.exists(), "the file is left as it was");
    }
    let _ = std::fs::remove_dir_all(&empty);

    // Told to, it moves the file aside and starts with an empty store.
    let mut s = start_with(&damaged, &["--move-damaged-store"]).await;
    let moved: Vec<_> = std::fs::read_dir(&damaged)
        .expect("dir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("jobs.redb.damaged-"))
        .collect();
    assert_eq!(moved.len(), 1, "{moved:?}");
    let id = s.app.submit(&scene(32, 24)).await;
    let v = s.app.wait_for_job(&id, Duration::from_secs(30)).await;
    assert_eq!(v["status"], "done", "{v}");
    s.child.kill().expect("kill");
    let _ = s.child.wait();
    let _ = std::fs::remove_dir_all(&damaged);
}

#[tokio::test]
async fn a_queued_job_past_the_limits_of_a_restarted_server_fails_as_limit_exceeded() {
    let dir = data_dir("lower-limits");
    let mut s = start_with(&dir, &[]).await;
    let mut slow = scene(480, 360);
    slow["render"]["samples"] = json!(16);
    let running = s.app.submit(&slow).await;
    let queued = s.app.submit(&scene(200, 150)).await;
    s.app
        .wait_for_status(&running, "running", Duration::from_secs(30))
        .await;
    terminate(&mut s).await;
    let mut s = start_with(&dir, &["--max-dimension", "100"]).await;
    for id in [&running, &queued] {
        let v = s.app.wait_for_job(id, Duration::from_secs(30)).await;
        assert_eq!(
            (v["status"].as_str(), v["error_code"].as_str()),
            (Some("failed"), Some("limit_exceeded")),
            "a scene past today's limits is not a fault of the renderer: {v}"
        );
        assert!(
            v["error"].as_str().is_some_and(|e| e.contains("100")),
            "{v}"
        );
    }
    s.child.kill().expect("kill");
    let _ = s.child.wait();
    let _ = std::fs::remove_dir_all(&dir);
}
