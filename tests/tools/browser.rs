//! The explorer page in headless Chromium (`tests/browser/explorer.mjs`, driven by
//! playwright-core) against the real server on a free loopback port. Needs node,
//! playwright-core (found through NODE_PATH) and chromium (CHROMIUM, or /usr/bin/chromium):
//! ignored by a plain `cargo test`, and failing without them when included (`.ci/run` installs
//! them). Screenshots go to target/browser-screenshots/. A second server, which asks for an
//! API key, checks how the page handles keys.

use raytree::server::{AppState, ServerConfig, hash_hex, serve_on};
use std::process::Command;

fn require_browser() {
    let chromium = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    // Quietly: a missing module is reported below, not as node's stack trace.
    let node = Command::new("node")
        .args(["-e", "require.resolve('playwright-core')"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    crate::needs::program(
        node,
        "node with playwright-core on NODE_PATH",
        "apt-get install nodejs npm; npm install playwright-core@1; export NODE_PATH=$PWD/node_modules",
    );
    crate::needs::program(
        std::path::Path::new(&chromium).exists(),
        &format!("Chromium at {chromium}"),
        "apt-get install chromium, or set CHROMIUM to its path",
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "needs node, playwright-core and Chromium: run with --include-ignored"]
async fn the_explorer_renders_traces_validates_and_cancels_in_a_real_browser() {
    require_browser();
    // A million-triangle mesh for the page to render while it is watched for long tasks.
    let assets =
        std::env::temp_dir().join(format!("raytree-browser-assets-{}", std::process::id()));
    std::fs::create_dir_all(&assets).unwrap();
    std::fs::write(assets.join("terrain.ply"), terrain_ply()).unwrap();
    let config = ServerConfig {
        threads: 2,
        assets: Some(assets.clone()),
        ..ServerConfig::default()
    };
    let state = AppState::new(config).expect("state");
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let base = format!("http://{}", listener.local_addr().unwrap());
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(serve_on(listener, state, async {
        let _ = rx.await;
    }));
    // The keyed server: one key, known to the test.
    let key = "rt_browser_test_key";
    let keys = std::env::temp_dir().join(format!("raytree-browser-keys-{}", std::process::id()));
    std::fs::write(&keys, format!("tester {}\n", hash_hex(key))).unwrap();
    let keyed = AppState::new(ServerConfig {
        threads: 1,
        api_keys: Some(keys.clone()),
        ..ServerConfig::default()
    })
    .expect("keyed state");
    let keyed_listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let keyed_base = format!("http://{}", keyed_listener.local_addr().unwrap());
    let (keyed_tx, keyed_rx) = tokio::sync::oneshot::channel::<()>();
    let keyed_server = tokio::spawn(serve_on(keyed_listener, keyed, async {
        let _ = keyed_rx.await;
    }));
    let shots = concat!(env!("CARGO_MANIFEST_DIR"), "/target/browser-screenshots");
    let url = base.clone();
    let out = tokio::task::spawn_blocking(move || {
        Command::new("node")
            .arg(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/browser/explorer.mjs"
            ))
            .arg(&url)
            .arg(shots)
            .arg(&keyed_base)
            .arg(key)
            .output()
    })
    .await
    .unwrap()
    .expect("node runs");
    let _ = tx.send(());
    let _ = server.await;
    let _ = keyed_tx.send(());
    let _ = keyed_server.await;
    let _ = std::fs::remove_file(&keys);
    let _ = std::fs::remove_dir_all(&assets);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("{stdout}");
    assert!(out.status.success(), "{stdout}\n{stderr}");
    assert!(stdout.contains("all checks passed"), "{stdout}");
}

/// `raytree bench-rays`' heightfield (999,698 triangles) as a binary PLY.
fn terrain_ply() -> Vec<u8> {
    use raytree::bench::rays::{BenchMesh, DEFAULT_TRIANGLES, binary_ply, mesh};
    let (pos, tris, _) = mesh(BenchMesh::Heightfield, DEFAULT_TRIANGLES);
    binary_ply(&pos, &tris)
}
