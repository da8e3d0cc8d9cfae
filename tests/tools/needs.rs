//! What a test here needs beyond Rust. Such a test is `#[ignore]`d with that reason, so a
//! plain `cargo test` counts it as ignored rather than passing it unrun; run with
//! `--include-ignored` (as `.ci/run` does, after installing them), it fails when what it
//! needs is missing.

/// Fails the test, naming what is missing and how to get it, unless `found`.
pub fn program(found: bool, what: &str, install: &str) {
    assert!(
        found,
        "this test needs {what}, which is missing: {install} (or run `bash .ci/run`, which \
         installs it)"
    );
}
