//! A bounding volume hierarchy built with the binned surface-area heuristic (in parallel over
//! rayon), flattened depth-first (the left child follows its parent), traversed near child
//! first. Node boxes are stored in f32, rounded outward, so a node is 32 bytes; the slab test
//! itself runs in f64 on the widened box, so the tree can only ever visit more, never fewer,
//! primitives than an exact f64 box would — it cannot change a hit.

use crate::math::{Aabb, DVec3, Ray, gamma};

const BINS: usize = 16;
const MAX_LEAF: usize = 4;
/// Cost of one node visit relative to one primitive test, for the SAH.
const TRAVERSAL_COST: f64 = 1.0;
/// Traversal stack depth. The builder stops splitting at MAX_DEPTH − 2 levels, so no
/// traversal ever needs more.
const MAX_DEPTH: usize = 64;
/// Below this many primitives a subtree is built on the current thread.
const PARALLEL_MIN: usize = 4096;

#[derive(Clone, Copy, Debug)]
struct Node {
    /// [min, max], rounded outward from the f64 bounds.
    b: [[f32; 3]; 2],
    /// Leaf: first primitive slot. Interior: index of the right child.
    offset: u32,
    /// Leaf: number of primitives (> 0). Interior: 0.
    count: u32,
}

/// A ray prepared for slab tests: per axis, which of [min, max] is the near plane.
struct SlabRay {
    o: [f64; 3],
    inv: [f64; 3],
    near: [usize; 3],
}

impl SlabRay {
    #[inline]
    fn new(r: &Ray) -> Self {
        let inv = r.inv_dir.to_array();
        SlabRay {
            o: r.origin.to_array(),
            inv,
            near: inv.map(|v| v.is_sign_negative() as usize),
        }
    }
}

impl Node {
    /// Entry distance of the ray into the box if it meets it within (0, t_max). The far
    /// distances are enlarged by 1 + 2γ₃ (pbrt-v4's robust slab test); a ray lying in a slab
    /// plane gives 0·∞ = NaN there, which f64::max/min ignore, keeping it inside that slab.
    #[inline(always)]
    fn enter(&self, r: &SlabRay, t_max: f64) -> Option<f64> {
        const GROW: f64 = 1.0 + 2.0 * gamma(3);
        let mut t0 = 0.0f64;
        let mut t1 = t_max;
        for a in 0..3 {
            let n = (self.b[r.near[a]][a] as f64 - r.o[a]) * r.inv[a];
            let f = (self.b[1 - r.near[a]][a] as f64 - r.o[a]) * r.inv[a] * GROW;
            t0 = t0.max(n);
            t1 = t1.min(f);
        }
        (t0 <= t1).then_some(t0)
    }
}

/// f32 bounds containing the f64 box: each coordinate rounded outward.
fn widen(b: &Aabb) -> ([f32; 3], [f32; 3]) {
    let down = |v: f64| {
        let f = v as f32;
        if (f as f64) > v { f.next_down() } else { f }
    };
    let up = |v: f64| {
        let f = v as f32;
        if (f as f64) < v { f.next_up() } else { f }
    };
    (
        [down(b.min.x), down(b.min.y), down(b.min.z)],
        [up(b.max.x), up(b.max.y), up(b.max.z)],
    )
}

/// What an any-hit callback tells the traversal.
pub enum Visit {
    Continue,
    Stop,
}

/// The tree over primitive *slots*: slot i is the i-th primitive of `Bvh::build`'s returned
/// order, so callers store their primitives in that order and leaves index them directly.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
}

#[derive(Clone, Copy)]
struct Item {
    bounds: Aabb,
    centroid: DVec3,
    index: u32,
}

/// A subtree under construction (before flattening).
pub(super) enum Build {
    Leaf {
        bounds: Aabb,
        items: Vec<u32>,
    },
    Interior {
        bounds: Aabb,
        children: Box<(Build, Build)>,
    },
}

impl Build {
    pub(super) fn bounds(&self) -> Aabb {
        match self {
            Build::Leaf { bounds, .. } | Build::Interior { bounds, .. } => *bounds,
        }
    }
}

