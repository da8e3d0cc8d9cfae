//! The traversal's `unsafe` but its stack's (`stack.rs`): the AVX2 kernels (a packet's and
//! a single ray's box tests, the sort of a node's hit children: their vector loads and
//! stores), the AVX-512 packet box test, and the walks compiled for AVX2 or AVX-512, called
//! once the processor said it has them; and the prefetch hint.

#![allow(unsafe_code)]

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
        let hit = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(mask as i32), bit), bit);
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

/// Work to be compiled for a tree's instruction set (`WideBvh::run_kernel`), as a type whose
/// `run` is `#[inline(always)]`: unlike a closure's body, which the compiler may leave out of
/// line and so compile for the portable build, it is then sure to be compiled inside the AVX2
/// entry below.
pub trait Kernel {
    type Out;
    fn run(self) -> Self::Out;
}

/// `k.run()` compiled for AVX2, for a tree whose `avx2` flag `has_avx2()` set: so is
/// everything `run` inlines (the same operations: Rust never fuses a product and a sum, so
/// the same bits).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(super) fn kernel_in_avx2<K: Kernel>(bvh: &super::WideBvh, k: K) -> K::Out {
    #[target_feature(enable = "avx2")]
    fn run<K: Kernel>(k: K) -> K::Out {
        k.run()
    }
    assert!(bvh.avx2, "AVX2 code on a tree built without it");
    // SAFETY: `WideBvh::avx2` is set from `has_avx2()`, the processor's own answer.
    unsafe { run(k) }
}

/// The instruction sets the traversal is compiled for, least first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Isa {
    Portable,
    /// AVX2 and FMA's processors: eight f32 lanes a vector.
    Avx2,
    /// AVX-512 (F, VL, BW, DQ): a packet's box test sixteen rays a vector, in walks compiled
    /// for it; every other kernel as in AVX2.
    Avx512,
}

/// The instruction set trees built now run their walks in: the best the processor has,
/// unless `RAYTREE_SIMD` asks for less (`portable` or `avx2`: to compare the paths'
/// images, or to rule one out). Read once.
pub(crate) fn isa() -> Isa {
    static ISA: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
    *ISA.get_or_init(|| {
        let cap = match std::env::var("RAYTREE_SIMD").as_deref() {
            Ok("portable") => Isa::Portable,
            Ok("avx2") => Isa::Avx2,
            _ => Isa::Avx512,
        };
        detected().min(cap)
    })
}

/// Whether trees built now run their walks in AVX2 or above (`isa`).
pub(crate) fn has_avx2() -> bool {
    isa() >= Isa::Avx2
}

/// Whether trees built now test packets in AVX-512 (`isa`).
pub(super) fn has_avx512() -> bool {
    isa() == Isa::Avx512
}

fn detected() -> Isa {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::is_x86_feature_detected as has;
        if has!("avx512f") && has!("avx512vl") && has!("avx512bw") && has!("avx512dq") {
            return Isa::Avx512;
        }
        if has!("avx2") {
            return Isa::Avx2;
        }
    }
    Isa::Portable
}

/// The instruction set the traversal runs in, as `bench-rays` and `/metrics` name it.
pub fn isa_name() -> &'static str {
    match isa() {
        Isa::Avx512 => "avx512",
        Isa::Avx2 => "avx2",
        Isa::Portable => "portable",
    }
}

/// `k.run()` compiled for AVX-512 (and so AVX2), for a tree whose `avx512` flag
/// `has_avx512()` set; as `kernel_in_avx2`.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(super) fn kernel_in_avx512<K: Kernel>(bvh: &super::WideBvh, k: K) -> K::Out {
    #[target_feature(enable = "avx512f,avx512vl,avx512bw,avx512dq,avx2,fma")]
    fn run<K: Kernel>(k: K) -> K::Out {
        k.run()
    }
    assert!(bvh.avx512, "AVX-512 code on a tree built without it");
    // SAFETY: `WideBvh::avx512` is set from `has_avx512()`, the processor's own answer.
    unsafe { run(k) }
}

