//! Thin sheets, shading normals and checker parity, as the contract's "Volumes and thin
//! surfaces", "Shading normals" and checker rule state them.

use raytree::math::{DVec3, Ray};
use raytree::render::{Node, RayKind, Termination};
use raytree::render::{RayState, RayTree, Tracer};
use raytree::{Scene, render, trace_pixel};
use serde_json::{Value, json};

fn scene(v: Value) -> Scene {
    Scene::from_json(&v.to_string()).expect("valid scene")
}

fn walk<'a>(n: &'a Node, out: &mut Vec<&'a Node>) {
    out.push(n);
    for c in &n.children {
        walk(c, out);
    }
}

fn nodes(n: &Node) -> Vec<&Node> {
    let mut v = Vec::new();
    walk(n, &mut v);
    v
}

// ------------------------------------------------------------------ checker parity

#[test]
fn a_checker_on_a_plane_lying_on_a_cell_boundary_reads_the_cell_behind_its_normal() {
    let colors = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let mut checked = 0;
    for axis in 0..3 {
        let (t1, t2) = ((axis + 1) % 3, (axis + 2) % 3);
        for sign in [1.0, -1.0] {
            for size in [0.5, 1.0, 2.0, 3.0, 1e3, 1e-3] {
                // Boundaries k·size, exact in f64 for these k and sizes.
                for k in [0.0, 2.0, -3.0] {
                    let at = k * size;
                    let mut normal = [0.0; 3];
                    normal[axis] = sign;
                    // From the side the normal faces, and from behind (inside the half-space).
                    for side in [1.0, -1.0] {
                        let mut eye = [0.0; 3];
                        eye[axis] = at + side * 7.0 * size;
                        eye[t1] = 0.31 * size;
                        eye[t2] = 0.17 * size;
                        let mut look = eye;
                        look[axis] = at;
                        let mut up = [0.0; 3];
                        up[t1] = 1.0;
                        let s = scene(json!({
                            "camera": {"eye": eye, "look_at": look, "up": up, "fov_y": 60, "width": 9, "height": 9},
                            "render": {"max_depth": 0},
                            "ambient": [1, 1, 1], "lights": [],
                            "materials": {"floor": {"color": [1, 1, 1], "ambient": 1, "diffuse": 0,
                                "texture": {"type": "checker", "size": size, "colors": colors}}},
                            "objects": [{"type": "plane", "normal": normal, "offset": -sign * at, "material": "floor"}]
                        }));
                        for y in (0..9).step_by(2) {
                            for x in (0..9).step_by(2) {
                                let t = trace_pixel(&s.world, x, y);
                                let node = &t.samples[0].ray;
                                let p = node.hit.as_ref().expect("the plane fills the view").point;
                                // Behind the normal: below the boundary for +, above for −.
                                let along = if sign > 0.0 { k - 1.0 } else { k };
                                let cells = along + (p[t1] / size).floor() + (p[t2] / size).floor();
                                let want = colors[(cells as i64).rem_euclid(2) as usize];
                                assert_eq!(
                                    node.local.0, want,
                                    "axis {axis}, normal {sign}, size {size}, plane at {at}, eye side {side}, pixel ({x}, {y}), hit {p:?}"
                                );
                                checked += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(checked, 3 * 2 * 6 * 3 * 2 * 25);
}

// ------------------------------------------------------------------ thin sheets

/// The one-sided primitives, each in the plane z = 0, in a given winding.
fn sheets(reversed: bool) -> Vec<(&'static str, Value)> {
    let quad = [
        [-1.2, -0.9, 0.0],
        [1.1, -1.0, 0.0],
        [1.3, 1.2, 0.0],
        [-1.0, 1.1, 0.0],
    ];
    let mut poly = quad.to_vec();
    let mut tri = vec![quad[0], quad[1], quad[2]];
    let mut faces = vec![[0, 1, 2], [0, 2, 3]];
    if reversed {
        poly.reverse();
        tri.reverse();
        for f in &mut faces {
            f.reverse();
        }
    }
    vec![
        (
            "polygon",
            json!({"type": "polygon", "vertices": poly, "material": "sheet"}),
        ),
        (
            "triangle",
            json!({"type": "triangle", "vertices": tri, "material": "sheet"}),
        ),
        (
            "open mesh",
            json!({"type": "mesh", "positions": quad, "triangles": faces, "material": "sheet"}),
        ),
    ]
}

fn sheet_materials() -> Vec<(&'static str, Value)> {
    vec![
        (
            "glass",
            json!({"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.5}),
        ),
        (
            "fresnel glass",
            json!({"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.5, "fresnel": true}),
        ),
        (
            "opaque fresnel",
            json!({"color": [0.9, 0.9, 0.9], "ambient": 0.05, "diffuse": 0.2, "specular": 0.9, "ior": 1.7, "fresnel": true}),
        ),
        (
            "dispersive",
            json!({"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0.1, "transmission": 0.9, "ior": [1.5, 1.6, 1.7], "fresnel": true}),
        ),
        (
            "spectral",
            json!({"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0.1, "transmission": 0.9, "ior": {"cauchy": [1.5, 0.01]}, "fresnel": true}),
        ),
    ]
}

/// A sheet at z = 0 between two mirror-image halves of a scene (coloured balls at ±z, a
/// light in the sheet's plane), so that from either side it should look the same.
fn sheet_scene(sheet: &Value, material: &Value, eye: [f64; 3]) -> Scene {
    scene(json!({
        "camera": {"eye": eye, "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 50, "width": 24, "height": 18},
        "render": {"max_depth": 4, "wavelengths": 8},
        "background": [0.2, 0.3, 0.5],
        "lights": [{"type": "point", "position": [4, 6, 0]}],
        "materials": {"sheet": material, "red": {"color": [0.9, 0.2, 0.1]}, "green": {"color": [0.1, 0.8, 0.2]}},
        "objects": [
            sheet,
            {"type": "sphere", "center": [0.4, 0.2, -3], "radius": 0.8, "material": "red"},
            {"type": "sphere", "center": [0.4, 0.2, 3], "radius": 0.8, "material": "red"},
            {"type": "sphere", "center": [-0.6, -0.5, -2], "radius": 0.5, "material": "green"},
            {"type": "sphere", "center": [-0.6, -0.5, 2], "radius": 0.5, "material": "green"}
        ]
    }))
}

#[test]
fn both_windings_of_every_sheet_render_the_same_bytes() {
    for (mname, mat) in sheet_materials() {
        for ((kind, a), (_, b)) in sheets(false).into_iter().zip(sheets(true)) {
            for eye in [[0.7, 0.6, -4.0], [0.7, 0.6, 4.0]] {
                let one = render(&sheet_scene(&a, &mat, eye).world, Default::default()).unwrap();
                let two = render(&sheet_scene(&b, &mat, eye).world, Default::default()).unwrap();
                assert!(
                    one.pixels == two.pixels,
                    "{kind} of {mname} seen from z = {}: the windings differ",
                    eye[2]
                );
            }
        }
    }
}

/// The tree of one ray, and the node where it first meets the sheet (object 0).
fn trace_ray(s: &Scene, o: DVec3, d: DVec3) -> Node {
    let mut tree = RayTree::default();
    let mut tracer = Tracer::new(&s.world);
    tracer.trace(&Ray::new(o, d.normalize()), RayState::primary(), &mut tree);
    tree.take_root().expect("a tree")
}

fn child(n: &Node, kind: RayKind) -> Option<&Node> {
    n.children.iter().find(|c| c.kind == kind)
}

/// Unpolarised dielectric reflectance, written out from Fresnel's equations.
fn fresnel(cos_i: f64, n1: f64, n2: f64) -> f64 {
    let sin_t = n1 / n2 * (1.0 - cos_i * cos_i).sqrt();
    let cos_t = (1.0 - sin_t * sin_t).sqrt();
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
    (rs * rs + rp * rp) / 2.0
}

#[test]
fn a_sheet_answers_the_same_from_either_side_passes_light_undeviated_and_never_totally_reflects() {
    for (mname, mat) in sheet_materials() {
        for (kind, sheet) in sheets(false) {
            let s = sheet_scene(&sheet, &mat, [0.7, 0.6, -4.0]);
            // Steep to grazing, from the front and the mirror-image ray from the back.
            for slope in [0.1, 1.0, 5.0] {
                let o = DVec3::new(0.3 - slope, -0.35, -1.0);
                let d = DVec3::new(slope, 0.05, 1.0);
                let front = trace_ray(&s, o, d);
                let back = trace_ray(
                    &s,
                    o * DVec3::new(1.0, 1.0, -1.0),
                    d * DVec3::new(1.0, 1.0, -1.0),
                );
                let what = format!("{kind} of {mname}, slope {slope}");
                for n in [&front, &back] {
                    assert_eq!(n.hit.as_ref().map(|h| h.object), Some(0), "{what}");
                    assert!(
                        !n.hit.as_ref().unwrap().inside,
                        "{what}: a sheet has no inside"
                    );
                    let ends: Vec<_> = nodes(n).iter().map(|m| m.terminated).collect();
                    assert!(
                        !ends.contains(&Some(Termination::TotalInternalReflection)),
                        "{what}"
                    );
                    if let Some(t) = child(n, RayKind::Refraction) {
                        assert_eq!(t.direction, n.direction, "{what}: undeviated");
                        let ior = t.ior.as_ref().unwrap();
                        assert_eq!((ior.from, ior.to), (1.0, 1.0), "{what}: still in air");
                        assert_eq!(t.channel, None, "{what}: a sheet does not split a ray");
                    }
                }
                for kind_ in [RayKind::Reflection, RayKind::Refraction] {
                    assert_eq!(
                        child(&front, kind_).map(|c| c.coefficient),
                        child(&back, kind_).map(|c| c.coefficient),
                        "{what}: {kind_:?} from the two sides"
                    );
                }
                for c in 0..3 {
                    assert!(
                        (front.color.0[c] - back.color.0[c]).abs() < 1e-12,
                        "{what}: {front:#?} {back:#?}"
                    );
                }
                // The reflectance is F from air into the material's index.
                let cos_i = d.normalize().z;
                let refl = child(&front, RayKind::Reflection).unwrap().coefficient.0;
                match mname {
                    "glass" => assert_eq!(refl, [0.1; 3], "{what}"),
                    "fresnel glass" => {
                        let f = fresnel(cos_i, 1.0, 1.5);
                        assert!(
                            refl.iter().all(|r| (r - f).abs() < 1e-14),
                            "{what}: {refl:?} vs {f}"
                        );
                        let trans = child(&front, RayKind::Refraction).unwrap().coefficient.0;
                        assert!(
                            trans.iter().all(|t| (t - (1.0 - f)).abs() < 1e-14),
                            "{what}"
                        );
                    }
                    "opaque fresnel" => {
                        let f = 0.9 * fresnel(cos_i, 1.0, 1.7);
                        assert!(
                            refl.iter().all(|r| (r - f).abs() < 1e-14),
                            "{what}: {refl:?} vs {f}"
                        );
                        assert!(child(&front, RayKind::Refraction).is_none());
                    }
                    "dispersive" => {
                        for (c, n2) in [1.5, 1.6, 1.7].into_iter().enumerate() {
                            assert!((refl[c] - fresnel(cos_i, 1.0, n2)).abs() < 1e-14, "{what}");
                        }
                    }
                    _ => {}
                }
            }
        }
    }
}

#[test]
fn a_sheet_inside_a_glass_ball_leaves_the_ray_in_the_glass() {
    let s = scene(json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 1, "width": 1, "height": 1},
        "materials": {"glass": {"diffuse": 0, "transmission": 1, "ior": 1.5},
                      "pane": {"diffuse": 0, "transmission": 1, "ior": 1.3}},
        "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": 2, "material": "glass"},
            {"type": "polygon", "vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], "material": "pane"}
        ]
    }));
    let t = trace_pixel(&s.world, 0, 0);
    let into_ball = child(&t.samples[0].ray, RayKind::Refraction).unwrap();
    assert_eq!(
        into_ball.hit.as_ref().unwrap().object,
        1,
        "the pane inside is hit next"
    );
    let through_pane = child(into_ball, RayKind::Refraction).unwrap();
    let ior = through_pane.ior.as_ref().unwrap();
    assert_eq!((ior.from, ior.to), (1.5, 1.5));
    assert_eq!(through_pane.direction, into_ball.direction);
    let out = child(through_pane, RayKind::Refraction).unwrap();
    let ior = out.ior.as_ref().unwrap();
    assert_eq!(
        (ior.from, ior.to),
        (1.5, 1.0),
        "then it leaves the ball into air"
    );
}

#[test]
fn a_closed_mesh_wound_inside_out_is_the_same_solid() {
    // An octahedron of glass, wound outward and inward.
    let pos = [
        [1, 0, 0],
        [-1, 0, 0],
        [0, 1, 0],
        [0, -1, 0],
        [0, 0, 1],
        [0, 0, -1],
    ];
    let out: Vec<[u32; 3]> = vec![
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ];
    let inward: Vec<[u32; 3]> = out.iter().map(|t| [t[0], t[2], t[1]]).collect();
    let img = |tris: &Vec<[u32; 3]>| {
        let s = scene(json!({
            "camera": {"eye": [0.5, 1.2, -4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "width": 20, "height": 16},
            "background": [0.3, 0.4, 0.6],
            "lights": [{"type": "point", "position": [3, 5, -4]}],
            "materials": {"glass": {"diffuse": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.5, "fresnel": true},
                          "floor": {"texture": {"type": "checker", "size": 0.5}}},
            "objects": [
                {"type": "mesh", "positions": pos, "triangles": tris, "material": "glass"},
                {"type": "plane", "normal": [0, 1, 0], "offset": 1.5, "material": "floor"}
            ]
        }));
        render(&s.world, Default::default()).unwrap().pixels
    };
    assert!(img(&out) == img(&inward));
}

// ------------------------------------------------------------------ shading normals

/// A flat triangle in y = 0 (geometric normal +y) whose vertex normals all lean to +x.
fn leaning(material: Value) -> Scene {
    let n = [0.2, 0.98, 0.0];
    scene(json!({
        "camera": {"width": 1, "height": 1},
        "materials": {"m": material},
        "objects": [{"type": "mesh", "positions": [[-5, 0, -5], [5, 0, -5], [0, 0, 5]], "triangles": [[0, 2, 1]],
                     "normals": [n, n, n], "material": "m"}]
    }))
}

#[test]
fn a_mirror_direction_below_the_surface_uses_the_geometric_normal() {
    let s = leaning(json!({"diffuse": 0.5, "specular": 0.5}));
    // d·N < 0 (N faces the ray) but the mirror direction about N points below y = 0.
    let d = DVec3::new(1.0, -0.3, 0.0).normalize();
    let root = trace_ray(&s, DVec3::new(-1.0, 0.3, 0.0), d);
    let n = DVec3::from_array(root.hit.as_ref().unwrap().normal);
    assert!(d.dot(n) < 0.0, "the shading normal faces the ray");
    assert!(
        (d - n * 2.0 * d.dot(n)).y < 0.0,
        "its mirror direction is below the surface"
    );
    let r = child(&root, RayKind::Reflection).unwrap();
    let want = DVec3::new(d.x, -d.y, d.z);
    assert!(
        (DVec3::from_array(r.direction) - want).length() < 1e-15,
        "{:?}",
        r.direction
    );
}

#[test]
fn a_mirror_direction_above_the_surface_keeps_the_shading_normal() {
    let s = leaning(json!({"diffuse": 0.5, "specular": 0.5}));
    let d = DVec3::new(-1.0, -0.3, 0.0).normalize();
    let root = trace_ray(&s, DVec3::new(1.0, 0.3, 0.0), d);
    let n = DVec3::from_array(root.hit.as_ref().unwrap().normal);
    let r = child(&root, RayKind::Reflection).unwrap();
    let want = d - n * 2.0 * d.dot(n);
    assert!((DVec3::from_array(r.direction) - want).length() < 1e-15);
}

#[test]
fn recursive_rays_of_a_smooth_mesh_never_go_through_the_wrong_side_of_its_surface() {
    // A coarse glass icosahedron with normals pointing far away from its faces' (those of a
    // sphere around a displaced centre): many hits where N alone would send the reflected
    // ray inside or the refracted ray back out.
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let pos: Vec<[f64; 3]> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .to_vec();
    let tris: Vec<[u32; 3]> = vec![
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
    let normals: Vec<[f64; 3]> = pos
        .iter()
        .map(|p| [p[0] + 1.5, p[1] * 0.3, p[2] - 0.8])
        .collect();
    let s = scene(json!({
        "camera": {"eye": [0.3, 0.8, -6], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "width": 32, "height": 32},
        "render": {"max_depth": 6},
        "lights": [{"type": "point", "position": [3, 5, -4]}],
        "materials": {"glass": {"diffuse": 0, "specular": 0.2, "transmission": 0.8, "ior": 1.5, "fresnel": true}},
        "objects": [{"type": "mesh", "positions": pos, "triangles": tris, "normals": normals, "material": "glass"}]
    }));
    let p: Vec<DVec3> = pos.iter().map(|a| DVec3::from_array(*a)).collect();
    let (mut checked, mut switched) = (0, 0);
    for y in 0..32 {
        for x in 0..32 {
            let tree = trace_pixel(&s.world, x, y);
            for n in nodes(&tree.samples[0].ray) {
                let Some(h) = &n.hit else { continue };
                let tri = tris[h.primitive.unwrap() as usize].map(|k| p[k as usize]);
                let d = DVec3::from_array(n.direction);
                let mut ng = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalize();
                if ng.dot(d) > 0.0 {
                    ng = -ng;
                }
                let ns = DVec3::from_array(h.normal);
                for c in &n.children {
                    if c.terminated == Some(Termination::TotalInternalReflection) {
                        continue;
                    }
                    let side = DVec3::from_array(c.direction).dot(ng);
                    match c.kind {
                        RayKind::Reflection => {
                            assert!(side > 0.0, "pixel ({x}, {y}): reflected inside")
                        }
                        _ => assert!(side < 0.0, "pixel ({x}, {y}): refracted back out"),
                    }
                    checked += 1;
                }
                if (d - ns * 2.0 * d.dot(ns)).dot(ng) <= 0.0 {
                    switched += 1;
                }
            }
        }
    }
    assert!(checked > 1000, "{checked} recursive rays checked");
    assert!(
        switched > 10,
        "the scene exercises the rule ({switched} hits)"
    );
}

// ------------------------------------------------------------------ seen from inside only

#[test]
fn an_inside_only_sphere_or_cone_is_met_at_its_far_wall_and_seen_from_within() {
    let base = |object: Value, eye: [f64; 3]| {
        scene(json!({
            "camera": {"eye": eye, "look_at": [0, 0, 0], "fov_y": 20, "width": 1, "height": 1},
            "render": {"max_depth": 2},
            "lights": [{"type": "point", "position": [0, 0, -8]}],
            "materials": {"m": {"specular": 0.5}, "glass": {"diffuse": 0, "transmission": 1, "ior": 1.5}},
            "objects": [object]
        }))
    };
    for object in [
        json!({"type": "sphere", "center": [0, 0, 0], "radius": 1, "inside_only": true, "material": "m"}),
        json!({"type": "cone", "base": [0, -2, 0], "base_radius": 1, "apex": [0, 2, 0], "apex_radius": 1,
               "inside_only": true, "material": "m"}),
    ] {
        // From outside: the near wall is not there, the far one is met (at x = 0, z = +1).
        let s = base(object.clone(), [0.0, 0.0, -5.0]);
        let t = trace_pixel(&s.world, 0, 0);
        let hit = t.samples[0].ray.hit.as_ref().expect("the far wall");
        assert!((hit.t - 6.0).abs() < 1e-9, "{object}: t = {}", hit.t);
        // The normal faces the ray (it sees the inside), and the mirror ray goes back inside
        // and meets the wall behind the eye's side, from within.
        assert!(hit.normal[2] < 0.0, "{object}: {:?}", hit.normal);
        let back = child(&t.samples[0].ray, RayKind::Reflection).expect("a mirror ray");
        let h2 = back.hit.as_ref().expect("the near wall, from inside");
        assert!((h2.point[2] + 1.0).abs() < 1e-9, "{object}: {:?}", h2.point);
        // From inside: the wall ahead.
        let s = base(object.clone(), [0.0, 0.0, -0.5]);
        let t = trace_pixel(&s.world, 0, 0);
        let hit = t.samples[0].ray.hit.as_ref().expect("the wall ahead");
        assert!((hit.t - 1.5).abs() < 1e-9, "{object}: t = {}", hit.t);
    }
    // A glass ball seen from inside only is a sheet: its transmitted ray goes on undeviated.
    let s = base(
        json!({"type": "sphere", "center": [0, 0, 0], "radius": 1, "inside_only": true, "material": "glass"}),
        [0.3, 0.2, -5.0],
    );
    let t = trace_pixel(&s.world, 0, 0);
    let through = child(&t.samples[0].ray, RayKind::Refraction).expect("a transmitted ray");
    let d = t.samples[0].ray.direction;
    assert!((0..3).all(|k| (through.direction[k] - d[k]).abs() < 1e-12));
}
