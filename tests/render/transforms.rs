//! Transforms, instances, cones and mesh sources, through the public API: placed objects
//! render like the same objects written out by hand, instances share one copy of their
//! geometry, and every bad placement is refused at its JSON path.

use raytree::film::to_srgb8;
use raytree::scene::Limits;
use raytree::{Scene, render, trace_pixel};
use serde_json::{Value, json};

fn scene(objects: Value, instances: Value) -> Value {
    json!({
        "camera": {"eye": [0, 2, -7], "look_at": [0, 0.8, 0], "fov_y": 40, "width": 96, "height": 72},
        "lights": [{"type": "point", "position": [-4, 7, -6]}],
        "materials": {
            "m": {"color": [0.9, 0.6, 0.3], "diffuse": 0.7, "specular": 0.3, "shininess": 30},
            "blue": {"color": [0.2, 0.3, 0.9], "diffuse": 0.8},
            "glass": {"color": [1, 1, 1], "diffuse": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.5}
        },
        "objects": objects,
        "instances": instances
    })
}

fn compile(v: &Value) -> Scene {
    Scene::from_json(&v.to_string()).unwrap_or_else(|e| panic!("{e}"))
}

fn pixels(v: &Value) -> Vec<u8> {
    let s = compile(v);
    to_srgb8(&render(&s.world, Default::default()).unwrap().pixels)
}

/// Channels differing by more than 2 levels, as a fraction of all.
fn differing(a: &[u8], b: &[u8]) -> f64 {
    a.iter().zip(b).filter(|(x, y)| x.abs_diff(**y) > 2).count() as f64 / a.len() as f64
}

fn cube() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let p = (0..8)
        .map(|i| {
            [
                (i & 1) as f64 - 0.5,
                ((i >> 1) & 1) as f64,
                ((i >> 2) & 1) as f64 - 0.5,
            ]
        })
        .collect();
    let t = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    (p, t)
}

fn placement() -> glam::DAffine3 {
    glam::DAffine3::from_scale_rotation_translation(
        glam::DVec3::new(1.5, 0.7, 1.2),
        glam::DQuat::from_axis_angle(glam::DVec3::new(0.3, 1.0, 0.2).normalize(), 0.6),
        glam::DVec3::new(0.4, 0.2, 0.5),
    )
}

const PLACE: &str = r#"{"scale": [1.5, 0.7, 1.2], "rotate": {"axis": [0.3, 1.0, 0.2], "degrees": 34.37746770784939}, "translate": [0.4, 0.2, 0.5]}"#;

#[test]
fn a_mesh_placed_by_a_transform_renders_as_its_vertices_moved_by_hand() {
    let (p, t) = cube();
    let place: Value = serde_json::from_str(PLACE).unwrap();
    let placed = scene(
        json!([{"type": "mesh", "positions": p, "triangles": t, "material": "m", "transform": place}]),
        json!([]),
    );
    // The same map as the scene's (degrees → radians as the compiler does).
    let deg: f64 = place["rotate"]["degrees"].as_f64().unwrap();
    let m = glam::DAffine3::from_scale_rotation_translation(
        glam::DVec3::new(1.5, 0.7, 1.2),
        glam::DQuat::from_axis_angle(
            glam::DVec3::new(0.3, 1.0, 0.2).normalize(),
            deg.to_radians(),
        ),
        glam::DVec3::new(0.4, 0.2, 0.5),
    );
    assert!((m.matrix3 - placement().matrix3).abs_diff_eq(glam::DMat3::ZERO, 1e-12));
    let moved: Vec<[f64; 3]> = p
        .iter()
        .map(|v| m.transform_point3(glam::DVec3::from_array(*v)).to_array())
        .collect();
    let by_hand = scene(
        json!([{"type": "mesh", "positions": moved, "triangles": t, "material": "m"}]),
        json!([]),
    );
    assert_eq!(pixels(&placed), pixels(&by_hand));
}

#[test]
fn an_instance_renders_like_the_object_placed_in_its_stead() {
    let (p, t) = cube();
    let place: Value = serde_json::from_str(PLACE).unwrap();
    // The cube itself far out of view, an instance of it where the baked one stands.
    let instanced = scene(
        json!([{"type": "mesh", "name": "cube", "positions": p, "triangles": t, "material": "m",
                "transform": {"translate": [0, -100, 0]}}]),
        json!([{"of": "cube", "transform": [{"translate": [0, 100, 0]}, place]}]),
    );
    let baked = scene(
        json!([{"type": "mesh", "positions": p, "triangles": t, "material": "m", "transform": place}]),
        json!([]),
    );
    let d = differing(&pixels(&instanced), &pixels(&baked));
    assert!(d < 0.005, "{:.2}% of channels differ", d * 100.0);
}