/// The binned-SAH binary tree over `bounds` (None when there are none).
pub(super) fn build_tree(bounds: &[Aabb]) -> Option<Build> {
    let mut items: Vec<Item> = bounds
        .iter()
        .enumerate()
        .map(|(i, b)| Item {
            bounds: *b,
            centroid: b.centroid(),
            index: i as u32,
        })
        .collect();
    if items.is_empty() {
        return None;
    }
    let (b, cb) = extents(&items);
    Some(build_rec(&mut items, 0, b, cb))
}

/// The union of the items' boxes and the bounds of their centroids.
fn extents(items: &[Item]) -> (Aabb, Aabb) {
    items.iter().fold((Aabb::EMPTY, Aabb::EMPTY), |(b, c), it| {
        (b.union(it.bounds), c.grow(it.centroid))
    })
}

/// Where `sah_split` cuts: the right half's first index, and each half's box (the union of
/// its bins, so no pass over its items) and centroid bounds.
struct Split {
    mid: usize,
    left: (Aabb, Aabb),
    right: (Aabb, Aabb),
}

impl Bvh {
    /// Build over `bounds`; returns the tree and the slot order (slot → input index).
    pub fn build(bounds: &[Aabb]) -> (Self, Vec<u32>) {
        let Some(tree) = build_tree(bounds) else {
            return (Bvh::default(), Vec::new());
        };
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * bounds.len() / MAX_LEAF + 1),
        };
        let mut order = Vec::with_capacity(bounds.len());
        bvh.flatten(tree, &mut order);
        (bvh, order)
    }

    fn flatten(&mut self, b: Build, order: &mut Vec<u32>) {
        match b {
            Build::Leaf { bounds, items } => {
                let (min, max) = widen(&bounds);
                self.nodes.push(Node {
                    b: [min, max],
                    offset: order.len() as u32,
                    count: items.len() as u32,
                });
                order.extend(items);
            }
            Build::Interior { bounds, children } => {
                let (min, max) = widen(&bounds);
                let idx = self.nodes.len();
                self.nodes.push(Node {
                    b: [min, max],
                    offset: 0,
                    count: 0,
                });
                let (l, r) = *children;
                self.flatten(l, order);
                self.nodes[idx].offset = self.nodes.len() as u32;
                self.flatten(r, order);
            }
        }
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>()
    }

    /// Closest hit: `hit(slot, t_max)` tests one primitive and returns its t when it is hit
    /// nearer than `t_max`. Returns the nearest t found (or `t_max` if none). Both children's
    /// boxes are tested before descending: the nearer is visited first and a missed one is
    /// never fetched again; a popped node whose entry is beyond the current hit is skipped.
    #[inline]
    pub fn closest(
        &self,
        ray: &Ray,
        mut t_max: f64,
        mut hit: impl FnMut(u32, f64) -> Option<f64>,
    ) -> f64 {
        let Some(root) = self.nodes.first() else {
            return t_max;
        };
        let r = SlabRay::new(ray);
        if root.enter(&r, t_max).is_none() {
            return t_max;
        }
        let mut stack = [(0u32, 0f64); MAX_DEPTH];
        let mut sp = 0usize;
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            if n.count > 0 {
                for slot in n.offset..n.offset + n.count {
                    if let Some(t) = hit(slot, t_max) {
                        t_max = t;
                    }
                }
            } else {
                let (a, b) = (node + 1, n.offset as usize);
                let (ta, tb) = (
                    self.nodes[a].enter(&r, t_max),
                    self.nodes[b].enter(&r, t_max),
                );
                match (ta, tb) {
                    (Some(x), Some(y)) => {
                        let (near, far, tf) = if x <= y { (a, b, y) } else { (b, a, x) };
                        stack[sp] = (far as u32, tf);
                        sp += 1;
                        node = near;
                        continue;
                    }
                    (Some(_), None) => {
                        node = a;
                        continue;
                    }
                    (None, Some(_)) => {
                        node = b;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            loop {
                if sp == 0 {
                    return t_max;
                }
                sp -= 1;
                let (next, t_enter) = stack[sp];
                if t_enter <= t_max {
                    node = next as usize;
                    break;
                }
            }
        }
    }

    /// Every slot whose leaf box the segment (0, t_max) touches, until `visit` says stop.
    /// Returns true if it stopped early. Children's boxes are tested before descending, so
    /// a missed subtree is never fetched.
    #[inline]
    pub fn any(&self, ray: &Ray, t_max: f64, mut visit: impl FnMut(u32) -> Visit) -> bool {
        let Some(root) = self.nodes.first() else {
            return false;
        };
        let r = SlabRay::new(ray);
        if root.enter(&r, t_max).is_none() {
            return false;
        }
        let mut stack = [0u32; MAX_DEPTH];
        let mut sp = 0usize;
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            if n.count > 0 {
                for slot in n.offset..n.offset + n.count {
                    if let Visit::Stop = visit(slot) {
                        return true;
                    }
                }
            } else {
                let (a, b) = (node + 1, n.offset as usize);
                let (ha, hb) = (
                    self.nodes[a].enter(&r, t_max).is_some(),
                    self.nodes[b].enter(&r, t_max).is_some(),
                );
                if ha {
                    if hb {
                        stack[sp] = b as u32;
                        sp += 1;
                    }
                    node = a;
                    continue;
                }
                if hb {
                    node = b;
                    continue;
                }
            }
            if sp == 0 {
                return false;
            }
            sp -= 1;
            node = stack[sp] as usize;
        }
    }
}

