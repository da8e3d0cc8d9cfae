//! A bounding volume hierarchy built with the binned surface-area heuristic (in parallel over
//! rayon), flattened depth-first (the left child follows its parent), traversed near child
//! first. Node boxes are stored in f32, rounded outward, so a node is 32 bytes; the slab test
//! itself runs in f64 on the widened box, so the tree can only ever visit more, never fewer,
//! primitives than an exact f64 box would — it cannot change a hit.

use crate::math::{Aabb, DVec3, Ray, gamma};

const BINS: usize = 16;
/// Most weight of primitives a leaf is made with where a split pays (see `build_tree`): four
/// triangles, or one of anything else.
pub const MAX_LEAF: usize = 4;
/// Cost of one node visit relative to a primitive of weight one, for the SAH.
const TRAVERSAL_COST: f64 = 1.0;
/// Traversal stack depth. The builder stops splitting at MAX_DEPTH − 2 levels, so no
/// traversal ever needs more.
pub(super) const MAX_DEPTH: usize = 64;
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

/// A box of f32 corners, the least containing an f64 box (`widen`): what the tree's nodes
/// keep of it. Rounding outward is monotone, so the f32 box of a union of these is their
/// union: the build may keep its boxes so and make the very nodes it made from f64 ones, in
/// 24 bytes a box instead of 48.
#[derive(Clone, Copy)]
pub(super) struct Box32 {
    lo: [f32; 3],
    hi: [f32; 3],
}

impl Box32 {
    const EMPTY: Box32 = Box32 {
        lo: [f32::INFINITY; 3],
        hi: [f32::NEG_INFINITY; 3],
    };

    /// The union, exact in f32 (min and max do not round). By comparisons, as the f64 boxes'
    /// unions take them (`DVec3::min`), so a NaN side goes through as it did there: one
    /// instruction each, where `f32::min`'s NaN rule costs several.
    #[inline(always)]
    fn union(self, o: Box32) -> Box32 {
        let min = |a: f32, b: f32| if a < b { a } else { b };
        let max = |a: f32, b: f32| if a > b { a } else { b };
        Box32 {
            lo: [0, 1, 2].map(|a| min(self.lo[a], o.lo[a])),
            hi: [0, 1, 2].map(|a| max(self.hi[a], o.hi[a])),
        }
    }

    fn of(b: &Aabb) -> Self {
        let (lo, hi) = widen(b);
        Box32 { lo, hi }
    }

    #[inline(always)]
    pub(super) fn aabb(&self) -> Aabb {
        let f = |v: [f32; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
        Aabb::new(f(self.lo), f(self.hi))
    }

    /// The surface area the SAH weighs, of the box held within ±f32::MAX: finite, so a box
    /// beyond f32's range (its side ∞ in the nodes) still has a cost to compare.
    #[inline(always)]
    fn area(&self) -> f64 {
        const MAX: f64 = f32::MAX as f64;
        let held = |v: [f32; 3]| DVec3::from(v.map(|x| (x as f64).clamp(-MAX, MAX)));
        Aabb::new(held(self.lo), held(self.hi)).surface_area()
    }

    /// The centre on `axis`, held within ±f32::MAX: finite, so one box beyond f32's range
    /// does not leave the SAH without bins for the rest (those boxes, [MAX, ∞] in the nodes,
    /// the walk cannot tell apart either); [−∞, ∞] counts as MAX. Two instructions (`minsd`,
    /// `maxsd`).
    #[inline(always)]
    fn centre_on(&self, axis: usize) -> f64 {
        const MAX: f64 = f32::MAX as f64;
        let c = (self.lo[axis] as f64 + self.hi[axis] as f64) * 0.5;
        let c = if c < MAX { c } else { MAX };
        if c > -MAX { c } else { -MAX }
    }
}

/// A primitive as the build sees it: its box as the nodes will keep it, its input index and
/// weight. 32 bytes, where its f64 box and centroid took 80: at ten million triangles, 480
/// MB of the build's peak.
#[derive(Clone, Copy)]
struct Item {
    b: Box32,
    index: u32,
    /// Its test's cost in the SAH, and its share of a leaf's `MAX_LEAF`.
    weight: u32,
}

impl Item {
    #[inline(always)]
    fn centroid_on(&self, axis: usize) -> f64 {
        self.b.centre_on(axis)
    }

