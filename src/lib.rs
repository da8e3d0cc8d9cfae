//! raytree: a recursive (Whitted-style) ray tracer that can explain every pixel ray by ray.
//!
//! ```no_run
//! let scene = raytree::Scene::from_json(&std::fs::read_to_string("scenes/whitted.json").unwrap()).unwrap();
//! let image = raytree::render(&scene.world, Default::default()).unwrap();
//! let tree = raytree::trace_pixel(&scene.world, 10, 20);
//! ```
#![forbid(unsafe_code)]

pub mod accel;
pub mod camera;
pub mod cli;
pub mod film;
pub mod geometry;
pub mod jobs;
pub mod material;
pub mod math;
pub mod render;
pub mod scene;
pub mod server;

pub use render::{render, trace_pixel, PixelTree, RenderControl, Rendered, Stats, World};
pub use scene::{Limits, Scene, SceneError, SceneErrorKind};
