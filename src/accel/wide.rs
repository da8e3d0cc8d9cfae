//! An 8-wide BVH: the binned-SAH binary tree of `bvh.rs` collapsed so that every node holds up
//! to eight children, their boxes stored structure-of-arrays in f32 and tested together. Where
//! the processor has AVX2 the single-ray walks are compiled for it, and a node's test and the
//! sort of its hit children are AVX2 intrinsics (`simd`); elsewhere the loops over the lanes
//! are written for the compiler's vectoriser (SSE on any x86-64), with the same results.
//! Children are visited nearest first from a fixed-size stack. Packets of up to 64 coherent
//! rays (`closest_packet`) walk the tree together: one box against eight rays at a time, in
//! AVX2 where the processor has it (`unsafe`, as in one other place of the crate, the frame's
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
use smallvec::SmallVec;

/// Relative slack on the f32 entry and exit distances: 2⁻²¹ > γ₃ in f32 (see the module).
const SLACK: f32 = 1.0 / (1u32 << 21) as f32;
/// Deferred children kept on the traversal's own stack frame. W − 1 a level at most (seven),
/// so more only in a tree deeper than nine levels where every node has all its children hit;
/// beyond it they go to the heap (allocated only then).
const INLINE: usize = 64;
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
            prefetch: false,
        }
    }
}

/// A LIFO of deferred children: on the traversal's stack frame up to `INLINE`, on the heap
/// beyond (allocated only then). Its slots are not filled when it is made (a fixed array
/// was, for every ray: 2% of a sphereflake's instructions).
struct Stack<T: Copy>(SmallVec<[T; INLINE]>);

impl<T: Copy> Stack<T> {
    #[inline(always)]
    fn new() -> Self {
        Stack(SmallVec::new())
    }
    #[inline(always)]
    fn push(&mut self, v: T) {
        self.0.push(v);
    }
    #[inline(always)]
    fn pop(&mut self) -> Option<T> {
        self.0.pop()
    }
}

/// A ray prepared for the f32 slab test of a node's boxes.
#[derive(Clone, Copy)]
struct WideRay {
    /// Per axis: the origin rounded for the near planes and for the far ones.
    o_near: [f32; 3],
    o_far: [f32; 3],
    inv: [f32; 3],
    /// Per axis: the direction is negative (the near planes are the maxima, rows 3..6).
    neg: [bool; 3],
    /// The f32 test applies: the origin fits in f32 and no direction component's inverse is
    /// infinite (so no 0·∞ can arise and plain min/max serve). Otherwise the f64 test is used.
    fast: bool,
    o64: [f64; 3],
    inv64: [f64; 3],
    /// The box test runs in AVX2 (`simd::ray_test`): set only for the walks compiled for it.
    avx2: bool,
}

/// `v` rounded to f32 towards +∞ (`up`) or −∞.
#[inline(always)]
fn round_f32(v: f64, up: bool) -> f32 {
    let (down, upper) = round_f32_both(v);
    if up { upper } else { down }
}

/// `v` (not NaN) rounded to f32 towards −∞ and towards +∞: the nearest f32 `f`, and where it
/// lies on the wrong side of `v`, its neighbour on the other side, one step of the bits away,
/// by selects rather than branches (every ray's origin is rounded so, per axis). Adding one
/// to the bits steps away from zero: up for a non-negative `f`, down for a negative one. The
/// step that would go wrong, from a zero of the other sign, never arises: nearest rounding
/// keeps the sign, so `f` = +0 only for v ≥ 0 (never stepped down) and −0 only for v ≤ 0
/// (never stepped up). Beyond ±f32::MAX, `f` is ±∞, which steps in to ±MAX.
#[inline(always)]
fn round_f32_both(v: f64) -> (f32, f32) {
    let f = v as f32;
    let back = f as f64;
    let bits = f.to_bits();
    // +1 or −1 (wrapping) on the bits: the step up.
    let step = 1u32.wrapping_sub((bits >> 31) << 1);
    let up = bits.wrapping_add(step.wrapping_mul((back < v) as u32));
    let down = bits.wrapping_sub(step.wrapping_mul((back > v) as u32));
    (f32::from_bits(down), f32::from_bits(up))
}

/// One axis of a ray for the f32 test: its inverse direction in f32, and whether the f32 test
/// applies on it (the origin fits in f32 and the inverse is finite, so no 0·∞ can arise).
#[inline(always)]
fn f32_inverse(origin: f64, inv: f64) -> (f32, bool) {
    let i = inv as f32;
    (i, origin.abs() <= f32::MAX as f64 && i.is_finite())
}

#[inline(always)]
fn max(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

#[inline(always)]
fn min(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

impl WideRay {
    #[inline(always)]
    fn new(r: &Ray) -> Self {
        let o = [r.origin.x, r.origin.y, r.origin.z];
        let inv64 = [r.inv_dir.x, r.inv_dir.y, r.inv_dir.z];
        let mut w = WideRay {
            o_near: [0.0; 3],
            o_far: [0.0; 3],
            inv: [0.0; 3],
            neg: [false; 3],
            fast: true,
            o64: o,
            inv64,
            avx2: false,
        };
        for a in 0..3 {
            let forward = !inv64[a].is_sign_negative();
            // Going forward, a larger origin gives a smaller entry (b_lo − o) and a smaller
            // origin a larger exit (b_hi − o); backward, the other way round.
            let (down, up) = round_f32_both(o[a]);
            (w.o_near[a], w.o_far[a]) = if forward { (up, down) } else { (down, up) };
            let (inv, fast) = f32_inverse(o[a], inv64[a]);
            w.inv[a] = inv;
            w.neg[a] = !forward;
            w.fast &= fast;
        }
        w
    }

    /// The W children's hit mask and entry distances, for the segment (0, t_max).
    #[inline(always)]
    /// `t_far` is t_max rounded up to f32 (the f64 test reads it back: exact for it).
    fn test(&self, n: &Node, t_far: f32) -> (u32, [f32; W]) {
        if !self.fast {
            return self.test_f64(n, t_far as f64);
        }
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            return simd::ray_test(self, n, t_far);
        }
        let mut t0 = [0.0f32; W];
        let mut t1 = [t_far; W];
        for a in 0..3 {
            let neg = self.neg[a] as usize;
            let (near, far) = (&n.b[a + 3 * neg], &n.b[a + 3 * (1 - neg)]);
            let (on, of, inv) = (self.o_near[a], self.o_far[a], self.inv[a]);
            for i in 0..W {
                t0[i] = max(t0[i], (near[i] - on) * inv);
                t1[i] = min(t1[i], (far[i] - of) * inv);
            }
        }
        let mut mask = 0;
        for i in 0..W {
            t0[i] *= 1.0 - SLACK;
            mask |= ((t0[i] <= t1[i] * (1.0 + SLACK)) as u32) << i;
        }
        (mask, t0)
    }

    /// The same test in f64 on the f32 boxes, for origins beyond the f32 range and axis-parallel
    /// directions (the robust slab test of the binary tree: the exit enlarged by 1 + 2γ₃ in
    /// f64; a ray lying in a slab plane gives 0·∞ = NaN there, which f64::max/min ignore).
    #[cold]
    fn test_f64(&self, n: &Node, t_max: f64) -> (u32, [f32; W]) {
        const GROW: f64 = 1.0 + 2.0 * crate::math::gamma(3);
        let mut mask = 0;
        let mut entry = [0.0f32; W];
        for i in 0..W {
            let (mut t0, mut t1) = (0.0f64, t_max);
            for a in 0..3 {
                let neg = self.neg[a] as usize;
                let (near, far) = (n.b[a + 3 * neg][i], n.b[a + 3 * (1 - neg)][i]);
                t0 = t0.max((near as f64 - self.o64[a]) * self.inv64[a]);
                t1 = t1.min((far as f64 - self.o64[a]) * self.inv64[a] * GROW);
            }
            if t0 <= t1 {
                mask |= 1 << i;
                // Lowered as the f32 test lowers its entries (by 2⁻²¹, far beyond the three
                // roundings of t0 here and the intersectors' own error in t): a deferred child
                // is never dropped for holding a hit at the very distance of the best one (a
                // triangle lying in its box's face, met where the box is entered).
                entry[i] = round_f32(t0 * (1.0 - SLACK as f64), false);
            }
        }
        (mask, entry)
    }
}

/// `nearest_first`, in AVX2 where `avx2` says the processor has it (the same order).
#[inline(always)]
fn ordered(avx2: bool, mask: u32, t0: [f32; W]) -> ([usize; W], usize) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        return simd::nearest_first(mask, t0);
    }
    let _ = avx2;
    nearest_first(mask, t0)
}

