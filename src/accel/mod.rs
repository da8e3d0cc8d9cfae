//! Acceleration structure. The BVH sees only primitive bounds and an intersect callback.

mod bvh;

pub use bvh::{Bvh, Visit};
