//! Rays, bounds, floating-point error bounds and sampling. Knows nothing of scenes.

mod affine;
mod bounds;
pub mod cone;
mod error;
mod ray;
mod rgb;
mod sampling;
mod sequence;

pub use affine::Placement;
pub use bounds::Aabb;
pub use error::{UNIT_ROUNDOFF, gamma, offset_origin};
pub use ray::Ray;
pub use rgb::Rgb;
pub use sampling::{Rng, SamplePattern, pixel_samples};
pub use sequence::Progressive;

pub use glam::DVec3;

/// Any vector orthogonal to `n` (not normalised), robust for every direction.
pub fn orthogonal(n: DVec3) -> DVec3 {
    if n.x.abs() > n.z.abs() {
        DVec3::new(-n.y, n.x, 0.0)
    } else {
        DVec3::new(0.0, -n.z, n.y)
    }
}
