//! The compiled scene the tracer runs on: plain data, already validated, with unit normals,
//! material indices and precomputed constants. Built only by `scene::compile`.

use crate::accel::{PACKET, Visit, WideBvh};
use crate::camera::Camera;
use crate::geometry::{
    AxisBox, Cone, LocalHit, Plane, Polygon, Polyhedron, Quadric, Sphere, Surface,
    intersect_triangle, surface_to_world, triangle_surface,
};
use crate::material::Material;
use crate::math::cone::{self, BlockerCone, HalfAngle, tracer_slack};
use crate::math::{Aabb, DVec3, Placement, Ray, Rgb, SamplePattern};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub max_depth: u32,
    pub min_weight: f64,
    pub samples: SamplePattern,
    pub seed: u64,
    /// Wavelengths per sample where a spectral material splits a refracted ray.
    pub wavelengths: u32,
    /// Most rays the render may cast (the scene's and the limits' budget, the lower).
    pub max_rays: u64,
    /// Contrast-driven refinement instead of uniform sampling.
    pub adaptive: Option<Adaptive>,
}

/// Adaptive supersampling (see `render::adaptive`): pixels whose corner samples differ by more
/// than `threshold` (largest sRGB channel difference), and their neighbours, are supersampled
/// along a progressive sequence, up to `max_samples` samples; pixels whose corners differ by
/// more than a quarter of it are checked first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Adaptive {
    pub threshold: f64,
    pub max_samples: u32,
}

#[derive(Clone, Copy, Debug)]
pub enum LightKind {
    Point {
        position: DVec3,
    },
    /// `to_light` is the unit vector against the light's travel; a ray that misses everything
    /// sees the light when its direction is within the disc: dir·to_light >= cos_radius.
    Directional {
        to_light: DVec3,
        cos_radius: f64,
    },
}

#[derive(Clone, Copy, Debug)]
pub struct Light {
    pub kind: LightKind,
    pub color: Rgb,
}

#[derive(Clone, Debug)]
pub struct ObjectInfo {
    /// What the ray tree calls it: the index in the scene's `objects` (for an instance, of
    /// the object it copies) and, for an instance, its index in `instances`.
    pub index: u32,
    pub instance: Option<u32>,
    pub name: Option<String>,
    pub material: u32,
    /// Meshes report the triangle index of a hit.
    pub is_mesh: bool,
    /// It bounds a volume (see `scene::compile`): a ray refracted into it is inside its
    /// medium until it leaves. A thin surface only bends the ray: its medium is not entered.
    pub encloses: bool,
    /// Where its geometry was moved into scene space when it was built (a placed mesh,
    /// polygon, triangle or plane): its placement in `World::placements`, to carry a hit
    /// back into the object's own space for its texture. None where the geometry is stored
    /// in scene space as written, or in its own space (instances, placed solids: their hits
    /// carry their own-space point).
    pub placement: Option<u32>,
    /// The object a shadow feeler's transmittance counts it as: the first internal object
    /// with the same scene object, instance and material (the contract counts each
    /// (object, material) pair a feeler crosses once, however a mesh's runs are stored).
    pub tally: u32,
}

/// What the scene uses, so the tracer can skip what it does not need.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Features {
    /// Some object lets light through: otherwise a shadow feeler's first hit decides.
    /// (Reflection, refraction, dispersion and textures are skipped per material, where the
    /// tracer already looks; only what needs a scene-wide answer is recorded here.)
    pub transmissive: bool,
    /// Some directional light has a disc a missing ray can see.
    pub visible_lights: bool,
    /// Some material's index is a function of wavelength: samples draw their wavelengths.
    pub spectral: bool,
    /// Per object, a bit per light (lights 0..64) that nothing in the scene can shadow
    /// from that object's surface: those shadow feelers are known unoccluded without casting.
    pub unshadowed: Vec<u64>,
    /// Per object and point light (`object × lights + light`, lights 0..64), where every
    /// object that may shadow that object's surface from that light is bounded: the range of
    /// `cones` around them. A feeler outside them all meets nothing (`clear_by_cones`).
    pub cone_lists: Vec<Option<(u32, u32)>>,
    pub cones: Vec<BlockerCone>,
    /// The scene's light count, the stride of `cone_lists`.
    pub lights: usize,
    /// Some object is placed (a transform or an instance): textures may be read elsewhere
    /// than at the scene point.
    pub placed: bool,
}

impl Features {
    /// Everything on: the general path, which the specialised ones must equal bit for bit.
    pub fn general(objects: usize) -> Self {
        Features {
            transmissive: true,
            visible_lights: true,
            spectral: true,
            unshadowed: vec![0; objects],
            cone_lists: Vec::new(),
            cones: Vec::new(),
            lights: 0,
            placed: true,
        }
    }

    /// Whether the shadow feeler along `dir` (stopping at `t_max`) from the outside of
    /// `object`'s surface to point light `light` is known to meet nothing: it lies outside the
    /// cone of every object that could block it (see `BlockerCone`).
    #[inline]
    pub fn clear_by_cones(&self, object: u32, light: usize, dir: DVec3, t_max: f64) -> bool {
        // One test for scenes without cones (most large ones), before the lookup.
        if self.cones.is_empty() || light >= self.lights {
            return false;
        }
        let Some(&Some((first, n))) = self.cone_lists.get(object as usize * self.lights + light)
        else {
            return false;
        };
        self.cones[first as usize..(first + n) as usize]
            .iter()
            .all(|c| c.clears(dir, t_max))
    }

