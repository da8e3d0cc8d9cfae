//! Description → compiled `World`. The only place user input is checked: every rule of the
//! contract is enforced here with the JSON path of the offending value, so the tracer can
//! trust what it is given.

use super::desc::*;
use super::error::SceneError;
use super::limits::Limits;
use super::objects::{Parts, encloses, object};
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

/// Cameras with `up` within this angle (radians, as its sine) of the view direction are
/// refused: the image's right vector would be mostly rounding.
const CAMERA_PARALLEL_SINE: f64 = 1e-6;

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
    if desc.lights.len() > limits.max_lights {
        return Err(SceneError::limit(
            "lights",
            format!(
                "at most {} lights are allowed (got {})",
                limits.max_lights,
                desc.lights.len()
            ),
        ));
    }
    let lights = desc
        .lights
        .iter()
        .enumerate()
        .map(|(i, l)| light(&Index(&"lights", i), l))
        .collect::<R<Vec<_>>>()?;

    let mut materials = Vec::with_capacity(desc.materials.len());
    let mut material_names = Vec::with_capacity(desc.materials.len());
    let mut by_name = HashMap::new();
    for (name, m) in &desc.materials {
        let path = material_path(name);
        by_name.insert(name.as_str(), materials.len() as u32);
        materials.push(material(&path, m)?);
        material_names.push(name.clone());
    }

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

    let instanced = instanced_objects(desc, limits)?;
    let n = desc.objects.len();
    let mut geo = Geometry::default();
    // The spheres' list at its full length at once (an upper bound: some may go into a
    // prototype), not grown by doubling, each doubling a copy into fresh memory.
    let spheres = desc
        .objects
        .iter()
        .filter(|o| matches!(o, ObjectDesc::Sphere(_)));
    geo.spheres.reserve(spheres.count());
    let mut objects = Vec::with_capacity(n + desc.instances.len());
    // Internal objects past the scene's objects and instances: the runs of a mesh's triangles
    // with a material of their own (`groups`), the object's and each instance's.
    let mut parts: Vec<ObjectInfo> = Vec::new();
    // Placements baked into geometry, for textures read in the object's own space.
    let mut placements: Vec<Placement> = Vec::new();
    // Per object: its own placement, and the prototype its instances share.
    let mut own: Vec<DAffine3> = Vec::with_capacity(n);
    let mut proto_of: Vec<Option<u32>> = vec![None; n];
    let mut protos = Protos::default();
    let mut closed_of: Vec<bool> = Vec::with_capacity(n);
    for (i, o) in desc.objects.iter().enumerate() {
        let path = Index(&"objects", i);
        let Some(&mat) = by_name.get(o.material()) else {
            let known: Vec<&str> = by_name.keys().copied().collect();
            return Err(bad(
                &format!("{path}.material"),
                format!(
                    "no material named {:?} (defined: {})",
                    o.material(),
                    if known.is_empty() {
                        "none".into()
                    } else {
                        sorted(known)
                    }
                ),
            ));
        };
        let id = i as u32;
        let closed = encloses(o);
        closed_of.push(closed);
        let m = match o.transform() {
            Some(t) => transform(&Field(&path, "transform"), t)?,
            None => DAffine3::IDENTITY,
        };
        own.push(m);
        // Meshes, polygons and planes are placed by mapping their vertices (or equation):
        // exact geometry in world space, nothing per ray. The solids keep their own space and
        // are reached through a placement, and so is whatever instances share: a prototype
        // of its own, so that an instance never changes how the object it copies is stored,
        // nor so its pixels (the contract's "Placed objects").
        let bakes = matches!(
            o,
            ObjectDesc::Plane(_)
                | ObjectDesc::Polygon(_)
                | ObjectDesc::Triangle(_)
                | ObjectDesc::Mesh(_)
        );
        let plane = matches!(o, ObjectDesc::Plane(_));
        let placement = if o.transform().is_some() && !bakes {
            let proto = protos.add(&path, o, closed, &by_name, &mut geo)?;
            geo.instances
                .push(protos.instance(proto, Placement::new(m), id, 0));
            if instanced[i] {
                proto_of[i] = Some(proto);
            }
            None
        } else {
            let place = o.transform().map(|_| Placement::new(m));
            let mut ps = Parts {
                next: (n + desc.instances.len() + parts.len()) as u32,
                made: Vec::new(),
                by_name: &by_name,
                keep: true,
            };
            object(&path, o, id, closed, &mut geo, place.as_ref(), &mut ps)?;
            if instanced[i] && !plane {
                proto_of[i] = Some(protos.add(&path, o, closed, &by_name, &mut geo)?);
            }
            let placement = place.map(|p| {
                placements.push(p);
                placements.len() as u32 - 1
            });
            parts.extend(
                ps.made
                    .into_iter()
                    .map(|material| info(o, id, closed, material, placement)),
            );
            placement
        };
        objects.push(info(o, id, closed, mat, placement));
    }
    for (k, inst) in desc.instances.iter().enumerate() {
        let path = Index(&"instances", k);
        let Some(&i) = instanced.by_name.get(inst.of.as_str()) else {
            return Err(bad(&Field(&path, "of"), "no object of that name"));
        };
        let m = match &inst.transform {
            Some(t) => transform(&Field(&path, "transform"), t)?,
            None => DAffine3::IDENTITY,
        };
        let base = &desc.objects[i];
        let material = match &inst.material {
            None => objects[i].material,
            Some(name) => *by_name.get(name.as_str()).ok_or_else(|| {
                bad(
                    &Field(&path, "material"),
                    format!(
                        "no material named {name:?} (defined: {})",
                        sorted(by_name.keys().copied().collect())
                    ),
                )
            })?,
        };
        let id = (n + k) as u32;
        let named = |mut o: ObjectInfo| {
            o.instance = Some(k as u32);
            o.name = inst.name.clone().or(o.name);
            o
        };
        let placed = m * own[i];
        let placement = match proto_of[i] {
            Some(proto) => {
                // The prototype's parts keep their runs' materials; the instance's own
                // `material` replaces only the mesh's (the triangles no group covers).
                let first = (n + desc.instances.len() + parts.len()) as u32;
                parts.extend(
                    protos.part_materials[proto as usize]
                        .iter()
                        .map(|&pm| named(info(base, i as u32, closed_of[i], pm, None))),
                );
                let inst = protos.instance(proto, Placement::new(placed), id, first);
                geo.instances.push(inst);
                None
            }
            // A plane is never shared: each copy is its own equation.
            None => {
                let mut no_parts = Parts::none(&by_name);
                let place = Placement::new(placed);
                object(&path, base, id, true, &mut geo, Some(&place), &mut no_parts)?;
                placements.push(place);
                Some(placements.len() as u32 - 1)
            }
        };
        objects.push(named(info(
            base,
            i as u32,
            closed_of[i],
            material,
            placement,
        )));
    }
    objects.extend(parts);
    tally(&mut objects);
    geo.finish();

    let mut world = World {
        camera,
        settings,
        background,
        ambient,
        lights,
        materials,
        material_names,
        objects,
        placements,
        geometry: geo,
        features: Default::default(),
    };
    world.features = features(&world);
    Ok(world)
}

