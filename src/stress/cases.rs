//! The single cases: a ball on the ground, grazing rays, rays from inside, a closed icosphere's
//! vertices and edges, nested glass, the critical angle.

use super::*;

pub(super) fn ground_sphere_case() -> StressRow {
    let mut row = StressRow::new("small scene on a r=1e6 ground sphere");
    let v = json!({
        "camera": {"eye": [0, 1.2, -5], "look_at": [0, 0.5, 0], "up": [0, 1, 0], "fov_y": 50, "width": 96, "height": 72},
        "lights": [{"type": "point", "position": [-4, 6, -3]}],
        "materials": {"ground": {"color": [0.8, 0.8, 0.8], "diffuse": 0.8}, "ball": {"color": [0.9, 0.3, 0.2], "specular": 0.3}},
        "objects": [
            {"type": "sphere", "center": [0, -1e6, 0], "radius": 1e6, "material": "ground"},
            {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "ball"},
            {"type": "sphere", "center": [1.2, 0.01, -0.5], "radius": 0.01, "material": "ball"}
        ]
    });
    let scene = scene_of(&v);
    let w = &scene.world;
    if let Ok(img) = render(w, Default::default()) {
        row.rays = img.stats.rays.total();
        row.non_finite += img
            .pixels
            .iter()
            .filter(|p| !p.0.iter().all(|v| v.is_finite()))
            .count() as u64;
    }
    for y in 0..72 {
        for x in 0..96 {
            audit(&trace_pixel(w, x, y).samples[0].ray, &mut row);
            if off_surface(w, &w.camera.ray(x as f64 + 0.5, y as f64 + 0.5)) == Some(true) {
                row.off_surface += 1;
            }
        }
    }
    row
}

pub(super) fn grazing_case() -> StressRow {
    let mut row = StressRow::new("grazing rays (spheres, plane)");
    let v = json!({
        "camera": {"width": 1, "height": 1},
        "lights": [{"type": "point", "position": [0, 10, 0]}],
        "materials": {"m": {"specular": 0.5}},
        "objects": [
            {"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "m"},
            {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "m"},
            {"type": "sphere", "center": [1e5, 1e3, 1e5], "radius": 1e3, "material": "m"}
        ]
    });
    let scene = scene_of(&v);
    let w = &scene.world;
    let mut rng = Rng::for_pixel(7, 0, 0);
    for k in 0..20_000u32 {
        let (c, r) = if k % 2 == 0 {
            (DVec3::new(0.0, 1.0, 0.0), 1.0)
        } else {
            (DVec3::new(1e5, 1e3, 1e5), 1e3)
        };
        // Aim at the silhouette, a relative 1e-12..1e-6 inside or outside of it.
        let d = (DVec3::new(
            rng.next_f64() - 0.5,
            rng.next_f64() * 0.2,
            rng.next_f64() - 0.5,
        ))
        .normalize();
        let side = crate::math::orthogonal(d).normalize();
        let rel =
            10f64.powf(-6.0 - 6.0 * rng.next_f64()) * if rng.next_f64() < 0.5 { 1.0 } else { -1.0 };
        let o = c + side * (r * (1.0 + rel)) - d * (5.0 * r);
        let ray = Ray::new(o, d);
        row.rays += 1;
        check_ray(w, &ray, &mut row);
        // Nearly parallel to the floor.
        let dp = DVec3::new(
            rng.next_f64() - 0.5,
            -(10f64.powf(-12.0 * rng.next_f64())),
            rng.next_f64() - 0.5,
        )
        .normalize();
        let rp = Ray::new(
            DVec3::new(rng.next_f64() * 10.0 + 5.0, 1e-3, rng.next_f64()),
            dp,
        );
        row.rays += 1;
        check_ray(w, &rp, &mut row);
    }
    row
}

/// Trace one ray with the recorder and audit its tree; check its first hit's surface error.
pub(super) fn check_ray(w: &World, ray: &Ray, row: &mut StressRow) {
    let mut tracer = Tracer::new(w);
    let mut tree = RayTree::default();
    let c = tracer.trace(ray, RayState::primary(), &mut tree);
    if !c.0.iter().all(|v| v.is_finite()) {
        row.non_finite += 1;
    }
    if let Some(root) = tree.take_root() {
        audit(&root, row);
    }
    if off_surface(w, ray) == Some(true) {
        row.off_surface += 1;
    }
}

pub(super) fn inside_case() -> StressRow {
    let mut row = StressRow::new("rays starting inside objects");
    let mut octa = Vec::new();
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                octa.push(json!({"normal": [sx, sy, sz], "offset": -1.0}));
            }
        }
    }
    let (pos, tris) = icosphere(2);
    let v = json!({
        "camera": {"width": 1, "height": 1},
        "materials": {"m": {}},
        "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
            {"type": "box", "min": [10, -1, -1], "max": [12, 1, 1], "material": "m"},
            {"type": "polyhedron", "planes": octa, "material": "m"},
            {"type": "quadric", "coefficients": [1, 1, 1, 0, 0, 0, 0, 0, 0, -1], "bounds": {"min": [-1.5, -1.5, -1.5], "max": [1.5, 1.5, 1.5]}, "material": "m"},
            {"type": "mesh", "positions": pos, "triangles": tris, "material": "m"}
        ]
    });
    // One object at a time, each centred at its own origin.
    let mut rng = Rng::for_pixel(11, 0, 0);
    for (k, centre) in [
        (0usize, DVec3::ZERO),
        (1, DVec3::new(11.0, 0.0, 0.0)),
        (2, DVec3::ZERO),
        (3, DVec3::ZERO),
        (4, DVec3::ZERO),
    ] {
        let mut one = v.clone();
        one["objects"] = json!([v["objects"][k].clone()]);
        let scene = scene_of(&one);
        let w = &scene.world;
        for _ in 0..20_000 {
            let o =
                centre + (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5) * 0.6;
            let d = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
            let ray = Ray::new(o, d);
            row.rays += 1;
            match w.geometry.closest(&ray, f64::INFINITY) {
                None => row.leaks += 1,
                Some(h) => {
                    let s = w.geometry.surface(&ray, &h);
                    if s.n.dot(d) <= 0.0 {
                        // Not leaving: it hit a surface facing it from inside.
                        row.leaks += 1;
                    }
                }
            }
            if off_surface(w, &ray) == Some(true) {
                row.off_surface += 1;
            }
        }
    }
    row
}