/// `test_avx2` sixteen rays a vector: two of its chunks at once, with the lanes of a chunk
/// that holds none of `mask`'s rays masked off (`test_avx2` skips such a chunk), so the same
/// hit lanes; and the same entries as values (a zero's sign aside, which the children's
/// sort does not see: it adds +0 first).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512bw,avx512dq,avx2,fma")]
fn test_avx512(p: &Packet, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
    use super::{CHUNK, CHUNKS, EMPTY, SLACK, min};
    use std::arch::x86_64::*;
    const WIDE: usize = 2 * CHUNK;
    const { assert!(WIDE == 16 && CHUNKS.is_multiple_of(2)) };
    // SAFETY (loads): `rows` is CHUNKS × CHUNK contiguous f32 and 16·g + 16 ≤ CHUNKS·CHUNK;
    // the pointer is the whole array's, so it may read across its rows.
    let load = |rows: &[[f32; CHUNK]; CHUNKS], g: usize| unsafe {
        _mm512_loadu_ps(rows.as_ptr().cast::<f32>().add(WIDE * g))
    };
    // The lanes of each chunk that holds a ray of `mask`.
    let mut live = [0u16; CHUNKS / 2];
    for (g, l) in live.iter_mut().enumerate() {
        let lo = (mask >> (WIDE * g)) as u8 != 0;
        let hi = (mask >> (WIDE * g + CHUNK)) as u8 != 0;
        *l = (lo as u16 * 0x00ff) | (hi as u16 * 0xff00);
    }
    let (below, above) = (_mm512_set1_ps(1.0 - SLACK), _mm512_set1_ps(1.0 + SLACK));
    let inf = _mm512_set1_ps(f32::INFINITY);
    let mut lanes = [0u64; W];
    let mut entry = [f32::INFINITY; W];
    for i in 0..W {
        if n.child[i] == EMPTY {
            continue;
        }
        let lo = [0, 1, 2].map(|a| _mm512_set1_ps(n.b[a][i]));
        let hi = [0, 1, 2].map(|a| _mm512_set1_ps(n.b[a + 3][i]));
        let mut least = inf;
        for (g, &live) in live.iter().enumerate() {
            if live == 0 {
                continue;
            }
            let mut t0 = _mm512_setzero_ps();
            let mut t1 = load(&p.t_far, g);
            for a in 0..3 {
                let inv = load(&p.inv[a], g);
                let x = _mm512_mul_ps(_mm512_sub_ps(lo[a], load(&p.o_up[a], g)), inv);
                let y = _mm512_mul_ps(_mm512_sub_ps(hi[a], load(&p.o_down[a], g)), inv);
                t0 = _mm512_max_ps(t0, _mm512_min_ps(x, y));
                t1 = _mm512_min_ps(t1, _mm512_max_ps(x, y));
            }
            let e = _mm512_mul_ps(t0, below);
            let h = _mm512_mask_cmp_ps_mask::<_CMP_LE_OQ>(live, e, _mm512_mul_ps(t1, above));
            lanes[i] |= (h as u64) << (WIDE * g);
            least = _mm512_min_ps(least, _mm512_mask_blend_ps(h, inf, e));
        }
        let mut v = [0.0f32; WIDE];
        // SAFETY: `v` holds 16 f32.
        unsafe { _mm512_storeu_ps(v.as_mut_ptr(), least) };
        entry[i] = v.iter().fold(f32::INFINITY, |m, &x| min(m, x));
    }
    (lanes, entry)
}

/// `test_avx512`, for trees whose `avx512` flag `has_avx512()` set when they were built.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(super) fn packet_test_avx512(p: &Packet, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
    debug_assert!(has_avx512());
    // SAFETY: `Packet::avx512` comes from `WideBvh::avx512`, set from `has_avx512()` (the
    // processor's own answer) by the process that built the tree and traces it.
    unsafe { test_avx512(p, n, mask) }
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
