//! Extreme values through every number of a scene: each is either refused with its path or
//! renders an image and a ray tree free of NaN and infinity.

use raytree::render::Node;
use raytree::{Limits, Scene, render, trace_pixel};
use serde_json::{Value, json};

/// One of everything: every object type, every kind of material, both kinds of light.
fn base() -> Value {
    json!({
        "camera": {"eye": [0.3, 1.5, -6], "look_at": [0, 0.6, 0], "up": [0, 1, 0], "fov_y": 50, "width": 6, "height": 4},
        "render": {"max_depth": 5, "min_weight": 0.001, "samples": 1, "seed": 1, "wavelengths": 3},
        "background": [0.2, 0.3, 0.4],
        "ambient": [0.1, 0.1, 0.1],
        "lights": [
            {"type": "point", "position": [2, 5, -3], "color": [1, 1, 1]},
            {"type": "directional", "direction": [-1, -1, 0.5], "color": [0.5, 0.5, 0.5], "angular_radius": 5}
        ],
        "materials": {
            "matte": {"color": [0.8, 0.2, 0.1], "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 30,
                      "texture": {"type": "checker", "size": 1, "colors": [[1, 1, 1], [0, 0, 0]]}},
            "glass": {"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0.1, "shininess": 100,
                      "transmission": 0.9, "ior": 1.5, "fresnel": true},
            "prism": {"diffuse": 0, "specular": 0.05, "transmission": 0.9, "ior": [1.5, 1.6, 1.7]},
            "spectral": {"diffuse": 0, "specular": 0.05, "transmission": 0.9, "ior": {"cauchy": [1.5, 0.01]}},
            "flint": {"diffuse": 0, "specular": 0.05, "transmission": 0.9,
                      "ior": {"sellmeier": {"b": [1.03, 0.23, 1.01], "c": [0.006, 0.02, 103.5]}}},
            "mirror": {"color": [0.9, 0.9, 0.9], "diffuse": 0.1, "specular": 0.8, "ior": 2.0, "fresnel": true}
        },
        "objects": [
            {"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "matte"},
            {"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "glass"},
            {"type": "quadric", "coefficients": [1, 1, 1, 0, 0, 0, 0, 0, 0, -0.25],
             "bounds": {"min": [-1, -1, -1], "max": [1, 1, 1]}, "material": "prism"},
            {"type": "polyhedron", "planes": [{"normal": [1, 1, 1], "offset": -1}, {"normal": [-1, -1, 1], "offset": -1},
                                              {"normal": [-1, 1, -1], "offset": -1}, {"normal": [1, -1, -1], "offset": -1}],
             "material": "spectral"},
            {"type": "box", "min": [1, 0, 1], "max": [2, 1, 2], "material": "flint"},
            {"type": "polygon", "vertices": [[-2, 0, 2], [-1, 0, 2], [-1, 1, 2], [-2, 1, 2]], "material": "mirror"},
            {"type": "triangle", "vertices": [[2, 0, -1], [3, 0, -1], [2, 1, -1]], "material": "glass"},
            {"type": "mesh", "positions": [[-3, 0, 0], [-2, 0, 0], [-2, 1, 0], [-3, 1, 0]], "triangles": [[0, 1, 2], [0, 2, 3]],
             "normals": [[0, 0, -1], [0, 0.2, -1], [0.1, 0, -1], [0, 0, -1]], "material": "matte"}
        ]
    })
}

/// Paths of every number in `v`.
fn number_paths(v: &Value, at: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
    match v {
        Value::Number(_) => out.push(at.clone()),
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                at.push(json!(i));
                number_paths(x, at, out);
                at.pop();
            }
        }
        Value::Object(o) => {
            for (k, x) in o {
                at.push(json!(k));
                number_paths(x, at, out);
                at.pop();
            }
        }
        _ => {}
    }
}

fn set(v: &mut Value, path: &[Value], x: f64) {
    let mut cur = v;
    for p in path {
        cur = match p {
            Value::String(k) => &mut cur[k.as_str()],
            Value::Number(i) => &mut cur[i.as_u64().unwrap() as usize],
            _ => unreachable!(),
        };
    }
    *cur = json!(x);
}

fn finite3(v: &[f64; 3]) -> bool {
    v.iter().all(|c| c.is_finite())
}

