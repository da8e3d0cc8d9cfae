//! A bounding volume hierarchy built with the binned surface-area heuristic, flattened
//! depth-first (the left child follows its parent), traversed near child first.

use crate::math::{Aabb, DVec3, Ray};

const BINS: usize = 16;
const MAX_LEAF: usize = 4;
/// Cost of one node visit relative to one primitive test, for the SAH.
const TRAVERSAL_COST: f64 = 1.0;
/// Deep enough for any tree this builder makes: it splits until leaves hold ≤ MAX_LEAF
/// primitives and falls back to median splits, so depth ≤ log₂(n) + a few SAH imbalances;
/// the builder caps depth at this so traversal stacks never overflow.
const MAX_DEPTH: usize = 64;

#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: first index into `order`. Interior: index of the right child.
    offset: u32,
    /// Leaf: number of primitives (> 0). Interior: 0.
    count: u16,
    axis: u16,
}

/// What an any-hit callback tells the traversal.
pub enum Visit {
    Continue,
    Stop,
}

#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Primitive indices in leaf order.
    order: Vec<u32>,
}

struct BuildItem {
    bounds: Aabb,
    centroid: DVec3,
    index: u32,
}

impl Bvh {
    pub fn build(bounds: &[Aabb]) -> Self {
        let mut items: Vec<BuildItem> = bounds
            .iter()
            .enumerate()
            .map(|(i, b)| BuildItem {
                bounds: *b,
                centroid: b.centroid(),
                index: i as u32,
            })
            .collect();
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * bounds.len().max(1)),
            order: Vec::with_capacity(bounds.len()),
        };
        if !items.is_empty() {
            bvh.build_node(&mut items, 0);
        }
        bvh
    }

    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>() + self.order.len() * 4
    }

    fn build_node(&mut self, items: &mut [BuildItem], depth: usize) -> usize {
        let bounds = items.iter().fold(Aabb::EMPTY, |b, it| b.union(it.bounds));
        let idx = self.nodes.len();
        self.nodes.push(Node {
            bounds,
            offset: 0,
            count: 0,
            axis: 0,
        });
        let n = items.len();
        let split = if n <= MAX_LEAF || depth >= MAX_DEPTH - 2 {
            None
        } else {
            sah_split(items, &bounds)
        };
        let Some((axis, mid)) = split else {
            // A leaf; MAX_DEPTH is only reached by degenerate inputs (all centroids equal).
            if n > u16::MAX as usize {
                // Too many coincident primitives for one leaf: split them by count.
                self.nodes.pop();
                return self.build_forced(items, depth);
            }
            let start = self.order.len() as u32;
            self.order.extend(items.iter().map(|it| it.index));
            self.nodes[idx] = Node {
                bounds,
                offset: start,
                count: n as u16,
                axis: 0,
            };
            return idx;
        };
        let (left, right) = items.split_at_mut(mid);
        self.build_node(left, depth + 1);
        let r = self.build_node(right, depth + 1);
        self.nodes[idx].offset = r as u32;
        self.nodes[idx].axis = axis as u16;
        idx
    }

    fn build_forced(&mut self, items: &mut [BuildItem], depth: usize) -> usize {
        let bounds = items.iter().fold(Aabb::EMPTY, |b, it| b.union(it.bounds));
        let idx = self.nodes.len();
        self.nodes.push(Node {
            bounds,
            offset: 0,
            count: 0,
            axis: 0,
        });
        let mid = items.len() / 2;
        let (left, right) = items.split_at_mut(mid);
        self.build_node(left, depth + 1);
        let r = self.build_node(right, depth + 1);
        self.nodes[idx].offset = r as u32;
        idx
    }

    /// Closest hit: `hit(prim, t_max)` tests one primitive and returns its t when it is hit
    /// nearer than `t_max`. Returns the nearest t found (or `t_max` if none).
    #[inline]
    pub fn closest(
        &self,
        ray: &Ray,
        mut t_max: f64,
        mut hit: impl FnMut(u32, f64) -> Option<f64>,
    ) -> f64 {
        if self.nodes.is_empty() {
            return t_max;
        }
        let neg = [ray.dir.x < 0.0, ray.dir.y < 0.0, ray.dir.z < 0.0];
        let mut stack = [0u32; MAX_DEPTH];
        let mut sp = 0usize;
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            if n.bounds.intersect(ray, 0.0, t_max).is_some() {
                if n.count > 0 {
                    let start = n.offset as usize;
                    for &p in &self.order[start..start + n.count as usize] {
                        if let Some(t) = hit(p, t_max) {
                            t_max = t;
                        }
                    }
                } else {
                    // Near child first: the left child holds the smaller coordinates.
                    let (first, second) = if neg[n.axis as usize] {
                        (n.offset as usize, node + 1)
                    } else {
                        (node + 1, n.offset as usize)
                    };
                    stack[sp] = second as u32;
                    sp += 1;
                    node = first;
                    continue;
                }
            }
            if sp == 0 {
                return t_max;
            }
            sp -= 1;
            node = stack[sp] as usize;
        }
    }

    /// Every primitive whose bounds the segment (0, t_max) touches, until `visit` says stop.
    /// Returns true if it stopped early.
    #[inline]
    pub fn any(&self, ray: &Ray, t_max: f64, mut visit: impl FnMut(u32) -> Visit) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let mut stack = [0u32; MAX_DEPTH];
        let mut sp = 0usize;
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            if n.bounds.intersect(ray, 0.0, t_max).is_some() {
                if n.count > 0 {
                    let start = n.offset as usize;
                    for &p in &self.order[start..start + n.count as usize] {
                        if let Visit::Stop = visit(p) {
                            return true;
                        }
                    }
                } else {
                    stack[sp] = n.offset;
                    sp += 1;
                    node += 1;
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

/// Best binned-SAH split of `items` (reordered in place): the axis and the index where the
/// right half starts. None when a leaf is cheaper or all centroids coincide.
fn sah_split(items: &mut [BuildItem], bounds: &Aabb) -> Option<(usize, usize)> {
    let cb = items.iter().fold(Aabb::EMPTY, |b, it| b.grow(it.centroid));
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
    let mut acc = Aabb::EMPTY;
    let mut right_count = [0usize; BINS];
    let mut cnt = 0;
    for i in (1..BINS).rev() {
        acc = acc.union(bin_bounds[i]);
        cnt += bin_count[i];
        right_area[i] = acc.surface_area();
        right_count[i] = cnt;
    }
    let mut best = (f64::INFINITY, 0usize);
    let mut acc = Aabb::EMPTY;
    let mut cnt = 0;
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
    let leaf_cost = n as f64;
    let split_cost = TRAVERSAL_COST
        + if parent_area > 0.0 {
            best.0 / parent_area
        } else {
            n as f64
        };
    // A leaf when splitting does not pay, but only for small sets: big leaves cost more in
    // practice than the SAH's linear model says.
    if best.0.is_infinite() || (split_cost >= leaf_cost && n <= MAX_LEAF * 4) {
        return None;
    }
    let mut mid = 0;
    for i in 0..n {
        if bin_of(items[i].centroid[axis]) <= best.1 {
            items.swap(i, mid);
            mid += 1;
        }
    }
    Some((axis, mid))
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

    #[test]
    fn closest_hit_matches_brute_force_on_random_rays() {
        let s = spheres(500);
        let bvh = Bvh::build(&s.iter().map(|s| s.bounds()).collect::<Vec<_>>());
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
                s[i as usize].intersect(&r, tm).map(|h| h.t)
            });
            assert_eq!(brute, fast);
        }
    }

    #[test]
    fn any_hit_visits_every_candidate_until_stopped() {
        let s = spheres(200);
        let bvh = Bvh::build(&s.iter().map(|s| s.bounds()).collect::<Vec<_>>());
        let r = Ray::new(DVec3::new(-15.0, 0.0, 0.0), DVec3::X);
        let brute = s
            .iter()
            .filter(|s| s.intersect(&r, f64::INFINITY).is_some())
            .count();
        let mut seen = 0;
        bvh.any(&r, f64::INFINITY, |i| {
            seen += s[i as usize].intersect(&r, f64::INFINITY).is_some() as usize;
            Visit::Continue
        });
        assert_eq!(seen, brute);
    }

    #[test]
    fn coincident_primitives_build_a_valid_tree() {
        let b = vec![Aabb::new(DVec3::ZERO, DVec3::ONE); 100];
        let bvh = Bvh::build(&b);
        let r = Ray::new(DVec3::new(0.5, 0.5, -1.0), DVec3::Z);
        let mut seen = 0;
        bvh.any(&r, f64::INFINITY, |_| {
            seen += 1;
            Visit::Continue
        });
        assert_eq!(seen, 100);
    }
}
