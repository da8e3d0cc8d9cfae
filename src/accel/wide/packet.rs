//! Packets of up to 64 coherent rays walking the tree together.

use super::*;

/// What `WideBvh::closest_packet` asks before it hands a leaf's slot to the rays of `mask`
/// one by one: those of them that may hit it (all, unless the slot can test the packet at
/// once). A trait rather than a closure, so that an implementation's `#[inline(always)]`
/// puts its code inside the walk, compiled for the walk's instruction set.
pub trait LeafFilter {
    fn filter(&self, slot: u32, mask: u64) -> u64;
}

/// Every ray handed every slot.
pub struct NoFilter;

impl LeafFilter for NoFilter {
    #[inline(always)]
    fn filter(&self, _: u32, mask: u64) -> u64 {
        mask
    }
}

/// Rays of a packet per chunk of `CHUNK`, structure of arrays, for testing one box against
/// many rays at once (`Packet::test`).
pub(super) const CHUNK: usize = 8;
pub(super) const CHUNKS: usize = PACKET / CHUNK;

/// A packet's rays prepared for the f32 slab test of one box against all of them. The form
/// without the direction's sign: per axis t = (b − o')·inv', entry the smaller of the two
/// planes' values and exit the larger. The origin is rounded up for the minimum plane and
/// down for the maximum one, which is the conservative direction whatever the sign: forward,
/// the minimum plane gives the entry, lowered by a larger origin, and the maximum plane the
/// exit, raised by a smaller one; backward, the minimum plane gives the exit (o − b)/|d|,
/// raised by a larger origin, and the maximum the entry, lowered by a smaller one. The
/// products carry the same three roundings as `WideRay::test`'s and get the same slack, so
/// each ray's verdict on each box is the one `WideRay::test` gives it.
pub(super) struct Packet {
    pub(super) o_up: [[[f32; CHUNK]; CHUNKS]; 3],
    pub(super) o_down: [[[f32; CHUNK]; CHUNKS]; 3],
    pub(super) inv: [[[f32; CHUNK]; CHUNKS]; 3],
    pub(super) t_far: [[f32; CHUNK]; CHUNKS],
    /// Rays the f32 test does not apply to (`WideRay::fast`): tested one by one in f64.
    pub(super) slow: u64,
    pub(super) avx2: bool,
    /// Its box test in AVX-512 (`avx2` set too).
    pub(super) avx512: bool,
}