#[test]
fn a_sphere_under_a_similarity_is_the_sphere_moved_and_scaled() {
    let placed = scene(
        json!([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass",
                "transform": {"scale": 1.3, "rotate": {"axis": [1, 1, 0], "degrees": 40}, "translate": [0.2, 1.3, 0]}},
               {"type": "plane", "normal": [0, 1, 0], "material": "blue"}]),
        json!([]),
    );
    let plain = scene(
        json!([{"type": "sphere", "center": [0.2, 1.3, 0], "radius": 1.3, "material": "glass"},
               {"type": "plane", "normal": [0, 1, 0], "material": "blue"}]),
        json!([]),
    );
    let d = differing(&pixels(&placed), &pixels(&plain));
    assert!(d < 0.005, "{:.2}% of channels differ", d * 100.0);
}

#[test]
fn hits_on_an_ellipsoid_lie_on_it_and_instances_are_named_in_the_ray_tree() {
    let v = scene(
        json!([{"type": "sphere", "name": "egg", "center": [0, 0, 0], "radius": 1, "material": "m",
                "transform": {"scale": [1.6, 0.6, 1.0], "rotate": {"axis": [0, 0, 1], "degrees": 25}, "translate": [0, 1, 0]}}]),
        json!([{"of": "egg", "name": "small egg", "material": "blue", "transform": {"scale": 0.5, "translate": [-2.2, 0, 0]}}]),
    );
    let s = compile(&v);
    let inv = glam::DAffine3::from_scale_rotation_translation(
        glam::DVec3::new(1.6, 0.6, 1.0),
        glam::DQuat::from_rotation_z(25f64.to_radians()),
        glam::DVec3::new(0.0, 1.0, 0.0),
    )
    .inverse();
    let (mut on_egg, mut on_copy) = (0, 0);
    for y in (0..72).step_by(3) {
        for x in (0..96).step_by(3) {
            let tree = serde_json::to_value(trace_pixel(&s.world, x, y)).unwrap();
            let ray = &tree["samples"][0]["ray"];
            let hit = &ray["hit"];
            if hit.is_null() {
                continue;
            }
            let p =
                |k: &str| glam::DVec3::from_array(serde_json::from_value(hit[k].clone()).unwrap());
            let o = glam::DVec3::from_array(serde_json::from_value(ray["origin"].clone()).unwrap());
            let d =
                glam::DVec3::from_array(serde_json::from_value(ray["direction"].clone()).unwrap());
            let t = hit["t"].as_f64().unwrap();
            assert!((o + d * t - p("point")).length() < 1e-9 * (1.0 + t));
            assert_eq!(hit["object"], 0, "both name the object they copy");
            if hit["instance"].is_null() {
                on_egg += 1;
                assert_eq!(hit["name"], "egg");
                let q = inv.transform_point3(p("point"));
                assert!(
                    (q.length() - 1.0).abs() < 1e-12,
                    "{q} is off the unit sphere"
                );
            } else {
                on_copy += 1;
                assert_eq!(hit["instance"], 0);
                assert_eq!(hit["name"], "small egg");
                assert_eq!(hit["material"], "blue");
            }
        }
    }
    assert!(on_egg > 20 && on_copy > 5, "{on_egg} {on_copy}");
}

#[test]
fn instances_share_one_copy_of_their_mesh() {
    let (p, t) = raytree::bench::bumpy_sphere_mesh(40, 64);
    let n = 20_000;
    let instances: Vec<Value> = (0..n)
        .map(|i| json!({"of": "ball", "transform": {"scale": 0.05, "translate": [(i % 200) as f64 * 0.2 - 20.0, 0.05, (i / 200) as f64 * 0.2]}}))
        .collect();
    let v = scene(
        json!([{"type": "mesh", "name": "ball", "positions": p, "triangles": t, "material": "m"}]),
        json!(instances),
    );
    let s = compile(&v);
    let w = &s.world;
    // The mesh where it stands, and once more in the prototype every instance shares.
    assert_eq!(w.geometry.protos.len(), 1);
    assert_eq!(w.geometry.protos[0].tris.len(), t.len());
    assert_eq!(
        w.geometry.tris.len(),
        t.len(),
        "the object keeps its own copy, and no instance adds one"
    );
    assert_eq!(w.geometry.instances.len(), n);
    // What each instance costs, well under one copy of the 5k-triangle mesh.
    let per_instance = w.approx_bytes() as f64 / n as f64;
    assert!(per_instance < 1024.0, "{per_instance} bytes per instance");
    let img = render(w, Default::default()).unwrap();
    assert!(img.stats.rays.shadow > 0);
}

