//! The tracer and the render loop. Knows nothing of JSON or HTTP: it runs on a compiled `World`.

mod adaptive;
mod budget;
pub mod cost;
mod explain;
mod frame;
mod local;
pub mod media;
mod pixel;
pub mod record;
mod recursion;
pub mod stats;
mod tracer;
pub mod world;

pub use explain::{
    PixelTree, SampleTree, TreeTooLarge, pixel_color, trace_pixel, trace_pixel_limited,
};
pub use frame::{
    RenderControl, Rendered, Stopped, render, render_region, render_region_within, render_with,
};
pub use pixel::{PixelClass, Rect};
pub use record::{NoRecord, Node, RayTree, Recorder};
pub use stats::Stats;
pub use tracer::{RayState, Tracer, wavelength_jitter};
pub use world::World;
