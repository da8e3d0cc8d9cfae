//! Scene v1 as NFF, for the SPD's workloads and other renderers' readers.

use serde_json::{Value, json};

/// A scene v1 description of spheres, polygons, triangles and planes as NFF (for the SPD's
/// workloads and other renderers' readers). NFF has no infinite plane: a plane becomes a
/// square polygon `2 × reach` on a side around the point of the plane nearest the origin; and
/// no ambient term, which is dropped.
///
/// One arm a kind of object, in the order of the NFF format's entities.
pub fn write(scene: &Value, reach: f64) -> Result<String, String> {
    use std::fmt::Write;
    let v3 = |v: &Value| -> [f64; 3] {
        let g = |i: usize| v.get(i).and_then(Value::as_f64).unwrap_or(0.0);
        [g(0), g(1), g(2)]
    };
    let f = |x: [f64; 3]| format!("{} {} {}", x[0], x[1], x[2]);
    let cam = &scene["camera"];
    let mut out = String::new();
    let _ = writeln!(
        out,
        "v\nfrom {}\nat {}\nup {}\nangle {}\nhither 0.001\nresolution {} {}",
        f(v3(&cam["eye"])),
        f(v3(&cam["look_at"])),
        f(v3(cam.get("up").unwrap_or(&json!([0, 1, 0])))),
        cam.get("fov_y").and_then(Value::as_f64).unwrap_or(40.0),
        cam["width"].as_u64().unwrap_or(640),
        cam["height"].as_u64().unwrap_or(480)
    );
    let _ = writeln!(
        out,
        "b {}",
        f(v3(scene.get("background").unwrap_or(&json!([0, 0, 0]))))
    );
    for (i, l) in scene["lights"].as_array().into_iter().flatten().enumerate() {
        if l["type"] != "point" {
            return Err(format!("lights[{i}]: NFF has point lights only"));
        }
        let color = v3(l.get("color").unwrap_or(&json!([1, 1, 1])));
        let _ = writeln!(out, "l {} {}", f(v3(&l["position"])), f(color));
    }
    if scene.get("instances").is_some_and(|v| !v.is_null()) {
        return Err("instances: NFF has no instances".into());
    }
    let mut current: Option<&str> = None;
    for (i, o) in scene["objects"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        if o.get("transform").is_some() {
            return Err(format!(
                "objects[{i}].transform: NFF places nothing by a transform"
            ));
        }
        let name = o["material"].as_str().unwrap_or("");
        if current != Some(name) {
            let m = &scene["materials"][name];
            let num = |k: &str, d: f64| m.get(k).and_then(Value::as_f64).unwrap_or(d);
            let ior = match m.get("ior") {
                None => 1.0,
                Some(v) => v
                    .as_f64()
                    .ok_or_else(|| format!("materials.{name}.ior: NFF has one index only"))?,
            };
            let _ = writeln!(
                out,
                "f {} {} {} {} {} {}",
                f(v3(m.get("color").unwrap_or(&json!([1, 1, 1])))),
                num("diffuse", 0.7),
                num("specular", 0.0),
                num("shininess", 50.0),
                num("transmission", 0.0),
                ior
            );
            current = Some(name);
        }
        match o["type"].as_str() {
            Some("sphere") => {
                let _ = writeln!(
                    out,
                    "s {} {}",
                    f(v3(&o["center"])),
                    o["radius"].as_f64().unwrap_or(1.0)
                );
            }
            Some("cone") => {
                let _ = writeln!(
                    out,
                    "c\n{} {}\n{} {}",
                    f(v3(&o["base"])),
                    o["base_radius"].as_f64().unwrap_or(1.0),
                    f(v3(&o["apex"])),
                    o["apex_radius"].as_f64().unwrap_or(1.0)
                );
            }
            Some("mesh") => {
                let pos = o["positions"].as_array().cloned().unwrap_or_default();
                for t in o["triangles"].as_array().into_iter().flatten() {
                    let _ = writeln!(out, "p 3");
                    for k in t.as_array().into_iter().flatten() {
                        let v = k.as_u64().and_then(|k| pos.get(k as usize));
                        let _ = writeln!(out, "{}", f(v.map_or([0.0; 3], v3)));
                    }
                }
            }
            Some("polygon" | "triangle") => {
                let vs = o["vertices"].as_array().cloned().unwrap_or_default();
                let _ = writeln!(out, "p {}", vs.len());
                for v in &vs {
                    let _ = writeln!(out, "{}", f(v3(v)));
                }
            }
            Some("plane") => {
                let n = v3(&o["normal"]);
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                if len == 0.0 {
                    return Err(format!("objects[{i}]: a plane with a zero normal"));
                }
                let n = [n[0] / len, n[1] / len, n[2] / len];
                let d = o.get("offset").and_then(Value::as_f64).unwrap_or(0.0) / len;
                let p0 = [-n[0] * d, -n[1] * d, -n[2] * d];
                let a = if n[1].abs() < 0.9 {
                    [0.0, 1.0, 0.0]
                } else {
                    [1.0, 0.0, 0.0]
                };
                let cross = |u: [f64; 3], v: [f64; 3]| {
                    [
                        u[1] * v[2] - u[2] * v[1],
                        u[2] * v[0] - u[0] * v[2],
                        u[0] * v[1] - u[1] * v[0],
                    ]
                };
                let e1 = cross(n, a);
                let l1 = (e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]).sqrt();
                let e1 = [e1[0] / l1, e1[1] / l1, e1[2] / l1];
                let e2 = cross(n, e1);
                let _ = writeln!(out, "p 4");
                for (s1, s2) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                    let q = [0, 1, 2].map(|k| p0[k] + reach * (s1 * e1[k] + s2 * e2[k]));
                    let _ = writeln!(out, "{}", f(q));
                }
            }
            other => {
                return Err(format!(
                    "objects[{i}]: {} has no NFF form (spheres, cones, polygons, triangles, \
                     meshes and planes do)",
                    other.unwrap_or("(no type)")
                ));
            }
        }
    }
    Ok(out)
}
