//! The kinds of primitive, a primitive's reference, and what each kind answers: its bounds,
//! its hits, its surface, its object; instances of a prototype's geometry.

use super::*;

/// The kind table: each kind of primitive that is a `Shape` of its own, its number in a
/// `PrimRef`, and the `Geometry` field holding them (each with the object it belongs to). A
/// new primitive is one line here; the enum, the storage, the tree's build, the dispatches
/// below and the memory count follow from it. The three kinds that are not shapes of their
/// own are written out where the table's users name them: triangles (5: their vertices are a
/// mesh's, shared), planes (6: unbounded, kept out of the tree) and instances (7: a
/// prototype's geometry, placed).
macro_rules! shape_kinds {
    ($then:ident! $args:tt) => {
        $then! { $args
            Sphere = 0, spheres: Sphere;
            Quadric = 1, quadrics: Quadric;
            Polyhedron = 2, polyhedra: Polyhedron;
            Box = 3, boxes: AxisBox;
            Polygon = 4, polygons: Polygon;
            Cone = 8, cones: Cone;
        }
    };
}
pub(super) use shape_kinds;

/// A `match` on a primitive's kind, the table's arms generated: for a shape, the pair
/// `(shape, object)` of its field bound to the two names, then the expression; the arms of
/// the other kinds follow as written.
macro_rules! match_kind {
    ({ $g:expr, $p:expr, |$s:ident, $o:ident| $e:expr, $($other:tt)* }
     $($kind:ident = $n:literal, $field:ident : $ty:ty;)*) => {
        match $p.kind() {
            $(PrimKind::$kind => {
                let ($s, $o) = &$g.$field[$p.index()];
                $e
            })*
            $($other)*
        }
    };
}

macro_rules! prim_kind {
    ({} $($kind:ident = $n:literal, $field:ident : $ty:ty;)*) => {
        /// Kinds of primitive, packed into the top bits of a `PrimRef`.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        #[repr(u8)]
        pub enum PrimKind {
            $($kind = $n,)*
            Triangle = 5,
            Plane = 6,
            /// A placed copy of a prototype's geometry (see `Instance`).
            Instance = 7,
        }

        impl PrimKind {
            /// The kind numbered `n` (the top bits of a `PrimRef`).
            #[inline(always)]
            pub(super) fn numbered(n: u32) -> PrimKind {
                match n {
                    $($n => PrimKind::$kind,)*
                    5 => PrimKind::Triangle,
                    6 => PrimKind::Plane,
                    _ => PrimKind::Instance,
                }
            }

            /// Whether a point lit from outside cannot be shadowed by the primitive itself (a
            /// convex solid, or flat), as the scene analysis asks.
            pub fn convex(self) -> bool {
                match self {
                    $(PrimKind::$kind => <$ty as Shape>::CONVEX,)*
                    PrimKind::Triangle => true,
                    PrimKind::Plane | PrimKind::Instance => false,
                }
            }
        }
    };
}
shape_kinds!(prim_kind! {});

/// Kind numbers run below this (the bits of a `PrimRef` above `KIND_SHIFT`).
pub(super) const KINDS: usize = 1 << (32 - KIND_SHIFT);

impl PrimKind {
    /// Its weight for the tree's builder (`bvh::build_tree`): what its test costs the SAH
    /// against a node visit, and how much of a leaf it fills. A triangle's test is a few
    /// products, and four make a leaf. Any other primitive's test (a sphere's roots in f64,
    /// an instance's own tree) costs more than the lane of a node's box test that would pick
    /// it out alone, so it is a leaf alone unless no split pays. Measured against leaves of up
    /// to four of anything: sphereflake 4 takes 7% fewer instructions a ray (1164 → 1083);
    /// and triangles one to a leaf made the million-triangle mesh's random rays 7–28% slower.
    pub fn leaf_weight(self) -> u32 {
        match self {
            PrimKind::Triangle => 1,
            _ => crate::accel::MAX_LEAF as u32,
        }
    }
}

/// A primitive: kind in the top 4 bits, index into that kind's array in the low 28.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PrimRef(pub(super) u32);

pub(super) const KIND_SHIFT: u32 = 28;