fn sorted(mut v: Vec<&str>) -> String {
    v.sort();
    v.join(", ")
}

fn material_path(name: &str) -> String {
    let plain = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if plain {
        format!("materials.{name}")
    } else {
        format!("materials[{name:?}]")
    }
}

fn camera(c: &CameraDesc, limits: &Limits) -> R<Camera> {
    let eye = vec3(&"camera.eye", c.eye)?;
    let look_at = vec3(&"camera.look_at", c.look_at)?;
    let up = direction(&"camera.up", c.up)?;
    if !(c.fov_y.is_finite() && c.fov_y > 0.0 && c.fov_y < 180.0) {
        return Err(bad(
            &"camera.fov_y",
            format!(
                "must be a number in (0, 180) degrees (got {})",
                short(c.fov_y)
            ),
        ));
    }
    let f = look_at - eye;
    let len = f.length();
    if !(len > 0.0 && len.is_finite()) {
        return Err(bad(
            &"camera.look_at",
            "must differ from camera.eye (the view direction is zero)",
        ));
    }
    if (f / len).cross(up).length() < CAMERA_PARALLEL_SINE {
        return Err(bad(
            &"camera.up",
            "must not be parallel to the view direction (look_at - eye)",
        ));
    }
    for (name, v) in [("width", c.width), ("height", c.height)] {
        if v == 0 {
            return Err(bad(
                &format!("camera.{name}"),
                "must be an integer >= 1 (got 0)",
            ));
        }
        if v > limits.max_dimension {
            return Err(SceneError::limit(
                format!("camera.{name}"),
                format!("must be <= {} (got {v})", limits.max_dimension),
            ));
        }
    }
    let pixels = c.width as u64 * c.height as u64;
    if pixels > limits.max_pixels {
        return Err(SceneError::limit(
            "camera",
            format!(
                "width × height must be <= {} pixels (got {} × {} = {pixels})",
                limits.max_pixels, c.width, c.height
            ),
        ));
    }
    Ok(Camera::new(eye, look_at, up, c.fov_y, c.width, c.height))
}