/// A lane's key: its entry's bits with the lowest three replaced by its lane number.
const LANE: u32 = W as u32 - 1;
/// Batcher's odd-even merge sort of eight: nineteen exchanges in six layers of disjoint pairs.
const _: () = assert!(W == 8, "the network sorts eight lanes");
const NETWORK: [&[(usize, usize)]; 6] = [
    &[(0, 1), (2, 3), (4, 5), (6, 7)],
    &[(0, 2), (1, 3), (4, 6), (5, 7)],
    &[(1, 2), (5, 6)],
    &[(0, 4), (1, 5), (2, 6), (3, 7)],
    &[(2, 4), (3, 5)],
    &[(1, 2), (3, 4), (5, 6)],
];

/// The lanes set in `mask`, ordered by entry distance (ties by lane), and how many there are.
/// Sorted without a branch: each lane's key is its entry's bits (an entry is ≥ 0, whose bits
/// order as its values do; + 0.0 turns −0 into +0) with the lowest three bits replaced by its
/// lane number, a missed lane's key the largest, and the network's exchanges put the eight in
/// order. Entries within eight units in the last place of each other count as equal: the
/// order only decides which child is visited first, never which hit is found. 32-bit keys, so
/// that AVX2 sorts all eight in one register (`simd::nearest_first`, the same keys and
/// network). The branchless sort replaced an insertion sort whose branches an incoherent ray
/// mispredicts; a node with one child hit (or none) skips it.
#[inline(always)]
fn nearest_first(mask: u32, t0: [f32; W]) -> ([usize; W], usize) {
    if mask & mask.wrapping_sub(1) == 0 {
        let mut order = [0; W];
        order[0] = mask.trailing_zeros() as usize & (W - 1);
        return (order, mask.count_ones() as usize);
    }
    let mut key: [u32; W] = std::array::from_fn(|i| {
        if mask >> i & 1 != 0 {
            (t0[i] + 0.0).to_bits() & !LANE | i as u32
        } else {
            u32::MAX
        }
    });
    for layer in NETWORK {
        for &(x, y) in layer {
            (key[x], key[y]) = (key[x].min(key[y]), key[x].max(key[y]));
        }
    }
    (key.map(|k| (k & LANE) as usize), mask.count_ones() as usize)
}

/// One step down from node `n` for a single ray: its boxes tested, the hit children but the
/// nearest deferred on `stack` farthest first (each as `deferred` makes it from the child's
/// reference and entry), and the nearest returned, to be visited next without a trip through
/// the stack; None when no box is hit. Nearest first for the any-hit walk too: an occluder of a
/// shadow feeler is most often right next to the surface it leaves (a neighbour in the same
/// cluster of objects), measured 12% fewer instructions for a sphereflake than lane order.
#[inline(always)]
fn descend<T: Copy>(
    ahead: Option<&[Node]>,
    n: &Node,
    r: &WideRay,
    t_far: f32,
    stack: &mut Stack<T>,
    deferred: impl Fn((u32, u32), f32) -> T,
    touch: &impl Fn(u32),
) -> Option<(u32, u32)> {
    let (mask, t0) = r.test(n, t_far);
    if mask == 0 {
        return None;
    }
    let (order, k) = ordered(r.avx2, mask, t0);
    // The children's memory asked for together: the nearest is read next, the others soon.
    if let Some(nodes) = ahead {
        for &i in order[..k].iter() {
            let c = n.child[i];
            if c & LEAF != 0 {
                touch(c & !LEAF);
            } else if let Some(c) = nodes.get(c as usize) {
                simd::prefetch_node(c);
            }
        }
    }
    for &i in order[1..k].iter().rev() {
        stack.push(deferred((n.child[i], n.count[i]), t0[i]));
    }
    Some((n.child[order[0]], n.count[order[0]]))
}

/// The traversal's one use of `unsafe`: the AVX2 kernels (a packet's and a single ray's box
/// tests, the sort of a node's hit children: their vector loads and stores) and the
/// single-ray walks compiled for AVX2, called once the processor said it has AVX2; and the
/// prefetch hint.
#[allow(unsafe_code)]
pub(crate) mod simd {
    use super::{Node, Packet, Ray, W};

    /// Asks for the two cache lines from `n` on (a leaf's first triangles), to be read soon.
    #[inline(always)]
    pub fn prefetch<T>(n: &T) {
        ask(n, 2);
    }

    /// Asks for the four cache lines of a node.
    #[inline(always)]
    pub(super) fn prefetch_node(n: &Node) {
        ask(n, std::mem::size_of::<Node>() / 64);
    }

    #[inline(always)]
    fn ask<T>(n: &T, lines: usize) {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
            let p = (n as *const T).cast::<i8>();
            for l in 0..lines {
                // SAFETY: a prefetch is a hint: it reads nothing the program sees and never
                // faults, wherever the address points.
                unsafe { _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(64 * l)) };
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = (n, lines);
    }

