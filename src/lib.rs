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

pub mod accel;
#[cfg(feature = "tools")]
pub mod bench;
pub mod camera;
pub mod cli;
#[cfg(feature = "client")]
pub mod client;
pub mod film;
pub mod formats;
pub mod geometry;
pub mod jobs;
pub mod material;
pub mod math;
pub mod prometheus;
pub mod render;
pub mod scene;
pub mod server;
#[cfg(feature = "tools")]
pub mod stress;
pub mod web;

pub use render::{PixelTree, RenderControl, Rendered, Stats, World, render, trace_pixel};
pub use scene::{Limits, Scene, SceneError, SceneErrorKind};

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