/// A unit icosphere (subdivided icosahedron), outward winding.
pub fn icosphere(level: u32) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<DVec3> = [
        [-1.0, phi, 0.0],
        [1.0, phi, 0.0],
        [-1.0, -phi, 0.0],
        [1.0, -phi, 0.0],
        [0.0, -1.0, phi],
        [0.0, 1.0, phi],
        [0.0, -1.0, -phi],
        [0.0, 1.0, -phi],
        [phi, 0.0, -1.0],
        [phi, 0.0, 1.0],
        [-phi, 0.0, -1.0],
        [-phi, 0.0, 1.0],
    ]
    .iter()
    .map(|a| DVec3::from_array(*a).normalize())
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut mid = std::collections::HashMap::new();
        let mut split = |a: u32, b: u32, v: &mut Vec<DVec3>| -> u32 {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                v.push(((v[a as usize] + v[b as usize]) * 0.5).normalize());
                v.len() as u32 - 1
            })
        };
        let mut nf = Vec::with_capacity(f.len() * 4);
        for [a, b, c] in f {
            let ab = split(a, b, &mut v);
            let bc = split(b, c, &mut v);
            let ca = split(c, a, &mut v);
            nf.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = nf;
    }
    (v.iter().map(|p| p.to_array()).collect(), f)
}

/// `shared`: the mesh placed far off by a rotation and a scale, its geometry shared with an
/// instance (so rays reach it through the placement), the rays mapped alike.
///
/// A stress case: its rays and its counts.
pub(super) fn icosphere_case(n_rays: u64, shared: bool) -> StressRow {
    let mut row = StressRow::new(if shared {
        "placed shared icosphere, at 1e5"
    } else {
        "closed icosphere: vertices and edges"
    });
    let (pos, tris) = icosphere(3);
    let (q, axis, deg) = placed_rotation();
    let (scale, at) = (3e2, [1e5, -2e5, 5e4]);
    let map = if shared {
        glam::DAffine3::from_scale_rotation_translation(
            DVec3::splat(scale),
            q,
            DVec3::from_array(at),
        )
    } else {
        glam::DAffine3::IDENTITY
    };
    let mut mesh = json!({"type": "mesh", "positions": pos, "triangles": tris, "material": "m", "name": "ball"});
    let mut v = json!({"camera": {"width": 1, "height": 1}, "materials": {"m": {}}, "objects": []});
    if shared {
        mesh["transform"] =
            json!({"scale": scale, "rotate": {"axis": axis, "degrees": deg}, "translate": at});
        v["instances"] = json!([{"of": "ball", "transform": {"translate": [0, 1e7, 0]}}]);
    }
    v["objects"] = json!([mesh]);
    let scene = scene_of(&v);
    let w = &scene.world;
    let p: Vec<DVec3> = pos.iter().map(|a| DVec3::from_array(*a)).collect();
    let mut rng = Rng::for_pixel(5, 5, 5);
    for k in 0..n_rays {
        let t = &tris[rng.below(tris.len() as u32) as usize];
        // Aim at a vertex, or at a point of an edge.
        let target = if k % 2 == 0 {
            p[t[0] as usize]
        } else {
            let a = rng.next_f64();
            p[t[0] as usize] * (1.0 - a) + p[t[1] as usize] * a
        };
        // Directions within 60° of the inward normal: far steeper than the ~10° the facets
        // around a vertex tilt, so every ray truly crosses the surface at the target rather
        // than grazing a vertex from outside (where a hit is not owed).
        let inward = -target.normalize();
        let mut d = (inward
            + (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5) * 1.2)
            .normalize();
        if d.dot(inward) < 0.5 {
            d = inward;
        }
        let from_inside = k % 7 == 3;
        let (ray, dist) = if from_inside {
            // From inside towards the target: must hit on the way out.
            let o = target * 0.5;
            (Ray::new(o, (target - o).normalize()), (target - o).length())
        } else {
            let dist = 0.5 + 2.5 * rng.next_f64();
            (Ray::new(target - d * dist, d), dist)
        };
        // Mapped to where the mesh is placed (distances scale with it).
        let (ray, dist) = if shared {
            let d = map.transform_vector3(ray.dir);
            let k = d.length();
            (Ray::new(map.transform_point3(ray.origin), d / k), dist * k)
        } else {
            (ray, dist)
        };
        row.rays += 1;
        match w.geometry.closest(&ray, f64::INFINITY) {
            None => row.leaks += 1,
            Some(h) => {
                // Through the surface without a hit there: the first hit is beyond the target.
                if h.local.t > dist * (1.0 + 1e-9) + 1e-12 {
                    row.leaks += 1;
                }
            }
        }
        // The any-hit query used by shadow rays must see the surface too.
        let mut seen = false;
        w.geometry
            .each_hit(&ray, dist * (1.0 + 1e-9) + 1e-12, |_, _| {
                seen = true;
                crate::accel::Visit::Stop
            });
        if !seen {
            row.leaks += 1;
        }
    }
    row
}

