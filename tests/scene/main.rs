//! Scenes as users write them, in one test binary: validation errors at their JSON paths, the
//! published schemas, the documentation's scenes and pictures, the command line.

mod cli;
mod docs;
mod schema;
mod validation;
