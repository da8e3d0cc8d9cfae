//! Schemathesis against the real server: every operation of the served `/openapi.json`
//! (which states this server's limits) fuzzed for a bounded time with every check on —
//! no 5xx, responses conforming to the schema, schema-breaking input refused, deleted jobs
//! gone, auth not ignored. Two servers, side by side: one with an API key (so `ignored_auth`
//! is tested), one without (whose document then has no bearer scheme), both with small
//! limits (so generated renders finish in moments, and the document's defaults meet them). Configuration and the one
//! relaxed expectation, with its reason: `tests/schemathesis/schemathesis.toml`.
//!
//! Needs `schemathesis` (RAYTREE_SCHEMATHESIS names the executable; else it is looked for on
//! the PATH): ignored by a plain `cargo test`, failing without it when included (`.ci/run`
//! installs it in a virtualenv and names it). RAYTREE_SCHEMATHESIS_SECS
//! sets each run's time budget (default 60).

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn schemathesis() -> Option<String> {
    let exe = std::env::var("RAYTREE_SCHEMATHESIS").unwrap_or_else(|_| "schemathesis".into());
    let ok = Command::new(&exe)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    ok.then_some(exe)
}

fn free_port() -> u16 {
    let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    l.local_addr().expect("addr").port()
}

fn healthy(addr: &str) -> bool {
    use std::io::Write;
    let Ok(mut s) = std::net::TcpStream::connect(addr) else {
        return false;
    };
    let _ = s.set_read_timeout(Some(Duration::from_secs(2)));
    let req = format!("GET /readyz HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n");
    if s.write_all(req.as_bytes()).is_err() {
        return false;
    }
    let mut out = String::new();
    let _ = s.read_to_string(&mut out);
    out.starts_with("HTTP/1.1 200")
}

#[test]
#[ignore = "needs schemathesis: run with --include-ignored"]
fn schemathesis_finds_nothing_with_every_check_on_a_server_with_keys() {
    fuzz(true);
}

#[test]
#[ignore = "needs schemathesis: run with --include-ignored"]
fn schemathesis_finds_nothing_with_every_check_on_a_server_without_keys() {
    fuzz(false);
}

/// One server, with an API key or without, fuzzed for the time budget.
fn fuzz(with_key: bool) {
    let found = schemathesis();
    crate::needs::program(
        found.is_some(),
        "schemathesis (on the PATH, or named by RAYTREE_SCHEMATHESIS)",
        "pip install 'schemathesis>=4,<5' in a virtualenv",
    );
    let Some(st) = found else { return };
    let bin = env!("CARGO_BIN_EXE_raytree");
    let dir = std::env::temp_dir().join(format!(
        "raytree-schemathesis-{}-{with_key}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let made = Command::new(bin)
        .args(["api-key", "fuzz"])
        .output()
        .unwrap();
    let text =
        String::from_utf8_lossy(&made.stdout).into_owned() + &String::from_utf8_lossy(&made.stderr);
    let key = text
        .split_whitespace()
        .find(|w| w.starts_with("rt_"))
        .expect("a key")
        .to_owned();
    let line = text
        .lines()
        .find_map(|l| {
            l.split_once("file: ")
                .map(|(_, line)| line.trim().to_owned())
        })
        .expect("the keys-file line");
    let keys = dir.join("keys.txt");
    std::fs::write(&keys, line + "\n").unwrap();

    let addr = format!("127.0.0.1:{}", free_port());
    let log = std::fs::File::create(dir.join("server.log")).unwrap();
    let mut server = Command::new(bin)
        .args(["serve", "--addr", &addr])
        .args(if with_key {
            vec!["--api-keys".into(), keys.display().to_string()]
        } else {
            vec![]
        })
        .args([
            "--threads",
            "1",
            "--max-dimension",
            "128",
            "--max-pixels",
            "16384",
        ])
        .args([
            "--max-samples",
            "16",
            "--max-depth",
            "8",
            "--max-wavelengths",
            "16",
        ])
        .args(["--max-rays-per-job", "2e7", "--max-render-secs", "10"])
        .stdout(Stdio::null())
        .stderr(log)
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !healthy(&addr) {
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "server not ready"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let secs = std::env::var("RAYTREE_SCHEMATHESIS_SECS").unwrap_or_else(|_| "60".into());
    let base = format!("http://{addr}");
    let run = || {
        Command::new(&st)
            .arg("--config-file")
            .arg("tests/schemathesis/schemathesis.toml")
            .args(["run", &format!("{base}/openapi.json"), "--url", &base])
            .args(if with_key {
                vec!["-H".to_string(), format!("Authorization: Bearer {key}")]
            } else {
                vec![]
            })
            .args(["--checks", "all", "--max-time", &secs, "--workers", "2"])
            .args(["--request-timeout", "30"])
            .env("NO_COLOR", "1")
            .output()
            .unwrap()
    };
    let mut out = run();
    // CPython 3.11's AST builder can lose count of its recursion depth when parsing fails
    // deep in a stack (python/cpython#106905), and Hypothesis parses sources to describe
    // its strategies: Schemathesis then reports a crash of its own, not a finding about the
    // server. Only that crash, with no failed check beside it, earns one more run.
    let report = String::from_utf8_lossy(&out.stdout).into_owned();
    if !out.status.success()
        && !report.contains("= FAILURES =")
        && report.contains("AST constructor recursion depth mismatch")
    {
        eprintln!("schemathesis crashed inside CPython's ast module; running it once more");
        out = run();
    }
    let _ = server.kill();
    let _ = server.wait();
    let report = String::from_utf8_lossy(&out.stdout);
    let server_log = std::fs::read_to_string(dir.join("server.log")).unwrap_or_default();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        !server_log.contains("panicked"),
        "the server panicked:\n{server_log}"
    );
    let lines: Vec<&str> = report.lines().collect();
    let tail = |n: usize| lines[lines.len().saturating_sub(n)..].join("\n");
    assert!(out.status.success(), "schemathesis failed:\n{}", tail(200));
    eprintln!("{}", tail(12));
}