/// The subtree over `items`, whose boxes' union is `bounds` and centroids' bounds `cb`.
fn build_rec(items: &mut [Item], depth: usize, bounds: Aabb, cb: Aabb) -> Build {
    let n = items.len();
    let split = if n <= MAX_LEAF || depth >= MAX_DEPTH - 2 {
        None
    } else {
        sah_split(items, &bounds, &cb)
    };
    let split = match split {
        Some(s) => Some(s),
        // Many primitives with coincident centroids (no SAH split exists): halve by count so
        // leaves stay small.
        None if n > MAX_LEAF * 64 => {
            let mid = n / 2;
            Some(Split {
                mid,
                left: extents(&items[..mid]),
                right: extents(&items[mid..]),
            })
        }
        None => None,
    };
    let Some(Split {
        mid,
        left: lb,
        right: rb,
    }) = split
    else {
        return Build::Leaf {
            bounds,
            items: items.iter().map(|it| it.index).collect(),
        };
    };
    let (left, right) = items.split_at_mut(mid);
    let (l, r) = if n >= PARALLEL_MIN {
        rayon::join(
            || build_rec(left, depth + 1, lb.0, lb.1),
            || build_rec(right, depth + 1, rb.0, rb.1),
        )
    } else {
        (
            build_rec(left, depth + 1, lb.0, lb.1),
            build_rec(right, depth + 1, rb.0, rb.1),
        )
    };
    Build::Interior {
        bounds,
        children: Box::new((l, r)),
    }
}

