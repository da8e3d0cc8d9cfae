//! Scene v1: the JSON description (`desc`), its parsing with JSON paths (`parse`), and its
//! compilation into the tracer's `World` (`compile`), where every rule is checked.
//!
//! Without the `server` feature (a light `client` build) only the description and the error
//! and warning shapes are compiled.

pub mod desc;
mod error;

pub use desc::SceneDesc;
pub use error::{SceneError, SceneErrorKind, Warning};

crate::server_only! {
    mod compile;
    mod compiled;
    mod counted;
    mod key;
    mod limits;
    mod parse;
    mod read_errors;
    pub mod rules;
    pub mod schema;
    mod strict;
    mod transform;
    mod transform_errors;

    pub use compile::{MAX_POLYHEDRON_PLANES, zero_area_polygon, zero_area_triangle};
    pub use compiled::Scene;
    pub(crate) use compiled::told_with_the_rest;
    pub use key::{ContentKey, RENDERER_VERSION};
    pub use limits::Limits;
    pub(crate) use read_errors::quoted;
}