impl Packet {
    pub(super) fn new(rays: &[Ray], t_max: &[f64], avx2: bool) -> Self {
        let mut p = Packet {
            o_up: [[[0.0; CHUNK]; CHUNKS]; 3],
            o_down: [[[0.0; CHUNK]; CHUNKS]; 3],
            // Rays past the packet's end: a slab test no box passes (t_far = −∞ below).
            inv: [[[1.0; CHUNK]; CHUNKS]; 3],
            t_far: [[f32::NEG_INFINITY; CHUNK]; CHUNKS],
            slow: 0,
            avx2,
            avx512: false,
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
    pub(super) fn test(&self, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
        #[cfg(target_arch = "x86_64")]
        if self.avx512 {
            return simd::packet_test_avx512(self, n, mask);
        }
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            return simd::packet_test_avx2(self, n, mask);
        }
        self.test_lanes(n, mask)
    }

    /// The rays of `mask` that enter each box (`test` for the fast ones, the f64 test one by
    /// one for the others), and a lower bound of their entries.
    #[inline(always)]
    pub(super) fn test_all(&self, n: &Node, mask: u64, rays: &[Ray]) -> ([u64; W], [f32; W]) {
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
    pub(super) fn test_lanes(&self, n: &Node, mask: u64) -> ([u64; W], [f32; W]) {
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

impl WideBvh {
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
    ///
    /// `filter.filter(slot, rays)` may take out of the rays a leaf's slot is about to be
    /// handed (bit k for ray k) those whose `hit` is sure to be None: the slot's test of the
    /// whole packet at once (a triangle's in f32), where it is cheaper than the tests one by
    /// one.
    pub fn closest_packet(
        &self,
        rays: &[Ray],
        t_max: &mut [f64],
        filter: impl LeafFilter,
        mut hit: impl FnMut(usize, u32, f64) -> Option<f64>,
    ) {
        let n = rays.len().min(t_max.len()).min(PACKET);
        if self.nodes.is_empty() {
            for k in 0..n {
                t_max[k] = self.closest(&rays[k], t_max[k], |slot, tm| hit(k, slot, tm));
            }
            return;
        }
        self.run_kernel(ClosestWalk {
            bvh: self,
            rays: &rays[..n],
            t_max,
            filter: &filter,
            hit: &mut hit,
        });
    }

    /// `closest_packet`'s walk of an interior root.
    #[inline(always)]
    fn closest_packet_walk(
        &self,
        rays: &[Ray],
        t_max: &mut [f64],
        filter: &impl LeafFilter,
        hit: &mut impl FnMut(usize, u32, f64) -> Option<f64>,
    ) {
        let n = rays.len();
        let mut p = Packet::new(rays, t_max, self.avx2);
        p.avx512 = self.avx512;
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
                    let mut m = filter.filter(slot, mask);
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
    ///
    /// `filter` is as for `closest_packet`: it may take out the rays `hit` is sure to refuse.
    pub fn any_packet(
        &self,
        rays: &[Ray],
        t_max: &[f64],
        mut done: u64,
        filter: impl LeafFilter,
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
        self.run_kernel(AnyWalk {
            bvh: self,
            rays: &rays[..n],
            t_max: &t_max[..n],
            done,
            all,
            filter: &filter,
            hit: &mut hit,
        })
    }

    /// `any_packet`'s walk of an interior root, for the rays of `all` not `done`.
    #[inline(always)]
    fn any_packet_walk(
        &self,
        rays: &[Ray],
        t_max: &[f64],
        mut done: u64,
        all: u64,
        filter: &impl LeafFilter,
        hit: &mut impl FnMut(usize, u32) -> bool,
    ) -> u64 {
        let mut p = Packet::new(rays, t_max, self.avx2);
        p.avx512 = self.avx512;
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
                    let live = mask & !done;
                    if live == 0 {
                        break;
                    }
                    let mut m = filter.filter(slot, live);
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
}

/// `closest_packet_walk` as a `Kernel`: its code compiled inside the tree's instruction-set
/// entry (a closure holding it is left out of line, in the portable build).
struct ClosestWalk<'a, F, H> {
    bvh: &'a WideBvh,
    rays: &'a [Ray],
    t_max: &'a mut [f64],
    filter: &'a F,
    hit: &'a mut H,
}

impl<F: LeafFilter, H: FnMut(usize, u32, f64) -> Option<f64>> simd::Kernel
    for ClosestWalk<'_, F, H>
{
    type Out = ();
    #[inline(always)]
    fn run(self) {
        self.bvh
            .closest_packet_walk(self.rays, self.t_max, self.filter, self.hit)
    }
}

/// `any_packet_walk` as a `Kernel` (as `ClosestWalk`).
struct AnyWalk<'a, F, H> {
    bvh: &'a WideBvh,
    rays: &'a [Ray],
    t_max: &'a [f64],
    done: u64,
    all: u64,
    filter: &'a F,
    hit: &'a mut H,
}

impl<F: LeafFilter, H: FnMut(usize, u32) -> bool> simd::Kernel for AnyWalk<'_, F, H> {
    type Out = u64;
    #[inline(always)]
    fn run(self) -> u64 {
        self.bvh.any_packet_walk(
            self.rays,
            self.t_max,
            self.done,
            self.all,
            self.filter,
            self.hit,
        )
    }
}
