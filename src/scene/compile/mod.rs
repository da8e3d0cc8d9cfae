//! Description → compiled `World`. The only place user input is checked: every rule of the
//! contract is enforced here with the JSON path of the offending value, so the tracer can
//! trust what it is given. `compile` is the recipe; each step has a file of its own.

use super::desc::*;
use super::error::SceneError;
use super::limits::Limits;
use super::rules::*;
use super::transform::transform;
use crate::camera::Camera;
use crate::material::{Checker, Dispersion, Ior, Material};
use crate::math::{Aabb, Placement, SamplePattern};
use crate::render::world::{
    Adaptive, Geometry, Instance, Light, LightKind, ObjectInfo, Settings, World, features,
};
use glam::DAffine3;
use std::collections::{HashMap, HashSet};
use std::fmt::Display;

mod camera;
mod instances;
mod lights;
mod materials;
mod objects;
mod placing;
mod settings;

use camera::*;
use instances::*;
use lights::*;
use materials::*;
use objects::{Parts, encloses, object};
use placing::*;
use settings::*;

pub use objects::{MAX_POLYHEDRON_PLANES, zero_area_polygon, zero_area_triangle};

pub fn compile(desc: &SceneDesc, limits: &Limits) -> R<World> {
    let camera = camera(&desc.camera, limits)?;
    // render.wavelengths only matters with a spectral material: without one, its default
    // passes whatever the limit (a server allowing fewer would otherwise refuse every scene
    // that never mentions it); any other value meets the limit as the schema states it.
    let spectral = desc
        .materials
        .values()
        .any(|m| matches!(m.ior, IorDesc::Spectral(_)));
    let settings = settings(&desc.render, limits, spectral)?;
    let background = radiance(&"background", desc.background)?;
    let ambient = radiance(&"ambient", desc.ambient)?;
    let lights = lights(&desc.lights, limits)?;
    let materials = Materials::of(&desc.materials)?;
    sizes(desc, limits)?;
    let (objects, placements, geometry) = Placer::place(desc, limits, &materials.by_name)?;
    let mut world = World {
        camera,
        settings,
        background,
        ambient,
        lights,
        materials: materials.list,
        material_names: materials.names,
        objects,
        placements,
        geometry,
        features: Default::default(),
    };
    world.features = features(&world);
    Ok(world)
}

/// The scene's object and triangle counts within the limits.
fn sizes(desc: &SceneDesc, limits: &Limits) -> R<()> {
    if desc.objects.len() > limits.max_objects {
        return Err(SceneError::limit(
            "objects",
            format!(
                "at most {} objects are allowed (got {})",
                limits.max_objects,
                desc.objects.len()
            ),
        ));
    }
    let triangles: usize = desc
        .objects
        .iter()
        .map(|o| match o {
            ObjectDesc::Mesh(m) => m.triangles.len(),
            ObjectDesc::Triangle(_) => 1,
            _ => 0,
        })
        .sum();
    if triangles > limits.max_triangles {
        return Err(SceneError::limit(
            "objects",
            format!(
                "at most {} triangles are allowed in all (got {triangles})",
                limits.max_triangles
            ),
        ));
    }
    Ok(())
}

pub(super) fn sorted(mut v: Vec<&str>) -> String {
    v.sort();
    v.join(", ")
}
