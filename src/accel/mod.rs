//! Acceleration structure. The BVH sees only primitive bounds and an intersect callback: the
//! binary binned-SAH tree (`bvh.rs`, the scalar reference) and the 8-wide tree collapsed from
//! it (`wide.rs`), which the tracer uses.

mod bvh;
mod wide;

pub use bvh::{Bvh, MAX_LEAF, Visit};
pub use wide::packet::{LeafFilter, NoFilter};
pub(crate) use wide::simd::has_avx2;
pub use wide::simd::{Kernel, isa_name, prefetch};
pub use wide::{PACKET, WideBvh};