/// Best binned-SAH split of `items` (reordered in place), their boxes' union `bounds` and
/// centroids' bounds `cb`. None when a leaf is cheaper or all centroids coincide.
fn sah_split(items: &mut [Item], bounds: &Aabb, cb: &Aabb) -> Option<Split> {
    let ext = cb.extent();
    let axis = if ext.x >= ext.y && ext.x >= ext.z {
        0
    } else if ext.y >= ext.z {
        1
    } else {
        2
    };
    if !(ext[axis] > 0.0) {
        return None;
    }
    let lo = cb.min[axis];
    let scale = BINS as f64 / ext[axis];
    let bin_of = |c: f64| (((c - lo) * scale) as usize).min(BINS - 1);
    let mut bin_bounds = [Aabb::EMPTY; BINS];
    let mut bin_count = [0usize; BINS];
    for it in items.iter() {
        let b = bin_of(it.centroid[axis]);
        bin_bounds[b] = bin_bounds[b].union(it.bounds);
        bin_count[b] += 1;
    }
    // Sweep from the right for suffix areas, then from the left choosing the cheapest plane.
    let mut right_area = [0.0; BINS];
    let mut right_count = [0usize; BINS];
    let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
    for i in (1..BINS).rev() {
        acc = acc.union(bin_bounds[i]);
        cnt += bin_count[i];
        right_area[i] = acc.surface_area();
        right_count[i] = cnt;
    }
    let mut best = (f64::INFINITY, 0usize);
    let (mut acc, mut cnt) = (Aabb::EMPTY, 0);
    for i in 0..BINS - 1 {
        acc = acc.union(bin_bounds[i]);
        cnt += bin_count[i];
        if cnt == 0 || right_count[i + 1] == 0 {
            continue;
        }
        let cost = acc.surface_area() * cnt as f64 + right_area[i + 1] * right_count[i + 1] as f64;
        if cost < best.0 {
            best = (cost, i);
        }
    }
    let parent_area = bounds.surface_area();
    let n = items.len();
    let split_cost = TRAVERSAL_COST
        + if parent_area > 0.0 {
            best.0 / parent_area
        } else {
            n as f64
        };
    // A leaf when splitting does not pay, but only for small sets: big leaves cost more in
    // practice than the SAH's linear model says.
    if best.0.is_infinite() || (split_cost >= n as f64 && n <= MAX_LEAF * 4) {
        return None;
    }
    let mut mid = 0;
    for i in 0..n {
        if bin_of(items[i].centroid[axis]) <= best.1 {
            items.swap(i, mid);
            mid += 1;
        }
    }
    // The halves' boxes are their bins' unions (exact: min and max do not round), so only
    // their centroids' bounds take a pass over the items.
    let union = |bins: &[Aabb]| bins.iter().fold(Aabb::EMPTY, |a, b| a.union(*b));
    let centroids = |items: &[Item]| items.iter().fold(Aabb::EMPTY, |c, it| c.grow(it.centroid));
    Some(Split {
        mid,
        left: (union(&bin_bounds[..=best.1]), centroids(&items[..mid])),
        right: (union(&bin_bounds[best.1 + 1..]), centroids(&items[mid..])),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Sphere;
    use crate::math::Rng;

    fn spheres(n: usize) -> Vec<Sphere> {
        let mut rng = Rng::for_pixel(1, 2, 3);
        (0..n)
            .map(|_| Sphere {
                center: DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 20.0 - 10.0,
                radius: 0.05 + rng.next_f64() * 0.5,
            })
            .collect()
    }

    fn build(s: &[Sphere]) -> (Bvh, Vec<Sphere>) {
        let (bvh, order) = Bvh::build(&s.iter().map(|s| s.bounds()).collect::<Vec<_>>());
        (bvh, order.iter().map(|&i| s[i as usize]).collect())
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_rays() {
        let s = spheres(20_000);
        let (bvh, slots) = build(&s);
        let mut rng = Rng::for_pixel(9, 9, 9);
        for _ in 0..2000 {
            let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 30.0 - 15.0;
            let d = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
            let r = Ray::new(o, d);
            let brute = s
                .iter()
                .filter_map(|s| s.intersect(&r, f64::INFINITY))
                .map(|h| h.t)
                .fold(f64::INFINITY, f64::min);
            let fast = bvh.closest(&r, f64::INFINITY, |i, tm| {
                slots[i as usize].intersect(&r, tm).map(|h| h.t)
            });
            assert_eq!(brute, fast);
        }
    }

    #[test]
    fn any_hit_visits_every_candidate_until_stopped() {
        let s = spheres(200);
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
    fn coincident_primitives_build_a_valid_tree() {
        let b = vec![Aabb::new(DVec3::ZERO, DVec3::ONE); 100_000];
        let (bvh, order) = Bvh::build(&b);
        assert_eq!(order.len(), 100_000);
        let r = Ray::new(DVec3::new(0.5, 0.5, -1.0), DVec3::Z);
        let mut seen = 0;
        bvh.any(&r, f64::INFINITY, |_| {
            seen += 1;
            Visit::Continue
        });
        assert_eq!(seen, 100_000);
    }

    #[test]
    fn f32_boxes_contain_their_f64_boxes() {
        let b = Aabb::new(
            DVec3::new(1e6 + 0.1, -0.3, 1e-30),
            DVec3::new(1e6 + 0.2, 0.7, 3.0),
        );
        let (min, max) = widen(&b);
        for i in 0..3 {
            assert!((min[i] as f64) <= b.min[i] && (max[i] as f64) >= b.max[i]);
        }
    }
}
