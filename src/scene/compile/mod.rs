//! Description → compiled `World`. The only place user input is checked: every rule of the
//! contract is enforced here with the JSON path of the offending value, so the tracer can
//! trust what it is given. `compile` is the recipe; each step has a file of its own.

use super::desc::*;
use super::error::{MAX_ERRORS, SceneError};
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
    // Each section is checked, and a fault in one does not hide those of the others: the
    // error reports them all (`SceneError::also`).
    let camera = camera(&desc.camera, limits);
    // render.wavelengths only matters with a spectral material: without one, its default
    // passes whatever the limit (a server allowing fewer would otherwise refuse every scene
    // that never mentions it); any other value meets the limit as the schema states it.
    let spectral = desc
        .materials
        .values()
        .any(|m| matches!(m.ior, IorDesc::Spectral(_)));
    let settings = settings(&desc.render, limits, spectral);
    let background = radiance(&"background", desc.background);
    let ambient = radiance(&"ambient", desc.ambient);
    let lights = lights(&desc.lights, limits);
    let materials = Materials::of(&desc.materials);
    let sizes = sizes(desc, limits);
    // Placing is the bulk of the work: only for a scene within its size limits. With a bad
    // material its objects are still checked, their material names resolved by name alone.
    let names: HashMap<&str, u32>;
    let by_name = match &materials {
        Ok(m) => &m.by_name,
        Err(_) => {
            names = desc.materials.keys().map(|k| (k.as_str(), 0)).collect();
            &names
        }
    };
    let placed = sizes
        .as_ref()
        .ok()
        .map(|()| Placer::place(desc, limits, by_name));
    let errors = [
        camera.as_ref().err(),
        settings.as_ref().err(),
        background.as_ref().err(),
        ambient.as_ref().err(),
        lights.as_ref().err(),
        materials.as_ref().err(),
        sizes.as_ref().err(),
        placed.as_ref().and_then(|p| p.as_ref().err()),
    ];
    if let Some(e) = SceneError::gathered(errors.into_iter().flatten().cloned()) {
        return Err(e);
    }
    let (camera, settings, background, ambient, lights, materials) = (
        camera?,
        settings?,
        background?,
        ambient?,
        lights?,
        materials?,
    );
    let Some(placed) = placed else {
        return Err(SceneError::invalid(
            "",
            "the scene's objects were not placed",
        ));
    };
    let (objects, placements, geometry) = placed?;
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
        ambient_colours: Default::default(),
    };
    world.features = features(&world);
    world.ambient_colours = world.ambient_colours_of();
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
