//! The lit scenes at every scale: a reference scene traced at scales 1e-100 to 1e100, its
//! ray trees audited for rays that start on the wrong side of their surface.

use super::*;

const LIT_W: u32 = 96;
const LIT_H: u32 = 72;

pub(super) fn lit_reference() -> RefScene {
    let m = |color: [f64; 3], ks: f64| RefMaterial {
        color,
        ka: 0.2,
        kd: 0.7,
        ks,
        shininess: 40.0,
    };
    RefScene {
        eye: DVec3::new(0.0, 2.0, -7.0),
        look_at: DVec3::new(0.0, 0.75, 0.0),
        up: DVec3::Y,
        fov_y: 45.0,
        width: LIT_W,
        height: LIT_H,
        background: [0.2, 0.3, 0.5],
        ambient: [0.3, 0.3, 0.3],
        light: DVec3::new(-3.0, 6.0, -4.0),
        light_color: [1.0, 1.0, 1.0],
        max_depth: 3,
        min_weight: 0.001,
        objects: vec![
            (
                RefShape::Plane {
                    n: DVec3::Y,
                    d: 0.0,
                },
                m([0.9, 0.9, 0.85], 0.0),
            ),
            (
                RefShape::Sphere {
                    c: DVec3::new(-1.2, 1.0, 0.5),
                    r: 1.0,
                },
                m([0.9, 0.2, 0.2], 0.4),
            ),
            (
                RefShape::Sphere {
                    c: DVec3::new(1.3, 0.6, -0.4),
                    r: 0.6,
                },
                m([0.2, 0.8, 0.3], 0.0),
            ),
            (
                RefShape::Sphere {
                    c: DVec3::new(0.4, 0.15, -1.6),
                    r: 0.15,
                },
                m([0.2, 0.3, 0.9], 0.3),
            ),
            (
                RefShape::Sphere {
                    c: DVec3::new(2.5, 2.0, 2.5),
                    r: 1.5,
                },
                m([0.8, 0.8, 0.8], 0.8),
            ),
        ],
    }
}

/// The reference scene as scene v1 JSON, every position mapped by p ↦ s·p + offset.
pub(super) fn to_json(r: &RefScene, s: f64, offset: f64) -> Value {
    let tr = |p: DVec3| (p * s + DVec3::splat(offset)).to_array();
    let mut materials = serde_json::Map::new();
    let mut objects = Vec::new();
    for (i, (shape, m)) in r.objects.iter().enumerate() {
        let name = format!("m{i}");
        materials.insert(
            name.clone(),
            json!({"color": m.color, "ambient": m.ka, "diffuse": m.kd, "specular": m.ks, "shininess": m.shininess}),
        );
        objects.push(match *shape {
            RefShape::Sphere { c, r } => json!({"type": "sphere", "center": tr(c), "radius": r * s, "material": name}),
            // n·(p' − T)/s + d = 0  ⇒  n·p' + (s·d − n·T) = 0
            RefShape::Plane { n, d } => {
                json!({"type": "plane", "normal": n.to_array(), "offset": s * d - n.dot(DVec3::splat(offset)), "material": name})
            }
        });
    }
    json!({
        "camera": {"eye": tr(r.eye), "look_at": tr(r.look_at), "up": r.up.to_array(), "fov_y": r.fov_y, "width": r.width, "height": r.height},
        "render": {"max_depth": r.max_depth, "min_weight": r.min_weight},
        "background": r.background, "ambient": r.ambient,
        "lights": [{"type": "point", "position": tr(r.light), "color": r.light_color}],
        "materials": materials,
        "objects": objects
    })
}

/// The rotation of the placed cases: 30° about a skew axis.
pub(super) fn placed_rotation() -> (glam::DQuat, [f64; 3], f64) {
    let axis = [1.0, 2.0, 0.5];
    let deg = 30.0;
    (
        glam::DQuat::from_axis_angle(DVec3::from_array(axis).normalize(), f64::to_radians(deg)),
        axis,
        deg,
    )
}

/// The reference scene with every object given a transform (scale `s`, the rotation, a move
/// by `offset` on each axis) and camera and light mapped by the same.
pub(super) fn to_json_placed(r: &RefScene, s: f64, offset: f64) -> Value {
    let (q, axis, deg) = placed_rotation();
    let map =
        glam::DAffine3::from_scale_rotation_translation(DVec3::splat(s), q, DVec3::splat(offset));
    let tr = |p: DVec3| map.transform_point3(p).to_array();
    let mut v = to_json(r, 1.0, 0.0);
    let place = json!({"scale": s, "rotate": {"axis": axis, "degrees": deg}, "translate": [offset, offset, offset]});
    if let Some(objects) = v["objects"].as_array_mut() {
        for o in objects {
            o["transform"] = place.clone();
        }
    }
    v["camera"]["eye"] = json!(tr(r.eye));
    v["camera"]["look_at"] = json!(tr(r.look_at));
    v["camera"]["up"] = json!((q * r.up).to_array());
    v["lights"][0]["position"] = json!(tr(r.light));
    v
}