fn settings(r: &RenderDesc, limits: &Limits, spectral: bool) -> R<Settings> {
    if r.max_depth > limits.max_depth {
        return Err(SceneError::limit(
            "render.max_depth",
            format!("must be <= {} (got {})", limits.max_depth, r.max_depth),
        ));
    }
    non_negative(&"render.min_weight", r.min_weight)?;
    if r.samples == 0 {
        return Err(bad(&"render.samples", "must be an integer >= 1 (got 0)"));
    }
    if r.samples > limits.max_samples {
        return Err(SceneError::limit(
            "render.samples",
            format!("must be <= {} (got {})", limits.max_samples, r.samples),
        ));
    }
    let adaptive = if let Some(a) = &r.adaptive {
        positive(&"render.adaptive.threshold", a.threshold)?;
        if a.max_samples == 0 {
            return Err(bad(
                &"render.adaptive.max_samples",
                "must be an integer >= 1 (got 0)",
            ));
        }
        if a.max_samples > limits.max_samples {
            return Err(SceneError::limit(
                "render.adaptive.max_samples",
                format!("must be <= {} (got {})", limits.max_samples, a.max_samples),
            ));
        }
        // Pixels whose corners differ get the first max_samples points of their sequence.
        Some(Adaptive {
            threshold: a.threshold,
            max_samples: a.max_samples,
        })
    } else {
        None
    };
    if r.wavelengths == 0 {
        return Err(bad(
            &"render.wavelengths",
            "must be an integer >= 1 (got 0)",
        ));
    }
    let default = r.wavelengths == RenderDesc::default().wavelengths;
    if (spectral || !default) && r.wavelengths > limits.max_wavelengths {
        return Err(SceneError::limit(
            "render.wavelengths",
            format!(
                "must be <= {} (got {})",
                limits.max_wavelengths, r.wavelengths
            ),
        ));
    }
    if let Some(n) = r.max_rays
        && n > limits.max_rays
    {
        return Err(SceneError::limit(
            "render.max_rays",
            format!(
                "must be at most the server's budget of {} rays (got {n})",
                limits.max_rays
            ),
        ));
    }
    if r.max_rays == Some(0) {
        return Err(bad(&"render.max_rays", "must be an integer >= 1 (got 0)"));
    }
    Ok(Settings {
        max_depth: r.max_depth,
        wavelengths: r.wavelengths,
        max_rays: r.max_rays.unwrap_or(u64::MAX).min(limits.max_rays),
        min_weight: r.min_weight,
        samples: SamplePattern::for_count(r.samples),
        seed: r.seed,
        adaptive,
    })
}

fn light(path: &dyn Display, l: &LightDesc) -> R<Light> {
    Ok(match l {
        LightDesc::Point(p) => Light {
            kind: LightKind::Point {
                position: vec3(&format!("{path}.position"), p.position)?,
            },
            color: radiance(&format!("{path}.color"), p.color)?,
        },
        LightDesc::Directional(d) => {
            let dir = direction(&format!("{path}.direction"), d.direction)?;
            let r = d.angular_radius;
            if !(r.is_finite() && (0.0..90.0).contains(&r)) {
                return Err(bad(
                    &format!("{path}.angular_radius"),
                    format!("must be a number of degrees in [0, 90) (got {})", short(r)),
                ));
            }
            // A zero radius is a single direction no ray can hit exactly: invisible.
            let cos_radius = if r > 0.0 {
                r.to_radians().cos()
            } else {
                f64::INFINITY
            };
            Light {
                kind: LightKind::Directional {
                    to_light: -dir,
                    cos_radius,
                },
                color: radiance(&format!("{path}.color"), d.color)?,
            }
        }
    })
}

