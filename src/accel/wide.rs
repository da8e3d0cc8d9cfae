//! A 4-wide BVH: the binned-SAH binary tree of `bvh.rs` collapsed so that every node holds up
//! to four children, their boxes stored structure-of-arrays in f32 and tested together (the
//! loops over the four lanes are written for the compiler's vectoriser: SSE on any x86-64,
//! without `unsafe`). Children are visited nearest first from a fixed-size stack.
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
//! - a ray parallel to a slab (inv' = ±∞) lying exactly in its plane gives 0·∞ = NaN, which
//!   f32::max/min ignore: the slab then does not constrain the ray, as in exact arithmetic.
//!
//! A ray whose origin does not fit in f32 (|o| > 3.4e38) is tested against the same boxes in
//! f64 instead.

// The lane loops index several arrays in step: the form the vectoriser turns into SIMD.
#![allow(clippy::needless_range_loop)]

use super::bvh::{Build, Visit, build_tree};
use crate::math::{Aabb, Ray};

/// Relative slack on the f32 entry and exit distances: 2⁻²¹ > γ₃ in f32 (see the module).
const SLACK: f32 = 1.0 / (1u32 << 21) as f32;
/// Enough for the deepest tree the builder makes (depth < 64, three deferred children per level).
const STACK: usize = 256;
/// Marks a child reference as a leaf (its primitives start at the low bits' slot).
const LEAF: u32 = 1 << 31;
const EMPTY: u32 = u32::MAX;

/// Four children: their boxes per axis (lanes 0..4), and what each is.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
struct Node {
    lo: [[f32; 4]; 3],
    hi: [[f32; 4]; 3],
    /// Interior: node index. Leaf: LEAF | first slot. Unused lane: EMPTY.
    child: [u32; 4],
    /// Primitives of a leaf lane (0 otherwise).
    count: [u32; 4],
}

const EMPTY_NODE: Node = Node {
    lo: [[f32::INFINITY; 4]; 3],
    hi: [[f32::NEG_INFINITY; 4]; 3],
    child: [EMPTY; 4],
    count: [0; 4],
};

/// The tree over primitive *slots*: slot i is the i-th primitive of `WideBvh::build`'s returned
/// order, so callers store their primitives in that order and leaves index them directly.
#[derive(Clone, Debug)]
pub struct WideBvh {
    nodes: Vec<Node>,
    /// The whole tree is one leaf (no node): its slot count.
    root_leaf: Option<u32>,
    bounds: Aabb,
}

impl Default for WideBvh {
    fn default() -> Self {
        WideBvh {
            nodes: Vec::new(),
            root_leaf: None,
            bounds: Aabb::EMPTY,
        }
    }
}

/// A ray prepared for the f32 slab test of four boxes.
struct WideRay {
    /// Per axis: the origin rounded for the near planes and for the far ones.
    o_near: [f32; 3],
    o_far: [f32; 3],
    inv: [f32; 3],
    /// Per axis: whether the near plane is the box's minimum (the direction is >= 0).
    near_lo: [bool; 3],
    /// The origin fits in f32; otherwise the f64 test is used.
    fits: bool,
    o64: [f64; 3],
    inv64: [f64; 3],
}

/// `v` rounded to f32 towards +∞ or −∞.
#[inline]
fn round_f32(v: f64, up: bool) -> f32 {
    let f = v as f32;
    if up && (f as f64) < v {
        f.next_up()
    } else if !up && (f as f64) > v {
        f.next_down()
    } else {
        f
    }
}

impl WideRay {
    #[inline]
    fn new(r: &Ray) -> Self {
        let o = r.origin.to_array();
        let inv64 = r.inv_dir.to_array();
        let mut w = WideRay {
            o_near: [0.0; 3],
            o_far: [0.0; 3],
            inv: [0.0; 3],
            near_lo: [true; 3],
            fits: o.iter().all(|v| v.abs() <= f32::MAX as f64),
            o64: o,
            inv64,
        };
        for a in 0..3 {
            let forward = !inv64[a].is_sign_negative();
            w.near_lo[a] = forward;
            // Going forward, a larger origin gives a smaller entry (b_lo − o) and a smaller
            // origin a larger exit (b_hi − o); backward, the other way round.
            w.o_near[a] = round_f32(o[a], forward);
            w.o_far[a] = round_f32(o[a], !forward);
            w.inv[a] = inv64[a] as f32;
        }
        w
    }

