//! Every primitive of the scene, by kind, and the tree over them.

use super::*;

/// Reorder `v` so that element i is the old `v[from[i]]` (`from` is a permutation).
pub(super) fn permute<T>(v: &mut Vec<T>, from: &[usize]) {
    debug_assert_eq!(v.len(), from.len());
    let mut old: Vec<Option<T>> = std::mem::take(v).into_iter().map(Some).collect();
    // Sized once: collected from the filter, the list would start empty and grow by doubling,
    // each time into fresh memory.
    let mut out = Vec::with_capacity(from.len());
    out.extend(from.iter().filter_map(|&i| old[i].take()));
    *v = out;
}

macro_rules! geometry {
    ({} $($kind:ident = $n:literal, $field:ident : $ty:ty;)*) => {
        /// Every primitive of the scene, by kind, with the object each belongs to; a BVH over
        /// the bounded ones and a list of the unbounded planes.
        #[derive(Clone, Debug, Default)]
        pub struct Geometry {
            $(pub $field: Vec<($ty, u32)>,)*
            pub planes: Vec<(Plane, u32)>,
            /// Triangles' vertex indices, and the rest of them, index for index.
            pub tris: Vec<[u32; 3]>,
            pub tri_info: Vec<TriInfo>,
            pub positions: Vec<DVec3>,
            /// Per-vertex normals of the meshes that have them, each mesh's run contiguous.
            pub normals: Vec<DVec3>,
            /// Per object: where its normals start, for smooth-shaded meshes.
            pub smooth: Vec<Option<SmoothMesh>>,
            /// Per-vertex colours of the meshes that have them, each mesh's run contiguous.
            pub colors: Vec<Rgb>,
            /// Per object: where its colours start (`normal_base` is the first colour's index),
            /// for meshes with vertex colours.
            pub colored: Vec<Option<SmoothMesh>>,
            /// Bounded primitives in the BVH's slot order.
            pub prims: Vec<PrimRef>,
            /// Set when every bounded primitive is of this one kind: slot i is then that kind's
            /// primitive i (each kind is stored in slot order), found without reading `prims`, whose
            /// load would otherwise sit between a leaf's node and its primitive's data.
            pub(super) uniform: Option<PrimKind>,
            pub bvh: WideBvh,
            /// Geometry shared by instances, and the instances placing it.
            pub protos: Vec<Geometry>,
            pub instances: Vec<Instance>,
            /// Per object, the object whose vertices its triangles use, where that is another (the
            /// runs of a mesh with `groups` share the mesh's); an object absent here owns its own.
            pub vertex_owner: Vec<u32>,
            /// When false, the BVH is ignored and every primitive is tested (the reference path).
            pub use_bvh: bool,
        }

        impl Geometry {
            /// How many primitives of kind `k` the tree holds (planes are outside it).
            fn count(&self, k: PrimKind) -> usize {
                match k {
                    $(PrimKind::$kind => self.$field.len(),)*
                    PrimKind::Triangle => self.tris.len(),
                    PrimKind::Instance => self.instances.len(),
                    PrimKind::Plane => 0,
                }
            }

            /// Each kind's primitives reordered: primitive i of kind k is the old
            /// `moved[k][i]`.
            fn permute_all(&mut self, moved: &[Vec<usize>; KINDS]) {
                $(permute(&mut self.$field, &moved[PrimKind::$kind as usize]);)*
                permute(&mut self.tris, &moved[PrimKind::Triangle as usize]);
                permute(&mut self.tri_info, &moved[PrimKind::Triangle as usize]);
                permute(&mut self.instances, &moved[PrimKind::Instance as usize]);
            }

            /// Bytes the shapes hold, with their heap data.
            fn shape_bytes(&self) -> usize {
                0 $(+ self.$field.len() * std::mem::size_of::<($ty, u32)>()
                    + self.$field.iter().map(|(s, _)| Shape::heap_bytes(s)).sum::<usize>())*
            }
        }
    };
}
shape_kinds!(geometry! {});

impl Geometry {
    /// A ray from `origin` along the unit `dir` for this geometry: with the triangle test's
    /// frame only where the geometry has triangles of its own (`Ray::without_shear`).
    #[inline(always)]
    pub fn ray(&self, origin: DVec3, dir: DVec3) -> Ray {
        if self.shears() {
            Ray::new(origin, dir)
        } else {
            Ray::without_shear(origin, dir)
        }
    }

    /// Whether this geometry's rays carry the triangle test's frame (`ray`).
    #[inline(always)]
    pub fn shears(&self) -> bool {
        !self.tris.is_empty()
    }

    /// Collect the bounded primitives and build the BVH over them.
    pub fn finish(&mut self) {
        let mut prims = Vec::new();
        // In kind-number order: the tree's input order, the same whatever the table's.
        for n in 0..KINDS as u32 {
            let k = PrimKind::numbered(n);
            if k as u32 == n {
                prims.extend((0..self.count(k)).map(|i| PrimRef::new(k, i)));
            }
        }
        // Each box made as the build takes it, not held in a list beside the build's copy.
        let (bvh, order) = WideBvh::build_with(
            prims.len(),
            |i| self.bounds(prims[i]),
            |i| prims[i].kind().leaf_weight(),
        );
        self.bvh = bvh;
        // Each kind's primitives stored in slot order: a leaf's primitives, and the next
        // leaf's, are then neighbours in memory (a mesh's vertices too, see `renumber`).
        let mut moved: [Vec<usize>; KINDS] = Default::default();
        self.prims = order
            .iter()
            .map(|&i| {
                let p = prims[i as usize];
                let list = &mut moved[p.kind() as usize];
                list.push(p.index());
                PrimRef::new(p.kind(), list.len() - 1)
            })
            .collect();
        self.permute_all(&moved);
        self.renumber_vertices();
        self.uniform = match self.prims.first() {
            Some(p) if self.prims.iter().all(|q| q.kind() == p.kind()) => Some(p.kind()),
            _ => None,
        };
        self.use_bvh = true;
    }

    /// The primitive in slot `slot`.
    #[inline(always)]
    pub(super) fn slot_prim(&self, slot: u32) -> PrimRef {
        match self.uniform {
            Some(k) => PrimRef::new(k, slot as usize),
            None => self.prims[slot as usize],
        }
    }

    /// Asks ahead for the data of the leaf whose first slot is `first`, in a tree of
    /// triangles alone: its triangles' vertex indices.
    #[inline(always)]
    pub(super) fn touch(&self, first: u32) {
        if self.uniform == Some(PrimKind::Triangle)
            && let Some(t) = self.tris.get(first as usize)
        {
            crate::accel::prefetch(t);
        }
    }
}

impl Geometry {
    /// Rough heap size of the primitives, their BVH and the prototypes instances share.
    pub fn approx_bytes(&self) -> usize {
        use std::mem::size_of;
        let g = self;
        g.tris.len() * (size_of::<[u32; 3]>() + size_of::<TriInfo>())
            + (g.positions.len() + g.normals.len()) * size_of::<DVec3>()
            + g.colors.len() * size_of::<Rgb>()
            + g.shape_bytes()
            + g.planes.len() * size_of::<(Plane, u32)>()
            + g.prims.len() * 4
            + g.bvh.memory_bytes()
            + g.instances.len() * size_of::<Instance>()
            + g.protos.iter().map(Geometry::approx_bytes).sum::<usize>()
    }
}
