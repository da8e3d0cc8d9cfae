//! The single-ray walks: closest hit and any hit, nearest child first from a fixed-size stack.

use super::*;

/// One step down from node `n` for a single ray: its boxes tested, the hit children but the
/// nearest deferred on `stack` farthest first (each as `deferred` makes it from the child's
/// reference and entry), and the nearest returned, to be visited next without a trip through
/// the stack; None when no box is hit. Nearest first for the any-hit walk too: an occluder of a
/// shadow feeler is most often right next to the surface it leaves (a neighbour in the same
/// cluster of objects), measured 12% fewer instructions for a sphereflake than lane order.
#[inline(always)]
pub(super) fn descend<T: Copy>(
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

/// A single-ray walk, compiled four ways by `WideBvh::dispatch`: for AVX2 or not, asking
/// ahead for memory (`AHEAD`) or not.
pub(super) trait Walk {
    type Out;
    fn walk<const AHEAD: bool>(self, bvh: &WideBvh, r: &WideRay) -> Self::Out;
}

/// `closest_below` from the root.
struct Closest<'a, H, T> {
    t_max: f64,
    hit: &'a mut H,
    touch: &'a T,
}

impl<H: FnMut(u32, f64) -> Option<f64>, T: Fn(u32)> Walk for Closest<'_, H, T> {
    type Out = f64;
    #[inline(always)]
    fn walk<const AHEAD: bool>(self, bvh: &WideBvh, r: &WideRay) -> f64 {
        bvh.closest_below::<AHEAD>(r, (0, 0), self.t_max, self.hit, self.touch)
    }
}

/// `any_from` from the root.
struct Any<'a, V, T> {
    t_far: f32,
    visit: &'a mut V,
    touch: &'a T,
}

impl<V: FnMut(u32) -> Visit, T: Fn(u32)> Walk for Any<'_, V, T> {
    type Out = bool;
    #[inline(always)]
    fn walk<const AHEAD: bool>(self, bvh: &WideBvh, r: &WideRay) -> bool {
        bvh.any_from::<AHEAD>(r, self.t_far, self.visit, self.touch)
    }
}

/// A single-ray walk as a `Kernel`: compiled inside the tree's instruction-set entry, with
/// its node tests and sorts inlined. (A closure handed to that entry was left out of line,
/// compiled for the portable build, and called the AVX2 node test and sort out of line.)
struct WalkKernel<'a, W> {
    bvh: &'a WideBvh,
    r: WideRay,
    w: W,
}

impl<W: Walk> simd::Kernel for WalkKernel<'_, W> {
    type Out = W::Out;
    #[inline(always)]
    fn run(self) -> W::Out {
        if self.bvh.prefetch {
            self.w.walk::<true>(self.bvh, &self.r)
        } else {
            self.w.walk::<false>(self.bvh, &self.r)
        }
    }
}

impl WideBvh {
    /// Runs walk `w` of `ray` as this tree's walks run: compiled for AVX2 where the processor
    /// has it (decided when the tree was built), asking ahead for memory in a tree too big
    /// for the caches (`PREFETCH_ABOVE`). The one place a single-ray walk's compilation is
    /// chosen.
    #[inline(always)]
    fn dispatch<W: Walk>(&self, ray: &Ray, w: W) -> W::Out {
        let r = WideRay {
            avx2: self.avx2,
            ..WideRay::new(ray)
        };
        self.run_kernel(WalkKernel { bvh: self, r, w })
    }

    /// `k.run()` compiled for this tree's instruction set: AVX-512 or AVX2 where the
    /// processor has it (decided when the tree was built), else the portable build. Every
    /// walk, single rays and packets, is entered through here, and so is a primitive's test
    /// of a whole packet that a walk's caller hands it (`LeafFilter`).
    #[inline(always)]
    pub fn run_kernel<K: simd::Kernel>(&self, k: K) -> K::Out {
        #[cfg(target_arch = "x86_64")]
        if self.avx512 {
            return simd::kernel_in_avx512(self, k);
        }
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            return simd::kernel_in_avx2(self, k);
        }
        k.run()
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
        // The root is interior (a one-leaf tree is handled above).
        self.dispatch(
            ray,
            Closest {
                t_max,
                hit: &mut hit,
                touch: &touch,
            },
        )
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
        self.dispatch(
            ray,
            Any {
                t_far: round_f32(t_max, true),
                visit: &mut visit,
                touch: &touch,
            },
        )
    }

    #[inline(always)]
    fn any_from<const AHEAD: bool>(
        &self,
        r: &WideRay,
        t_far: f32,
        visit: &mut impl FnMut(u32) -> Visit,
        touch: &impl Fn(u32),
    ) -> bool {
        let stack = &mut Stack::new();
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