fn material(path: &dyn Display, m: &MaterialDesc) -> R<Material> {
    let p = |f: &str| format!("{path}.{f}");
    let ior = match m.ior {
        IorDesc::Single(v) => Ior::Single(ior(&p("ior"), v)?),
        IorDesc::PerChannel(v) => {
            for (i, c) in v.iter().enumerate() {
                ior(&format!("{}[{i}]", p("ior")), *c)?;
            }
            Ior::PerChannel(v)
        }
        IorDesc::Spectral(s) => Ior::Spectral(dispersion(&p("ior"), s)?),
    };
    let texture = match &m.texture {
        None => None,
        Some(t) => {
            let TextureKind::Checker = t.kind;
            let size = positive(&p("texture.size"), t.size)?;
            let a = reflectance(&p("texture.colors[0]"), t.colors[0])?;
            let b = reflectance(&p("texture.colors[1]"), t.colors[1])?;
            Some(Checker {
                size,
                colors: [a, b],
            })
        }
    };
    let shininess = within(&p("shininess"), m.shininess, 0.0, MAX_SHININESS)?;
    Ok(Material {
        color: reflectance(&p("color"), m.color)?,
        ambient: within(&p("ambient"), m.ambient, 0.0, MAX_RADIANCE)?,
        diffuse: within(&p("diffuse"), m.diffuse, 0.0, MAX_RADIANCE)?,
        specular: within(&p("specular"), m.specular, 0.0, MAX_RECURSIVE)?,
        shininess,
        whole_shininess: Material::whole(shininess),
        transmission: within(&p("transmission"), m.transmission, 0.0, MAX_RECURSIVE)?,
        ior,
        fresnel: m.fresnel,
        texture,
    })
}

/// A dispersion formula whose index is real, finite and positive over the whole visible
/// range, with each step of the argument below.
fn dispersion(path: &dyn Display, s: SpectralIorDesc) -> R<Dispersion> {
    use crate::material::spectrum::{LAMBDA_MAX, LAMBDA_MIN};
    let (lo, hi) = (LAMBDA_MIN * 1e-3, LAMBDA_MAX * 1e-3);
    let d = match s {
        SpectralIorDesc::Cauchy([a, b]) => Dispersion::Cauchy {
            a: within(
                &format!("{path}.cauchy[0]"),
                a,
                -MAX_RECURSIVE,
                MAX_RECURSIVE,
            )?,
            b: within(
                &format!("{path}.cauchy[1]"),
                b,
                -MAX_RECURSIVE,
                MAX_RECURSIVE,
            )?,
        },
        SpectralIorDesc::Sellmeier(SellmeierDesc { b, c }) => {
            for i in 0..3 {
                within(
                    &format!("{path}.sellmeier.b[{i}]"),
                    b[i],
                    0.0,
                    MAX_RECURSIVE,
                )?;
                let ci = within(&format!("{path}.sellmeier.c[{i}]"), c[i], 0.0, MAX_RADIANCE)?;
                if ci >= lo * lo && ci <= hi * hi {
                    return Err(bad(
                        &format!("{path}.sellmeier.c[{i}]"),
                        format!(
                            "must not put a resonance inside 380-780 nm (c is λ² in µm²: \
                             outside [{:.4}, {:.4}], got {})",
                            lo * lo,
                            hi * hi,
                            short(ci)
                        ),
                    ));
                }
            }
            Dispersion::Sellmeier { b, c }
        }
    };
    // Cauchy's n is monotonic in λ; with bᵢ, cᵢ >= 0 and no resonance in range every
    // Sellmeier term falls as λ grows. So n over the range lies between its two ends, and
    // checking them checks it all.
    for lambda in [LAMBDA_MIN, LAMBDA_MAX] {
        let n = d.at(lambda);
        if !(n.is_finite() && n >= IOR_RANGE.0 && n <= IOR_RANGE.1) {
            return Err(bad(
                path,
                format!(
                    "must give an index from {} to {} over 380-780 nm (got {} at {lambda} nm)",
                    short(IOR_RANGE.0),
                    short(IOR_RANGE.1),
                    short(n)
                ),
            ));
        }
    }
    Ok(d)
}

/// Which objects instances copy (by their `name`, which must then be unique), checked.
struct Instanced<'a> {
    flags: Vec<bool>,
    by_name: HashMap<&'a str, usize>,
}