pub const MAX_PRIMS_PER_KIND: usize = 1 << KIND_SHIFT;

impl PrimRef {
    pub fn new(kind: PrimKind, index: usize) -> Self {
        debug_assert!(index < MAX_PRIMS_PER_KIND);
        PrimRef(((kind as u32) << KIND_SHIFT) | index as u32)
    }

    #[inline]
    pub fn kind(self) -> PrimKind {
        PrimKind::numbered(self.0 >> KIND_SHIFT)
    }

    #[inline]
    pub fn index(self) -> usize {
        (self.0 & ((1 << KIND_SHIFT) - 1)) as usize
    }

    /// The reference an instance's hit carries in `LocalHit::inner`.
    #[inline]
    pub fn from_raw(raw: u32) -> PrimRef {
        PrimRef(raw)
    }
}

/// An object placed by an affine map whose geometry lives once, in `Geometry::protos`: rays
/// are carried into its object space and its hits back out (a two-level hierarchy; a
/// prototype holds no instances of its own).
#[derive(Clone, Debug)]
pub struct Instance {
    pub placement: Placement,
    pub proto: u32,
    /// The object (in `World::objects`) its hits belong to: the prototype's object 0 (its
    /// triangles no group covers, or the whole of it).
    pub object: u32,
    /// The objects of the prototype's objects 1..=`part_count` (a mesh's runs of materials,
    /// `groups`): `parts`, `parts + 1`, ...
    pub parts: u32,
    pub part_count: u32,
    pub bounds: Aabb,
}

impl Instance {
    /// The scene object of the prototype's object `local`.
    #[inline]
    pub fn object_of(&self, local: u32) -> u32 {
        if local == 0 {
            self.object
        } else {
            self.parts + local - 1
        }
    }

    /// Every scene object its hits can belong to.
    pub fn objects(&self) -> impl Iterator<Item = u32> + '_ {
        std::iter::once(self.object).chain(self.parts..self.parts + self.part_count)
    }
}

/// A closest hit: the primitive and what its intersector reported.
#[derive(Clone, Copy, Debug)]
pub struct Hit {
    pub prim: PrimRef,
    pub local: LocalHit,
}

impl Geometry {
    pub fn bounds(&self, p: PrimRef) -> Aabb {
        shape_kinds!(match_kind! { self, p, |s, _o| Shape::bounds(s),
            PrimKind::Plane => Aabb::new(DVec3::NEG_INFINITY, DVec3::INFINITY),
            PrimKind::Instance => self.instances[p.index()].bounds,
            PrimKind::Triangle => Aabb::from_points(self.tri_vertices(p.index())),
        })
    }

    #[inline]
    pub fn intersect(&self, p: PrimRef, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        shape_kinds!(
            match_kind! { self, p, |s, _o| Shape::intersect(s, ray, t_max),
                PrimKind::Triangle => {
                    let [a, b, c] = self.tri_vertices(p.index());
                    intersect_triangle(ray, a, b, c, t_max)
                }
                PrimKind::Plane => self.planes[p.index()].0.intersect(ray, t_max),
                PrimKind::Instance => self.intersect_instance(p.index(), ray, t_max),
            }
        )
    }

    /// The nearest hit inside instance `i`: the ray carried into its object space (with a
    /// unit direction, so distances scale by k there), the hit's t carried back.
    pub(super) fn intersect_instance(&self, i: usize, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let inst = &self.instances[i];
        let (r, k) = inst.placement.object_ray(ray);
        let h = self.protos[inst.proto as usize].closest(&r, t_max * k)?;
        let t = Placement::t_to_world(h.local.t, k, t_max)?;
        Some(LocalHit {
            t,
            inner: h.prim.0,
            ..h.local
        })
    }

    /// The object a primitive belongs to.
    #[inline]
    pub fn object(&self, p: PrimRef) -> u32 {
        shape_kinds!(match_kind! { self, p, |_s, o| *o,
            PrimKind::Triangle => self.tri_info[p.index()].object,
            PrimKind::Plane => self.planes[p.index()].1,
            PrimKind::Instance => self.instances[p.index()].object,
        })
    }

