//! Scene v1 → POV-Ray 3.7 scene language, for the side-by-side benchmark: the same camera,
//! lights, materials and objects. Supports what the benchmark scenes use (spheres, planes,
//! boxes, point lights, checker textures, reflection, refraction).

use serde_json::Value;
use std::fmt::Write;

fn v3(v: &Value) -> [f64; 3] {
    let a = |i: usize| v.get(i).and_then(Value::as_f64).unwrap_or(0.0);
    [a(0), a(1), a(2)]
}
fn vec(v: [f64; 3]) -> String {
    format!("<{}, {}, {}>", v[0], v[1], v[2])
}
fn num(v: &Value, key: &str, default: f64) -> f64 {
    v.get(key).and_then(Value::as_f64).unwrap_or(default)
}

/// The POV-Ray file for `scene` (scene v1 JSON), or what it cannot express; its first line
/// names `command`, what wrote it.
///
/// Long as the list of what POV-Ray is told: one arm a scene field, in the order of the file
/// it writes.
pub fn to_pov(scene: &Value, command: &str) -> Result<String, String> {
    let mut s = String::new();
    let cam = &scene["camera"];
    let (w, h) = (num(cam, "width", 640.0), num(cam, "height", 480.0));
    let aspect = w / h;
    let fov_y = num(cam, "fov_y", 40.0);
    // POV-Ray's `angle` is the horizontal field of view.
    let angle = 2.0
        * (aspect * (fov_y.to_radians() / 2.0).tan())
            .atan()
            .to_degrees();
    let render = &scene["render"];
    let max_depth = render.get("max_depth").and_then(Value::as_u64).unwrap_or(5);
    let min_weight = num(render, "min_weight", 0.001);
    let ambient = scene.get("ambient").map(v3).unwrap_or([0.1; 3]);
    let background = scene.get("background").map(v3).unwrap_or([0.0; 3]);
    let _ = writeln!(
        s,
        "// Generated from a raytree scene ({command}).\n#version 3.7;"
    );
    let _ = writeln!(
        s,
        "global_settings {{ assumed_gamma 1.0 max_trace_level {} adc_bailout {} ambient_light rgb {} }}",
        max_depth + 1,
        min_weight,
        vec(ambient)
    );
    // raytree is right-handed: a negative `right` makes POV-Ray's camera right-handed too.
    let _ = writeln!(
        s,
        "camera {{ perspective location {} look_at {} sky {} up y right -x*{} angle {} }}",
        vec(v3(&cam["eye"])),
        vec(v3(&cam["look_at"])),
        vec(v3(&cam["up"])),
        aspect,
        angle
    );
    let _ = writeln!(s, "background {{ rgb {} }}", vec(background));
    for (li, l) in scene["lights"].as_array().into_iter().flatten().enumerate() {
        let color = l.get("color").map(v3).unwrap_or([1.0; 3]);
        match l["type"].as_str() {
            Some("point") => {
                let _ = writeln!(
                    s,
                    "light_source {{ {} color rgb {} }}",
                    vec(v3(&l["position"])),
                    vec(color)
                );
            }
            Some("directional") => {
                let d = v3(&l["direction"]);
                let far = [-d[0] * 1e6, -d[1] * 1e6, -d[2] * 1e6];
                let _ = writeln!(
                    s,
                    "light_source {{ {} color rgb {} parallel point_at <0, 0, 0> }}",
                    vec(far),
                    vec(color)
                );
            }
            other => {
                return Err(format!(
                    "lights[{li}]: type {} is not supported by the POV-Ray writer",
                    other.unwrap_or("(none)")
                ));
            }
        }
    }
    let empty = serde_json::Map::new();
    let materials = scene["materials"].as_object().unwrap_or(&empty);
    for (name, m) in materials {
        let color = m.get("color").map(v3).unwrap_or([1.0; 3]);
        let kt = num(m, "transmission", 0.0);
        let pigment = match m.get("texture").filter(|t| !t.is_null()) {
            Some(t) => {
                let size = num(t, "size", 1.0);
                let c = t["colors"].as_array().cloned().unwrap_or_default();
                let (a, b) = (
                    c.first().map(v3).unwrap_or([1.0; 3]),
                    c.get(1).map(v3).unwrap_or([0.0; 3]),
                );
                let mul = |x: [f64; 3]| [x[0] * color[0], x[1] * color[1], x[2] * color[2]];
                // Nudged so a plane on a cell boundary reads the cell below, as raytree does.
                format!(
                    "pigment {{ checker rgb {} rgb {} scale {size} translate <0, {}, 0> }}",
                    vec(mul(a)),
                    vec(mul(b)),
                    size * 1e-4
                )
            }
            None if kt > 0.0 => format!(
                "pigment {{ rgbt <{}, {}, {}, {kt}> }}",
                color[0], color[1], color[2]
            ),
            None => format!("pigment {{ rgb {} }}", vec(color)),
        };
        let ks = num(m, "specular", 0.0);
        let mut finish = format!(
            "ambient {} diffuse {} phong {ks} phong_size {}",
            num(m, "ambient", 0.1),
            num(m, "diffuse", 0.7),
            num(m, "shininess", 50.0)
        );
        if ks > 0.0 {
            let _ = write!(finish, " reflection {{ {ks} }}");
        }
        let interior = if kt > 0.0 {
            let ior = match m.get("ior") {
                Some(Value::Array(a)) => a.get(1).and_then(Value::as_f64).unwrap_or(1.5),
                Some(v) => v.as_f64().unwrap_or(1.5),
                None => 1.5,
            };
            format!(" interior {{ ior {ior} }}")
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "#declare M_{} = material {{ texture {{ {pigment} finish {{ {finish} }} }}{interior} }}",
            ident(name)
        );
    }
    if scene.get("instances").is_some_and(|v| v != &Value::Null) {
        return Err("instances: not supported by the POV-Ray writer".into());
    }
    for (i, o) in scene["objects"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        if o.get("transform").is_some() {
            return Err(format!(
                "objects[{i}].transform: not supported by the POV-Ray writer"
            ));
        }
        let mat = format!(
            "material {{ M_{} }}",
            ident(o["material"].as_str().unwrap_or(""))
        );
        match o["type"].as_str() {
            Some("sphere") => {
                let _ = writeln!(
                    s,
                    "sphere {{ {}, {} {mat} }}",
                    vec(v3(&o["center"])),
                    num(o, "radius", 1.0)
                );
            }
            Some("plane") => {
                let n = v3(&o["normal"]);
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                let un = [n[0] / len, n[1] / len, n[2] / len];
                let _ = writeln!(
                    s,
                    "plane {{ {}, {} {mat} }}",
                    vec(un),
                    -num(o, "offset", 0.0) / len
                );
            }
            Some("box") => {
                let _ = writeln!(
                    s,
                    "box {{ {}, {} {mat} }}",
                    vec(v3(&o["min"])),
                    vec(v3(&o["max"]))
                );
            }
            other => {
                return Err(format!(
                    "objects[{i}]: type {} is not supported by the POV-Ray writer (spheres, \
                     planes and boxes are)",
                    other.unwrap_or("(none)")
                ));
            }
        }
    }
    Ok(s)
}

fn ident(name: &str) -> String {
    name.chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect()
}