impl std::ops::Index<usize> for Instanced<'_> {
    type Output = bool;
    fn index(&self, i: usize) -> &bool {
        &self.flags[i]
    }
}

fn instanced_objects<'a>(desc: &'a SceneDesc, limits: &Limits) -> R<Instanced<'a>> {
    let mut flags = vec![false; desc.objects.len()];
    let mut by_name = HashMap::new();
    if desc.instances.is_empty() {
        return Ok(Instanced { flags, by_name });
    }
    if desc.instances.len() > limits.max_objects {
        return Err(SceneError::limit(
            "instances",
            format!(
                "at most {} instances are allowed (got {})",
                limits.max_objects,
                desc.instances.len()
            ),
        ));
    }
    let mut twice = HashSet::new();
    for (i, o) in desc.objects.iter().enumerate() {
        if let Some(name) = o.name()
            && by_name.insert(name, i).is_some()
        {
            twice.insert(name);
        }
    }
    for (k, inst) in desc.instances.iter().enumerate() {
        let path = Field(&Index(&"instances", k), "of");
        let name = inst.of.as_str();
        if twice.contains(name) {
            return Err(bad(
                &path,
                format!("several objects are named {name:?}: an instance needs one"),
            ));
        }
        let Some(&i) = by_name.get(name) else {
            let mut known: Vec<&str> = by_name.keys().copied().collect();
            known.sort_unstable();
            return Err(bad(
                &path,
                format!(
                    "no object named {name:?} (named objects: {})",
                    if known.is_empty() {
                        "none".into()
                    } else {
                        known.join(", ")
                    }
                ),
            ));
        };
        flags[i] = true;
    }
    Ok(Instanced { flags, by_name })
}

/// The prototypes instances share: each an object's geometry in its own space (object 0 the
/// object itself, 1.. the runs of a mesh's `groups` in materials of their own), its bounds
/// there, and its parts' materials.
#[derive(Default)]
struct Protos {
    bounds: Vec<Aabb>,
    part_materials: Vec<Vec<u32>>,
}

impl Protos {
    /// Object `o`'s geometry as a new prototype of `geo`: its number.
    fn add(
        &mut self,
        path: &dyn Display,
        o: &ObjectDesc,
        closed: bool,
        by_name: &HashMap<&str, u32>,
        geo: &mut Geometry,
    ) -> R<u32> {
        let mut sub = Geometry::default();
        let mut ps = Parts {
            next: 1,
            made: Vec::new(),
            by_name,
            keep: true,
        };
        object(path, o, 0, closed, &mut sub, None, &mut ps)?;
        sub.finish();
        let bounds = sub
            .prims
            .iter()
            .fold(Aabb::EMPTY, |b, &p| b.union(sub.bounds(p)));
        self.bounds.push(bounds);
        self.part_materials.push(ps.made);
        geo.protos.push(sub);
        Ok(geo.protos.len() as u32 - 1)
    }

    /// The instance placing prototype `proto` by `placement`, as scene object `object`, its
    /// parts numbered from `parts`.
    fn instance(&self, proto: u32, placement: Placement, object: u32, parts: u32) -> Instance {
        Instance {
            bounds: placement.bounds_to_world(&self.bounds[proto as usize]),
            placement,
            proto,
            object,
            parts,
            part_count: self.part_materials[proto as usize].len() as u32,
        }
    }
}

/// The record of scene object `o` (number `index`, bounding a volume if `closed`) in
/// `material`.
fn info(
    o: &ObjectDesc,
    index: u32,
    closed: bool,
    material: u32,
    placement: Option<u32>,
) -> ObjectInfo {
    ObjectInfo {
        index,
        instance: None,
        name: o.name().map(str::to_owned),
        material,
        is_mesh: matches!(o, ObjectDesc::Mesh(_)),
        encloses: closed,
        placement,
        tally: 0,
    }
}

/// Each object's `tally`: the first object of the same scene object, instance and material.
fn tally(objects: &mut [ObjectInfo]) {
    let mut first: HashMap<(u32, Option<u32>, u32), u32> = HashMap::new();
    for (i, o) in objects.iter_mut().enumerate() {
        o.tally = *first
            .entry((o.index, o.instance, o.material))
            .or_insert(i as u32);
    }
}
