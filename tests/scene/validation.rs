//! One test per class of bad input: each is refused with the JSON path and the rule.

use raytree::{Scene, SceneErrorKind};
use serde_json::{Value, json};

fn base() -> Value {
    json!({
        "camera": {"eye": [0, 1, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "width": 8, "height": 6},
        "lights": [{"type": "point", "position": [2, 5, -3]}, {"type": "directional", "direction": [0, -1, 0]}],
        "materials": {"m": {"color": [1, 0, 0]}, "glass": {"transmission": 0.9, "ior": [1.5, 1.6, 1.7]}},
        "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
            {"type": "plane", "normal": [0, 1, 0], "offset": 1, "material": "m"},
            {"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]], "material": "m"},
            {"type": "polygon", "vertices": [[0, 0, 2], [1, 0, 2], [1, 1, 2], [0, 1, 2]], "material": "m"},
            {"type": "polyhedron", "planes": [
                {"normal": [1, 0, 0], "offset": -1}, {"normal": [-1, 0, 0], "offset": -1},
                {"normal": [0, 1, 0], "offset": -1}, {"normal": [0, -1, 0], "offset": -1},
                {"normal": [0, 0, 1], "offset": -1}, {"normal": [0, 0, -1], "offset": -1}], "material": "glass"},
            {"type": "quadric", "coefficients": [1, 1, 1, 0, 0, 0, 0, 0, 0, -1], "bounds": {"min": [-1, -1, -1], "max": [1, 1, 1]}, "material": "m"}
        ]
    })
}

/// Apply `edit` to the base scene and return the error's (path, message).
fn refuse(edit: impl FnOnce(&mut Value)) -> (String, String, SceneErrorKind) {
    let mut v = base();
    edit(&mut v);
    match Scene::from_json(&v.to_string()) {
        Ok(_) => panic!("scene was accepted: {v}"),
        Err(e) => {
            assert!(
                e.to_string().starts_with(&e.path),
                "display starts with the path: {e}"
            );
            (e.path, e.message, e.kind)
        }
    }
}

#[test]
fn the_base_scene_is_valid() {
    Scene::from_json(&base().to_string()).unwrap();
}

#[test]
fn negative_radius_is_refused_with_its_path() {
    let (path, msg, _) = refuse(|v| v["objects"][0]["radius"] = json!(-1));
    assert_eq!(path, "objects[0].radius");
    assert_eq!(msg, "must be a finite number > 0 (got -1)");
}

#[test]
fn unknown_field_is_refused_with_its_path() {
    let (path, msg, _) = refuse(|v| v["materials"]["m"]["shine"] = json!(3));
    assert_eq!(path, "materials.m.shine");
    assert!(msg.contains("unknown field"));
}

#[test]
fn wrong_type_is_refused_with_its_path() {
    let (path, msg, _) = refuse(|v| v["objects"][1]["offset"] = json!("far"));
    assert_eq!(path, "objects[1].offset");
    assert!(msg.contains("invalid type"), "{msg}");
}

#[test]
fn out_of_range_number_is_refused() {
    let (path, _, _) = refuse(|v| v["camera"]["fov_y"] = json!(180));
    assert_eq!(path, "camera.fov_y");
}

#[test]
fn zero_length_normal_is_refused() {
    let (path, msg, _) = refuse(|v| v["objects"][1]["normal"] = json!([0, 0, 0]));
    assert_eq!(path, "objects[1].normal");
    assert!(msg.contains("non-zero"));
}

#[test]
fn zero_length_light_direction_is_refused() {
    let (path, _, _) = refuse(|v| v["lights"][1]["direction"] = json!([0, 0, 0]));
    assert_eq!(path, "lights[1].direction");
}

#[test]
fn degenerate_camera_is_refused() {
    let (path, _, _) = refuse(|v| v["camera"]["up"] = json!([0, 1, -5]));
    assert_eq!(path, "camera.up");
    let (path, _, _) = refuse(|v| v["camera"]["look_at"] = json!([0, 1, -5]));
    assert_eq!(path, "camera.look_at");
    let (path, _, _) = refuse(|v| v["camera"]["width"] = json!(0));
    assert_eq!(path, "camera.width");
}

#[test]
fn unknown_material_is_refused() {
    let (path, msg, _) = refuse(|v| v["objects"][0]["material"] = json!("gold"));
    assert_eq!(path, "objects[0].material");
    assert!(msg.contains("\"gold\""));
}

#[test]
fn mesh_index_out_of_range_is_refused() {
    let (path, msg, _) = refuse(|v| v["objects"][2]["triangles"] = json!([[0, 1, 3]]));
    assert_eq!(path, "objects[2].triangles[0][2]");
    assert!(msg.contains("out of range"));
}

#[test]
fn mesh_normals_of_the_wrong_count_are_refused() {
    let (path, _, _) = refuse(|v| v["objects"][2]["normals"] = json!([[0, 0, 1]]));
    assert_eq!(path, "objects[2].normals");
}

#[test]
fn unbounded_polyhedron_is_refused() {
    let (path, msg, _) = refuse(|v| {
        v["objects"][4]["planes"].as_array_mut().unwrap().remove(5);
    });
    assert_eq!(path, "objects[4].planes");
    assert!(msg.contains("unbounded"), "{msg}");
}

#[test]
fn empty_polyhedron_is_refused() {
    let (path, msg, _) = refuse(|v| v["objects"][4]["planes"][0]["offset"] = json!(3));
    assert_eq!(path, "objects[4].planes");
    assert!(msg.contains("non-empty"), "{msg}");
}

#[test]
fn flat_polyhedron_is_refused() {
    // x <= -1 and x >= -1: a square of no thickness.
    let (path, msg, _) = refuse(|v| v["objects"][4]["planes"][0]["offset"] = json!(1));
    assert_eq!(path, "objects[4].planes");
    assert!(
        msg.contains("non-zero volume") && msg.contains("planes[0]"),
        "{msg}"
    );
}

#[test]
fn thin_tiny_and_distant_polyhedra_are_solids() {
    let accepted = |edit: &dyn Fn(&mut Value)| {
        let mut v = base();
        edit(&mut v);
        Scene::from_json(&v.to_string())
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    // A slab 1e-6 thick at unit scale.
    accepted(&|v| v["objects"][4]["planes"][0]["offset"] = json!(1.0 - 1e-6)).unwrap();
    // The cube at 1e-12 scale, and at unit size 1e6 away.
    for (size, shift) in [(1e-12, 0.0), (1.0, 1e6)] {
        accepted(&|v| {
            for p in v["objects"][4]["planes"].as_array_mut().unwrap() {
                let n: Vec<f64> = serde_json::from_value(p["normal"].clone()).unwrap();
                let toward = n.iter().sum::<f64>() * shift;
                p["offset"] = json!(-size - toward);
            }
        })
        .unwrap();
    }
}

#[test]
fn mesh_without_a_hittable_triangle_is_refused() {
    let (path, msg, _) = refuse(|v| v["objects"][2]["triangles"] = json!([]));
    assert_eq!(path, "objects[2].triangles");
    assert!(msg.contains("at least one"), "{msg}");
    let (path, msg, _) = refuse(|v| {
        v["objects"][2]["positions"] = json!([[0, 0, 0], [1, 0, 0], [2, 0, 0]]);
    });
    assert_eq!(path, "objects[2].triangles");
    assert!(msg.contains("non-zero area"), "{msg}");
}

#[test]
fn a_direction_too_short_to_normalise_says_so() {
    let (path, msg, _) = refuse(|v| v["lights"][1]["direction"] = json!([1e-300, 0, 0]));
    assert_eq!(path, "lights[1].direction");
    assert!(msg.contains("length of at least"), "{msg}");
    let mut v = base();
    v["lights"][1]["direction"] = json!([1e-150, 0, 0]);
    Scene::from_json(&v.to_string()).unwrap();
}

#[test]
fn non_planar_polygon_is_refused() {
    let (path, msg, _) = refuse(|v| v["objects"][3]["vertices"][2] = json!([1, 1, 2.5]));
    assert!(path.starts_with("objects[3].vertices["), "{path}");
    assert!(msg.contains("plane"), "{msg}");
}

#[test]
fn self_intersecting_polygon_is_refused() {
    let (path, msg, _) = refuse(|v| {
        v["objects"][3]["vertices"] = json!([[0, 0, 2], [1, 1, 2], [1, 0, 2], [0, 1, 2]])
    });
    assert_eq!(path, "objects[3].vertices");
    assert!(msg.contains("simple"), "{msg}");
}

#[test]
fn inverted_bounds_are_refused() {
    let (path, _, _) = refuse(|v| v["objects"][5]["bounds"]["max"][1] = json!(-2));
    assert_eq!(path, "objects[5].bounds.max[1]");
}

#[test]
fn reflectance_above_one_is_refused() {
    let (path, _, _) = refuse(|v| v["materials"]["m"]["color"][1] = json!(1.5));
    assert_eq!(path, "materials.m.color[1]");
}

#[test]
fn non_positive_ior_in_a_triple_is_refused() {
    let (path, _, _) = refuse(|v| v["materials"]["glass"]["ior"] = json!([1.5, 0, 1.6]));
    assert_eq!(path, "materials.glass.ior[1]");
}

#[test]
fn unknown_object_type_is_refused() {
    let (path, msg, _) = refuse(|v| v["objects"][0]["type"] = json!("torus"));
    assert_eq!(path, "objects[0].type");
    assert!(msg.contains("sphere"), "lists the known types: {msg}");
}

#[test]
fn missing_required_field_is_refused() {
    let (path, msg, _) = refuse(|v| {
        v.as_object_mut().unwrap().remove("objects");
    });
    assert_eq!(path, "objects");
    assert_eq!(msg, "is required");
}

#[test]
fn huge_coordinates_that_would_overflow_are_refused() {
    let (path, _, _) = refuse(|v| v["objects"][0]["center"] = json!([1e200, 0, 0]));
    assert_eq!(path, "objects[0].center[0]");
}

#[test]
fn malformed_json_is_a_syntax_error() {
    let e = Scene::from_json("{\"camera\": [").unwrap_err();
    assert_eq!(e.kind, SceneErrorKind::Syntax);
}

#[test]
fn samples_over_the_limit_are_a_limit_error() {
    let (path, msg, kind) = refuse(|v| v["render"] = json!({"samples": 100000}));
    assert_eq!(path, "render.samples");
    assert_eq!(kind, SceneErrorKind::Limit);
    assert!(msg.contains("4096"));
}

#[test]
fn a_wavelength_limit_below_the_default_spares_scenes_that_never_use_it() {
    let limits = raytree::Limits {
        max_wavelengths: 8,
        ..raytree::Limits::default()
    };
    // No spectral material: the default of render.wavelengths (16) is ignored, so is its
    // limit; another value over it is refused, as the served schema says.
    assert!(Scene::from_json_with_limits(&base().to_string(), &limits).is_ok());
    let mut plain = base();
    plain["render"] = json!({"wavelengths": 9});
    let e = Scene::from_json_with_limits(&plain.to_string(), &limits).unwrap_err();
    assert_eq!(e.path, "render.wavelengths");
    let mut v = base();
    v["materials"]["glass"]["ior"] = json!({"cauchy": [1.5, 0.01]});
    let e = Scene::from_json_with_limits(&v.to_string(), &limits).unwrap_err();
    assert_eq!(e.path, "render.wavelengths");
    v["render"] = json!({"wavelengths": 8});
    assert!(Scene::from_json_with_limits(&v.to_string(), &limits).is_ok());
}