    /// `WideRay::test` in AVX2, eight boxes at once: the same operations in the same order
    /// (`_mm256_max_ps(a, b)` is `if a > b { a } else { b }`, as `max` is), so the same bits.
    /// Only the walks compiled for AVX2 set `WideRay::avx2`, so this is inlined there.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(super) fn ray_test(r: &super::WideRay, n: &Node, t_far: f32) -> (u32, [f32; W]) {
        #[target_feature(enable = "avx2")]
        #[inline]
        fn test(r: &super::WideRay, n: &Node, t_far: f32) -> (u32, [f32; W]) {
            use super::SLACK;
            use std::arch::x86_64::*;
            const { assert!(W == 8) };
            // SAFETY (loads, store): each row of `n.b` and `out` is exactly 8 f32.
            let load = |row: &[f32; W]| unsafe { _mm256_loadu_ps(row.as_ptr()) };
            let mut t0 = _mm256_setzero_ps();
            let mut t1 = _mm256_set1_ps(t_far);
            for a in 0..3 {
                let neg = r.neg[a] as usize;
                let (near, far) = (load(&n.b[a + 3 * neg]), load(&n.b[a + 3 * (1 - neg)]));
                let inv = _mm256_set1_ps(r.inv[a]);
                let x = _mm256_mul_ps(_mm256_sub_ps(near, _mm256_set1_ps(r.o_near[a])), inv);
                let y = _mm256_mul_ps(_mm256_sub_ps(far, _mm256_set1_ps(r.o_far[a])), inv);
                t0 = _mm256_max_ps(t0, x);
                t1 = _mm256_min_ps(t1, y);
            }
            let e = _mm256_mul_ps(t0, _mm256_set1_ps(1.0 - SLACK));
            let h = _mm256_cmp_ps::<_CMP_LE_OQ>(e, _mm256_mul_ps(t1, _mm256_set1_ps(1.0 + SLACK)));
            let mut out = [0.0f32; W];
            unsafe { _mm256_storeu_ps(out.as_mut_ptr(), e) };
            (_mm256_movemask_ps(h) as u32, out)
        }
        debug_assert!(r.avx2 && has_avx2());
        // SAFETY: `WideRay::avx2` is set only where `WideBvh::avx2` is, from `has_avx2()`.
        unsafe { test(r, n, t_far) }
    }

    /// `super::nearest_first` in AVX2: the same keys, sorted by the same network a layer at
    /// a time (each lane against its partner's, by a permutation; the pair's lower lane keeps
    /// the minimum), so the same order.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(super) fn nearest_first(mask: u32, t0: [f32; W]) -> ([usize; W], usize) {
        #[target_feature(enable = "avx2")]
        #[inline]
        fn sort(mask: u32, t0: [f32; W]) -> [u32; W] {
            use super::{LANE, NETWORK};
            use std::arch::x86_64::*;
            // SAFETY (load, store): `t0` and `out` are 8 lanes of 4 bytes.
            let e = unsafe { _mm256_loadu_ps(t0.as_ptr()) };
            let bits = _mm256_castps_si256(_mm256_add_ps(e, _mm256_setzero_ps()));
            let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
            let key = _mm256_or_si256(
                _mm256_andnot_si256(_mm256_set1_epi32(LANE as i32), bits),
                lanes,
            );
            let bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
            let hit =
                _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(mask as i32), bit), bit);
            let mut key = _mm256_blendv_epi8(_mm256_set1_epi32(-1), key, hit);
            for layer in NETWORK {
                let mut partner = [0i32, 1, 2, 3, 4, 5, 6, 7];
                let mut upper = [0i32; W];
                for &(x, y) in layer {
                    (partner[x], partner[y]) = (y as i32, x as i32);
                    upper[y] = -1;
                }
                // SAFETY: both arrays are 8 lanes of 4 bytes.
                let (p, u) = unsafe {
                    (
                        _mm256_loadu_si256(partner.as_ptr().cast()),
                        _mm256_loadu_si256(upper.as_ptr().cast()),
                    )
                };
                let other = _mm256_permutevar8x32_epi32(key, p);
                let (lo, hi) = (_mm256_min_epu32(key, other), _mm256_max_epu32(key, other));
                key = _mm256_blendv_epi8(lo, hi, u);
            }
            let mut out = [0u32; W];
            unsafe { _mm256_storeu_si256(out.as_mut_ptr().cast(), key) };
            out
        }
        if mask & mask.wrapping_sub(1) == 0 {
            let mut order = [0; W];
            order[0] = mask.trailing_zeros() as usize & (W - 1);
            return (order, mask.count_ones() as usize);
        }
        // SAFETY: called only where the ray's or the tree's `avx2` flag is set, which only
        // `has_avx2()`, the processor's own answer, sets.
        let key = unsafe { sort(mask, t0) };
        (
            key.map(|k| (k & super::LANE) as usize),
            mask.count_ones() as usize,
        )
    }

    /// `f` run in code compiled for AVX2, for a tree whose `avx2` flag `has_avx2()` set: so
    /// is everything `f` inlines, as it inlines the walks (the same operations: Rust never
    /// fuses a product and a sum, so the same bits). `f` has this one caller, where the compiler
    /// inlines it (the instruction counts of `bench/callgrind.sh` show it).
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(super) fn in_avx2<R>(bvh: &super::WideBvh, f: impl FnOnce() -> R) -> R {
        #[target_feature(enable = "avx2")]
        fn run<R>(f: impl FnOnce() -> R) -> R {
            f()
        }
        assert!(bvh.avx2, "AVX2 code on a tree built without it");
        // SAFETY: `WideBvh::avx2` is set from `has_avx2()`, the processor's own answer.
        unsafe { run(f) }
    }

    #[inline(always)]
    pub(super) fn has_avx2() -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            std::arch::is_x86_feature_detected!("avx2")
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            false
        }
    }

    /// `Packet::test_lanes` in AVX2 intrinsics, eight rays a vector: the same operations in
    /// the same order (`_mm256_min_ps(a, b)` is `if a < b { a } else { b }`, as `min` is, and
    /// the comparison is the ordered ≤), so the same bits and entries.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn test_avx2(p: &Packet, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
        use super::{CHUNK, CHUNKS, EMPTY, SLACK, min};
        use std::arch::x86_64::*;
        // SAFETY (loads): every pointer is to an array of exactly CHUNK = 8 f32.
        let load = |v: &[f32; CHUNK]| unsafe { _mm256_loadu_ps(v.as_ptr()) };
        let (below, above) = (_mm256_set1_ps(1.0 - SLACK), _mm256_set1_ps(1.0 + SLACK));
        let inf = _mm256_set1_ps(f32::INFINITY);
        let mut lanes = [0u64; W];
        let mut entry = [f32::INFINITY; W];
        for i in 0..W {
            if n.child[i] == EMPTY {
                continue;
            }
            let lo = [0, 1, 2].map(|a| _mm256_set1_ps(n.b[a][i]));
            let hi = [0, 1, 2].map(|a| _mm256_set1_ps(n.b[a + 3][i]));
            let mut least = inf;
            for c in 0..CHUNKS {
                if (mask >> (c * CHUNK)) as u8 == 0 {
                    continue;
                }
                let mut t0 = _mm256_setzero_ps();
                let mut t1 = load(&p.t_far[c]);
                for a in 0..3 {
                    let inv = load(&p.inv[a][c]);
                    let x = _mm256_mul_ps(_mm256_sub_ps(lo[a], load(&p.o_up[a][c])), inv);
                    let y = _mm256_mul_ps(_mm256_sub_ps(hi[a], load(&p.o_down[a][c])), inv);
                    // max(t0, min(x, y)) and min(t1, max(x, y)), operands in `min`'s order.
                    t0 = _mm256_max_ps(t0, _mm256_min_ps(x, y));
                    t1 = _mm256_min_ps(t1, _mm256_max_ps(x, y));
                }
                let e = _mm256_mul_ps(t0, below);
                let h = _mm256_cmp_ps::<_CMP_LE_OQ>(e, _mm256_mul_ps(t1, above));
                lanes[i] |= (_mm256_movemask_ps(h) as u32 as u64) << (c * CHUNK);
                least = _mm256_min_ps(least, _mm256_blendv_ps(inf, e, h));
            }
            let mut v = [0.0f32; CHUNK];
            // SAFETY: `v` holds 8 f32.
            unsafe { _mm256_storeu_ps(v.as_mut_ptr(), least) };
            entry[i] = v.iter().fold(f32::INFINITY, |m, &x| min(m, x));
        }
        (lanes, entry)
    }

    /// `Packet::new`'s roundings for the rays of whole groups of four (the first 4⌊n/4⌋):
    /// `round_f32_both` of the origin, the inverse in f32 and `f32_inverse`'s test, t_max
    /// rounded up, four rays per instruction. The same IEEE conversions (nearest, as `as f32`
    /// rounds) and the same integer steps on their bits, as selects: the same bits as the
    /// scalar code. Returns how many rays it set up.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn setup_avx2(p: &mut Packet, rays: &[Ray], t_max: &[f64]) -> usize {
        use super::CHUNK;
        use std::arch::x86_64::*;
        // The low halves of four 64-bit lanes' masks, packed into four 32-bit lanes.
        let pack = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
        let narrow = |m: __m256d| {
            _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(m), pack))
        };
        // (round down, round up) of four doubles, as `round_f32_both`.
        let both = |v: __m256d| {
            let f = _mm256_cvtpd_ps(v);
            let back = _mm256_cvtps_pd(f);
            let bits = _mm_castps_si128(f);
            // +1 or −1 on the bits: the step up (the sign bit spread, or 1).
            let step = _mm_or_si128(_mm_srai_epi32::<31>(bits), _mm_set1_epi32(1));
            let lt = narrow(_mm256_cmp_pd::<_CMP_LT_OQ>(back, v));
            let gt = narrow(_mm256_cmp_pd::<_CMP_GT_OQ>(back, v));
            let up = _mm_add_epi32(bits, _mm_and_si128(step, lt));
            let down = _mm_sub_epi32(bits, _mm_and_si128(step, gt));
            (_mm_castsi128_ps(down), _mm_castsi128_ps(up))
        };
        let sign = _mm256_set1_pd(-0.0);
        let f32_max = _mm256_set1_pd(f32::MAX as f64);
        let inf = _mm_set1_ps(f32::INFINITY);
        // SAFETY (stores): each pointer is to four f32 inside an array of CHUNK = 8, at an
        // offset of 0 or 4 (g is a multiple of 4).
        let store = |row: &mut [f32; CHUNK], j: usize, v: __m128| unsafe {
            _mm_storeu_ps(row[j..j + 4].as_mut_ptr(), v)
        };
        let groups = rays.len().min(t_max.len()) / 4;
        for g in (0..groups).map(|g| 4 * g) {
            let (c, j) = (g / CHUNK, g % CHUNK);
            let r = &rays[g..g + 4];
            let mut fast = _mm_set1_epi32(-1);
            for a in 0..3 {
                let o = _mm256_setr_pd(
                    r[0].origin[a],
                    r[1].origin[a],
                    r[2].origin[a],
                    r[3].origin[a],
                );
                let (down, up) = both(o);
                store(&mut p.o_down[a][c], j, down);
                store(&mut p.o_up[a][c], j, up);
                let inv64 = _mm256_setr_pd(
                    r[0].inv_dir[a],
                    r[1].inv_dir[a],
                    r[2].inv_dir[a],
                    r[3].inv_dir[a],
                );
                let inv = _mm256_cvtpd_ps(inv64);
                store(&mut p.inv[a][c], j, inv);
                // |o| ≤ f32::MAX and the inverse finite (false for NaN, as in `f32_inverse`).
                let fits = narrow(_mm256_cmp_pd::<_CMP_LE_OQ>(
                    _mm256_andnot_pd(sign, o),
                    f32_max,
                ));
                let abs_inv = _mm_andnot_ps(_mm_set1_ps(-0.0), inv);
                let finite = _mm_castps_si128(_mm_cmp_ps::<_CMP_LT_OQ>(abs_inv, inf));
                fast = _mm_and_si128(fast, _mm_and_si128(fits, finite));
            }
            let far = _mm256_setr_pd(t_max[g], t_max[g + 1], t_max[g + 2], t_max[g + 3]);
            store(&mut p.t_far[c], j, both(far).1);
            let fast = _mm_movemask_ps(_mm_castsi128_ps(fast)) as u64;
            p.slow |= (!fast & 0xf) << g;
        }
        4 * groups
    }

    /// `setup_avx2`, for packets whose `avx2` flag came from `has_avx2()`.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(super) fn packet_setup_avx2(p: &mut Packet, rays: &[Ray], t_max: &[f64]) -> usize {
        debug_assert!(has_avx2());
        // SAFETY: as for `packet_test_avx2`: the flag is the processor's own answer.
        unsafe { setup_avx2(p, rays, t_max) }
    }

    /// `test_avx2`, for trees whose `avx2` flag `has_avx2()` set when they were built.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(super) fn packet_test_avx2(p: &Packet, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
        debug_assert!(has_avx2());
        // SAFETY: `Packet::avx2` comes from `WideBvh::avx2`, set from `has_avx2()` (the
        // processor's own answer) by the process that built the tree and traces it.
        unsafe { test_avx2(p, n, mask) }
    }
}

