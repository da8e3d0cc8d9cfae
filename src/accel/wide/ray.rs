//! A ray prepared for the f32 slab test of a node's eight boxes, and the order its hit children are visited in.

use super::*;

/// A ray prepared for the f32 slab test of a node's boxes.
#[derive(Clone, Copy)]
pub(super) struct WideRay {
    /// Per axis: the origin rounded for the near planes and for the far ones.
    pub(super) o_near: [f32; 3],
    pub(super) o_far: [f32; 3],
    pub(super) inv: [f32; 3],
    /// Per axis: the direction is negative (the near planes are the maxima, rows 3..6).
    pub(super) neg: [bool; 3],
    /// The f32 test applies: the origin fits in f32 and no direction component's inverse is
    /// infinite (so no 0·∞ can arise and plain min/max serve). Otherwise the f64 test is used.
    pub(super) fast: bool,
    pub(super) o64: [f64; 3],
    pub(super) inv64: [f64; 3],
    /// The box test runs in AVX2 (`simd::ray_test`): set only for the walks compiled for it.
    pub(super) avx2: bool,
}

/// `v` rounded to f32 towards +∞ (`up`) or −∞.
#[inline(always)]
pub(super) fn round_f32(v: f64, up: bool) -> f32 {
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
pub(super) fn round_f32_both(v: f64) -> (f32, f32) {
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
pub(super) fn f32_inverse(origin: f64, inv: f64) -> (f32, bool) {
    let i = inv as f32;
    (i, origin.abs() <= f32::MAX as f64 && i.is_finite())
}

#[inline(always)]
pub(super) fn max(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

#[inline(always)]
pub(super) fn min(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

impl WideRay {
    #[inline(always)]
    pub(super) fn new(r: &Ray) -> Self {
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
    pub(super) fn test(&self, n: &Node, t_far: f32) -> (u32, [f32; W]) {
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
    pub(super) fn test_f64(&self, n: &Node, t_max: f64) -> (u32, [f32; W]) {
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
pub(super) fn ordered(avx2: bool, mask: u32, t0: [f32; W]) -> ([usize; W], usize) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        return simd::nearest_first(mask, t0);
    }
    let _ = avx2;
    nearest_first(mask, t0)
}

/// A lane's key: its entry's bits with the lowest three replaced by its lane number.
pub(super) const LANE: u32 = W as u32 - 1;
/// Batcher's odd-even merge sort of eight: nineteen exchanges in six layers of disjoint pairs.
const _: () = assert!(W == 8, "the network sorts eight lanes");
pub(super) const NETWORK: [&[(usize, usize)]; 6] = [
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
pub(super) fn nearest_first(mask: u32, t0: [f32; W]) -> ([usize; W], usize) {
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