    /// The four children's hit mask and entry distances, for the segment (0, t_max).
    #[inline(always)]
    fn test(&self, n: &Node, t_max: f64) -> (u32, [f32; 4]) {
        if !self.fits {
            return self.test_f64(n, t_max);
        }
        let mut t0 = [0.0f32; 4];
        let mut t1 = [round_f32(t_max, true); 4];
        for a in 0..3 {
            let (near, far) = if self.near_lo[a] {
                (&n.lo[a], &n.hi[a])
            } else {
                (&n.hi[a], &n.lo[a])
            };
            let (on, of, inv) = (self.o_near[a], self.o_far[a], self.inv[a]);
            for i in 0..4 {
                t0[i] = t0[i].max((near[i] - on) * inv);
                t1[i] = t1[i].min((far[i] - of) * inv);
            }
        }
        let mut mask = 0;
        for i in 0..4 {
            t0[i] *= 1.0 - SLACK;
            mask |= ((t0[i] <= t1[i] * (1.0 + SLACK)) as u32) << i;
        }
        (mask, t0)
    }

    /// The same test in f64 on the f32 boxes, for origins beyond the f32 range (the robust slab
    /// test of the binary tree: the exit enlarged by 1 + 2γ₃ in f64).
    #[cold]
    fn test_f64(&self, n: &Node, t_max: f64) -> (u32, [f32; 4]) {
        const GROW: f64 = 1.0 + 2.0 * crate::math::gamma(3);
        let mut mask = 0;
        let mut entry = [0.0f32; 4];
        for i in 0..4 {
            let (mut t0, mut t1) = (0.0f64, t_max);
            for a in 0..3 {
                let (near, far) = if self.near_lo[a] {
                    (n.lo[a][i], n.hi[a][i])
                } else {
                    (n.hi[a][i], n.lo[a][i])
                };
                t0 = t0.max((near as f64 - self.o64[a]) * self.inv64[a]);
                t1 = t1.min((far as f64 - self.o64[a]) * self.inv64[a] * GROW);
            }
            if t0 <= t1 {
                mask |= 1 << i;
                entry[i] = round_f32(t0, false);
            }
        }
        (mask, entry)
    }
}

/// f32 bounds containing the f64 box: each coordinate rounded outward.
fn widen(b: &Aabb) -> ([f32; 3], [f32; 3]) {
    let lo = b.min.to_array().map(|v| round_f32(v, false));
    let hi = b.max.to_array().map(|v| round_f32(v, true));
    (lo, hi)
}