/// Rays of a packet per chunk of `CHUNK`, structure of arrays, for testing one box against
/// many rays at once (`Packet::test`).
const CHUNK: usize = 8;
const CHUNKS: usize = PACKET / CHUNK;

/// A packet's rays prepared for the f32 slab test of one box against all of them. The form
/// without the direction's sign: per axis t = (b − o')·inv', entry the smaller of the two
/// planes' values and exit the larger. The origin is rounded up for the minimum plane and
/// down for the maximum one, which is the conservative direction whatever the sign: forward,
/// the minimum plane gives the entry, lowered by a larger origin, and the maximum plane the
/// exit, raised by a smaller one; backward, the minimum plane gives the exit (o − b)/|d|,
/// raised by a larger origin, and the maximum the entry, lowered by a smaller one. The
/// products carry the same three roundings as `WideRay::test`'s and get the same slack, so
/// each ray's verdict on each box is the one `WideRay::test` gives it.
struct Packet {
    o_up: [[[f32; CHUNK]; CHUNKS]; 3],
    o_down: [[[f32; CHUNK]; CHUNKS]; 3],
    inv: [[[f32; CHUNK]; CHUNKS]; 3],
    t_far: [[f32; CHUNK]; CHUNKS],
    /// Rays the f32 test does not apply to (`WideRay::fast`): tested one by one in f64.
    slow: u64,
    avx2: bool,
}

impl Packet {
    fn new(rays: &[Ray], t_max: &[f64], avx2: bool) -> Self {
        let mut p = Packet {
            o_up: [[[0.0; CHUNK]; CHUNKS]; 3],
            o_down: [[[0.0; CHUNK]; CHUNKS]; 3],
            // Rays past the packet's end: a slab test no box passes (t_far = −∞ below).
            inv: [[[1.0; CHUNK]; CHUNKS]; 3],
            t_far: [[f32::NEG_INFINITY; CHUNK]; CHUNKS],
            slow: 0,
            avx2,
        };
        let n = rays.len().min(t_max.len()).min(PACKET);
        // Four rays at a time with AVX2 (the same conversions and selects), the rest here.
        #[cfg(target_arch = "x86_64")]
        let done = if avx2 {
            simd::packet_setup_avx2(&mut p, &rays[..n], &t_max[..n])
        } else {
            0
        };
        #[cfg(not(target_arch = "x86_64"))]
        let done = 0;
        for k in done..n {
            let r = &rays[k];
            let (c, j) = (k / CHUNK, k % CHUNK);
            let mut fast = true;
            for a in 0..3 {
                let o = r.origin[a];
                (p.o_down[a][c][j], p.o_up[a][c][j]) = round_f32_both(o);
                let (inv, f) = f32_inverse(o, r.inv_dir[a]);
                p.inv[a][c][j] = inv;
                fast &= f;
            }
            p.t_far[c][j] = round_f32(t_max[k], true);
            p.slow |= (!fast as u64) << k;
        }
        p
    }

    /// Per box, which rays of the chunks that hold rays of `mask` (fast ones) enter it before
    /// their `t_far`, and the least entry over those: a lower bound of the entries of `mask`'s
    /// rays. With AVX2 where the processor has it (the same IEEE operations, eight lanes wide,
    /// so the same bits), else SSE2.
    #[inline(always)]
    fn test(&self, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            return simd::packet_test_avx2(self, n, mask);
        }
        self.test_lanes(n, mask)
    }

    /// The rays of `mask` that enter each box (`test` for the fast ones, the f64 test one by
    /// one for the others), and a lower bound of their entries.
    #[inline(always)]
    fn test_all(&self, n: &Node, mask: u64, rays: &[Ray]) -> ([u64; W], [f32; W]) {
        let (mut lanes, mut entry) = self.test(n, mask & !self.slow);
        // The chunks' other rays are not this node's (or are tested below).
        for l in &mut lanes {
            *l &= mask & !self.slow;
        }
        let mut m = mask & self.slow;
        while m != 0 {
            let k = m.trailing_zeros() as usize;
            m &= m - 1;
            let far = self.t_far[k / CHUNK][k % CHUNK];
            let (hits, t0) = WideRay::new(&rays[k]).test_f64(n, far as f64);
            for i in 0..W {
                if (hits >> i) & 1 != 0 {
                    lanes[i] |= 1 << k;
                    entry[i] = min(entry[i], t0[i]);
                }
            }
        }
        (lanes, entry)
    }

    #[inline(always)]
    fn test_lanes(&self, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
        let mut lanes = [0u64; W];
        let mut entry = [f32::INFINITY; W];
        for i in 0..W {
            if n.child[i] == EMPTY {
                continue;
            }
            let lo = [n.b[0][i], n.b[1][i], n.b[2][i]];
            let hi = [n.b[3][i], n.b[4][i], n.b[5][i]];
            let mut least = [f32::INFINITY; CHUNK];
            for c in 0..CHUNKS {
                if (mask >> (c * CHUNK)) as u8 == 0 {
                    continue;
                }
                let mut t0 = [0.0f32; CHUNK];
                let mut t1 = self.t_far[c];
                for a in 0..3 {
                    let (ou, od, inv) = (&self.o_up[a][c], &self.o_down[a][c], &self.inv[a][c]);
                    for j in 0..CHUNK {
                        let x = (lo[a] - ou[j]) * inv[j];
                        let y = (hi[a] - od[j]) * inv[j];
                        t0[j] = max(t0[j], min(x, y));
                        t1[j] = min(t1[j], max(x, y));
                    }
                }
                let mut bits = 0u32;
                for j in 0..CHUNK {
                    let e = t0[j] * (1.0 - SLACK);
                    let h = e <= t1[j] * (1.0 + SLACK);
                    bits |= (h as u32) << j;
                    least[j] = if h { min(least[j], e) } else { least[j] };
                }
                lanes[i] |= (bits as u64) << (c * CHUNK);
            }
            entry[i] = least.iter().fold(f32::INFINITY, |m, &v| min(m, v));
        }
        (lanes, entry)
    }
}

/// f32 bounds containing the f64 box: each coordinate rounded outward.
fn widen(b: &Aabb) -> ([f32; 3], [f32; 3]) {
    let lo = b.min.to_array().map(|v| round_f32(v, false));
    let hi = b.max.to_array().map(|v| round_f32(v, true));
    (lo, hi)
}

/// Children of a binary subtree collapsed into at most W: the interior child with the
/// largest surface area is opened until there are W or only leaves are left.
fn collapse(b: Build) -> Vec<Build> {
    let mut kids = match b {
        Build::Interior { children, .. } => {
            let (l, r) = *children;
            vec![l, r]
        }
        leaf => return vec![leaf],
    };
    while kids.len() < W {
        let best = kids
            .iter()
            .enumerate()
            .filter(|(_, k)| matches!(k, Build::Interior { .. }))
            .max_by(|a, b| {
                a.1.bounds()
                    .surface_area()
                    .total_cmp(&b.1.bounds().surface_area())
            })
            .map(|(i, _)| i);
        let Some(i) = best else { break };
        let Build::Interior { children, .. } = kids.swap_remove(i) else {
            unreachable!("filtered to interiors")
        };
        let (l, r) = *children;
        kids.push(l);
        kids.push(r);
    }
    kids
}

impl WideBvh {
    /// Build over `bounds`, every primitive of weight one; returns the tree and the slot
    /// order (slot → input index).
    pub fn build(bounds: &[Aabb]) -> (Self, Vec<u32>) {
        Self::build_weighted(bounds, |_| 1)
    }

    /// Build over `bounds`, primitive i of weight `weight(i)` (see `bvh::build_tree`).
    pub fn build_weighted(bounds: &[Aabb], weight: impl Fn(usize) -> u32) -> (Self, Vec<u32>) {
        let mut order = Vec::with_capacity(bounds.len());
        let Some((tree, index)) = build_tree(bounds, weight) else {
            return (WideBvh::default(), order);
        };
        let mut bvh = WideBvh {
            nodes: Vec::with_capacity(bounds.len() / 6 + 1),
            root_leaf: None,
            bounds: tree.bounds(),
            avx2: simd::has_avx2(),
            prefetch: false,
        };
        match tree {
            Build::Leaf { first, count, .. } => {
                bvh.root_leaf = Some(count);
                order.extend_from_slice(Build::items(first, count, &index));
            }
            interior => {
                bvh.flatten(interior, &index, &mut order);
            }
        }
        bvh.prefetch = bvh.memory_bytes() > PREFETCH_ABOVE;
        (bvh, order)
    }