    #[inline]
    pub fn unshadowed(&self, object: u32, light: usize) -> bool {
        light < 64
            && self
                .unshadowed
                .get(object as usize)
                .is_some_and(|m| m >> light & 1 == 1)
    }
}

/// A triangle of a mesh: vertex indices into `Geometry::positions`, in a canonical order
/// (see `Tri::new`), so that a triangle's hits and normal do not depend on how it was wound.
/// `Geometry` keeps the vertex indices (all an intersection test reads) apart from the rest.
#[derive(Clone, Copy, Debug)]
pub struct Tri {
    pub v: [u32; 3],
    pub info: TriInfo,
}

/// What a triangle's hit needs beyond its vertices.
#[derive(Clone, Copy, Debug)]
pub struct TriInfo {
    pub object: u32,
    /// Index within its mesh (the ray tree's `primitive`) in the low 31 bits; the top bit
    /// says the outward normal is the reverse of `v`'s right-hand normal.
    index_and_flip: u32,
}

const FLIP_BIT: u32 = 1 << 31;

impl Tri {
    /// The triangle `v` (indices into `positions`), number `index` of its mesh, stored with
    /// its vertices sorted by position: its two windings, and the three rotations of each,
    /// become the same three vertices in the same order (so the intersector computes the
    /// very same sums), the winding kept as a flip of the normal.
    pub fn new(v: [u32; 3], positions: &[DVec3], object: u32, index: u32) -> Tri {
        let before = |a: u32, b: u32| {
            let (pa, pb) = (positions[a as usize], positions[b as usize]);
            pa.x.total_cmp(&pb.x)
                .then(pa.y.total_cmp(&pb.y))
                .then(pa.z.total_cmp(&pb.z))
                .then(a.cmp(&b))
                .is_gt()
        };
        let mut s = v;
        let mut odd = false;
        for (i, j) in [(0, 1), (1, 2), (0, 1)] {
            if before(s[i], s[j]) {
                s.swap(i, j);
                odd = !odd;
            }
        }
        debug_assert!(index < FLIP_BIT);
        Tri {
            v: s,
            info: TriInfo {
                object,
                index_and_flip: index | if odd { FLIP_BIT } else { 0 },
            },
        }
    }
    /// The same triangle wound the other way.
    pub fn reversed(mut self) -> Tri {
        self.info.index_and_flip ^= FLIP_BIT;
        self
    }
}

impl TriInfo {
    /// Index within its mesh.
    #[inline]
    pub fn index(&self) -> u32 {
        self.index_and_flip & !FLIP_BIT
    }
    /// Whether the outward (wound) normal is −(v1 − v0) × (v2 − v0).
    #[inline]
    pub fn flipped(&self) -> bool {
        self.index_and_flip & FLIP_BIT != 0
    }
}

/// Where a smooth mesh's normals are: vertex k's normal is `normals[k − vertex_base + normal_base]`.
#[derive(Clone, Copy, Debug)]
pub struct SmoothMesh {
    pub vertex_base: u32,
    pub normal_base: u32,
}

/// Kinds of bounded primitive, packed into the top bits of a `PrimRef`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum PrimKind {
    Sphere = 0,
    Quadric = 1,
    Polyhedron = 2,
    Box = 3,
    Polygon = 4,
    Triangle = 5,
    Plane = 6,
    /// A placed copy of a prototype's geometry (see `Instance`).
    Instance = 7,
    Cone = 8,
}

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
pub struct PrimRef(u32);

const KIND_SHIFT: u32 = 28;
pub const MAX_PRIMS_PER_KIND: usize = 1 << KIND_SHIFT;

