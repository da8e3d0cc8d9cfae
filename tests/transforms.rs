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
    assert_eq!(w.geometry.protos.len(), 1);
    assert_eq!(w.geometry.protos[0].tris.len(), t.len());
    assert_eq!(
        w.geometry.tris.len(),
        0,
        "no triangle is copied into the scene"
    );
    assert_eq!(w.geometry.instances.len(), n + 1);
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