/// Children of a binary subtree collapsed into at most four: the interior child with the
/// largest surface area is opened until there are four or only leaves are left.
fn collapse(b: Build) -> Vec<Build> {
    let mut kids = match b {
        Build::Interior { children, .. } => {
            let (l, r) = *children;
            vec![l, r]
        }
        leaf => return vec![leaf],
    };
    while kids.len() < 4 {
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
    /// Build over `bounds`; returns the tree and the slot order (slot → input index).
    pub fn build(bounds: &[Aabb]) -> (Self, Vec<u32>) {
        let mut order = Vec::with_capacity(bounds.len());
        let Some(tree) = build_tree(bounds) else {
            return (WideBvh::default(), order);
        };
        let mut bvh = WideBvh {
            nodes: Vec::with_capacity(bounds.len() / 6 + 1),
            root_leaf: None,
            bounds: tree.bounds(),
        };
        match tree {
            Build::Leaf { items, .. } => {
                bvh.root_leaf = Some(items.len() as u32);
                order.extend(items);
            }
            interior => {
                bvh.flatten(interior, &mut order);
            }
        }
        (bvh, order)
    }

    /// Write the wide node of an interior binary node (depth first: children after it).
    fn flatten(&mut self, b: Build, order: &mut Vec<u32>) -> u32 {
        let idx = self.nodes.len();
        self.nodes.push(EMPTY_NODE);
        let mut node = EMPTY_NODE;
        for (i, kid) in collapse(b).into_iter().enumerate() {
            let (lo, hi) = widen(&kid.bounds());
            for a in 0..3 {
                node.lo[a][i] = lo[a];
                node.hi[a][i] = hi[a];
            }
            match kid {
                Build::Leaf { items, .. } => {
                    node.child[i] = LEAF | order.len() as u32;
                    node.count[i] = items.len() as u32;
                    order.extend(items);
                }
                interior => {
                    node.child[i] = self.flatten(interior, order);
                }
            }
        }
        self.nodes[idx] = node;
        idx as u32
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
    /// nearer than `t_max`. Returns the nearest t found (or `t_max` if none). Each node's four
    /// boxes are tested at once; the hit children are visited nearest first, and a deferred
    /// one whose entry is beyond the current hit is skipped when it is popped.
    #[inline]
    pub fn closest(
        &self,
        ray: &Ray,
        mut t_max: f64,
        mut hit: impl FnMut(u32, f64) -> Option<f64>,
    ) -> f64 {
        if let Some(n) = self.root_leaf {
            if self.enters_root(ray, t_max) {
                for slot in 0..n {
                    if let Some(t) = hit(slot, t_max) {
                        t_max = t;
                    }
                }
            }
            return t_max;
        }
        if self.nodes.is_empty() {
            return t_max;
        }
        let r = WideRay::new(ray);
        let mut stack = [(0u32, 0u32, 0f32); STACK];
        let mut sp = 0usize;
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            let (mask, t0) = r.test(n, t_max);
            // The hit lanes, nearest first (at most four: insertion sort).
            let mut order = [0usize; 4];
            let mut k = 0;
            for i in 0..4 {
                if mask >> i & 1 == 1 {
                    let mut j = k;
                    while j > 0 && t0[order[j - 1]] > t0[i] {
                        order[j] = order[j - 1];
                        j -= 1;
                    }
                    order[j] = i;
                    k += 1;
                }
            }
            // Deferred farthest first, so the nearest is popped first.
            for &i in order[..k].iter().rev() {
                stack[sp] = (n.child[i], n.count[i], t0[i]);
                sp += 1;
            }
            // Next: the nearest pending child whose entry is not beyond the current hit; leaves
            // are tested as they come.
            loop {
                if sp == 0 {
                    return t_max;
                }
                sp -= 1;
                let (child, count, entry) = stack[sp];
                if entry as f64 > t_max {
                    continue;
                }
                if child & LEAF != 0 {
                    let first = child & !LEAF;
                    for slot in first..first + count {
                        if let Some(t) = hit(slot, t_max) {
                            t_max = t;
                        }
                    }
                    continue;
                }
                node = child as usize;
                break;
            }
        }
    }

    /// Every slot whose leaf box the segment (0, t_max) touches, until `visit` says stop.
    /// Returns true if it stopped early.
    #[inline]
    pub fn any(&self, ray: &Ray, t_max: f64, mut visit: impl FnMut(u32) -> Visit) -> bool {
        if let Some(n) = self.root_leaf {
            if self.enters_root(ray, t_max) {
                for slot in 0..n {
                    if let Visit::Stop = visit(slot) {
                        return true;
                    }
                }
            }
            return false;
        }
        if self.nodes.is_empty() {
            return false;
        }
        let r = WideRay::new(ray);
        let mut stack = [(0u32, 0u32); STACK];
        let mut sp = 0usize;
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            let (mask, _) = r.test(n, t_max);
            for i in 0..4 {
                if mask >> i & 1 == 1 {
                    stack[sp] = (n.child[i], n.count[i]);
                    sp += 1;
                }
            }
            loop {
                if sp == 0 {
                    return false;
                }
                sp -= 1;
                let (child, count) = stack[sp];
                if child & LEAF != 0 {
                    let first = child & !LEAF;
                    for slot in first..first + count {
                        if let Visit::Stop = visit(slot) {
                            return true;
                        }
                    }
                    continue;
                }
                node = child as usize;
                break;
            }
        }
    }

    /// For a tree that is a single leaf: whether the segment meets its box (f64 slab test).
    fn enters_root(&self, ray: &Ray, t_max: f64) -> bool {
        let mut n = EMPTY_NODE;
        let (lo, hi) = widen(&self.bounds);
        for a in 0..3 {
            n.lo[a][0] = lo[a];
            n.hi[a][0] = hi[a];
        }
        let mut r = WideRay::new(ray);
        r.fits = false;
        r.test(&n, t_max).0 & 1 == 1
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
        for (n, scale, offset) in [
            (1, 1.0, 0.0),
            (3, 1.0, 0.0),
            (20_000, 1.0, 0.0),
            (5000, 1e-4, 1e6),
            (5000, 1e5, -1e7),
        ] {
            let s = spheres(n, scale, offset);
            let (bvh, slots) = build(&s);
            let mut rng = Rng::for_pixel(9, 9, 9);
            for _ in 0..2000 {
                let o = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 30.0 - 15.0)
                    * scale
                    + DVec3::splat(offset);
                let d =
                    (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
                let r = Ray::new(o, d);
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

    #[test]
    fn nodes_are_two_cache_lines() {
        assert_eq!(std::mem::size_of::<Node>(), 128);
    }
}
