//! An 8-wide BVH: the binned-SAH binary tree of `bvh.rs` collapsed so that every node holds up
//! to eight children, their boxes stored structure-of-arrays in f32 and tested together. Where
//! the processor has AVX2 the single-ray walks are compiled for it, and a node's test and the
//! sort of its hit children are AVX2 intrinsics (`simd`); elsewhere the loops over the lanes
//! are written for the compiler's vectoriser (SSE on any x86-64), with the same results.
//! Children are visited nearest first from a fixed-size stack. Packets of up to 64 coherent
//! rays (`closest_packet`) walk the tree together: one box against eight rays at a time, in
//! AVX2 where the processor has it, sixteen rays at a time in AVX-512 where it has that
//! (`unsafe`, as in one other place of the crate, the frame's
//! unwritten memory: calling that compilation after the processor said it can run it). In a
//! tree too big for the caches, single rays ask ahead for the memory of the children they
//! will visit (a prefetch hint, in the same `unsafe` module).
//!
//! The f32 slab test is conservative: a box the ray touches in exact arithmetic is never
//! culled, so the tree can only hand the f64 intersectors more candidates, never fewer, and
//! every hit is still the one they find. Why the bound holds:
//! - the boxes are the f64 boxes rounded outward to f32;
//! - the origin is rounded to f32 in two directions, once for the near planes and once for
//!   the far ones, each the direction that can only make the entry smaller or the exit larger;
//! - then t = (b − o')·inv' carries three roundings in f32 (the subtraction, the product, and
//!   inv' = fl32(1/d)), a relative error below γ₃ = 3u/(1 − 3u) with u = 2⁻²⁴, and rounding
//!   never changes a sign: so entry·(1 − 2⁻²¹) is below the exact entry wherever that is
//!   positive (where it is negative the clamp at 0 decides) and exit·(1 + 2⁻²¹) above the
//!   exact exit, and the exact interval being non-empty implies the computed one is;
//! - empty lanes have min = +∞ and max = −∞, which no finite ray enters.
//!
//! A ray whose origin does not fit in f32 (|o| > 3.4e38), or with a direction component whose
//! inverse is infinite in f32 (an axis-parallel ray, for which 0·∞ = NaN could arise), is
//! tested against the same boxes in f64 instead.

// The lane loops index several arrays in step: the form the vectoriser turns into SIMD.
#![allow(clippy::needless_range_loop)]

use super::bvh::{Build, Visit, build_tree};
use crate::math::{Aabb, Ray};

mod build;
pub mod packet;
mod ray;
pub(crate) mod simd;
mod stack;
#[cfg(test)]
mod tests;
mod walk;

// The parts see one another through this module, as the one file they were.
use packet::*;
use ray::*;
use stack::Stack;

/// Relative slack on the f32 entry and exit distances: 2⁻²¹ > γ₃ in f32 (see the module).
const SLACK: f32 = 1.0 / (1u32 << 21) as f32;
/// Marks a child reference as a leaf (its primitives start at the low bits' slot).
const LEAF: u32 = 1 << 31;
const EMPTY: u32 = u32::MAX;
/// Rays in a packet of `closest_packet`: one bit each in a u64 mask.
pub const PACKET: usize = 64;
/// Children a node: lanes of the boxes' test, one AVX2 register of f32. Eight against four
/// (measured, alternating `bench-rays --mesh heightfield`, four rounds): random rays 13–29%
/// faster (closest) and 19–35% (any hit), with fewer levels to wait on memory for; packets
/// and camera rays one by one as fast, where the single-ray walks run in AVX2.
const W: usize = 8;
/// Trees of more node bytes than this have their single-ray walks ask ahead for the next
/// nodes and leaves (`descend`). Asking costs instructions and pays only where a node is a
/// trip to memory. Measured with 4-wide nodes: a million triangles (a tree of 18.7 MB),
/// random rays 5–12% faster; the 66k spheres of sphereflake 5 (1.2 MB, held by the
/// last-level cache) 3.4% more instructions for no time saved.
const PREFETCH_ABOVE: usize = 4 << 20;

/// W children: their boxes per axis (lanes 0..W), and what each is.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
struct Node {
    /// Rows 0..3: the children's minima on x, y, z; rows 3..6: their maxima.
    b: [[f32; W]; 6],
    /// Interior: node index. Leaf: LEAF | first slot. Unused lane: EMPTY.
    child: [u32; W],
    /// Primitives of a leaf lane (0 otherwise).
    count: [u32; W],
}

const EMPTY_NODE: Node = Node {
    b: [
        [f32::INFINITY; W],
        [f32::INFINITY; W],
        [f32::INFINITY; W],
        [f32::NEG_INFINITY; W],
        [f32::NEG_INFINITY; W],
        [f32::NEG_INFINITY; W],
    ],
    child: [EMPTY; W],
    count: [0; W],
};

/// The tree over primitive *slots*: slot i is the i-th primitive of `WideBvh::build`'s returned
/// order, so callers store their primitives in that order and leaves index them directly.
#[derive(Clone, Debug)]
pub struct WideBvh {
    nodes: Vec<Node>,
    /// The whole tree is one leaf (no node): its slot count.
    root_leaf: Option<u32>,
    bounds: Aabb,
    /// The packet test's AVX2 kernel runs here: decided once, when the tree is built.
    avx2: bool,
    /// And its AVX-512 one, in walks compiled for AVX-512 (implies `avx2`).
    avx512: bool,
    /// The single-ray walks ask ahead for the nodes and leaves they will visit: in a tree
    /// too big for the caches (see `PREFETCH_ABOVE`).
    prefetch: bool,
}

impl Default for WideBvh {
    fn default() -> Self {
        WideBvh {
            nodes: Vec::new(),
            root_leaf: None,
            bounds: Aabb::EMPTY,
            avx2: false,
            avx512: false,
            prefetch: false,
        }
    }
}

impl WideBvh {
    /// For a tree that is one leaf: whether the ray can meet it. Up to four primitives their
    /// own tests are the box test; more are behind an f64 slab test on their bounds (robust:
    /// the exit enlarged by 1 + 2γ₃; a ray in a slab plane gives a NaN that max/min ignore).
    #[inline]
    pub fn enters_root(&self, ray: &Ray, t_max: f64) -> bool {
        const GROW: f64 = 1.0 + 2.0 * crate::math::gamma(3);
        if self.root_leaf.is_some_and(|n| n <= 4) {
            return true;
        }
        let (b, o, inv) = (&self.bounds, ray.origin, ray.inv_dir);
        let (mut t0, mut t1) = (0.0f64, t_max);
        for a in 0..3 {
            let (x, y) = ((b.min[a] - o[a]) * inv[a], (b.max[a] - o[a]) * inv[a]);
            t0 = t0.max(x.min(y));
            t1 = t1.min(x.max(y) * GROW);
        }
        t0 <= t1
    }

    /// The primitive count of a tree that is one leaf (the slots 0..n), else None.
    pub fn root_leaf(&self) -> Option<u32> {
        self.root_leaf
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty() && self.root_leaf.is_none()
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the tree's walks run in AVX-512, where kernels handed to `run_kernel` may
    /// take sixteen f32 lanes a vector.
    pub fn sixteen_lanes(&self) -> bool {
        self.avx512
    }

    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>()
    }
}