    #[inline(always)]
    fn centroid(&self) -> DVec3 {
        DVec3::new(self.centroid_on(0), self.centroid_on(1), self.centroid_on(2))
    }
}

/// A subtree under construction (before flattening).
pub(super) enum Build {
    /// Its items are `count` from `first` in the build's final item order (`build_tree`'s
    /// index): a range, not a vector per leaf, so a tree of many small leaves is not as many
    /// allocations.
    Leaf {
        bounds: Box32,
        first: u32,
        count: u32,
    },
    Interior {
        bounds: Box32,
        children: Box<(Build, Build)>,
    },
}

impl Build {
    pub(super) fn bounds(&self) -> Aabb {
        match self {
            Build::Leaf { bounds, .. } | Build::Interior { bounds, .. } => bounds.aabb(),
        }
    }

    /// A leaf's input indices, from the build's `index`.
    pub(super) fn items(first: u32, count: u32, index: &[u32]) -> &[u32] {
        &index[first as usize..first as usize + count as usize]
    }
}

/// The binned-SAH binary tree over the `n` boxes `bound(i)` (None when there are none; each
/// box is asked for once, so the caller need not hold them all beside the build's own copy),
/// primitive i of weight `weight(i)` (1 to `MAX_LEAF`): what its test costs the SAH, against a node visit's
/// `TRAVERSAL_COST`, and how much of a leaf it fills. Leaves are made at most `MAX_LEAF` in
/// weight, or up to four times that where the SAH finds no split that pays. A tree of up to
/// `MAX_LEAF` primitives, of any weight, is one leaf (a scene of a few objects is then tested
/// object by object, with no box test at all). With the tree, the input index of each item
/// in the order the build left them, which its leaves' ranges index.
pub(super) fn build_tree(
    n: usize,
    bound: impl Fn(usize) -> Aabb,
    weight: impl Fn(usize) -> u32,
) -> Option<(Build, Vec<u32>)> {
    let mut items = items_of(n, bound, weight);
    if items.is_empty() {
        return None;
    }
    let (b, cb) = extents(&items);
    let mut index = vec![0; items.len()];
    let tree = if items.len() <= MAX_LEAF {
        leaf(&items, &mut index, 0, b)
    } else {
        let w = weight_of(&items);
        build_rec(&mut items, &mut index, 0, 0, b, cb, w)
    };
    Some((tree, index))
}

fn items_of(n: usize, bound: impl Fn(usize) -> Aabb, weight: impl Fn(usize) -> u32) -> Vec<Item> {
    (0..n)
        .map(|i| Item {
            b: Box32::of(&bound(i)),
            index: i as u32,
            weight: weight(i).clamp(1, MAX_LEAF as u32),
        })
        .collect()
}

/// A leaf of `items`, which start at `offset` in the build's item order; their input indices
/// written to `index`, their place in the build's index (while they are in cache, and on the
/// thread that built the subtree).
fn leaf(items: &[Item], index: &mut [u32], offset: usize, bounds: Aabb) -> Build {
    for (slot, it) in index.iter_mut().zip(items) {
        *slot = it.index;
    }
    Build::Leaf {
        bounds: Box32::of(&bounds),
        first: offset as u32,
        count: items.len() as u32,
    }
}

fn weight_of(items: &[Item]) -> u64 {
    items.iter().map(|it| it.weight as u64).sum()
}

/// The union of the items' boxes and the bounds of their centroids.
fn extents(items: &[Item]) -> (Aabb, Aabb) {
    let (b, c) = items.iter().fold((Box32::EMPTY, Aabb::EMPTY), |(b, c), it| {
        (b.union(it.b), c.grow(it.centroid()))
    });
    (b.aabb(), c)
}

/// Where `sah_split` cuts: the right half's first index, and each half's box (the union of
/// its bins, so no pass over its items), centroid bounds and weight.
struct Split {
    mid: usize,
    left: (Aabb, Aabb, u64),
    right: (Aabb, Aabb, u64),
}

impl Bvh {
    /// Build over `bounds`; returns the tree and the slot order (slot → input index).
    pub fn build(bounds: &[Aabb]) -> (Self, Vec<u32>) {
        let Some((tree, index)) = build_tree(bounds.len(), |i| bounds[i], |_| 1) else {
            return (Bvh::default(), Vec::new());
        };
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * bounds.len() / MAX_LEAF + 1),
        };
        let mut order = Vec::with_capacity(bounds.len());
        bvh.flatten(tree, &index, &mut order);
        (bvh, order)
    }

    fn flatten(&mut self, b: Build, index: &[u32], order: &mut Vec<u32>) {
        match b {
            Build::Leaf {
                bounds,
                first,
                count,
            } => {
                let (min, max) = (bounds.lo, bounds.hi);
                self.nodes.push(Node {
                    b: [min, max],
                    offset: order.len() as u32,
                    count,
                });
                order.extend_from_slice(Build::items(first, count, index));
            }
            Build::Interior { bounds, children } => {
                let (min, max) = (bounds.lo, bounds.hi);
                let idx = self.nodes.len();
                self.nodes.push(Node {
                    b: [min, max],
                    offset: 0,
                    count: 0,
                });
                let (l, r) = *children;
                self.flatten(l, index, order);
                self.nodes[idx].offset = self.nodes.len() as u32;
                self.flatten(r, index, order);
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

/// The subtree over `items`, whose boxes' union is `bounds`, centroids' bounds `cb` and
/// weights' sum `w`; `items` start at `offset` in the whole build's items, and `index` is
/// their part of the build's index.
fn build_rec(
    items: &mut [Item],
    index: &mut [u32],
    offset: usize,
    depth: usize,
    bounds: Aabb,
    cb: Aabb,
    w: u64,
) -> Build {
    let n = items.len();
    let split = if w <= MAX_LEAF as u64 || depth >= MAX_DEPTH - 2 {
        None
    } else {
        sah_split(items, &bounds, &cb, w)
    };
    let split = match split {
        Some(s) => Some(s),
        // Many primitives with coincident centroids (no SAH split exists): halve by count so
        // leaves stay small.
        None if n > MAX_LEAF * 64 => {
            let mid = n / 2;
            Some(Split {
                mid,
                left: half(&items[..mid]),
                right: half(&items[mid..]),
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
        return leaf(items, index, offset, bounds);
    };
    let (left, right) = items.split_at_mut(mid);
    let (left_index, right_index) = index.split_at_mut(mid);
    let d = depth + 1;
    let mut left = move || build_rec(left, left_index, offset, d, lb.0, lb.1, lb.2);
    let mut right = move || build_rec(right, right_index, offset + mid, d, rb.0, rb.1, rb.2);
    let (l, r) = if n >= PARALLEL_MIN {
        rayon::join(left, right)
    } else {
        (left(), right())
    };
    Build::Interior {
        bounds: Box32::of(&bounds),
        children: Box::new((l, r)),
    }
}

/// Best binned-SAH split of `items` (reordered in place), their boxes' union `bounds` and
/// centroids' bounds `cb`. None when a leaf is cheaper or all centroids coincide.
///
/// The binned SAH sweep: binning, the two sweeps and the choice share their bins.
fn sah_split(items: &mut [Item], bounds: &Aabb, cb: &Aabb, w: u64) -> Option<Split> {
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
    if items.len() <= MAX_LEAF {
        return small_split(items, bounds, axis, w);
    }
    let lo = cb.min[axis];
    let scale = BINS as f64 / ext[axis];
    // Through i32, not usize: the same bin for the values here (0 to BINS), in fewer
    // instructions than a conversion to 64 bits unsigned.
    let bin_of = |c: f64| (((c - lo) * scale) as i32).min(BINS as i32 - 1) as usize;
    let mut bin_bounds = [Box32::EMPTY; BINS];
    // Weights, not counts: a bin is empty exactly when its weight is 0 (each is ≥ 1).
    let mut bin_weight = [0u64; BINS];
    for it in items.iter() {
        let b = bin_of(it.centroid_on(axis));
        bin_bounds[b] = bin_bounds[b].union(it.b);
        bin_weight[b] += it.weight as u64;
    }
    // Only a bin that is not empty can end a cut's left side: a cut after an empty bin has
    // the halves of the cut before it, so the same cost, and the sweep keeps the first of
    // equal costs. Sweeping those bins alone finds the same cut in fewer steps where most
    // are empty, as in the many small sets near the leaves.
    let mut used = [0usize; BINS];
    let mut k = 0;
    for (b, &bw) in bin_weight.iter().enumerate() {
        if bw > 0 {
            used[k] = b;
            k += 1;
        }
    }
    let used = &used[..k];
    // Sweep from the right for suffix areas (over used[j..]), then from the left choosing the
    // cheapest cut.
    let mut right_area = [0.0; BINS];
    let mut right_weight = [0u64; BINS];
    let (mut acc, mut sum) = (Box32::EMPTY, 0);
    for j in (1..k).rev() {
        acc = acc.union(bin_bounds[used[j]]);
        sum += bin_weight[used[j]];
        right_area[j] = acc.area();
        right_weight[j] = sum;
    }
    let mut best = (f64::INFINITY, 0usize);
    let (mut acc, mut sum) = (Box32::EMPTY, 0);
    for j in 0..k.saturating_sub(1) {
        acc = acc.union(bin_bounds[used[j]]);
        sum += bin_weight[used[j]];
        let cost = acc.area() * sum as f64 + right_area[j + 1] * right_weight[j + 1] as f64;
        if cost < best.0 {
            best = (cost, used[j]);
        }
    }
    if best.0.is_infinite() || leaf_pays(best.0, bounds, w) {
        return None;
    }
    let n = items.len();
    let mut mid = 0;
    for i in 0..n {
        if bin_of(items[i].centroid_on(axis)) <= best.1 {
            items.swap(i, mid);
            mid += 1;
        }
    }
    // The halves' boxes are their bins' unions (exact: min and max do not round), so only
    // their centroids' bounds take a pass over the items.
    let union = |bins: &[Box32]| bins.iter().fold(Box32::EMPTY, |a, b| a.union(*b)).aabb();
    let centroids = |items: &[Item]| items.iter().fold(Aabb::EMPTY, |c, it| c.grow(it.centroid()));
    let left_w: u64 = bin_weight[..=best.1].iter().sum();
    Some(Split {
        mid,
        left: (
            union(&bin_bounds[..=best.1]),
            centroids(&items[..mid]),
            left_w,
        ),
        right: (
            union(&bin_bounds[best.1 + 1..]),
            centroids(&items[mid..]),
            w - left_w,
        ),
    })
}

/// `sah_split` for a set of at most `MAX_LEAF` items (so one of them weighs more than one:
/// lighter sets are leaves already), on the same axis: every cut between neighbours in
/// centroid order, with no bins to fill and sweep, and the same rule for a leaf.
fn small_split(items: &mut [Item], bounds: &Aabb, axis: usize, w: u64) -> Option<Split> {
    items.sort_by(|a, b| a.centroid_on(axis).total_cmp(&b.centroid_on(axis)));
    let mut best: Option<(f64, usize)> = None;
    for mid in 1..items.len() {
        let (l, r) = (half(&items[..mid]), half(&items[mid..]));
        let cost = l.0.surface_area() * l.2 as f64 + r.0.surface_area() * r.2 as f64;
        if best.is_none_or(|b| cost < b.0) {
            best = Some((cost, mid));
        }
    }
    let (cost, mid) = best?;
    if leaf_pays(cost, bounds, w) {
        return None;
    }
    Some(Split {
        mid,
        left: half(&items[..mid]),
        right: half(&items[mid..]),
    })
}

/// Whether a set of weight `w` in `bounds` is better a leaf than split at the cut of SAH cost
/// `cost` (the halves' areas times their weights). Only for small sets: big leaves cost more
/// in practice than the SAH's linear model says.
fn leaf_pays(cost: f64, bounds: &Aabb, w: u64) -> bool {
    let parent_area = bounds.surface_area();
    let split_cost = TRAVERSAL_COST
        + if parent_area > 0.0 {
            cost / parent_area
        } else {
            w as f64
        };
    split_cost >= w as f64 && w <= MAX_LEAF as u64 * 4
}

/// A run of items' boxes' union, centroids' bounds and weight.
fn half(items: &[Item]) -> (Aabb, Aabb, u64) {
    let (b, c) = extents(items);
    (b, c, weight_of(items))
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

    /// Leaves of `b` (its build's item order `index`): (their items, their weight) given
    /// each input's weight.
    fn leaves(b: &Build, index: &[u32], weight: &dyn Fn(u32) -> u32, out: &mut Vec<(usize, u32)>) {
        match b {
            Build::Leaf { first, count, .. } => {
                let items = Build::items(*first, *count, index);
                out.push((items.len(), items.iter().map(|&i| weight(i)).sum()));
            }
            Build::Interior { children, .. } => {
                leaves(&children.0, index, weight, out);
                leaves(&children.1, index, weight, out);
            }
        }
    }

    #[test]
    fn heavy_primitives_are_leaves_alone_unless_no_split_pays() {
        let s = spheres(5000);
        let bounds: Vec<Aabb> = s.iter().map(|s| s.bounds()).collect();
        // Every third primitive light (a triangle's weight), the others heavy.
        let weight = |i: u32| {
            if i.is_multiple_of(3) {
                1
            } else {
                MAX_LEAF as u32
            }
        };
        let (tree, index) = build_tree(bounds.len(), |i| bounds[i], |i| weight(i as u32)).unwrap();
        let mut out = Vec::new();
        leaves(&tree, &index, &weight, &mut out);
        assert_eq!(out.iter().map(|l| l.0).sum::<usize>(), 5000);
        assert!(out.iter().all(|&(_, w)| w <= 4 * MAX_LEAF as u32));
        let over = out.iter().filter(|&&(_, w)| w > MAX_LEAF as u32).count();
        assert!(
            over * 20 < out.len(),
            "{over} of {} leaves over MAX_LEAF",
            out.len()
        );
        // All light: leaves of up to four, as before weights.
        let (tree, index) = build_tree(bounds.len(), |i| bounds[i], |_| 1).unwrap();
        let mut light = Vec::new();
        leaves(&tree, &index, &|_| 1, &mut light);
        assert!(light.len() * 2 < out.len());
    }

    #[test]
    fn a_few_primitives_of_any_weight_are_one_leaf() {
        let s = spheres(MAX_LEAF);
        let bounds: Vec<Aabb> = s.iter().map(|s| s.bounds()).collect();
        let (tree, _) = build_tree(bounds.len(), |i| bounds[i], |_| MAX_LEAF as u32).unwrap();
        assert!(matches!(tree, Build::Leaf { count, .. } if count as usize == MAX_LEAF));
        let more = spheres(MAX_LEAF + 1);
        let bounds: Vec<Aabb> = more.iter().map(|s| s.bounds()).collect();
        assert!(matches!(
            build_tree(bounds.len(), |i| bounds[i], |_| MAX_LEAF as u32).unwrap().0,
            Build::Interior { .. }
        ));
    }

    /// The sweep `sah_split` had before it skipped empty bins: every bin a cut candidate.
    fn full_sweep_cut(items: &[Item], cb: &Aabb) -> Option<(f64, usize)> {
        let ext = cb.extent();
        let axis = if ext.x >= ext.y && ext.x >= ext.z {
            0
        } else if ext.y >= ext.z {
            1
        } else {
            2
        };
        let lo = cb.min[axis];
        let scale = BINS as f64 / ext[axis];
        let bin_of = |c: f64| (((c - lo) * scale) as usize).min(BINS - 1);
        let mut bb = [Aabb::EMPTY; BINS];
        let mut bw = [0u64; BINS];
        for it in items {
            let b = bin_of(it.centroid_on(axis));
            bb[b] = bb[b].union(it.b.aabb());
            bw[b] += it.weight as u64;
        }
        let mut best = None::<(f64, usize)>;
        for i in 0..BINS - 1 {
            let l = bb[..=i].iter().fold(Aabb::EMPTY, |a, b| a.union(*b));
            let r = bb[i + 1..].iter().fold(Aabb::EMPTY, |a, b| a.union(*b));
            let (wl, wr): (u64, u64) = (bw[..=i].iter().sum(), bw[i + 1..].iter().sum());
            if wl == 0 || wr == 0 {
                continue;
            }
            let cost = l.surface_area() * wl as f64 + r.surface_area() * wr as f64;
            if best.is_none_or(|b| cost < b.0) {
                best = Some((cost, i));
            }
        }
        best
    }

    #[test]
    fn f32_boxes_hold_their_boxes_and_union_as_their_f64_boxes_do() {
        let mut rng = Rng::for_pixel(9, 8, 7);
        let mut v = || {
            let scale = [1e-40, 1e-20, 1.0, 3.3e38, 1e39, 1e100][(rng.next_f64() * 6.0) as usize];
            (rng.next_f64() * 2.0 - 1.0) * scale
        };
        for _ in 0..2000 {
            let boxes: Vec<Aabb> = (0..3)
                .map(|_| {
                    let (a, b) = (DVec3::new(v(), v(), v()), DVec3::new(v(), v(), v()));
                    Aabb::new(a.min(b), a.max(b))
                })
                .collect();
            for b in &boxes {
                let f = Box32::of(b).aabb();
                // Holds it, and is the least f32 box that does.
                for a in 0..3 {
                    assert!(f.min[a] <= b.min[a] && f.max[a] >= b.max[a], "{b:?} {f:?}");
                    let (lo, hi) = (f.min[a] as f32, f.max[a] as f32);
                    assert!(lo == f32::MAX || (lo.next_up() as f64) > b.min[a]);
                    assert!(hi == -f32::MAX || (hi.next_down() as f64) < b.max[a]);
                }
            }
            let u64 = boxes.iter().fold(Aabb::EMPTY, |u, b| u.union(*b));
            let u32 = boxes.iter().fold(Box32::EMPTY, |u, b| u.union(Box32::of(b)));
            assert_eq!(Box32::of(&u64).aabb(), u32.aabb());
        }
        let all = Box32::of(&Aabb::new(DVec3::splat(-1e100), DVec3::splat(1e100)));
        assert_eq!(all.centre_on(0), f32::MAX as f64);
        let far = Box32::of(&Aabb::new(DVec3::splat(-2e39), DVec3::splat(-1e39)));
        assert_eq!(far.centre_on(1), -f32::MAX as f64);
        let near = Box32::of(&Aabb::new(DVec3::splat(1.0), DVec3::splat(2.0)));
        assert_eq!(near.centre_on(2), 1.5);
    }

    #[test]
    fn a_box_beyond_f32_range_leaves_the_rest_split_by_the_sah() {
        // A thousand unit boxes and one far beyond f32's range: the far one is cut off, and
        // the rest still make small leaves (not one leaf of all, as with no finite centre).
        let mut bounds: Vec<Aabb> = (0..1000)
            .map(|i| {
                let c = DVec3::new((i % 10) as f64, (i / 10 % 10) as f64, (i / 100) as f64) * 3.0;
                Aabb::new(c, c + DVec3::ONE)
            })
            .collect();
        bounds.push(Aabb::new(DVec3::splat(1e39), DVec3::splat(1e40)));
        let (tree, _) = build_tree(bounds.len(), |i| bounds[i], |_| 1).unwrap();
        fn largest_leaf(b: &Build) -> u32 {
            match b {
                Build::Leaf { count, .. } => *count,
                Build::Interior { children, .. } => {
                    largest_leaf(&children.0).max(largest_leaf(&children.1))
                }
            }
        }
        assert!(largest_leaf(&tree) <= MAX_LEAF as u32, "{}", largest_leaf(&tree));
    }

    #[test]
    fn the_sweep_over_filled_bins_cuts_where_a_sweep_over_all_bins_does() {
        let mut rng = Rng::for_pixel(4, 5, 6);
        for case in 0..300 {
            // A few clusters of boxes, so that most bins are empty.
            let n = 5 + case % 60;
            let clusters: Vec<DVec3> = (0..1 + case % 4)
                .map(|_| DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 100.0)
                .collect();
            let bounds: Vec<Aabb> = (0..n)
                .map(|i| {
                    let c = clusters[i % clusters.len()]
                        + DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64());
                    Aabb::new(c, c + DVec3::splat(0.1 + rng.next_f64()))
                })
                .collect();
            let mut items = items_of(bounds.len(), |i| bounds[i], |_| 1 + (case % 4) as u32);
            let (b, cb) = extents(&items);
            let w = weight_of(&items);
            let Some((_, i)) = full_sweep_cut(&items, &cb) else {
                continue;
            };
            let ext = cb.extent();
            let axis = (0..3).fold(0, |m, a| if ext[a] > ext[m] { a } else { m });
            let left = items
                .iter()
                .filter(|it| {
                    let x = (it.centroid_on(axis) - cb.min[axis]) * (BINS as f64 / ext[axis]);
                    (x as usize).min(BINS - 1) <= i
                })
                .count();
            match sah_split(&mut items, &b, &cb, w) {
                Some(split) => assert_eq!(split.mid, left, "case {case}"),
                // A leaf: the rule is the same for both sweeps; check it holds.
                None => assert!(w <= 4 * MAX_LEAF as u64, "case {case}"),
            }
        }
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
