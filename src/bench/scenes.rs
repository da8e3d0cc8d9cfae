use serde_json::{Value, json};

/// Spheres in the SPD "balls" (sphereflake) of `level`: 1 + 9 + … + 9^level.
pub fn sphereflake_count(level: u32) -> usize {
    (0..=level).map(|l| 9usize.pow(l)).sum()
}

/// Eric Haines' SPD "balls" scene: a sphere carrying 9 children of a third of its radius
/// (six around its equator, three above), recursively, on a ground plane, lit by three lights.
pub fn sphereflake(level: u32, width: u32, height: u32) -> Value {
    let mut spheres = Vec::with_capacity(sphereflake_count(level));
    let root = [0.0, 0.5, 0.0];
    spheres.push(json!({"type": "sphere", "center": root, "radius": 0.5, "material": "ball"}));
    let up = [0.0, 1.0, 0.0];
    grow(&mut spheres, root, 0.5, up, level);
    let mut objects =
        vec![json!({"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "ground"})];
    objects.extend(spheres);
    json!({
        "camera": {"eye": [2.1, 1.7, -1.3], "look_at": [0, 0.45, 0], "up": [0, 1, 0], "fov_y": 45, "width": width, "height": height},
        "render": {"max_depth": 4, "min_weight": 0.01, "samples": 1, "seed": 0},
        "background": [0.078, 0.361, 0.753],
        "ambient": [0.1, 0.1, 0.1],
        "lights": [
            {"type": "point", "position": [4, 3, -2], "color": [0.6, 0.6, 0.6]},
            {"type": "point", "position": [1, -4, -4], "color": [0.3, 0.3, 0.3]},
            {"type": "point", "position": [-3, 1, -5], "color": [0.4, 0.4, 0.4]}
        ],
        "materials": {
            "ball": {"color": [1.0, 0.75, 0.33], "ambient": 0.1, "diffuse": 0.8, "specular": 0.5, "shininess": 28.2},
            "ground": {"color": [1.0, 0.75, 0.33], "ambient": 0.1, "diffuse": 0.8, "specular": 0.0}
        },
        "objects": objects
    })
}

fn add(a: [f64; 3], b: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s]
}
fn norm(a: [f64; 3]) -> [f64; 3] {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Nine children of a sphere at `c` with radius `r`, pointing along `axis`.
fn grow(out: &mut Vec<Value>, c: [f64; 3], r: f64, axis: [f64; 3], level: u32) {
    if level == 0 {
        return;
    }
    let cr = r / 3.0;
    let helper = if axis[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let u = norm(cross(axis, helper));
    let v = cross(axis, u);
    let mut dirs = Vec::with_capacity(9);
    for k in 0..6 {
        let a = k as f64 * std::f64::consts::TAU / 6.0;
        dirs.push(norm(add(add([0.0; 3], u, a.cos()), v, a.sin())));
    }
    for k in 0..3 {
        // Tilted 60° up from the equator, between the equatorial ones.
        let a = (k as f64 * 2.0 + 0.5) * std::f64::consts::TAU / 6.0;
        let e = add(add([0.0; 3], u, a.cos()), v, a.sin());
        let d = add(add([0.0; 3], e, 0.5), axis, 3f64.sqrt() / 2.0);
        dirs.push(norm(d));
    }
    for d in dirs {
        let cc = add(c, d, r + cr);
        out.push(json!({"type": "sphere", "center": cc, "radius": cr, "material": "ball"}));
        grow(out, cc, cr, d, level - 1);
    }
}

/// A sphere of radius 1 displaced by ridges, as a (rings × segments × 2)-triangle mesh:
/// a stand-in for a scanned model. Positions and triangles, outward winding.
pub fn bumpy_sphere_mesh(rings: u32, segments: u32) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut pos = Vec::with_capacity(((rings + 1) * segments) as usize);
    for i in 0..=rings {
        let th = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let ph = std::f64::consts::TAU * j as f64 / segments as f64;
            let r = 1.0
                + 0.04 * (7.0 * th).sin() * (9.0 * ph).cos()
                + 0.015 * (31.0 * th + 3.0 * ph).sin();
            pos.push([
                r * th.sin() * ph.cos(),
                r * th.cos(),
                r * th.sin() * ph.sin(),
            ]);
        }
    }
    let mut tris = Vec::with_capacity((rings * segments * 2) as usize);
    for i in 0..rings {
        for j in 0..segments {
            let a = i * segments + j;
            let b = i * segments + (j + 1) % segments;
            let c = (i + 1) * segments + j;
            let d = (i + 1) * segments + (j + 1) % segments;
            tris.push([a, b, c]);
            tris.push([b, d, c]);
        }
    }
    (pos, tris)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphereflake_levels_have_the_spd_counts() {
        assert_eq!(sphereflake_count(3), 820);
        assert_eq!(sphereflake_count(4), 7381);
        assert_eq!(sphereflake_count(5), 66430);
        let s = sphereflake(3, 8, 6);
        assert_eq!(s["objects"].as_array().unwrap().len(), 821);
        crate::Scene::from_json(&s.to_string()).unwrap();
    }
}
