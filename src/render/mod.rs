//! The tracer and the render loop. Knows nothing of JSON or HTTP: it runs on a compiled `World`.

mod adaptive;
pub mod cost;
mod image;
mod local;
pub mod media;
pub mod record;
pub mod stats;
mod tracer;
pub mod world;

pub use image::{
    PixelClass, PixelTree, Rect, RenderControl, Rendered, SampleTree, Stopped, TreeTooLarge,
    pixel_color, render, render_region, render_region_within, render_with, trace_pixel,
    trace_pixel_limited,
};
pub use record::{NoRecord, Node, RayTree, Recorder};
pub use stats::Stats;
pub use tracer::{RayState, Tracer, wavelength_jitter};
pub use world::World;