impl PrimRef {
    pub fn new(kind: PrimKind, index: usize) -> Self {
        debug_assert!(index < MAX_PRIMS_PER_KIND);
        PrimRef(((kind as u32) << KIND_SHIFT) | index as u32)
    }
    #[inline]
    pub fn kind(self) -> PrimKind {
        match self.0 >> KIND_SHIFT {
            0 => PrimKind::Sphere,
            1 => PrimKind::Quadric,
            2 => PrimKind::Polyhedron,
            3 => PrimKind::Box,
            4 => PrimKind::Polygon,
            5 => PrimKind::Triangle,
            6 => PrimKind::Plane,
            7 => PrimKind::Instance,
            _ => PrimKind::Cone,
        }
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

/// The directions of a packet of rays from one origin (camera rays), as a cone around their
/// mean: what a sphere outside it cannot meet.
struct RayCone {
    origin: DVec3,
    axis: DVec3,
    half: HalfAngle,
    /// |origin|, for the rounding the rays carry.
    reach: f64,
}

impl RayCone {
    /// None unless every ray starts at the very same point.
    fn of(rays: &[Ray]) -> Option<Self> {
        let origin = rays.first()?.origin;
        if rays.iter().any(|r| r.origin != origin) {
            return None;
        }
        let axis = rays.iter().fold(DVec3::ZERO, |s, r| s + r.dir).normalize();
        if !axis.is_finite() {
            return None;
        }
        let cos = rays.iter().fold(1.0f64, |m, r| m.min(axis.dot(r.dir)));
        Some(RayCone {
            origin,
            axis,
            half: HalfAngle::of_cos(cos),
            reach: origin.abs().max_element(),
        })
    }

    /// Whether no ray of the cone can meet sphere `s`: the origin outside it and the cone
    /// from the origin around it apart from this one, by the rays' rounding (the sphere
    /// test's, as an angle at the sphere's distance) and the trigonometry's.
    fn clear_of(&self, s: &Sphere) -> bool {
        let v = s.center - self.origin;
        if !cone::measurable(v) {
            return false;
        }
        let d = v.length();
        let m = self.reach + s.center.abs().max_element() + s.radius;
        if !(d > s.radius + tracer_slack(m)) {
            return false;
        }
        cone::apart(
            self.axis.dot(v / d),
            self.half,
            HalfAngle::around_ball(s.radius, d),
            tracer_slack(m) / d,
        )
    }
}

/// Reorder `v` so that element i is the old `v[from[i]]` (`from` is a permutation).
fn permute<T>(v: &mut Vec<T>, from: &[usize]) {
    debug_assert_eq!(v.len(), from.len());
    let mut old: Vec<Option<T>> = std::mem::take(v).into_iter().map(Some).collect();
    // Sized once: collected from the filter, the list would start empty and grow by doubling,
    // each time into fresh memory.
    let mut out = Vec::with_capacity(from.len());
    out.extend(from.iter().filter_map(|&i| old[i].take()));
    *v = out;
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

/// No BVH slot (no tree primitive is the best hit yet).
const NO_SLOT: u32 = u32::MAX;

/// A closest hit: the primitive and what its intersector reported.
#[derive(Clone, Copy, Debug)]
pub struct Hit {
    pub prim: PrimRef,
    pub local: LocalHit,
}

/// Every primitive of the scene, by kind, with the object each belongs to; a BVH over the
/// bounded ones and a list of the unbounded planes.
#[derive(Clone, Debug, Default)]
pub struct Geometry {
    pub spheres: Vec<(Sphere, u32)>,
    pub quadrics: Vec<(Quadric, u32)>,
    pub polyhedra: Vec<(Polyhedron, u32)>,
    pub boxes: Vec<(AxisBox, u32)>,
    pub polygons: Vec<(Polygon, u32)>,
    pub planes: Vec<(Plane, u32)>,
    pub cones: Vec<(Cone, u32)>,
    /// Triangles' vertex indices, and the rest of them, index for index.
    pub tris: Vec<[u32; 3]>,
    pub tri_info: Vec<TriInfo>,
    pub positions: Vec<DVec3>,
    /// Per-vertex normals of the meshes that have them, each mesh's run contiguous.
    pub normals: Vec<DVec3>,
    /// Per object: where its normals start, for smooth-shaded meshes.
    pub smooth: Vec<Option<SmoothMesh>>,
    /// Bounded primitives in the BVH's slot order.
    pub prims: Vec<PrimRef>,
    /// Set when every bounded primitive is of this one kind: slot i is then that kind's
    /// primitive i (each kind is stored in slot order), found without reading `prims`, whose
    /// load would otherwise sit between a leaf's node and its primitive's data.
    uniform: Option<PrimKind>,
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
    /// A ray from `origin` along the unit `dir` for this geometry: with the triangle test's
    /// frame only where the geometry has triangles of its own (`Ray::without_shear`).
    #[inline(always)]
    pub fn ray(&self, origin: DVec3, dir: DVec3) -> Ray {
        if self.tris.is_empty() {
            Ray::without_shear(origin, dir)
        } else {
            Ray::new(origin, dir)
        }
    }

    pub fn set_vertex_owner(&mut self, object: u32, owner: u32) {
        let o = object as usize;
        if self.vertex_owner.len() <= o {
            let n = self.vertex_owner.len() as u32;
            self.vertex_owner.extend(n..=object);
        }
        self.vertex_owner[o] = owner;
    }

    #[inline]
    fn owner(&self, object: u32) -> usize {
        self.vertex_owner
            .get(object as usize)
            .map_or(object, |&o| o) as usize
    }

    /// Collect the bounded primitives and build the BVH over them.
    pub fn finish(&mut self) {
        let mut prims = Vec::new();
        let kinds: [(PrimKind, usize); 8] = [
            (PrimKind::Sphere, self.spheres.len()),
            (PrimKind::Quadric, self.quadrics.len()),
            (PrimKind::Polyhedron, self.polyhedra.len()),
            (PrimKind::Box, self.boxes.len()),
            (PrimKind::Polygon, self.polygons.len()),
            (PrimKind::Triangle, self.tris.len()),
            (PrimKind::Instance, self.instances.len()),
            (PrimKind::Cone, self.cones.len()),
        ];
        for (k, n) in kinds {
            prims.extend((0..n).map(|i| PrimRef::new(k, i)));
        }
        let bounds: Vec<Aabb> = prims.iter().map(|&p| self.bounds(p)).collect();
        let (bvh, order) = WideBvh::build_weighted(&bounds, |i| prims[i].kind().leaf_weight());
        self.bvh = bvh;
        // Each kind's primitives stored in slot order: a leaf's primitives, and the next
        // leaf's, are then neighbours in memory (a mesh's vertices too, see `renumber`).
        let mut moved: [Vec<usize>; 9] = Default::default();
        self.prims = order
            .iter()
            .map(|&i| {
                let p = prims[i as usize];
                let list = &mut moved[p.kind() as usize];
                list.push(p.index());
                PrimRef::new(p.kind(), list.len() - 1)
            })
            .collect();
        permute(&mut self.spheres, &moved[PrimKind::Sphere as usize]);
        permute(&mut self.quadrics, &moved[PrimKind::Quadric as usize]);
        permute(&mut self.polyhedra, &moved[PrimKind::Polyhedron as usize]);
        permute(&mut self.boxes, &moved[PrimKind::Box as usize]);
        permute(&mut self.polygons, &moved[PrimKind::Polygon as usize]);
        permute(&mut self.tris, &moved[PrimKind::Triangle as usize]);
        permute(&mut self.tri_info, &moved[PrimKind::Triangle as usize]);
        permute(&mut self.instances, &moved[PrimKind::Instance as usize]);
        permute(&mut self.cones, &moved[PrimKind::Cone as usize]);
        self.renumber_vertices();
        self.uniform = match self.prims.first() {
            Some(p) if self.prims.iter().all(|q| q.kind() == p.kind()) => Some(p.kind()),
            _ => None,
        };
        self.use_bvh = true;
    }

    /// The primitive in slot `slot`.
    #[inline(always)]
    fn slot_prim(&self, slot: u32) -> PrimRef {
        match self.uniform {
            Some(k) => PrimRef::new(k, slot as usize),
            None => self.prims[slot as usize],
        }
    }

    /// Number each mesh's vertices in the order its triangles (now in slot order) first use
    /// them, within the mesh's own range of `positions` (and of `normals`, for a smooth one):
    /// the vertices a leaf's triangles read, and the next leaves', are then neighbours.
    fn renumber_vertices(&mut self) {
        let n = self.positions.len();
        if n == 0 {
            return;
        }
        // Each object's range of vertex indices.
        let objects = self
            .tri_info
            .iter()
            .map(|t| self.owner(t.object) + 1)
            .max()
            .unwrap_or(0);
        let mut range = vec![(u32::MAX, 0u32); objects];
        for (v, t) in self.tris.iter().zip(&self.tri_info) {
            let r = &mut range[self.owner(t.object)];
            for &k in v {
                r.0 = r.0.min(k);
                r.1 = r.1.max(k);
            }
        }
        const NONE: u32 = u32::MAX;
        let mut new_of = vec![NONE; n];
        let mut next: Vec<u32> = range.iter().map(|r| r.0).collect();
        for (v, t) in self.tris.iter().zip(&self.tri_info) {
            for &k in v {
                if new_of[k as usize] == NONE {
                    let c = &mut next[self.owner(t.object)];
                    new_of[k as usize] = *c;
                    *c += 1;
                }
            }
        }
        // Vertices no triangle uses keep the rest of their mesh's range, in their order.
        for (o, &(lo, hi)) in range.iter().enumerate() {
            if lo == u32::MAX {
                continue;
            }
            for k in lo..=hi {
                if new_of[k as usize] == NONE {
                    new_of[k as usize] = next[o];
                    next[o] += 1;
                }
            }
        }
        for (k, v) in new_of.iter_mut().enumerate() {
            if *v == NONE {
                *v = k as u32;
            }
        }
        let mut positions = vec![DVec3::ZERO; n];
        for (k, &p) in self.positions.iter().enumerate() {
            positions[new_of[k] as usize] = p;
        }
        self.positions = positions;
        if !self.normals.is_empty() {
            let mut normals = self.normals.clone();
            for (object, m) in self.smooth.iter().enumerate() {
                let (Some(m), Some(&(lo, hi))) = (m, range.get(object)) else {
                    continue;
                };
                if lo == u32::MAX {
                    continue;
                }
                for k in lo..=hi {
                    let from = (k - m.vertex_base + m.normal_base) as usize;
                    let to = (new_of[k as usize] - m.vertex_base + m.normal_base) as usize;
                    normals[to] = self.normals[from];
                }
            }
            self.normals = normals;
        }
        for v in &mut self.tris {
            *v = v.map(|k| new_of[k as usize]);
        }
    }

    pub fn bounds(&self, p: PrimRef) -> Aabb {
        let i = p.index();
        match p.kind() {
            PrimKind::Sphere => self.spheres[i].0.bounds(),
            PrimKind::Quadric => self.quadrics[i].0.bounds,
            PrimKind::Polyhedron => self.polyhedra[i].0.bounds,
            PrimKind::Box => self.boxes[i].0.bounds,
            PrimKind::Polygon => self.polygons[i].0.bounds,
            PrimKind::Plane => Aabb::new(DVec3::NEG_INFINITY, DVec3::INFINITY),
            PrimKind::Instance => self.instances[i].bounds,
            PrimKind::Cone => self.cones[i].0.bounds,
            PrimKind::Triangle => {
                let v = self.tri_vertices(i);
                Aabb::from_points(v)
            }
        }
    }

    /// Asks ahead for the data of the leaf whose first slot is `first`, in a tree of
    /// triangles alone: its triangles' vertex indices.
    #[inline(always)]
    fn touch(&self, first: u32) {
        if self.uniform == Some(PrimKind::Triangle)
            && let Some(t) = self.tris.get(first as usize)
        {
            crate::accel::prefetch(t);
        }
    }

    #[inline]
    pub fn tri_vertices(&self, i: usize) -> [DVec3; 3] {
        self.tris[i].map(|k| self.positions[k as usize])
    }

    #[inline]
    pub fn intersect(&self, p: PrimRef, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let i = p.index();
        match p.kind() {
            PrimKind::Sphere => self.spheres[i].0.intersect(ray, t_max),
            PrimKind::Quadric => self.quadrics[i].0.intersect(ray, t_max),
            PrimKind::Polyhedron => self.polyhedra[i].0.intersect(ray, t_max),
            PrimKind::Box => self.boxes[i].0.intersect(ray, t_max),
            PrimKind::Polygon => self.polygons[i].0.intersect(ray, t_max),
            PrimKind::Triangle => {
                let [a, b, c] = self.tri_vertices(i);
                intersect_triangle(ray, a, b, c, t_max)
            }
            PrimKind::Plane => self.planes[i].0.intersect(ray, t_max),
            PrimKind::Instance => self.intersect_instance(i, ray, t_max),
            PrimKind::Cone => self.cones[i].0.intersect(ray, t_max),
        }
    }

    /// The nearest hit inside instance `i`: the ray carried into its object space (with a
    /// unit direction, so distances scale by k there), the hit's t carried back.
    fn intersect_instance(&self, i: usize, ray: &Ray, t_max: f64) -> Option<LocalHit> {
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
        let i = p.index();
        match p.kind() {
            PrimKind::Sphere => self.spheres[i].1,
            PrimKind::Quadric => self.quadrics[i].1,
            PrimKind::Polyhedron => self.polyhedra[i].1,
            PrimKind::Box => self.boxes[i].1,
            PrimKind::Polygon => self.polygons[i].1,
            PrimKind::Triangle => self.tri_info[i].object,
            PrimKind::Plane => self.planes[i].1,
            PrimKind::Instance => self.instances[i].object,
            PrimKind::Cone => self.cones[i].1,
        }
    }

    /// The triangle's index within its mesh, for triangle primitives (and instances of them).
    pub fn mesh_triangle(&self, hit: &Hit) -> Option<u32> {
        match hit.prim.kind() {
            PrimKind::Triangle => Some(self.tri_info[hit.prim.index()].index()),
            PrimKind::Instance => {
                let proto = &self.protos[self.instances[hit.prim.index()].proto as usize];
                let inner = PrimRef(hit.local.inner);
                (inner.kind() == PrimKind::Triangle).then(|| proto.tri_info[inner.index()].index())
            }
            _ => None,
        }
    }

    /// Nearest hit with 0 < t < t_max over the whole database. Among hits at the very same
    /// distance the first plane wins, then the primitive of the lowest BVH slot (`take`), so
    /// the answer does not depend on the order the tree is walked in: `closest_packet` and
    /// the reference path without the tree find the same hit.
    #[inline]
    pub fn closest(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let mut best = self.closest_plane(ray, t_max);
        let mut t_best = best.map_or(t_max, |h| h.local.t);
        let mut slot_best = NO_SLOT;
        if self.use_bvh {
            self.bvh.closest_touching(
                ray,
                t_best,
                |slot, tm| self.take(ray, slot, tm, &mut best, &mut slot_best),
                |first| self.touch(first),
            );
        } else {
            for slot in 0..self.prims.len() as u32 {
                if let Some(t) = self.take(ray, slot, t_best, &mut best, &mut slot_best) {
                    t_best = t;
                }
            }
        }
        best
    }

    /// `closest` for each of up to `PACKET` rays (coherent ones: camera rays of a tile), the
    /// tree walked once for all of them: `out[k]` is exactly `closest(&rays[k], ∞)`.
    pub fn closest_packet(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        let n = rays.len().min(out.len()).min(PACKET);
        if !self.use_bvh {
            for k in 0..n {
                out[k] = self.closest(&rays[k], f64::INFINITY);
            }
            return;
        }
        let mut t_best = [f64::INFINITY; PACKET];
        let mut slot_best = [NO_SLOT; PACKET];
        for k in 0..n {
            out[k] = self.closest_plane(&rays[k], f64::INFINITY);
            t_best[k] = out[k].map_or(f64::INFINITY, |h| h.local.t);
        }
        if let Some(slots) = self.bvh.root_leaf() {
            return self.closest_packet_one_leaf(slots, rays, &mut t_best, out, &mut slot_best);
        }
        self.bvh
            .closest_packet(&rays[..n], &mut t_best[..n], |k, slot, tm| {
                self.take(&rays[k], slot, tm, &mut out[k], &mut slot_best[k])
            });
    }

    /// `closest_packet`'s rays in a tree of one leaf of `slots` primitives (a scene of a few
    /// objects), their plane hits found: out of line, so that the tree walk's code is laid out
    /// as it was without it.
    #[inline(never)]
    fn closest_packet_one_leaf(
        &self,
        slots: u32,
        rays: &[Ray],
        t_best: &mut [f64; PACKET],
        out: &mut [Option<Hit>],
        slot_best: &mut [u32; PACKET],
    ) {
        let n = rays.len().min(out.len()).min(PACKET);
        // A tree of one leaf (a scene of a few objects): each ray is handed every slot in
        // order, as `closest` hands them, but a sphere the packet's cone of directions
        // passes clear of is skipped for all its rays (its test would refuse each).
        let cone = (!self.spheres.is_empty())
            .then(|| RayCone::of(&rays[..n]))
            .flatten();
        let entering: [bool; PACKET] =
            std::array::from_fn(|k| k < n && self.bvh.enters_root(&rays[k], t_best[k]));
        for slot in 0..slots {
            let p = self.slot_prim(slot);
            if let (Some(cone), PrimKind::Sphere) = (&cone, p.kind())
                && cone.clear_of(&self.spheres[p.index()].0)
            {
                continue;
            }
            for k in (0..n).filter(|&k| entering[k]) {
                let found = self.take(&rays[k], slot, t_best[k], &mut out[k], &mut slot_best[k]);
                if let Some(t) = found {
                    t_best[k] = t;
                }
            }
        }
    }

    /// The nearest plane hit below `t_max` (the first plane of equal ones).
    #[inline]
    fn closest_plane(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let mut best = None;
        let mut t_best = t_max;
        for (i, (pl, _)) in self.planes.iter().enumerate() {
            if let Some(h) = pl.intersect(ray, t_best) {
                t_best = h.t;
                best = Some(Hit {
                    prim: PrimRef::new(PrimKind::Plane, i),
                    local: h,
                });
            }
        }
        best
    }

    /// Slot `slot`'s hit if it beats `best` (nearer than `tm`, the best distance so far; or
    /// at exactly that distance with a lower slot than the best's, a primitive of the tree):
    /// the order-free choice among ties that `closest` promises.
    #[inline(always)]
    fn take(
        &self,
        ray: &Ray,
        slot: u32,
        tm: f64,
        best: &mut Option<Hit>,
        slot_best: &mut u32,
    ) -> Option<f64> {
        let p = self.slot_prim(slot);
        let tie_possible = *slot_best != NO_SLOT;
        // Intersectors take hits strictly below their bound: the next double up admits a tie.
        let bound = if tie_possible { tm.next_up() } else { tm };
        let h = self.intersect(p, ray, bound)?;
        if h.t == tm && slot > *slot_best {
            return None;
        }
        *slot_best = slot;
        *best = Some(Hit { prim: p, local: h });
        Some(h.t)
    }

    /// Every primitive hit by the segment (0, t_max), in no particular order, until `visit`
    /// says stop. Returns true if stopped.
    #[inline]
    pub fn each_hit(
        &self,
        ray: &Ray,
        t_max: f64,
        mut visit: impl FnMut(PrimRef, f64) -> Visit,
    ) -> bool {
        for (i, (pl, _)) in self.planes.iter().enumerate() {
            if let Some(h) = pl.intersect(ray, t_max)
                && let Visit::Stop = visit(PrimRef::new(PrimKind::Plane, i), h.t)
            {
                return true;
            }
        }
        let mut test = |p: PrimRef| match self.intersect(p, ray, t_max) {
            Some(h) => visit(p, h.t),
            None => Visit::Continue,
        };
        if self.use_bvh {
            self.bvh.any_touching(
                ray,
                t_max,
                |i| test(self.slot_prim(i)),
                |first| self.touch(first),
            )
        } else {
            self.prims.iter().any(|&p| matches!(test(p), Visit::Stop))
        }
    }

    /// For each of up to `PACKET` segments (0, t_max[k]) whether some primitive meets it
    /// (bit k), and one primitive that did: `each_hit` stopped at its first hit, for many
    /// rays at once, the tree walked once for all of them.
    pub fn occluded_packet(&self, rays: &[Ray], t_max: &[f64]) -> (u64, Option<PrimRef>) {
        let n = rays.len().min(t_max.len()).min(PACKET);
        let mut blocked = 0u64;
        let mut blocker = None;
        for k in 0..n {
            for (i, (pl, _)) in self.planes.iter().enumerate() {
                if pl.intersect(&rays[k], t_max[k]).is_some() {
                    blocked |= 1 << k;
                    blocker = Some(PrimRef::new(PrimKind::Plane, i));
                    break;
                }
            }
        }
        let mut test = |k: usize, p: PrimRef| {
            let hit = self.intersect(p, &rays[k], t_max[k]).is_some();
            if hit {
                blocker = Some(p);
            }
            hit
        };
        if self.use_bvh {
            blocked = self
                .bvh
                .any_packet(&rays[..n], &t_max[..n], blocked, |k, slot| {
                    test(k, self.slot_prim(slot))
                });
        } else {
            for k in 0..n {
                if blocked >> k & 1 == 0 && self.prims.iter().any(|&p| test(k, p)) {
                    blocked |= 1 << k;
                }
            }
        }
        (blocked, blocker)
    }

    pub fn surface(&self, ray: &Ray, hit: &Hit) -> Surface {
        let i = hit.prim.index();
        let h = &hit.local;
        match hit.prim.kind() {
            PrimKind::Instance => self.instance_surface(i, ray, h),
            PrimKind::Sphere => self.spheres[i].0.surface(ray, h.t),
            PrimKind::Quadric => self.quadrics[i].0.surface(ray, h.t),
            PrimKind::Polyhedron => self.polyhedra[i].0.surface(ray, h),
            PrimKind::Box => self.boxes[i].0.surface(ray, h),
            PrimKind::Polygon => self.polygons[i].0.surface(ray, h.t),
            PrimKind::Plane => self.planes[i].0.surface(ray, h.t),
            PrimKind::Cone => self.cones[i].0.surface(ray, h.t),
            PrimKind::Triangle => {
                let v = self.tri_vertices(i);
                triangle_surface(v, h.uv, self.vertex_normals(i), self.tri_info[i].flipped())
            }
        }
    }

    /// `surface` of a hit inside instance `i`: the prototype's surface carried out (out of
    /// line: the other kinds' arms stay small enough to inline).
    #[inline(never)]
    fn instance_surface(&self, i: usize, ray: &Ray, h: &LocalHit) -> Surface {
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

    /// Triangle `i`'s vertex normals, where its mesh has them.
    #[inline(always)]
    fn vertex_normals(&self, i: usize) -> Option<[DVec3; 3]> {
        let (t, idx) = (&self.tri_info[i], self.tris[i]);
        let m = self.smooth.get(t.object as usize).copied().flatten()?;
        Some(idx.map(|k| self.normals[(k - m.vertex_base + m.normal_base) as usize]))
    }

    /// Triangle `i`'s surface at barycentrics `uv` with its geometric normal alone.
    #[inline]
    fn flat_triangle_surface(&self, i: usize, uv: [f64; 2]) -> Surface {
        triangle_surface(self.tri_vertices(i), uv, None, self.tri_info[i].flipped())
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
    fn instance_object(&self, hit: &Hit) -> u32 {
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

/// A smooth triangle's outward geometric normal `n` and shading normal from its unit vertex
/// normals `nv` at barycentrics `uv` (`triangle_surface`'s rule): the interpolated normal
/// made unit, the geometric one turned to its side; where the interpolation vanishes, the
/// geometric normal for both.
#[inline]
fn smooth_normals(n: DVec3, nv: [DVec3; 3], uv: [f64; 2]) -> (DVec3, DVec3) {
    let b0 = 1.0 - uv[0] - uv[1];
    let ns = (nv[0] * b0 + nv[1] * uv[0] + nv[2] * uv[1]).normalize_or_zero();
    if ns == DVec3::ZERO {
        (n, n)
    } else if ns.dot(n) < 0.0 {
        (-n, ns)
    } else {
        (n, ns)
    }
}

/// The compiled scene.
#[derive(Clone, Debug)]
pub struct World {
    pub camera: Camera,
    pub settings: Settings,
    pub background: Rgb,
    pub ambient: Rgb,
    pub lights: Vec<Light>,
    pub materials: Vec<Material>,
    pub material_names: Vec<String>,
    pub objects: Vec<ObjectInfo>,
    /// The placements baked into objects' geometry (`ObjectInfo::placement`).
    pub placements: Vec<Placement>,
    pub geometry: Geometry,
    pub features: Features,
}

/// The scene-space surface `surf` of an object placed by `pl`, carried back into the object's
/// own space: the point and its error box (`Placement::error_to_object`), and the normal by
/// the transpose of the forward map (the inverse of the inverse transpose that carried it
/// out), keeping the side the scene-space one says is out.
#[inline(never)]
fn own_space(pl: &Placement, surf: &Surface) -> TexturePoint {
    TexturePoint {
        p: pl.to_object.transform_point3(surf.p),
        p_err: pl.error_to_object(surf.p, surf.p_err),
        n: pl.to_world.matrix3.transpose().mul_vec3(surf.n).normalize(),
    }
}

/// Where a texture is read: a point in the object's own space (before its `transform` and
/// its instance's), the bound on its error there, and the object's outward normal there
/// (unit), against which the point is nudged inside the surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexturePoint {
    pub p: DVec3,
    pub p_err: DVec3,
    pub n: DVec3,
}

impl World {
    #[inline]
    pub fn material_of(&self, object: u32) -> &Material {
        &self.materials[self.objects[object as usize].material as usize]
    }

    pub fn triangle_count(&self) -> usize {
        self.geometry.tris.len()
    }

    /// Where the texture of `object` is read at a hit on primitive `prim` (surface `surf` in
    /// scene space): in the object's own space (the contract's "Placed objects"), so its
    /// pattern moves with it. An object stored as written reads it at the scene point.
    #[inline]
    pub fn texture_point(&self, prim: PrimRef, surf: &Surface, object: u32) -> TexturePoint {
        if prim.kind() == PrimKind::Instance {
            return own_space(&self.geometry.instances[prim.index()].placement, surf);
        }
        match self.objects[object as usize].placement {
            Some(k) => own_space(&self.placements[k as usize], surf),
            None => TexturePoint {
                p: surf.p,
                p_err: surf.p_err,
                n: surf.n,
            },
        }
    }
}

impl World {
    /// Rough heap size of the compiled scene, for the result store's memory bound.
    pub fn approx_bytes(&self) -> usize {
        use std::mem::size_of;
        self.geometry.approx_bytes()
            + self
                .objects
                .iter()
                .map(|o| size_of::<ObjectInfo>() + o.name.as_ref().map_or(0, String::len))
                .sum::<usize>()
            + 4096
    }
}

impl Geometry {
    /// Rough heap size of the primitives, their BVH and the prototypes instances share.
    pub fn approx_bytes(&self) -> usize {
        use std::mem::size_of;
        let g = self;
        g.tris.len() * (size_of::<[u32; 3]>() + size_of::<TriInfo>())
            + (g.positions.len() + g.normals.len()) * size_of::<DVec3>()
            + g.spheres.len() * size_of::<(Sphere, u32)>()
            + g.cones.len() * size_of::<(Cone, u32)>()
            + g.quadrics.len() * size_of::<(Quadric, u32)>()
            + g.polyhedra
                .iter()
                .map(|p| p.0.planes.len() * size_of::<Plane>() + 64)
                .sum::<usize>()
            + g.polygons
                .iter()
                .map(|p| p.0.vertices_2d().len() * 16 + 96)
                .sum::<usize>()
            + g.prims.len() * 4
            + g.bvh.memory_bytes()
            + g.instances.len() * size_of::<Instance>()
            + g.protos.iter().map(Geometry::approx_bytes).sum::<usize>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Sphere;

    /// Packets of rays from one point, narrow and wide, and spheres around them at scales
    /// from 1e-100 to 1e100: a sphere the packet's cone is said to pass clear of is met by
    /// none of its rays, and both verdicts come often.
    #[test]
    fn a_sphere_clear_of_a_packets_cone_is_met_by_none_of_its_rays() {
        let mut rng = crate::math::Rng::for_pixel(9, 8, 7);
        let (mut clear, mut met) = (0, 0);
        for scale in [1e-100, 1e-3, 1.0, 1e5, 1e100] {
            for i in 0..400 {
                let mut v = || DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5;
                let eye = v() * 10.0 * scale;
                let axis = v().normalize();
                let spread = [0.01, 0.1, 0.5][i % 3];
                let rays: Vec<Ray> = (0..PACKET)
                    .map(|_| Ray::new(eye, (axis + v() * spread).normalize()))
                    .collect();
                let s = Sphere {
                    center: eye + (axis + v() * 1.5).normalize() * (3.0 + v().x) * scale,
                    radius: (0.6 + v().x) * 0.5 * scale,
                };
                let Some(cone) = RayCone::of(&rays) else {
                    panic!("one origin")
                };
                let hits = rays
                    .iter()
                    .filter(|r| s.intersect(r, f64::INFINITY).is_some());
                if cone.clear_of(&s) {
                    clear += 1;
                    assert_eq!(hits.count(), 0, "{s:?} from {eye} at scale {scale}");
                } else {
                    met += (hits.count() > 0) as u32;
                }
            }
        }
        assert!(clear > 300 && met > 150, "{clear} clear, {met} met");
        // Rays from two origins make no cone.
        let two = [
            Ray::new(DVec3::ZERO, DVec3::Z),
            Ray::new(DVec3::X, DVec3::Z),
        ];
        assert!(RayCone::of(&two).is_none());
    }

    /// `n` spheres on a scattered grid (object 0), and a geometry holding them.
    fn spheres(n: usize) -> Geometry {
        let mut g = Geometry::default();
        for i in 0..n {
            let c = DVec3::new((i * 7 % 13) as f64, (i * 5 % 11) as f64, (i % 3) as f64);
            g.spheres.push((
                Sphere {
                    center: c,
                    radius: 0.4,
                },
                0,
            ));
        }
        g
    }

    /// The shortcut past `prims` holds only where every slot's primitive is the one `prims`
    /// names: in a scene of one kind it is taken, in a mixed one it must not be.
    #[test]
    fn a_slot_is_found_without_the_primitive_list_only_in_a_scene_of_one_kind() {
        let mut one = spheres(300);
        one.finish();
        assert_eq!(one.uniform, Some(PrimKind::Sphere));
        let mut mixed = spheres(300);
        mixed.positions = vec![DVec3::ZERO, DVec3::X, DVec3::Y];
        let t = Tri::new([0, 1, 2], &mixed.positions, 1, 0);
        mixed.tris.push(t.v);
        mixed.tri_info.push(t.info);
        mixed.finish();
        assert_eq!(mixed.uniform, None);
        for g in [&one, &mixed] {
            assert_eq!(g.prims.len(), g.spheres.len() + g.tris.len());
            for slot in 0..g.prims.len() as u32 {
                assert_eq!(g.slot_prim(slot), g.prims[slot as usize]);
            }
        }
    }
}