#[test]
fn a_cone_in_nff_is_an_open_cone_and_a_cylinder_has_its_radius() {
    let nff = "v\nfrom 0 1 -6\nat 0 1 0\nup 0 1 0\nangle 40\nhither 1\nresolution 64 48\n\
               b 0 0 0\nl -4 8 -6\nf 0.8 0.3 0.2 0.7 0.3 30 0 1\nc\n0 0 0 1\n0 2 0 1\n";
    let conv = raytree::formats::nff::read(nff).unwrap();
    assert_eq!(conv.scene["objects"][0]["type"], "cone");
    let s = compile(&conv.scene);
    let mut hits = 0;
    for x in 0..64 {
        let tree = serde_json::to_value(trace_pixel(&s.world, x, 24)).unwrap();
        let hit = &tree["samples"][0]["ray"]["hit"];
        if let Some(p) = hit["point"].as_array() {
            let (px, pz) = (p[0].as_f64().unwrap(), p[2].as_f64().unwrap());
            assert!(((px * px + pz * pz).sqrt() - 1.0).abs() < 1e-12);
            hits += 1;
        }
    }
    assert!(hits > 10);
}

#[test]
fn bad_placements_and_sources_are_refused_at_their_path() {
    let sphere =
        json!({"type": "sphere", "name": "s", "center": [0, 0, 0], "radius": 1, "material": "m"});
    let cases: Vec<(Value, Value, &str)> = vec![
        (
            json!([sphere]),
            json!([{"of": "nothing"}]),
            "instances[0].of",
        ),
        (
            json!([sphere, sphere]),
            json!([{"of": "s"}]),
            "instances[0].of",
        ),
        (
            json!([sphere]),
            json!([{"of": "s", "material": "gold"}]),
            "instances[0].material",
        ),
        (
            json!([sphere]),
            json!([{"of": "s", "transform": {"scale": [1, 0, 1]}}]),
            "instances[0].transform.scale",
        ),
        (
            json!([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m",
                    "transform": [{"translate": [1, 2, 3]}, {"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]]}]}]),
            json!([]),
            "objects[0].transform",
        ),
        (
            json!([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m", "transform": {"spin": 3}}]),
            json!([]),
            "objects[0].transform",
        ),
        (
            json!([{"type": "cone", "base": [0, 0, 0], "base_radius": 1, "apex": [0, 0, 0], "apex_radius": 1, "material": "m"}]),
            json!([]),
            "objects[0].apex",
        ),
        (
            json!([{"type": "cone", "base": [0, 0, 0], "base_radius": -1, "apex": [0, 1, 0], "apex_radius": 1, "material": "m"}]),
            json!([]),
            "objects[0].base_radius",
        ),
        (
            json!([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
                    "groups": [{"first": 0, "material": "gold"}], "material": "m"}]),
            json!([]),
            "objects[0].groups[0].material",
        ),
    ];
    for (objects, instances, path) in cases {
        let v = scene(objects, instances);
        let e = Scene::from_json_with_limits(&v.to_string(), &Limits::default()).unwrap_err();
        assert!(e.path.starts_with(path), "{path}: got {e}");
    }
}

#[test]
fn a_mesh_with_groups_shades_each_run_in_its_material() {
    let obj = "v -1 0 0\nv 1 0 0\nv 1 2 0\nv -1 2 0\nusemtl blue\nf 1 2 3\nusemtl other\nf 1 3 4\n";
    let mut desc = Scene::parse(
        &scene(
            json!([{"type": "mesh", "name": "quad", "obj": obj, "material": "m"}]),
            json!([]),
        )
        .to_string(),
    )
    .unwrap();
    raytree::formats::assets::resolve(&mut desc, &raytree::formats::assets::Assets::none(), 100)
        .unwrap();
    let s = Scene::from_desc(desc, &Limits::default()).unwrap();
    let mut materials = std::collections::BTreeSet::new();
    for x in (0..96).step_by(4) {
        for y in (0..72).step_by(4) {
            let tree = serde_json::to_value(trace_pixel(&s.world, x, y)).unwrap();
            let hit = &tree["samples"][0]["ray"]["hit"];
            if let Some(m) = hit["material"].as_str() {
                assert_eq!(hit["object"], 0);
                let primitive = hit["primitive"].as_u64().unwrap();
                assert_eq!(
                    m,
                    if primitive == 0 { "blue" } else { "m" },
                    "triangle {primitive}"
                );
                materials.insert(m.to_owned());
            }
        }
    }
    assert_eq!(materials.len(), 2);
}

/// The two placements the placed-object tests use: neither is a similarity.
fn skewed_placements() -> [(Value, glam::DAffine3); 2] {
    let (axis, deg) = (glam::DVec3::new(0.3, 1.0, 0.2), 35.0f64);
    let scaled = glam::DAffine3::from_translation(glam::DVec3::new(0.2, 0.9, 0.1))
        * glam::DAffine3::from_axis_angle(axis.normalize(), deg.to_radians())
        * glam::DAffine3::from_scale(glam::DVec3::new(1.6, 0.6, 1.1));
    let rows = [
        [1.0, 0.45, 0.0, -0.1],
        [0.0, 0.8, 0.0, 0.9],
        [0.3, 0.0, 1.2, 0.2],
    ];
    let sheared = glam::DAffine3::from_cols_array(&[
        rows[0][0], rows[1][0], rows[2][0], rows[0][1], rows[1][1], rows[2][1], rows[0][2],
        rows[1][2], rows[2][2], rows[0][3], rows[1][3], rows[2][3],
    ]);
    [
        (
            json!({"scale": [1.6, 0.6, 1.1], "rotate": {"axis": axis.to_array(), "degrees": deg},
                   "translate": [0.2, 0.9, 0.1]}),
            scaled,
        ),
        (
            json!({"matrix": [rows[0], rows[1], rows[2], [0.0, 0.0, 0.0, 1.0]]}),
            sheared,
        ),
    ]
}

/// The symmetric 4×4 matrix of a quadric's ten coefficients (POV-Ray's order), and back.
fn quadric_matrix(k: &[f64]) -> glam::DMat4 {
    glam::DMat4::from_cols_array(&[
        k[0],
        k[3] / 2.0,
        k[4] / 2.0,
        k[6] / 2.0,
        k[3] / 2.0,
        k[1],
        k[5] / 2.0,
        k[7] / 2.0,
        k[4] / 2.0,
        k[5] / 2.0,
        k[2],
        k[8] / 2.0,
        k[6] / 2.0,
        k[7] / 2.0,
        k[8] / 2.0,
        k[9],
    ])
}

fn quadric_coefficients(q: glam::DMat4) -> Vec<f64> {
    let e = |r: usize, c: usize| q.col(c)[r];
    vec![
        e(0, 0),
        e(1, 1),
        e(2, 2),
        2.0 * e(0, 1),
        2.0 * e(0, 2),
        2.0 * e(1, 2),
        2.0 * e(0, 3),
        2.0 * e(1, 3),
        2.0 * e(2, 3),
        e(3, 3),
    ]
}

/// `o` with its geometry moved by `m` by hand, where its type allows it (None for a cone:
/// its image under a non-similarity is no cone). Normals go by the inverse transpose.
fn baked(o: &Value, m: glam::DAffine3) -> Option<Value> {
    let v3 = |v: &Value| glam::DVec3::from_array(serde_json::from_value(v.clone()).unwrap());
    let point = |v: &Value| m.transform_point3(v3(v)).to_array();
    let inv_t = m.matrix3.inverse().transpose();
    let mut out = o.clone();
    let plane = |n: glam::DVec3, d: f64| {
        // n·x + d = 0 with x = m⁻¹(w): (m⁻ᵀn)·w + d − (m⁻ᵀn)·t = 0.
        let n2 = inv_t * n;
        (n2, d - n2.dot(m.translation))
    };
    let h = glam::DMat4::from(m).inverse();
    let world_box = |lo: glam::DVec3, hi: glam::DVec3| {
        let mut b = (glam::DVec3::INFINITY, glam::DVec3::NEG_INFINITY);
        for i in 0..8 {
            let c =
                glam::DVec3::select(glam::BVec3::new(i & 1 == 1, i & 2 == 2, i & 4 == 4), hi, lo);
            let w = m.transform_point3(c);
            b = (b.0.min(w), b.1.max(w));
        }
        json!({"min": b.0.to_array(), "max": b.1.to_array()})
    };
    match o["type"].as_str().unwrap() {
        "sphere" => {
            let (c, r) = (v3(&o["center"]), o["radius"].as_f64().unwrap());
            let k = [
                1.0,
                1.0,
                1.0,
                0.0,
                0.0,
                0.0,
                -2.0 * c.x,
                -2.0 * c.y,
                -2.0 * c.z,
                c.length_squared() - r * r,
            ];
            let q = h.transpose() * quadric_matrix(&k) * h;
            let pad = glam::DVec3::splat(r * 1.5);
            out = json!({"type": "quadric", "coefficients": quadric_coefficients(q),
                         "bounds": world_box(c - pad, c + pad), "material": o["material"]});
        }
        "quadric" => {
            // An ellipsoid well inside its bounds: any box holding its image clips nothing.
            let k: Vec<f64> = serde_json::from_value(o["coefficients"].clone()).unwrap();
            let q = h.transpose() * quadric_matrix(&k) * h;
            out["coefficients"] = json!(quadric_coefficients(q));
            out["bounds"] = world_box(v3(&o["bounds"]["min"]), v3(&o["bounds"]["max"]));
        }
        "polyhedron" => {
            for pl in out["planes"].as_array_mut().unwrap() {
                let (n, d) = plane(v3(&pl["normal"]), pl["offset"].as_f64().unwrap());
                *pl = json!({"normal": n.to_array(), "offset": d});
            }
        }
        "box" => {
            let (lo, hi) = (v3(&o["min"]), v3(&o["max"]));
            let mut planes = Vec::new();
            for i in 0..3 {
                let e = glam::DVec3::AXES[i];
                for (n, d) in [plane(e, -hi[i]), plane(-e, lo[i])] {
                    planes.push(json!({"normal": n.to_array(), "offset": d}));
                }
            }
            out = json!({"type": "polyhedron", "planes": planes, "material": o["material"]});
        }
        "plane" => {
            let (n, d) = plane(v3(&o["normal"]), o["offset"].as_f64().unwrap_or(0.0));
            out["normal"] = json!(n.to_array());
            out["offset"] = json!(d);
        }
        "polygon" | "triangle" => {
            let v: Vec<_> = o["vertices"]
                .as_array()
                .unwrap()
                .iter()
                .map(point)
                .collect();
            out["vertices"] = json!(v);
        }
        "mesh" => {
            let v: Vec<_> = o["positions"]
                .as_array()
                .unwrap()
                .iter()
                .map(point)
                .collect();
            out["positions"] = json!(v);
            if let Some(ns) = o.get("normals") {
                let ns: Vec<_> = ns
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|n| (inv_t * v3(n)).normalize().to_array())
                    .collect();
                out["normals"] = json!(ns);
            }
        }
        _ => return None,
    }
    Some(out)
}

/// One object of every type, in its own space around the origin.
fn every_type() -> Vec<Value> {
    let (p, t) = cube();
    let centred: Vec<[f64; 3]> = p
        .iter()
        .map(|v| [v[0] * 1.4, (v[1] - 0.5) * 1.4, v[2] * 1.4])
        .collect();
    let outward: Vec<[f64; 3]> = centred
        .iter()
        .map(|v| {
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            [v[0] / l + 0.1, v[1] / l, v[2] / l - 0.05]
        })
        .collect();
    let faces = |n: &[f64; 3], d: f64| json!({"normal": n, "offset": d});
    vec![
        json!({"type": "sphere", "center": [0, 0, 0], "radius": 0.8}),
        json!({"type": "quadric", "coefficients": [0.5, 1.0, 0.8, 0.2, 0, 0, 0.05, 0, 0, -0.5],
               "bounds": {"min": [-1.5, -1.5, -1.5], "max": [1.5, 1.5, 1.5]}}),
        json!({"type": "polyhedron", "planes": [faces(&[1.0, 1.0, 1.0], -0.8), faces(&[1.0, -1.0, -1.0], -0.8),
                                                faces(&[-1.0, 1.0, -1.0], -0.8), faces(&[-1.0, -1.0, 1.0], -0.8),
                                                faces(&[0.0, 1.0, 0.0], -0.6)]}),
        json!({"type": "box", "min": [-0.6, -0.5, -0.4], "max": [0.6, 0.5, 0.4]}),
        json!({"type": "polygon", "vertices": [[-0.8, -0.6, 0.2], [0.8, -0.6, 0.2], [0.8, 0.6, 0.2],
                                               [0.0, 0.1, 0.2], [-0.8, 0.6, 0.2]]}),
        json!({"type": "triangle", "vertices": [[-1.1, -0.8, 0.1], [1.2, -0.6, 0.3], [0.0, 1.0, 0.0]]}),
        json!({"type": "mesh", "positions": centred, "triangles": t}),
        json!({"type": "mesh", "positions": centred, "triangles": t, "normals": outward}),
        json!({"type": "plane", "normal": [0.05, 1, 0], "offset": 1.5}),
        json!({"type": "cone", "base": [0, -0.6, 0], "base_radius": 0.7, "apex": [0.1, 0.7, 0], "apex_radius": 0.2}),
    ]
}

fn with(o: &Value, material: &str, extra: Value) -> Value {
    let mut o = o.clone();
    o["material"] = json!(material);
    for (k, v) in extra.as_object().unwrap() {
        o[k] = v.clone();
    }
    o
}

fn max_channel_difference(a: &[u8], b: &[u8]) -> u8 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

/// How `o` is placed for the comparisons: by `place` (its own transform); by an instance of
/// a copy that stands elsewhere (the instance's transform undoing the copy's own); and with
/// an instance of it out of view. An infinite plane is never out of view: its copies are
/// moved down, parallel to it, behind it from the camera and the light.
fn placements_of(o: &Value, place: &Value) -> (Value, Value, Value, Value) {
    if o["type"] == "plane" {
        (
            json!([place, {"translate": [0, -100, 0]}]),
            json!({"translate": [0, 100, 0]}),
            json!({"translate": [0, -10000, 0]}),
            place.clone(),
        )
    } else {
        (
            json!({"translate": [0, -100, 0]}),
            json!([{"translate": [0, 100, 0]}, place]),
            json!({"translate": [0, 0, -10000]}),
            place.clone(),
        )
    }
}

/// The contract's "Placed objects": an object placed by its own transform, the same object
/// moved by hand (where its type allows), an instance of a copy of it standing elsewhere, and
/// the placed object with an instance of it far out of view all render alike; the last pair
/// bit for bit, as an instance never changes the object it copies.
#[test]
fn every_object_type_renders_alike_however_it_is_placed() {
    for (place, m) in skewed_placements() {
        for o in every_type() {
            let kind = o["type"].as_str().unwrap().to_owned();
            let (hidden, back, away, place) = placements_of(&o, &place);
            let own = scene(
                json!([with(&o, "m", json!({"name": "it", "transform": place}))]),
                json!([]),
            );
            let reference = pixels(&own);
            let copied = scene(
                json!([with(&o, "m", json!({"name": "it", "transform": place}))]),
                json!([{"of": "it", "transform": away}]),
            );
            let changed = pixels(&copied)
                .chunks(3)
                .zip(reference.chunks(3))
                .filter(|(a, b)| a != b)
                .count();
            assert!(
                changed == 0,
                "{kind} under {place}: an instance out of view changed {changed} of the object's pixels"
            );
            let instance = scene(
                json!([with(&o, "m", json!({"name": "it", "transform": hidden}))]),
                json!([{"of": "it", "transform": back}]),
            );
            let d = max_channel_difference(&pixels(&instance), &reference);
            assert!(
                d <= 2,
                "{kind} under {place}: the instance differs by {d}/255"
            );
            if let Some(b) = baked(&with(&o, "m", json!({})), m) {
                let d = max_channel_difference(&pixels(&scene(json!([b]), json!([]))), &reference);
                assert!(
                    d <= 2,
                    "{kind} under {place}: moved by hand it differs by {d}/255"
                );
            }
            assert!(
                reference.chunks(3).filter(|p| p != &[0, 0, 0]).count() > 200,
                "{kind} under {place} is hardly in view"
            );
        }
    }
}

/// A checker is read in the object's own space: placed by its transform or by an instance, the
/// pattern moves with the object, the ray tree gives the own-space point it was read at, and
/// the renders of each way agree.
#[test]
fn a_texture_moves_with_its_placed_object() {
    let checker = json!({"color": [1, 1, 1], "ambient": 0.3, "diffuse": 0.7,
                         "texture": {"type": "checker", "size": 0.3, "colors": [[1, 0.9, 0.1], [0.1, 0.2, 0.9]]}});
    let textured = |v: Value| {
        let mut v = v;
        v["materials"]["tex"] = checker.clone();
        v
    };
    for (place, m) in skewed_placements() {
        let inv = m.inverse();
        for o in every_type() {
            let kind = o["type"].as_str().unwrap().to_owned();
            let (hidden, back, _, place) = placements_of(&o, &place);
            let own = textured(scene(
                json!([with(&o, "tex", json!({"name": "it", "transform": place}))]),
                json!([]),
            ));
            let instance = textured(scene(
                json!([with(&o, "tex", json!({"name": "it", "transform": hidden}))]),
                json!([{"of": "it", "transform": back}]),
            ));
            let reference = pixels(&own);
            let d = max_channel_difference(&pixels(&instance), &reference);
            assert!(
                d <= 2,
                "{kind} under {place}: the instance differs by {d}/255"
            );
            // The pattern is that of the object's own space: the point each hit reports it
            // was read at is its scene point carried back.
            let (s, si) = (compile(&own), compile(&instance));
            let mut seen = 0;
            for y in (0..72).step_by(3) {
                for x in (0..96).step_by(3) {
                    for w in [&s.world, &si.world] {
                        let tree = serde_json::to_value(trace_pixel(w, x, y)).unwrap();
                        let hit = &tree["samples"][0]["ray"]["hit"];
                        if hit.is_null() {
                            continue;
                        }
                        let at = |k: &str| {
                            glam::DVec3::from_array(serde_json::from_value(hit[k].clone()).unwrap())
                        };
                        let (p, q) = (at("point"), at("texture_point"));
                        let want = inv.transform_point3(p);
                        assert!(
                            (q - want).length() < 1e-9 * (1.0 + p.length()),
                            "{kind}: read at {q}, the point carried back is {want}"
                        );
                        seen += 1;
                    }
                }
            }
            assert!(seen > 40, "{kind}: {seen} hits");
        }
    }
    // Untransformed, the texture is read at the scene point (every scene without
    // transforms renders as before).
    let plain = textured(scene(
        json!([{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "tex"}]),
        json!([]),
    ));
    let s = compile(&plain);
    let tree = serde_json::to_value(trace_pixel(&s.world, 48, 36)).unwrap();
    let hit = &tree["samples"][0]["ray"]["hit"];
    assert_eq!(hit["texture_point"], hit["point"]);
}

/// A mesh whose groups give it several materials keeps them, on the object and on every
/// instance of it; an instance's `material` replaces only the mesh's own (the triangles no
/// group covers).
#[test]
fn instances_keep_a_meshs_groups_and_replace_only_its_own_material() {
    let quad = json!({"type": "mesh", "name": "quad", "material": "m",
                      "positions": [[-1, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 1, 0], [-1, 2, 0], [1, 2, 0]],
                      "triangles": [[0, 1, 2], [0, 2, 3], [3, 2, 5], [3, 5, 4]],
                      "groups": [{"first": 0, "material": "blue"}, {"first": 1, "material": "m"}, {"first": 2, "material": "glass"}]});
    let alone = scene(json!([quad]), json!([]));
    let copied = scene(
        json!([quad]),
        json!([{"of": "quad", "material": "blue", "transform": {"translate": [2.5, 0, 0]}},
               {"of": "quad", "transform": {"translate": [0, 0, -10000]}}]),
    );
    assert_eq!(
        pixels(&scene(
            json!([quad]),
            json!([{"of": "quad", "transform": {"translate": [0, 0, -10000]}}])
        )),
        pixels(&alone),
        "an instance changed the pixels of the mesh it copies"
    );
    let s = compile(&copied);
    let mut seen = std::collections::BTreeSet::new();
    for y in 0..72 {
        for x in 0..96 {
            let tree = serde_json::to_value(trace_pixel(&s.world, x, y)).unwrap();
            let hit = &tree["samples"][0]["ray"]["hit"];
            let Some(material) = hit["material"].as_str() else {
                continue;
            };
            let primitive = hit["primitive"].as_u64().unwrap();
            let instance = hit["instance"].as_u64();
            // Triangle 0 is blue, 1 in the mesh's own material, 2 and 3 glass; the instance
            // in blue changes none of them (every triangle is covered by a group).
            let want = match primitive {
                0 => "blue",
                1 => "m",
                _ => "glass",
            };
            assert_eq!(material, want, "triangle {primitive} of {instance:?}");
            seen.insert((instance, primitive));
        }
    }
    assert!(seen.iter().any(|s| s.0 == Some(0)) && seen.iter().any(|s| s.0.is_none()));
    // Where no group covers a triangle, the instance's material takes it.
    let partly = json!({"type": "mesh", "name": "quad", "material": "m",
                        "positions": [[-1, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 1, 0]],
                        "triangles": [[0, 1, 2], [0, 2, 3]],
                        "groups": [{"first": 1, "material": "glass"}]});
    let v = scene(
        json!([partly]),
        json!([{"of": "quad", "material": "blue", "transform": {"translate": [2.5, 0, 0]}}]),
    );
    let s = compile(&v);
    let mut materials = std::collections::BTreeSet::new();
    for y in 0..72 {
        for x in 0..96 {
            let tree = serde_json::to_value(trace_pixel(&s.world, x, y)).unwrap();
            let hit = &tree["samples"][0]["ray"]["hit"];
            if let Some(m) = hit["material"].as_str() {
                let want = match (hit["primitive"].as_u64(), hit["instance"].is_null()) {
                    (Some(1), _) => "glass",
                    (_, true) => "m",
                    _ => "blue",
                };
                assert_eq!(m, want);
                materials.insert(m.to_owned());
            }
        }
    }
    assert_eq!(materials.len(), 3);
}

/// A feeler through a mesh whose groups give it several materials counts each (object,
/// material) pair it crosses once: two runs of one glass material are one filter, a run of
/// another glass a second; an instance of it counts its own pairs, alike.
#[test]
fn a_feeler_counts_each_object_and_material_it_crosses_once() {
    // A closed box of two runs (its −z half and +z half) between a floor point and the light.
    let (p, t) = cube();
    let slab = |groups: Value| {
        json!({"type": "mesh", "name": "slab", "material": "g1", "positions": p, "triangles": t,
               "groups": groups, "transform": {"scale": [3, 0.2, 3], "translate": [0, 2, 0]}})
    };
    let v = |groups: Value, instances: Value| {
        json!({
            "camera": {"eye": [0, 1, -3], "look_at": [0, 0, 0], "fov_y": 30, "width": 8, "height": 8},
            "lights": [{"type": "point", "position": [0, 8, 0]}],
            "materials": {
                "g1": {"color": [1, 1, 1], "diffuse": 0, "transmission": 0.5, "ior": 1},
                "g2": {"color": [1, 1, 1], "diffuse": 0, "transmission": 0.8, "ior": 1},
                "floor": {"color": [1, 1, 1], "diffuse": 1, "ambient": 0}
            },
            "objects": [{"type": "plane", "normal": [0, 1, 0], "material": "floor"}, slab(groups)],
            "instances": instances
        })
    };
    let feeler = |scene: &Value| {
        let s = compile(scene);
        let tree = serde_json::to_value(trace_pixel(&s.world, 4, 4)).unwrap();
        let rays = tree["samples"][0]["ray"]["shadow_rays"].clone();
        assert_eq!(rays.as_array().unwrap().len(), 1, "{tree}");
        rays[0]["transmittance"][0].as_f64().unwrap()
    };
    // Triangles 0–5 and 6–11: each half of the box, crossed once each by the feeler.
    let same = json!([{"first": 0, "material": "g1"}, {"first": 6, "material": "g1"}]);
    let two = json!([{"first": 0, "material": "g1"}, {"first": 6, "material": "g2"}]);
    assert_eq!(feeler(&v(json!([]), json!([]))), 0.5);
    assert_eq!(feeler(&v(same.clone(), json!([]))), 0.5);
    assert_eq!(feeler(&v(two.clone(), json!([]))), 0.5 * 0.8);
    // An instance standing where the slab is, the slab itself moved away.
    let in_place = |groups: Value| {
        let mut s = v(
            groups,
            json!([{"of": "slab", "transform": [{"translate": [0, 0, -10000]}]}]),
        );
        s["objects"][1]["transform"] = json!([{"scale": [3, 0.2, 3], "translate": [0, 2, 10000]}]);
        s
    };
    assert_eq!(feeler(&in_place(same)), 0.5);
    assert_eq!(feeler(&in_place(two)), 0.5 * 0.8);
}
