//! The wide tree built from the binary SAH tree: collapsed to eight children a node, flattened depth first.

use super::*;

/// f32 bounds containing the f64 box: each coordinate rounded outward.
pub(super) fn widen(b: &Aabb) -> ([f32; 3], [f32; 3]) {
    let lo = b.min.to_array().map(|v| round_f32(v, false));
    let hi = b.max.to_array().map(|v| round_f32(v, true));
    (lo, hi)
}

/// Children of a binary subtree collapsed into at most W: the interior child with the
/// largest surface area is opened until there are W or only leaves are left.
pub(super) fn collapse(b: Build) -> Vec<Build> {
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
        Self::build_with(bounds.len(), |i| bounds[i], weight)
    }

    /// Build over the `n` boxes `bound(i)`, each asked for once (see `bvh::build_tree`):
    /// for a caller that need not keep them.
    pub fn build_with(
        n: usize,
        bound: impl Fn(usize) -> Aabb,
        weight: impl Fn(usize) -> u32,
    ) -> (Self, Vec<u32>) {
        let mut order = Vec::with_capacity(n);
        let Some((tree, index)) = build_tree(n, bound, weight) else {
            return (WideBvh::default(), order);
        };
        let mut bvh = WideBvh {
            nodes: Vec::with_capacity(n / 6 + 1),
            root_leaf: None,
            bounds: tree.bounds(),
            avx2: simd::has_avx2(),
            avx512: simd::has_avx512(),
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
}