    pub fn surface(&self, ray: &Ray, hit: &Hit) -> Surface {
        let (p, h) = (hit.prim, &hit.local);
        shape_kinds!(match_kind! { self, p, |s, _o| Shape::surface(s, ray, h),
            PrimKind::Instance => self.instance_surface(p.index(), ray, h),
            PrimKind::Plane => self.planes[p.index()].0.surface(ray, h.t),
            PrimKind::Triangle => {
                let i = p.index();
                let v = self.tri_vertices(i);
                triangle_surface(v, h.uv, self.vertex_normals(i), self.tri_info[i].flipped())
            }
        })
    }

    /// `surface` of a hit inside instance `i`: the prototype's surface carried out (out of
    /// line: the other kinds' arms stay small enough to inline).
    #[inline(never)]
    pub(super) fn instance_surface(&self, i: usize, ray: &Ray, h: &LocalHit) -> Surface {
        let inst = &self.instances[i];
        let proto = &self.protos[inst.proto as usize];
        let (r, k) = inst.placement.object_ray(ray);
        let t = Placement::object_t(h.t, k);
        let inner = PrimRef(h.inner);
        let smooth = (inner.kind() == PrimKind::Triangle)
            .then(|| proto.vertex_normals(inner.index()))
            .flatten();
        match smooth {
            // A smooth mesh placed: each vertex normal carried out by the inverse
            // transpose and made unit, then interpolated, as the same mesh placed by
            // moving its vertices is shaded (the contract's "Placed objects"); the
            // interpolated object-space normal carried out would differ under a
            // placement that is not a similarity.
            Some(nv) => {
                let s = proto.flat_triangle_surface(inner.index(), h.uv);
                let w = surface_to_world(&inst.placement, s, &r, t);
                let nv = nv.map(|n| inst.placement.normal_to_world(n));
                let (n, ns) = smooth_normals(w.n, nv, h.uv);
                Surface { n, ns, ..w }
            }
            None => {
                let inner = Hit {
                    prim: inner,
                    local: LocalHit { t, ..*h },
                };
                surface_to_world(&inst.placement, proto.surface(&r, &inner), &r, t)
            }
        }
    }

    /// The scene object a hit belongs to: for a hit inside an instance, the object of the
    /// prototype's part it hit (a mesh's runs of materials are objects of their own).
    #[inline(always)]
    pub fn hit_object(&self, hit: &Hit) -> u32 {
        if hit.prim.kind() == PrimKind::Instance {
            self.instance_object(hit)
        } else {
            self.object(hit.prim)
        }
    }

    #[inline(never)]
    pub(super) fn instance_object(&self, hit: &Hit) -> u32 {
        let inst = &self.instances[hit.prim.index()];
        if inst.part_count == 0 {
            return inst.object;
        }
        let proto = &self.protos[inst.proto as usize];
        inst.object_of(proto.object(PrimRef(hit.local.inner)))
    }

    /// Whether any hit of primitive `p` belongs to one object: what a feeler met there is
    /// then known from the primitive alone (an instance of a mesh with runs of materials is
    /// several objects).
    #[inline]
    pub fn one_object(&self, p: PrimRef) -> bool {
        p.kind() != PrimKind::Instance || self.instances[p.index()].part_count == 0
    }

    /// For instance `p` of several objects (a mesh's runs of materials), each hit inside it
    /// on the segment (0, t_max), with the scene object it belongs to, until `visit` says stop
    /// (then `Visit::Stop`).
    #[inline(never)]
    pub fn each_part_hit(
        &self,
        p: PrimRef,
        ray: &Ray,
        t_max: f64,
        mut visit: impl FnMut(u32, f64) -> Visit,
    ) -> Visit {
        let inst = &self.instances[p.index()];
        let proto = &self.protos[inst.proto as usize];
        let (r, k) = inst.placement.object_ray(ray);
        // A prototype holds no instances: its primitives answer for themselves.
        let stopped = proto.each_hit(&r, t_max * k, |q, t| {
            match Placement::t_to_world(t, k, t_max) {
                Some(t) => visit(inst.object_of(proto.object(q)), t),
                None => Visit::Continue,
            }
        });
        if stopped {
            Visit::Stop
        } else {
            Visit::Continue
        }
    }
}
