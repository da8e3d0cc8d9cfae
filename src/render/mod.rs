//! The tracer and the render loop. Knows nothing of JSON or HTTP: it runs on a compiled `World`.
//!
//! Without the `server` feature (a light `client` build) only the wire types are compiled:
//! the ray tree (`tree`) and the ray counts (`stats`).

pub mod stats;
pub mod tree;

pub use stats::Stats;
pub use tree::{HitJson, IorPair, Node, PixelTree, RayKind, SampleTree, ShadowJson, Termination};

crate::server_only! {
    mod adaptive;
    mod budget;
    mod camera_rays;
    pub mod cost;
    mod explain;
    mod frame;
    mod local;
    pub mod media;
    mod pixel;
    pub mod record;
    mod recursion;
    mod tracer;
    pub mod world;

    pub use explain::{TreeTooLarge, pixel_color, trace_pixel, trace_pixel_limited};
    pub use frame::{
        RenderControl, Rendered, Stopped, render, render_region, render_region_within, render_with,
    };
    pub use pixel::{PixelClass, Rect};
    pub use record::{NoRecord, RayTree, Recorder};
    pub use tracer::{RayState, Tracer, wavelength_jitter};
    pub use world::World;
}
