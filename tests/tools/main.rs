//! The tests that drive another program, in one test binary: POV-Ray side by side, Redis
//! workers, Schemathesis against the OpenAPI document, the explorer in Chromium, the SPD
//! against POV-Ray rendering its own output. Each needs
//! its program (`.ci/run` installs them all).

mod browser;
mod distributed;
mod povray;
mod schemathesis;
mod spd;