pub(super) fn nested_glass_case() -> StressRow {
    let mut row = StressRow::new("nested glass (1.3 around 1.7)");
    let v = json!({
        "camera": {"eye": [0, 0, -6], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45, "width": 64, "height": 48},
        "render": {"max_depth": 8, "min_weight": 0.0},
        "background": [0.3, 0.4, 0.5],
        "lights": [{"type": "point", "position": [3, 5, -5]}],
        "materials": {
            "outer": {"diffuse": 0, "ambient": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.3},
            "inner": {"diffuse": 0, "ambient": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.7},
            "floor": {"color": [0.8, 0.8, 0.8]}
        },
        "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": 2, "material": "outer"},
            {"type": "sphere", "center": [0.3, 0.2, 0], "radius": 1, "material": "inner"},
            {"type": "plane", "normal": [0, 1, 0], "offset": 2.5, "material": "floor"}
        ]
    });
    let scene = scene_of(&v);
    let w = &scene.world;
    for y in 0..48 {
        for x in 0..64 {
            let t = trace_pixel(w, x, y);
            row.rays += t.stats.rays.total();
            audit(&t.samples[0].ray, &mut row);
            media_check(&t.samples[0].ray, &mut row);
        }
    }
    row
}

/// Entering the inner sphere (object 1) from outside it must come from the outer glass.
pub(super) fn media_check(n: &Node, row: &mut StressRow) {
    if let Some(h) = &n.hit {
        for c in n.children.iter().filter(|c| c.kind == RayKind::Refraction) {
            if let Some(ior) = &c.ior {
                let want = match (h.object, h.inside) {
                    (1, false) => (1.3, 1.7),
                    (1, true) => (1.7, 1.3),
                    (0, false) => (1.0, 1.3),
                    (0, true) => (1.3, 1.0),
                    _ => (ior.from, ior.to),
                };
                if (ior.from, ior.to) != want {
                    row.snell += 1;
                }
            }
        }
    }
    for c in &n.children {
        media_check(c, row);
    }
}

pub(super) fn critical_angle_case() -> StressRow {
    let mut row = StressRow::new("TIR at the critical angle ± 1e-9");
    let v = json!({
        "camera": {"width": 1, "height": 1},
        "materials": {"glass": {"diffuse": 0, "ambient": 0, "specular": 0.0, "transmission": 1.0, "ior": 1.5}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]
    });
    let scene = scene_of(&v);
    let w = &scene.world;
    let crit = (1.0f64 / 1.5).asin();
    let mut rng = Rng::for_pixel(3, 1, 4);
    for k in 0..2000 {
        let above = k % 2 == 0;
        let theta = crit + if above { 1e-9 } else { -1e-9 };
        // Inside the unit sphere, along +x at height z: the wall is met at sin θ = z.
        let phi = rng.next_f64() * std::f64::consts::TAU;
        let (z, rot) = (theta.sin(), DVec3::new(0.0, phi.cos(), phi.sin()));
        let o = rot * z - DVec3::X * 0.3;
        let ray = Ray::new(o, DVec3::X);
        let mut tracer = Tracer::new(w);
        let mut tree = RayTree::default();
        tracer.trace(&ray, RayState::primary(), &mut tree);
        row.rays += tracer.stats.rays.total();
        let Some(root) = tree.take_root() else {
            continue;
        };
        audit(&root, &mut row);
        let tir = root
            .children
            .iter()
            .any(|c| c.terminated == Some(Termination::TotalInternalReflection));
        if tir != above {
            row.snell += 1;
        }
    }
    row
}