pub(super) fn placed_scene_case(name: &str, s: f64, offset: f64) -> StressRow {
    let reference = lit_reference();
    lit_case(name, &reference, &to_json_placed(&reference, s, offset))
}

pub(super) fn scene_of(v: &Value) -> Scene {
    match Scene::from_json(&v.to_string()) {
        Ok(s) => s,
        Err(e) => panic!("a stress scene is invalid: {e}"),
    }
}

/// Walk a ray tree counting self-shadowing, non-finite values and Snell violations.
pub(super) fn audit(n: &Node, row: &mut StressRow) {
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    if !(finite(&n.origin) && finite(&n.direction) && finite(&n.color.0) && finite(&n.local.0)) {
        row.non_finite += 1;
    }
    if let Some(h) = &n.hit {
        for s in &n.shadow_rays {
            // The suite's objects are all convex: any self-occlusion is acne.
            if s.occluded_by == Some(h.object) {
                row.self_shadow += 1;
            }
        }
        let d = DVec3::from_array(n.direction);
        let nrm = DVec3::from_array(h.normal);
        for c in &n.children {
            if c.kind == RayKind::Refraction
                && c.terminated != Some(Termination::TotalInternalReflection)
                && let Some(ior) = &c.ior
            {
                let sin_i = d.cross(nrm).length();
                let sin_t = DVec3::from_array(c.direction).cross(nrm).length();
                if (ior.from * sin_i - ior.to * sin_t).abs() > 1e-9 {
                    row.snell += 1;
                }
            }
        }
    }
    for c in &n.children {
        audit(c, row);
    }
}

/// Distance from the hit to its surface, against the surface's error bound.
pub(super) fn off_surface(world: &World, ray: &Ray) -> Option<bool> {
    let hit = world.geometry.closest(ray, f64::INFINITY)?;
    let s: Surface = world.geometry.surface(ray, &hit);
    let g = &world.geometry;
    let i = hit.prim.index();
    let (dist, eval_err) = match hit.prim.kind() {
        PrimKind::Sphere => {
            let sp = g.spheres[i].0;
            let l = (s.p - sp.center).length();
            (
                (l - sp.radius).abs(),
                gamma(6) * (s.p.abs().max_element() + sp.center.abs().max_element() + sp.radius),
            )
        }
        PrimKind::Plane => {
            let pl = g.planes[i].0;
            (
                (s.p.dot(pl.n) + pl.c).abs(),
                gamma(4) * (s.p.abs().dot(pl.n.abs()) + pl.c.abs()),
            )
        }
        PrimKind::Triangle => {
            let v = g.tri_vertices(i);
            let n = (v[1] - v[0]).cross(v[2] - v[0]).normalize();
            (
                (s.p - v[0]).dot(n).abs(),
                gamma(8) * (s.p.abs().max_element() + v[0].abs().max_element()),
            )
        }
        // A placed sphere: measured in its own space, where its error box maps to at most
        // |L⁻¹|·p_err, plus the rounding of mapping the point there.
        PrimKind::Instance => {
            let inst = &g.instances[i];
            let sub = &g.protos[inst.proto as usize];
            let inner = crate::render::world::PrimRef::from_raw(hit.local.inner);
            if inner.kind() != PrimKind::Sphere {
                return Some(false);
            }
            let sp = sub.spheres[inner.index()].0;
            let q = inst.placement.to_object.transform_point3(s.p);
            let err = inst.placement.error_to_object(s.p, s.p_err);
            let l = (q - sp.center).length();
            (
                (l - sp.radius).abs(),
                err.length()
                    + gamma(6)
                        * (q.abs().max_element() + sp.center.abs().max_element() + sp.radius),
            )
        }
        _ => return Some(false),
    };
    Some(dist > s.p_err.length() + eval_err)
}

pub(super) fn lit_scene_case(name: &str, s: f64, offset: f64) -> StressRow {
    let reference = lit_reference();
    lit_case(name, &reference, &to_json(&reference, s, offset))
}

pub(super) fn lit_case(name: &str, reference: &RefScene, json: &Value) -> StressRow {
    let mut row = StressRow::new(name);
    let want = to_srgb8(&reference.render());
    let scene = scene_of(json);
    let w = &scene.world;
    let Ok(img) = render(w, Default::default()) else {
        return row;
    };
    row.rays = img.stats.rays.total();
    row.non_finite += img
        .pixels
        .iter()
        .filter(|p| !p.0.iter().all(|v| v.is_finite()))
        .count() as u64;
    let got = to_srgb8(&img.pixels);
    row.pixels_off = got
        .chunks(3)
        .zip(want.chunks(3))
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 1))
        .count() as u64;
    for y in 0..LIT_H {
        for x in 0..LIT_W {
            let t = trace_pixel(w, x, y);
            for smp in &t.samples {
                audit(&smp.ray, &mut row);
            }
            let ray = w.camera.ray(x as f64 + 0.5, y as f64 + 0.5);
            if off_surface(w, &ray) == Some(true) {
                row.off_surface += 1;
            }
        }
    }
    row
}