    /// Write the wide node of an interior binary node (depth first: children after it).
    fn flatten(&mut self, b: Build, index: &[u32], order: &mut Vec<u32>) -> u32 {
        let idx = self.nodes.len();
        self.nodes.push(EMPTY_NODE);
        let mut node = EMPTY_NODE;
        for (i, kid) in collapse(b).into_iter().enumerate() {
            let (lo, hi) = widen(&kid.bounds());
            for a in 0..3 {
                node.b[a][i] = lo[a];
                node.b[a + 3][i] = hi[a];
            }
            match kid {
                Build::Leaf { first, count, .. } => {
                    node.child[i] = LEAF | order.len() as u32;
                    node.count[i] = count;
                    order.extend_from_slice(Build::items(first, count, index));
                }
                interior => {
                    node.child[i] = self.flatten(interior, index, order);
                }
            }
        }
        self.nodes[idx] = node;
        idx as u32
    }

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

    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>()
    }

    /// Closest hit: `hit(slot, t_max)` tests one primitive and returns its t when it is hit
    /// nearer than `t_max`. Returns the nearest t found (or `t_max` if none). Each node's
    /// boxes are tested at once; the hit children are visited nearest first, and a deferred
    /// one whose entry is beyond the current hit is skipped when it is popped.
    #[inline]
    pub fn closest(&self, ray: &Ray, t_max: f64, hit: impl FnMut(u32, f64) -> Option<f64>) -> f64 {
        self.closest_touching(ray, t_max, hit, |_| {})
    }

    /// `closest`, calling `touch(first slot)` for each leaf whose box the ray is found to
    /// enter, before it is visited: where its primitives' data can be asked for ahead.
    #[inline]
    pub fn closest_touching(
        &self,
        ray: &Ray,
        mut t_max: f64,
        mut hit: impl FnMut(u32, f64) -> Option<f64>,
        touch: impl Fn(u32),
    ) -> f64 {
        if let Some(n) = self.root_leaf {
            if !self.enters_root(ray, t_max) {
                return t_max;
            }
            for slot in 0..n {
                if let Some(t) = hit(slot, t_max) {
                    t_max = t;
                }
            }
            return t_max;
        }
        if self.nodes.is_empty() {
            return t_max;
        }
        // The root is interior (a one-leaf tree is handled above). Four compilations: for
        // AVX2 or not, asking ahead or not.
        let r = WideRay::new(ray);
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            let r = WideRay { avx2: true, ..r };
            let (hit, touch) = (&mut hit, &touch);
            return if self.prefetch {
                simd::in_avx2(self, move || {
                    self.closest_below::<true>(&r, (0, 0), t_max, hit, touch)
                })
            } else {
                simd::in_avx2(self, move || {
                    self.closest_below::<false>(&r, (0, 0), t_max, hit, touch)
                })
            };
        }
        if self.prefetch {
            self.closest_below::<true>(&r, (0, 0), t_max, &mut hit, &touch)
        } else {
            self.closest_below::<false>(&r, (0, 0), t_max, &mut hit, &touch)
        }
    }

    /// `closest` in the subtree of child reference `start` (an interior node or a leaf).
    #[inline(always)]
    fn closest_below<const AHEAD: bool>(
        &self,
        r: &WideRay,
        start: (u32, u32),
        mut t_max: f64,
        hit: &mut impl FnMut(u32, f64) -> Option<f64>,
        touch: &impl Fn(u32),
    ) -> f64 {
        // t_max rounded up to f32, for the box tests; kept in step with t_max.
        let mut t_far = round_f32(t_max, true);
        let ahead = AHEAD.then_some(&self.nodes[..]);
        let mut stack = Stack::new();
        let mut next = start;
        loop {
            let (child, count) = next;
            if child & LEAF != 0 {
                let first = child & !LEAF;
                let before = t_max;
                for slot in first..first + count {
                    if let Some(t) = hit(slot, t_max) {
                        t_max = t;
                    }
                }
                if t_max != before {
                    t_far = round_f32(t_max, true);
                }
            } else if let Some(nearest) = descend(
                ahead,
                &self.nodes[child as usize],
                r,
                t_far,
                &mut stack,
                |c, t| (c.0, c.1, t),
                touch,
            ) {
                next = nearest;
                continue;
            }
            // The nearest pending child whose entry is not beyond the current hit.
            loop {
                let Some((child, count, entry)) = stack.pop() else {
                    return t_max;
                };
                if entry as f64 <= t_max {
                    next = (child, count);
                    break;
                }
            }
        }
    }

    /// Closest hits of up to `PACKET` rays at once: each node is fetched once for all the rays
    /// that reach it, each ray tests its boxes with its own distance bound, and only the
    /// rays that hit a child go on into it (a bit mask per deferred child). The children are
    /// visited in the order of their nearest entry over the packet; a deferred child is
    /// dropped, when popped, for the rays whose hit is nearer than every ray's entry to it.
    ///
    /// `hit(ray, slot, t_max)` is as for `closest`, and `t_max[k]` holds ray k's bound in and
    /// its nearest t out. Every ray is handed every slot `closest` would hand it (a leaf is
    /// skipped only for a ray whose box test or entry bound rules it out, the same
    /// conservative tests) and maybe more, in another order: so a caller whose choice among
    /// equal distances does not depend on the order finds exactly the hits `closest` finds.
    pub fn closest_packet(
        &self,
        rays: &[Ray],
        t_max: &mut [f64],
        mut hit: impl FnMut(usize, u32, f64) -> Option<f64>,
    ) {
        let n = rays.len().min(t_max.len()).min(PACKET);
        if self.nodes.is_empty() {
            for k in 0..n {
                t_max[k] = self.closest(&rays[k], t_max[k], |slot, tm| hit(k, slot, tm));
            }
            return;
        }
        let mut p = Packet::new(&rays[..n], t_max, self.avx2);
        let rays = &rays[..n];
        let all = if n == PACKET {
            u64::MAX
        } else {
            (1u64 << n) - 1
        };
        let mut stack = Stack::new();
        let mut next = (0u32, 0u32, all);
        loop {
            let (child, count, mask) = next;
            if child & LEAF != 0 {
                let first = child & !LEAF;
                for slot in first..first + count {
                    let mut m = mask;
                    while m != 0 {
                        let k = m.trailing_zeros() as usize;
                        m &= m - 1;
                        if let Some(t) = hit(k, slot, t_max[k]) {
                            t_max[k] = t;
                            p.t_far[k / CHUNK][k % CHUNK] = round_f32(t, true);
                        }
                    }
                }
            } else {
                let node = &self.nodes[child as usize];
                let (lanes, entry) = p.test_all(node, mask, rays);
                let hit_lanes = (0..W).fold(0u32, |acc, i| acc | ((lanes[i] != 0) as u32) << i);
                if hit_lanes != 0 {
                    let (order, k) = ordered(self.avx2, hit_lanes, entry);
                    for &i in order[1..k].iter().rev() {
                        stack.push((node.child[i], node.count[i], lanes[i], entry[i]));
                    }
                    let i = order[0];
                    next = (node.child[i], node.count[i], lanes[i]);
                    continue;
                }
            }
            loop {
                let Some((child, count, mask, entry)) = stack.pop() else {
                    return;
                };
                // `entry` is below every ray's own entry to the child: a ray whose hit is
                // nearer than it cannot meet anything there.
                let mut live = 0u64;
                let mut m = mask;
                while m != 0 {
                    let k = m.trailing_zeros() as usize;
                    m &= m - 1;
                    live |= ((entry as f64 <= t_max[k]) as u64) << k;
                }
                if live != 0 {
                    next = (child, count, live);
                    break;
                }
            }
        }
    }

    /// Any hit for each of up to `PACKET` rays at once (shadow feelers of neighbouring
    /// points): the rays whose bit is set in `done` start answered; `hit(ray, slot)` tests
    /// one primitive against ray k's segment (0, t_max[k]) and says whether it blocks it.
    /// Returns `done` with the bit of every ray that met a blocker. A ray once blocked leaves
    /// the packet: its box tests fail from then on (its bound is −∞) and it is handed no more
    /// slots. Every other ray is handed every slot `any` would hand it (the same conservative
    /// box tests, ray by ray), so whether it is blocked is what `any` finds.
    pub fn any_packet(
        &self,
        rays: &[Ray],
        t_max: &[f64],
        mut done: u64,
        mut hit: impl FnMut(usize, u32) -> bool,
    ) -> u64 {
        let n = rays.len().min(t_max.len()).min(PACKET);
        let all = if n == PACKET {
            u64::MAX
        } else {
            (1u64 << n) - 1
        };
        done &= all;
        if self.root_leaf.is_some() || self.nodes.is_empty() {
            for k in 0..n {
                if done >> k & 1 == 0
                    && self.any(&rays[k], t_max[k], |slot| match hit(k, slot) {
                        true => Visit::Stop,
                        false => Visit::Continue,
                    })
                {
                    done |= 1 << k;
                }
            }
            return done;
        }
        // Every ray answered already (its feeler's cached blocker, say): no packet to build.
        if all & !done == 0 {
            return done;
        }
        let rays = &rays[..n];
        let mut p = Packet::new(rays, &t_max[..n], self.avx2);
        let mut m = done;
        while m != 0 {
            let k = m.trailing_zeros() as usize;
            m &= m - 1;
            p.t_far[k / CHUNK][k % CHUNK] = f32::NEG_INFINITY;
        }
        let mut stack: Stack<(u32, u32, u64)> = Stack::new();
        let mut next = (0u32, 0u32, all & !done);
        loop {
            let (child, count, mask) = next;
            if child & LEAF != 0 {
                let first = child & !LEAF;
                for slot in first..first + count {
                    let mut m = mask & !done;
                    if m == 0 {
                        break;
                    }
                    while m != 0 {
                        let k = m.trailing_zeros() as usize;
                        m &= m - 1;
                        if hit(k, slot) {
                            done |= 1 << k;
                            p.t_far[k / CHUNK][k % CHUNK] = f32::NEG_INFINITY;
                        }
                    }
                }
                if done == all {
                    return done;
                }
            } else {
                let node = &self.nodes[child as usize];
                let (lanes, entry) = p.test_all(node, mask, rays);
                let hit_lanes = (0..W).fold(0u32, |acc, i| acc | ((lanes[i] != 0) as u32) << i);
                if hit_lanes != 0 {
                    let (order, k) = ordered(self.avx2, hit_lanes, entry);
                    for &i in order[1..k].iter().rev() {
                        stack.push((node.child[i], node.count[i], lanes[i]));
                    }
                    let i = order[0];
                    next = (node.child[i], node.count[i], lanes[i]);
                    continue;
                }
            }
            loop {
                let Some((child, count, mask)) = stack.pop() else {
                    return done;
                };
                let live = mask & !done;
                if live != 0 {
                    next = (child, count, live);
                    break;
                }
            }
        }
    }

    /// Every slot whose leaf box the segment (0, t_max) touches, until `visit` says stop.
    /// Returns true if it stopped early.
    #[inline]
    pub fn any(&self, ray: &Ray, t_max: f64, visit: impl FnMut(u32) -> Visit) -> bool {
        self.any_touching(ray, t_max, visit, |_| {})
    }

    /// `any`, calling `touch` as `closest_touching` does.
    #[inline]
    pub fn any_touching(
        &self,
        ray: &Ray,
        t_max: f64,
        mut visit: impl FnMut(u32) -> Visit,
        touch: impl Fn(u32),
    ) -> bool {
        if let Some(n) = self.root_leaf {
            if !self.enters_root(ray, t_max) {
                return false;
            }
            for slot in 0..n {
                if let Visit::Stop = visit(slot) {
                    return true;
                }
            }
            return false;
        }
        if self.nodes.is_empty() {
            return false;
        }
        let r = WideRay::new(ray);
        let t_far = round_f32(t_max, true);
        let mut stack = Stack::new();
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            let r = WideRay { avx2: true, ..r };
            let (stack, visit, touch) = (&mut stack, &mut visit, &touch);
            return if self.prefetch {
                simd::in_avx2(self, move || {
                    self.any_from::<true>(&r, t_far, stack, visit, touch)
                })
            } else {
                simd::in_avx2(self, move || {
                    self.any_from::<false>(&r, t_far, stack, visit, touch)
                })
            };
        }
        if self.prefetch {
            self.any_from::<true>(&r, t_far, &mut stack, &mut visit, &touch)
        } else {
            self.any_from::<false>(&r, t_far, &mut stack, &mut visit, &touch)
        }
    }

    #[inline(always)]
    fn any_from<const AHEAD: bool>(
        &self,
        r: &WideRay,
        t_far: f32,
        stack: &mut Stack<(u32, u32)>,
        visit: &mut impl FnMut(u32) -> Visit,
        touch: &impl Fn(u32),
    ) -> bool {
        // The root is interior (a one-leaf tree is handled by `any`).
        let mut next = (0u32, 0u32);
        let ahead = AHEAD.then_some(&self.nodes[..]);
        loop {
            let (child, count) = next;
            if child & LEAF != 0 {
                let first = child & !LEAF;
                for slot in first..first + count {
                    if let Visit::Stop = visit(slot) {
                        return true;
                    }
                }
            } else if let Some(nearest) = descend(
                ahead,
                &self.nodes[child as usize],
                r,
                t_far,
                stack,
                |c, _| c,
                touch,
            ) {
                next = nearest;
                continue;
            }
            let Some(pending) = stack.pop() else {
                return false;
            };
            next = pending;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Sphere;
    use crate::math::{DVec3, Rng};

    fn spheres(n: usize, scale: f64, offset: f64) -> Vec<Sphere> {
        let mut rng = Rng::for_pixel(1, 2, 3);
        (0..n)
            .map(|_| Sphere {
                center: (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 20.0 - 10.0)
                    * scale
                    + DVec3::splat(offset),
                radius: (0.05 + rng.next_f64() * 0.5) * scale,
            })
            .collect()
    }

    fn build(s: &[Sphere]) -> (WideBvh, Vec<Sphere>) {
        let (bvh, order) = WideBvh::build(&s.iter().map(|s| s.bounds()).collect::<Vec<_>>());
        (bvh, order.iter().map(|&i| s[i as usize]).collect())
    }

    #[test]
    fn closest_hit_matches_brute_force_at_every_scale() {
        for (n, scale, offset, weight) in [
            (1, 1.0, 0.0, 1),
            (3, 1.0, 0.0, 1),
            (20_000, 1.0, 0.0, 1),
            (20_000, 1.0, 0.0, 4),
            (5000, 1e-4, 1e6, 1),
            (5000, 1e5, -1e7, 4),
        ] {
            let s = spheres(n, scale, offset);
            let (bvh, order) =
                WideBvh::build_weighted(&s.iter().map(|s| s.bounds()).collect::<Vec<_>>(), |_| {
                    weight
                });
            let slots: Vec<Sphere> = order.iter().map(|&i| s[i as usize]).collect();
            let mut rng = Rng::for_pixel(9, 9, 9);
            for _ in 0..2000 {
                let r = random_ray(&mut rng, scale, offset);
                let brute = s
                    .iter()
                    .filter_map(|s| s.intersect(&r, f64::INFINITY))
                    .map(|h| h.t)
                    .fold(f64::INFINITY, f64::min);
                let fast = bvh.closest(&r, f64::INFINITY, |i, tm| {
                    slots[i as usize].intersect(&r, tm).map(|h| h.t)
                });
                assert_eq!(brute, fast, "{n} spheres at scale {scale}, offset {offset}");
            }
        }
    }

    #[test]
    fn walks_that_ask_ahead_find_what_the_others_find_and_touch_every_leaf_they_visit() {
        // A tree too small to ask ahead on its own, made to: the same walk otherwise.
        let s = spheres(3000, 1.0, 0.0);
        let (plain, slots) = build(&s);
        assert!(!plain.prefetch);
        let ahead = WideBvh {
            prefetch: true,
            ..plain.clone()
        };
        // The first slot of the leaf holding slot i.
        let leaf_of = |i: u32| {
            let lanes = plain
                .nodes
                .iter()
                .flat_map(|n| n.child.iter().zip(&n.count));
            lanes
                .filter(|&(&c, _)| c != EMPTY && c & LEAF != 0)
                .map(|(&c, &k)| (c & !LEAF, k))
                .find(|&(f, k)| f <= i && i < f + k)
                .map(|(f, _)| f)
                .expect("every slot is in a leaf")
        };
        let mut rng = Rng::for_pixel(4, 5, 6);
        for _ in 0..2000 {
            let r = random_ray(&mut rng, 1.0, 0.0);
            let test = |i: u32, tm: f64| slots[i as usize].intersect(&r, tm).map(|h| h.t);
            // Leaves are known by their first slot; a slot is visited inside one.
            let touched = std::cell::RefCell::new(Vec::new());
            let visited = std::cell::RefCell::new(Vec::new());
            let t = ahead.closest_touching(
                &r,
                f64::INFINITY,
                |i, tm| {
                    visited.borrow_mut().push(i);
                    test(i, tm)
                },
                |first| touched.borrow_mut().push(first),
            );
            assert_eq!(t, plain.closest(&r, f64::INFINITY, test));
            let touched = touched.into_inner();
            for &i in visited.borrow().iter() {
                let first = leaf_of(i);
                assert!(
                    touched.contains(&first),
                    "slot {i}'s leaf {first} not touched"
                );
            }
            let blocked = |i: u32| match slots[i as usize].intersect(&r, t) {
                Some(_) => Visit::Stop,
                None => Visit::Continue,
            };
            assert_eq!(
                ahead.any_touching(&r, t, blocked, |_| {}),
                plain.any(&r, t, blocked)
            );
        }
    }

    #[test]
    fn the_portable_walks_find_what_the_avx2_ones_find() {
        // On a processor with AVX2 the trees walk in AVX2; the same tree told otherwise takes
        // the portable code, whose slots, order and hits must be the same.
        for (n, scale, offset) in [(3000, 1.0, 0.0), (2000, 1e-4, 1e6)] {
            let s = spheres(n, scale, offset);
            let (bvh, slots) = build(&s);
            let portable = WideBvh {
                avx2: false,
                ..bvh.clone()
            };
            let mut rng = Rng::for_pixel(7, 8, 9);
            for _ in 0..1000 {
                let r = random_ray(&mut rng, scale, offset);
                let walk = |tree: &WideBvh| {
                    let mut seen = Vec::new();
                    let t = tree.closest(&r, f64::INFINITY, |i, tm| {
                        seen.push(i);
                        slots[i as usize].intersect(&r, tm).map(|h| h.t)
                    });
                    (t, seen)
                };
                assert_eq!(walk(&bvh), walk(&portable));
                let blockers = |tree: &WideBvh| {
                    let mut seen = Vec::new();
                    tree.any(&r, f64::INFINITY, |i| {
                        seen.push(i);
                        Visit::Continue
                    });
                    seen
                };
                assert_eq!(blockers(&bvh), blockers(&portable));
            }
        }
    }

    #[test]
    fn any_hit_visits_every_candidate_until_stopped() {
        let s = spheres(200, 1.0, 0.0);
        let (bvh, slots) = build(&s);
        let r = Ray::new(DVec3::new(-15.0, 0.0, 0.0), DVec3::X);
        let brute = s
            .iter()
            .filter(|s| s.intersect(&r, f64::INFINITY).is_some())
            .count();
        let mut seen = 0;
        bvh.any(&r, f64::INFINITY, |i| {
            seen += slots[i as usize].intersect(&r, f64::INFINITY).is_some() as usize;
            Visit::Continue
        });
        assert_eq!(seen, brute);
    }

    #[test]
    fn a_box_the_ray_grazes_exactly_is_not_culled() {
        // Unit boxes side by side; rays along their shared faces and through their corners,
        // with axis-parallel directions (inv = ±∞) and origins on the planes (0·∞ = NaN).
        let boxes: Vec<Aabb> = (0..64)
            .map(|i| {
                let p = DVec3::new((i % 4) as f64, ((i / 4) % 4) as f64, (i / 16) as f64);
                Aabb::new(p, p + DVec3::ONE)
            })
            .collect();
        let (bvh, order) = WideBvh::build(&boxes);
        for (o, d) in [
            (DVec3::new(1.0, 2.0, -5.0), DVec3::Z),
            (DVec3::new(-5.0, 1.0, 3.0), DVec3::X),
            (DVec3::new(2.0, 9.0, 2.0), -DVec3::Y),
            (DVec3::new(-1.0, -1.0, -1.0), DVec3::ONE.normalize()),
        ] {
            let r = Ray::new(o, d);
            let mut seen = std::collections::HashSet::new();
            bvh.any(&r, f64::INFINITY, |i| {
                seen.insert(order[i as usize]);
                Visit::Continue
            });
            for (i, b) in boxes.iter().enumerate() {
                // Does the ray touch the closed box in exact arithmetic? (these are exact)
                let touches = (0..3).all(|a| {
                    if d[a] == 0.0 {
                        o[a] >= b.min[a] && o[a] <= b.max[a]
                    } else {
                        true
                    }
                }) && {
                    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
                    for a in 0..3 {
                        if d[a] != 0.0 {
                            let (x, y) = ((b.min[a] - o[a]) / d[a], (b.max[a] - o[a]) / d[a]);
                            t0 = t0.max(x.min(y));
                            t1 = t1.min(x.max(y));
                        }
                    }
                    t0 <= t1
                };
                if touches {
                    assert!(
                        seen.contains(&(i as u32)),
                        "box {i} culled for ray {o:?} {d:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn origins_beyond_f32_use_the_f64_test() {
        let s = vec![
            Sphere {
                center: DVec3::new(1e39, 0.0, 0.0),
                radius: 1e37,
            };
            10
        ];
        let (bvh, slots) = build(&s);
        let r = Ray::new(DVec3::new(0.5e39, 0.0, 0.0), DVec3::X);
        let t = bvh.closest(&r, f64::INFINITY, |i, tm| {
            slots[i as usize].intersect(&r, tm).map(|h| h.t)
        });
        assert!(t < f64::INFINITY);
    }

    /// The packet tests' trees: one sphere, a few, many, and many small ones far from the
    /// origin (sphere count, scale, offset as for `spheres`).
    const PACKET_CASES: [(usize, f64, f64); 4] = [
        (1, 1.0, 0.0),
        (3, 1.0, 0.0),
        (20_000, 1.0, 0.0),
        (5000, 1e-4, 1e6),
    ];

    /// A random point of the cube of side 30 around the spheres (theirs is 20), scaled and
    /// offset as they are.
    /// A ray from `around` in a uniformly random direction.
    fn random_ray(rng: &mut Rng, scale: f64, offset: f64) -> Ray {
        let o = around(rng, scale, offset);
        let d = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
        Ray::new(o, d)
    }

    fn around(rng: &mut Rng, scale: f64, offset: f64) -> DVec3 {
        (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 30.0 - 15.0) * scale
            + DVec3::splat(offset)
    }

    #[test]
    fn packets_find_what_single_rays_find_at_every_scale() {
        for (n, scale, offset) in PACKET_CASES {
            let s = spheres(n, scale, offset);
            let (bvh, slots) = build(&s);
            let mut rng = Rng::for_pixel(4, 5, 6);
            // A camera-like fan of rays, and a packet of unrelated ones.
            let eye = DVec3::new(0.0, 0.0, -30.0) * scale + DVec3::splat(offset);
            let mut rays: Vec<Ray> = (0..64)
                .map(|k| {
                    let d = DVec3::new((k % 8) as f64 - 3.5, (k / 8) as f64 - 3.5, 40.0);
                    Ray::new(eye, d.normalize())
                })
                .collect();
            rays.extend((0..64).map(|_| {
                let o = around(&mut rng, scale, offset);
                let d =
                    (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
                Ray::new(o, d)
            }));
            for packet in rays.chunks(PACKET) {
                let mut t = vec![f64::INFINITY; packet.len()];
                bvh.closest_packet(packet, &mut t, |k, i, tm| {
                    slots[i as usize].intersect(&packet[k], tm).map(|h| h.t)
                });
                for (r, &tp) in packet.iter().zip(&t) {
                    let single = bvh.closest(r, f64::INFINITY, |i, tm| {
                        slots[i as usize].intersect(r, tm).map(|h| h.t)
                    });
                    assert_eq!(tp, single, "{n} spheres at scale {scale}");
                }
            }
        }
    }

    #[test]
    fn any_hit_packets_find_what_single_rays_find_at_every_scale() {
        for (n, scale, offset) in PACKET_CASES {
            let s = spheres(n, scale, offset);
            let (bvh, slots) = build(&s);
            let mut rng = Rng::for_pixel(8, 9, 10);
            // Feelers from the spheres' neighbourhood to one point (converging, as to a point
            // light), then unrelated ones; segments of every length, some ending short.
            let light = DVec3::new(3.0, 20.0, -10.0) * scale + DVec3::splat(offset);
            let mut rays = Vec::new();
            let mut t_max = Vec::new();
            for k in 0..192 {
                let o = around(&mut rng, scale, offset);
                let (d, t) = if k < 128 {
                    ((light - o).normalize(), (light - o).length())
                } else {
                    let d = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5;
                    (d.normalize(), rng.next_f64() * 20.0 * scale)
                };
                rays.push(Ray::new(o, d));
                t_max.push(if k % 7 == 0 { f64::INFINITY } else { t });
            }
            let mut blocked_rays = 0;
            for (packet, t) in rays.chunks(PACKET).zip(t_max.chunks(PACKET)) {
                let single: u64 = packet
                    .iter()
                    .zip(t)
                    .enumerate()
                    .fold(0, |acc, (k, (r, &t))| {
                        let blocked = bvh.any(r, t, |i| match slots[i as usize].intersect(r, t) {
                            Some(_) => Visit::Stop,
                            None => Visit::Continue,
                        });
                        acc | (blocked as u64) << k
                    });
                blocked_rays += single.count_ones();
                for done in [0u64, 0x8000_0000_0000_0001, rng.next_u64()] {
                    let mut handed_after_blocked = false;
                    let mut blocked = done;
                    let got = bvh.any_packet(packet, t, done, |k, i| {
                        handed_after_blocked |= blocked >> k & 1 == 1;
                        let hit = slots[i as usize].intersect(&packet[k], t[k]).is_some();
                        blocked |= (hit as u64) << k;
                        hit
                    });
                    let all = if packet.len() == PACKET {
                        u64::MAX
                    } else {
                        (1u64 << packet.len()) - 1
                    };
                    assert_eq!(got, (single | done) & all, "{n} spheres at scale {scale}");
                    assert!(
                        !handed_after_blocked,
                        "a blocked ray was handed another slot"
                    );
                }
            }
            // Both answers arise, not only one.
            assert!(n < 100 || (0 < blocked_rays && blocked_rays < rays.len() as u32));
        }
    }

    #[test]
    fn the_avx2_and_the_portable_packet_setups_agree() {
        #[cfg(target_arch = "x86_64")]
        if simd::has_avx2() {
            let mut rng = Rng::for_pixel(2, 3, 4);
            let tiny = f32::from_bits(1) as f64;
            let edges = [
                0.0,
                -0.0,
                tiny * 0.75,
                -tiny / 4.0,
                1.0,
                -1.0 - f64::EPSILON,
                f32::MAX as f64,
                -(f32::MAX as f64) * (1.0 + f64::EPSILON),
                1e39,
                -1e300,
            ];
            let pick = |rng: &mut Rng| match rng.below(3) {
                0 => edges[rng.below(edges.len() as u32) as usize],
                1 => f64::from_bits(rng.next_u64()),
                _ => (rng.next_f64() - 0.5) * 10f64.powi(rng.below(40) as i32 - 20),
            };
            let dirs = [
                DVec3::X,
                -DVec3::Y,
                DVec3::new(0.0, 0.6, -0.8),
                DVec3::new(1e-30, 1.0, 0.0).normalize(),
            ];
            for _ in 0..200 {
                let mut rays = Vec::new();
                let mut t_max = Vec::new();
                for _ in 0..PACKET {
                    let mut o = DVec3::new(pick(&mut rng), pick(&mut rng), pick(&mut rng));
                    if !o.is_finite() {
                        o = DVec3::splat(0.5);
                    }
                    let d = if rng.below(3) == 0 {
                        dirs[rng.below(4) as usize]
                    } else {
                        (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5)
                            .normalize()
                    };
                    rays.push(Ray::new(o, d));
                    let t = pick(&mut rng).abs();
                    t_max.push(if t.is_nan() { f64::INFINITY } else { t });
                }
                for n in [PACKET, 13, 4, 3] {
                    let a = Packet::new(&rays[..n], &t_max[..n], true);
                    let b = Packet::new(&rays[..n], &t_max[..n], false);
                    let bits = |p: &Packet| {
                        let rows = [&p.o_up, &p.o_down, &p.inv];
                        let mut v: Vec<u32> = rows
                            .iter()
                            .flat_map(|r| r.iter().flatten().flatten().map(|x| x.to_bits()))
                            .collect();
                        v.extend(p.t_far.iter().flatten().map(|x| x.to_bits()));
                        (v, p.slow)
                    };
                    assert_eq!(bits(&a), bits(&b), "{n} rays");
                }
            }
        }
    }

    #[test]
    fn the_avx2_and_the_portable_packet_tests_agree() {
        let s = spheres(2000, 1.0, 0.0);
        let (bvh, _) = build(&s);
        let mut rng = Rng::for_pixel(1, 1, 1);
        let rays: Vec<Ray> = (0..PACKET)
            .map(|_| {
                let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 30.0 - 15.0;
                Ray::new(o, (DVec3::ZERO - o).normalize())
            })
            .collect();
        let p = Packet::new(&rays, &[f64::INFINITY; PACKET], simd::has_avx2());
        for node in &bvh.nodes {
            let portable = p.test_lanes(node, u64::MAX);
            assert_eq!(portable, p.test(node, u64::MAX));
            #[cfg(target_arch = "x86_64")]
            if simd::has_avx2() {
                assert_eq!(portable, simd::packet_test_avx2(&p, node, u64::MAX));
            }
        }
    }

    #[test]
    fn the_avx2_and_the_portable_single_ray_tests_agree() {
        #[cfg(target_arch = "x86_64")]
        if simd::has_avx2() {
            let s = spheres(2000, 1.0, 0.0);
            let (bvh, _) = build(&s);
            let mut rng = Rng::for_pixel(2, 2, 2);
            for _ in 0..200 {
                let portable = WideRay::new(&random_ray(&mut rng, 1.0, 0.0));
                let wide = WideRay {
                    avx2: true,
                    ..portable
                };
                let t_far = round_f32(rng.next_f64() * 40.0, true);
                for node in &bvh.nodes {
                    for far in [t_far, f32::INFINITY] {
                        assert_eq!(portable.test(node, far), wide.test(node, far));
                    }
                }
            }
        }
    }

    #[test]
    fn f32_roundings_are_the_directed_ones() {
        let mut rng = Rng::for_pixel(5, 6, 7);
        // The edges: zeros of both signs, values that round to a zero, to the least
        // subnormal, to ±f32::MAX and beyond it, and exact f32s.
        let tiny = f32::from_bits(1) as f64;
        let max = f32::MAX as f64;
        let edges = [
            0.0,
            -0.0,
            tiny / 4.0,
            -tiny / 4.0,
            tiny * 0.75,
            -tiny * 0.75,
            tiny,
            -tiny,
            f32::MIN_POSITIVE as f64,
            1.0,
            -1.0,
            1.0 + f64::EPSILON,
            -1.0 - f64::EPSILON,
            max,
            -max,
            max * (1.0 + f64::EPSILON),
            -max * (1.0 + f64::EPSILON),
            max * 1.5,
            -max * 1.5,
            f64::MAX,
            -f64::MAX,
        ];
        for v in edges {
            let (down, up) = round_f32_both(v);
            assert!((down as f64) <= v && (down.next_up() as f64) > v, "{v:e}");
            assert!((up as f64) >= v && (up.next_down() as f64) < v, "{v:e}");
            if (v as f32) as f64 == v {
                assert_eq!(
                    (down.to_bits(), up.to_bits()),
                    ((v as f32).to_bits(), (v as f32).to_bits())
                );
            }
        }
        for _ in 0..200_000 {
            // Any double half the time, else one of ordinary size.
            let bits = f64::from_bits(rng.next_u64());
            let ordinary = (rng.next_f64() - 0.5) * 10f64.powi(rng.below(40) as i32 - 20);
            let v = if rng.below(2) == 0 { bits } else { ordinary };
            if !v.is_finite() {
                continue;
            }
            let (down, up) = round_f32_both(v);
            // The largest f32 at or below v and the least at or above it.
            assert!((down as f64) <= v && (down.next_up() as f64) > v, "{v:e}");
            assert!((up as f64) >= v && (up.next_down() as f64) < v, "{v:e}");
        }
    }

    #[test]
    fn the_sorting_network_orders_lanes_as_an_insertion_sort_does() {
        // The reference: lanes in mask order, each inserted after the entries not above it,
        // entries compared as the keys do: to eight units in the last place (their lowest
        // three bits dropped), −0 as +0.
        let coarse = |t: f32| (t + 0.0).to_bits() & !LANE;
        let insertion = |mask: u32, t0: [f32; W]| {
            let mut order = Vec::new();
            for i in (0..W).filter(|&i| mask >> i & 1 != 0) {
                let at = order
                    .iter()
                    .take_while(|&&j: &&usize| coarse(t0[j]) <= coarse(t0[i]))
                    .count();
                order.insert(at, i);
            }
            order
        };
        let mut rng = Rng::for_pixel(5, 0, 0);
        // Few distinct values, so that ties (and −0 against +0, and entries a few units in
        // the last place apart) are common.
        let half = 0.5f32;
        let values = [
            0.0f32,
            -0.0,
            1e-30,
            half,
            half.next_up(),
            f32::from_bits(half.to_bits() + 8),
            f32::from_bits(half.to_bits() + 9),
            2.0,
            3.0e38,
        ];
        for _ in 0..50_000 {
            let mask = (rng.next_f64() * (1 << W) as f64) as u32 & ((1 << W) - 1);
            let t0: [f32; W] =
                std::array::from_fn(|_| values[(rng.next_f64() * values.len() as f64) as usize]);
            let (order, k) = nearest_first(mask, t0);
            assert_eq!(k, mask.count_ones() as usize);
            assert_eq!(
                order[..k],
                insertion(mask, t0)[..],
                "mask {mask:b}, entries {t0:?}"
            );
            #[cfg(target_arch = "x86_64")]
            if simd::has_avx2() {
                assert_eq!(simd::nearest_first(mask, t0), (order, k), "{mask:b} {t0:?}");
            }
        }
    }

    #[test]
    fn nodes_are_four_cache_lines() {
        assert_eq!(std::mem::size_of::<Node>(), 256);
        assert_eq!(std::mem::align_of::<Node>(), 64);
    }
}
