//! raytree: a recursive (Whitted-style) ray tracer that can explain every pixel ray by ray.
//!
//! ```no_run
//! let scene = raytree::Scene::from_json(&std::fs::read_to_string("scenes/whitted.json").unwrap()).unwrap();
//! let image = raytree::render(&scene.world, Default::default()).unwrap();
//! let tree = raytree::trace_pixel(&scene.world, 10, 20);
//! ```
#![deny(unsafe_code)]
// `!(x > y)` is deliberate throughout: it is true for NaN, which must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

/// Items compiled only with the `server` feature (on by default): the tracer, the job queue,
/// the HTTP server, the readers and the command line. Without it, a `client` build compiles
/// the wire types and the HTTP client alone.
macro_rules! server_only {
    ($($item:item)*) => { $( #[cfg(feature = "server")] $item )* };
}
pub(crate) use server_only;

#[cfg(feature = "client")]
pub mod client;
pub mod jobs;
pub mod math;
pub mod render;
pub mod scene;

pub use render::{PixelTree, Stats};
pub use scene::{SceneError, SceneErrorKind};

#[cfg(feature = "tools")]
pub mod bench;
#[cfg(feature = "tools")]
pub mod stress;

server_only! {
    pub mod accel;
    pub mod camera;
    pub mod cli;
    pub mod film;
    pub mod formats;
    pub mod geometry;
    pub mod material;
    pub mod prometheus;
    pub mod server;
    pub mod web;

    pub use render::{RenderControl, Rendered, World, render, trace_pixel};
    pub use scene::{Limits, Scene};

    /// The JSON Schemas of `api/`: scene v1 and the ray-tree response, from the serde types.
    pub fn schemas() -> [(&'static str, String); 2] {
        let pretty = |s: schemars::Schema| serde_json::to_string_pretty(&s).unwrap_or_default() + "\n";
        [
            (
                "scene.schema.json",
                serde_json::to_string_pretty(&scene::schema::scene_schema(None)).unwrap_or_default()
                    + "\n",
            ),
            (
                "raytree.schema.json",
                pretty(schemars::schema_for!(render::PixelTree)),
            ),
        ]
    }
}
