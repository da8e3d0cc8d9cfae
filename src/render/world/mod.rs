//! The compiled scene the tracer runs on: plain data, already validated, with unit normals,
//! material indices and precomputed constants. Built only by `scene::compile`.

use crate::accel::{PACKET, Visit, WideBvh};
use crate::camera::Camera;
use crate::geometry::{
    AxisBox, Cone, LocalHit, Plane, Polygon, Polyhedron, Quadric, Shape, Sphere, Surface,
    intersect_triangle, surface_to_world, triangle_surface,
};
use crate::material::Material;
use crate::math::cone::{self, BlockerCone, HalfAngle, tracer_slack};
use crate::math::{Aabb, DVec3, Placement, Ray, Rgb, SamplePattern};

mod analysis;
mod features;
mod geometry;
mod mesh;
mod prims;
mod query;
mod settings;
#[cfg(test)]
mod tests;

pub use analysis::features;
pub use features::Features;
pub use geometry::Geometry;
pub use mesh::{SmoothMesh, Tri, TriInfo};
pub use prims::{Hit, Instance, MAX_PRIMS_PER_KIND, PrimKind, PrimRef};
pub use settings::{Adaptive, Light, LightKind, Settings};

// The parts see one another through this module, as the one file they were.
use mesh::*;
use prims::{KINDS, shape_kinds};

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
    /// Per object, its material's ambient term of its colour, Ka·colour·ambient
    /// (`World::ambient_colours_of`): the whole colour of a hit in an unlit scene
    /// (`Features::unlit`) where no vertex colour varies it, made once, not per hit.
    pub ambient_colours: AmbientColours,
}

/// `World::ambient_colours`: one colour when every object has the same (then a hit's object
/// need not be looked up), else one an object.
#[derive(Clone, Debug)]
pub enum AmbientColours {
    Uniform(Rgb),
    PerObject(Vec<Rgb>),
}

impl Default for AmbientColours {
    fn default() -> Self {
        AmbientColours::PerObject(Vec::new())
    }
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
    /// `ambient_colours`: for each object, the `ambient_term` of its material's colour.
    pub fn ambient_colours_of(&self) -> AmbientColours {
        let each: Vec<Rgb> = self
            .objects
            .iter()
            .map(|o| {
                let mat = &self.materials[o.material as usize];
                self.ambient_term(mat.color, mat)
            })
            .collect();
        // One colour only where all have the very same bits (−0 and +0 are equal numbers,
        // not the same colour to write).
        let bits = |c: &Rgb| c.0.map(f64::to_bits);
        match each.first() {
            Some(&c) if each.iter().all(|e| bits(e) == bits(&c)) => AmbientColours::Uniform(c),
            _ => AmbientColours::PerObject(each),
        }
    }

    /// The `ambient_colours` entry of the object `hit` is on.
    #[inline(always)]
    pub fn ambient_colour(&self, hit: &Hit) -> Rgb {
        match &self.ambient_colours {
            AmbientColours::Uniform(c) => *c,
            AmbientColours::PerObject(each) => each[self.geometry.hit_object(hit) as usize],
        }
    }

    /// The ambient term of a local colour, Ka·base·ambient (the whole local term where no
    /// light reaches: `Features::unlit`).
    #[inline(always)]
    pub fn ambient_term(&self, base: Rgb, mat: &Material) -> Rgb {
        base * self.ambient * mat.ambient
    }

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
    /// The vertex colour at a hit on primitive `prim` (`inner`: the primitive inside an
    /// instance) at barycentrics `uv`, where it is a triangle of a mesh with colours.
    #[inline(never)]
    pub fn vertex_color(&self, prim: PrimRef, inner: u32, uv: [f64; 2]) -> Option<Rgb> {
        let g = &self.geometry;
        match prim.kind() {
            PrimKind::Triangle => g.vertex_color(prim.index(), uv),
            PrimKind::Instance => {
                let inner = PrimRef(inner);
                let proto = &g.protos[g.instances[prim.index()].proto as usize];
                (inner.kind() == PrimKind::Triangle)
                    .then(|| proto.vertex_color(inner.index(), uv))
                    .flatten()
            }
            _ => None,
        }
    }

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
