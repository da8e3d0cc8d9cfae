//! The tests that drive another program, in one test binary: POV-Ray side by side, Redis
//! workers, Schemathesis against the OpenAPI document, the explorer in Chromium, the SPD
//! against POV-Ray rendering its own output. Each needs its program: ignored by a plain
//! `cargo test`, run by `cargo test -- --include-ignored` (`.ci/run` installs the programs,
//! then runs them).

mod browser;
mod distributed;
mod needs;
mod povray;
mod schemathesis;
mod spd;