/// Every colour, weight, coefficient, position and direction of the tree is finite.
fn check(n: &Node, what: &str) {
    for (name, v) in [
        ("weight", n.weight.0),
        ("coefficient", n.coefficient.0),
        ("origin", n.origin),
        ("direction", n.direction),
        ("local", n.local.0),
        ("color", n.color.0),
    ] {
        assert!(finite3(&v), "{what}: node {name} {v:?}");
    }
    if let Some(h) = &n.hit {
        assert!(
            h.t.is_finite() && finite3(&h.point) && finite3(&h.normal),
            "{what}: hit {h:?}"
        );
    }
    for s in &n.shadow_rays {
        assert!(
            finite3(&s.transmittance.0) && finite3(&s.direction),
            "{what}: shadow {s:?}"
        );
    }
    for c in &n.children {
        check(c, what);
    }
}

fn render_and_trace(v: &Value, what: &str) {
    let Ok(scene) = Scene::from_value(v.clone(), &Limits::default()) else {
        return;
    };
    let img = render(&scene.world, Default::default()).unwrap();
    for p in &img.pixels {
        assert!(finite3(&p.0), "{what}: pixel {p:?}");
    }
    let (w, h) = (scene.world.camera.width, scene.world.camera.height);
    for (x, y) in [(0, 0), (w / 2, h / 2), (w - 1, h - 1)] {
        let t = trace_pixel(&scene.world, x, y);
        assert!(finite3(&t.color.0), "{what}: trace colour");
        for s in t.samples.iter().chain(&t.probes) {
            check(&s.ray, what);
        }
    }
}

#[test]
fn every_number_at_an_extreme_is_refused_or_renders_finite() {
    let base = base();
    let mut paths = Vec::new();
    number_paths(&base, &mut Vec::new(), &mut paths);
    assert!(paths.len() > 120, "{} numbers", paths.len());
    let extremes = [
        1e100, -1e100, 1e300, 1e6, 1e3, 999.0, 100.0, 1e-300, 0.0, -0.0,
    ];
    let (mut accepted, mut refused) = (0, 0);
    for p in &paths {
        // Sizes of the image and counts stay small: the sweep is about magnitudes.
        let key = p.last().and_then(Value::as_str).unwrap_or("");
        if matches!(
            key,
            "width" | "height" | "max_depth" | "samples" | "wavelengths"
        ) {
            continue;
        }
        for &x in &extremes {
            let mut v = base.clone();
            set(&mut v, p, x);
            let what = format!("{p:?} = {x:e}");
            match Scene::from_value(v.clone(), &Limits::default()) {
                Ok(_) => {
                    accepted += 1;
                    render_and_trace(&v, &what);
                }
                Err(e) => {
                    refused += 1;
                    assert!(!e.path.is_empty(), "{what}: error without a path: {e}");
                    assert!(e.message.len() < 200, "{what}: {e}");
                }
            }
        }
    }
    assert!(
        accepted > 500 && refused > 300,
        "{accepted} accepted, {refused} refused"
    );
}

#[test]
fn every_coefficient_at_its_bound_at_once_stays_finite() {
    let mut v = base();
    for m in v["materials"].as_object_mut().unwrap().values_mut() {
        m["ambient"] = json!(1e6);
        m["diffuse"] = json!(1e6);
        m["specular"] = json!(1e3);
        m["transmission"] = json!(1e3);
        m["shininess"] = json!(1e6);
    }
    for l in v["lights"].as_array_mut().unwrap() {
        l["color"] = json!([1e6, 1e6, 1e6]);
    }
    v["ambient"] = json!([1e6, 1e6, 1e6]);
    v["background"] = json!([1e6, 1e6, 1e6]);
    v["render"]["min_weight"] = json!(0);
    render_and_trace(&v, "all at their bounds");
    // The deepest a ray tree may go, one branch per level: two facing mirrors of Ks = 1000.
    let mirrors = json!({
        "camera": {"eye": [0, 0, 0], "look_at": [0, 0, 1], "width": 2, "height": 2},
        "render": {"max_depth": 64, "min_weight": 0},
        "background": [1e6, 1e6, 1e6],
        "lights": [{"type": "point", "position": [0, 0.5, 0], "color": [1e6, 1e6, 1e6]}],
        "materials": {"m": {"ambient": 1e6, "diffuse": 1e6, "specular": 1e3}},
        "objects": [
            {"type": "plane", "normal": [0, 0, 1], "offset": -1, "material": "m"},
            {"type": "plane", "normal": [0, 0, -1], "offset": -1, "material": "m"}
        ]
    });
    render_and_trace(&mirrors, "facing mirrors at depth 64");
}
