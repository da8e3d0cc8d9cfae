//! The other scenes of Eric Haines' Standard Procedural Databases, at a size parameter, as
//! scene v1 JSON (`raytree generate --scene NAME`; `balls` is `scenes::sphereflake`). Each is
//! built the way the SPD describes it — tetra: a recursive pyramid of tetrahedra; mount: a
//! fractal mountain behind glass spheres; rings: rings of spheres joined by cylinders; gears:
//! toothed gears, opaque and clear, on a floor; tree: a branching tree of cones with spheres
//! at its joints — written here from those descriptions, so object counts and placements
//! are ours, not the SPD programs' to the digit.

use glam::DVec3;
use serde_json::{Value, json};

/// The generators and the size each takes by default (the SPD's own default sizes where the
/// counts are alike, smaller where a size step multiplies them).
pub const SPD_SCENES: &[(&str, u32)] = &[
    ("balls", 4),
    ("tetra", 5),
    ("mount", 6),
    ("rings", 4),
    ("gears", 3),
    ("tree", 9),
];

/// The largest size each generator takes (past it the scene runs into millions of objects).
pub fn max_size(name: &str) -> u32 {
    match name {
        "balls" => 6,
        "tetra" => 8,
        "mount" => 10,
        "rings" => 20,
        "gears" => 12,
        "tree" => 16,
        _ => 0,
    }
}

pub fn spd(name: &str, size: u32, width: u32, height: u32) -> Option<Value> {
    Some(match name {
        "balls" => super::sphereflake(size, width, height),
        "tetra" => tetra(size, width, height),
        "mount" => mount(size, width, height),
        "rings" => rings(size, width, height),
        "gears" => gears(size, width, height),
        "tree" => tree(size, width, height),
        _ => return None,
    })
}

fn a(v: DVec3) -> [f64; 3] {
    v.to_array()
}

fn scene(
    camera: (DVec3, DVec3, f64),
    (width, height): (u32, u32),
    background: [f64; 3],
    lights: Vec<DVec3>,
    materials: Value,
    objects: Vec<Value>,
) -> Value {
    let (eye, look_at, fov) = camera;
    // The SPD's lights share one unit of intensity.
    let share = 1.0 / (lights.len().max(1) as f64).sqrt();
    let lights: Vec<Value> = lights
        .iter()
        .map(|p| json!({"type": "point", "position": a(*p), "color": [share, share, share]}))
        .collect();
    json!({
        "camera": {"eye": a(eye), "look_at": a(look_at), "up": [0, 1, 0], "fov_y": fov, "width": width, "height": height},
        "render": {"max_depth": 5, "min_weight": 0.01, "samples": 1, "seed": 0},
        "background": background,
        "ambient": [0.1, 0.1, 0.1],
        "lights": lights,
        "materials": materials,
        "objects": objects
    })
}

/// A Sierpinski pyramid: a tetrahedron replaced by the four at its corners, `size` times;
/// 4^size closed tetrahedra (16·4^size... as one mesh of 4·4^size triangles).
pub fn tetra(size: u32, width: u32, height: u32) -> Value {
    let s3 = 3f64.sqrt();
    let top = DVec3::new(0.0, 1.0, 0.0);
    let base = [
        DVec3::new(0.0, -1.0 / 3.0, 2.0 * 2f64.sqrt() / 3.0),
        DVec3::new(-2f64.sqrt() / s3, -1.0 / 3.0, -2f64.sqrt() / 3.0),
        DVec3::new(2f64.sqrt() / s3, -1.0 / 3.0, -2f64.sqrt() / 3.0),
    ];
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    fn split(c: [DVec3; 4], level: u32, pos: &mut Vec<[f64; 3]>, tris: &mut Vec<[u32; 3]>) {
        if level == 0 {
            let b = pos.len() as u32;
            pos.extend(c.iter().map(|p| p.to_array()));
            tris.extend([
                [b, b + 1, b + 2],
                [b, b + 3, b + 1],
                [b, b + 2, b + 3],
                [b + 1, b + 3, b + 2],
            ]);
            return;
        }
        for i in 0..4 {
            let sub = std::array::from_fn(|j| (c[i] + c[j]) * 0.5);
            split(sub, level - 1, pos, tris);
        }
    }
    split(
        [top, base[0], base[1], base[2]],
        size,
        &mut positions,
        &mut triangles,
    );
    let objects = vec![
        json!({"type": "mesh", "positions": positions, "triangles": triangles, "material": "tetra"}),
    ];
    scene(
        (DVec3::new(1.4, 1.1, -3.0), DVec3::new(0.0, 0.2, 0.0), 40.0),
        (width, height),
        [0.078, 0.361, 0.753],
        vec![DVec3::new(1.9, 3.0, -3.5), DVec3::new(-4.0, 1.5, -2.0)],
        json!({"tetra": {"color": [1.0, 0.2, 0.05], "ambient": 0.1, "diffuse": 0.8, "specular": 0.2, "shininess": 20}}),
        objects,
    )
}

/// A value in [-1, 1) from integer coordinates: the mountain's displacements, the same on
/// every machine.
fn hash(x: u64, y: u64, salt: u64) -> f64 {
    let mut h = x.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ y.wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ salt.wrapping_mul(0x1656_67B1_9E37_79F9);
    h ^= h >> 33;
    h = h.wrapping_mul(0xFF51_AFD7_ED55_8CCD);
    h ^= h >> 33;
    (h >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// A fractal mountain (midpoint displacement of a square grid of side 2^size, 2·4^size
/// triangles) seen through four glass and mirror spheres.
///
/// The SPD's mountain, as its generator builds it.
pub fn mount(size: u32, width: u32, height: u32) -> Value {
    let n = 1usize << size;
    let side = n + 1;
    let mut h = vec![0.0f64; side * side];
    let at = |x: usize, y: usize| y * side + x;
    // Diamond-square: each pass halves the step and the roughness.
    let mut step = n;
    let mut amp = 0.55;
    while step > 1 {
        let half = step / 2;
        for y in (half..n).step_by(step) {
            for x in (half..n).step_by(step) {
                let m = (h[at(x - half, y - half)]
                    + h[at(x + half, y - half)]
                    + h[at(x - half, y + half)]
                    + h[at(x + half, y + half)])
                    / 4.0;
                h[at(x, y)] = m + amp * hash(x as u64, y as u64, 1);
            }
        }
        for y in (0..=n).step_by(half) {
            let start = if (y / half).is_multiple_of(2) {
                half
            } else {
                0
            };
            for x in (start..=n).step_by(step) {
                let mut sum = 0.0;
                let mut k = 0.0;
                for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                    let (xx, yy) = (x as i64 + dx * half as i64, y as i64 + dy * half as i64);
                    if xx >= 0 && yy >= 0 && xx <= n as i64 && yy <= n as i64 {
                        sum += h[at(xx as usize, yy as usize)];
                        k += 1.0;
                    }
                }
                h[at(x, y)] = sum / k + amp * hash(x as u64, y as u64, 2);
            }
        }
        step = half;
        amp *= 0.5;
    }
    // Raised in the middle, so it reads as one mountain.
    let mut positions = Vec::with_capacity(side * side);
    for y in 0..side {
        for x in 0..side {
            let (u, v) = (
                x as f64 / n as f64 * 2.0 - 1.0,
                y as f64 / n as f64 * 2.0 - 1.0,
            );
            let dome = (1.0 - (u * u + v * v) * 0.5).max(0.0);
            positions.push([u * 2.0, (h[at(x, y)] * 0.5 + dome * 0.9).max(0.0), v * 2.0]);
        }
    }
    let mut triangles = Vec::with_capacity(2 * n * n);
    for y in 0..n {
        for x in 0..n {
            let (p, q, r, s) = (at(x, y), at(x + 1, y), at(x, y + 1), at(x + 1, y + 1));
            triangles.push([p as u32, r as u32, q as u32]);
            triangles.push([q as u32, r as u32, s as u32]);
        }
    }
    let mut objects = vec![
        json!({"type": "mesh", "positions": positions, "triangles": triangles, "material": "rock"}),
    ];
    for (c, r, m) in [
        ([-0.8, 0.9, -2.3], 0.35, "glass"),
        ([0.1, 1.0, -2.4], 0.3, "glass"),
        ([0.85, 0.75, -2.2], 0.32, "mirror"),
        ([0.3, 0.45, -2.9], 0.2, "glass"),
    ] {
        objects.push(json!({"type": "sphere", "center": c, "radius": r, "material": m}));
    }
    scene(
        (DVec3::new(0.0, 1.1, -4.8), DVec3::new(0.0, 0.6, 0.0), 45.0),
        (width, height),
        [0.078, 0.361, 0.753],
        vec![DVec3::new(-3.0, 6.0, -6.0)],
        json!({
            "rock": {"color": [1.0, 0.5, 0.45], "ambient": 0.1, "diffuse": 1.0, "specular": 0.0},
            "glass": {"color": [1, 1, 1], "ambient": 0.0, "diffuse": 0.0, "specular": 0.1, "shininess": 30, "transmission": 0.9, "ior": 1.5},
            "mirror": {"color": [1, 0.9, 0.7], "ambient": 0.05, "diffuse": 0.3, "specular": 0.6, "shininess": 60}
        }),
        objects,
    )
}

/// Rings of spheres joined by cylinders, on a size × size lattice, alternately tilted so
/// that neighbours interlock, over a floor: 2·24·size² primitives.
pub fn rings(size: u32, width: u32, height: u32) -> Value {
    const BEADS: usize = 24;
    let (ring_r, bead_r, rod_r) = (1.0, 0.16, 0.06);
    let mut objects =
        vec![json!({"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "floor"})];
    let spacing = 1.6;
    let half = (size as f64 - 1.0) * spacing / 2.0;
    for i in 0..size {
        for j in 0..size {
            let c = DVec3::new(i as f64 * spacing - half, 1.2, j as f64 * spacing - half);
            // Tilted about x or z in turn, a little about the other: a chain-mail of rings.
            let tilt = if (i + j) % 2 == 0 { 0.5 } else { -0.5 };
            let (u, v) = if (i + j) % 2 == 0 {
                (DVec3::X, DVec3::new(0.0, tilt, 1.0).normalize())
            } else {
                (DVec3::new(1.0, tilt, 0.0).normalize(), DVec3::Z)
            };
            let mat = ["red", "green", "blue"][((i * 7 + j * 3) % 3) as usize];
            let bead = |k: usize| {
                let t = k as f64 / BEADS as f64 * std::f64::consts::TAU;
                c + (u * t.cos() + v * t.sin()) * ring_r
            };
            for k in 0..BEADS {
                let (p, q) = (bead(k), bead(k + 1));
                objects.push(
                    json!({"type": "sphere", "center": a(p), "radius": bead_r, "material": mat}),
                );
                objects.push(json!({"type": "cone", "base": a(p), "base_radius": rod_r, "apex": a(q), "apex_radius": rod_r, "material": mat}));
            }
        }
    }
    let reach = half + 3.0;
    scene(
        (
            DVec3::new(reach * 0.9, reach * 0.8 + 2.0, -reach * 1.3),
            DVec3::new(0.0, 0.8, 0.0),
            45.0,
        ),
        (width, height),
        [0.078, 0.361, 0.753],
        vec![
            DVec3::new(-reach, reach * 2.0, -reach * 1.5),
            DVec3::new(reach * 1.5, reach, -reach * 0.5),
        ],
        json!({
            "red": {"color": [1.0, 0.3, 0.3], "diffuse": 0.7, "specular": 0.3, "shininess": 40},
            "green": {"color": [0.3, 1.0, 0.4], "diffuse": 0.7, "specular": 0.3, "shininess": 40},
            "blue": {"color": [0.3, 0.4, 1.0], "diffuse": 0.7, "specular": 0.3, "shininess": 40},
            "floor": {"color": [1, 1, 1], "diffuse": 0.8, "specular": 0.0, "texture": {"type": "checker", "size": 1.0, "colors": [[0.9, 0.9, 0.9], [0.3, 0.3, 0.35]]}}
        }),
        objects,
    )
}

/// Toothed gears (prisms: a concave outline top and bottom, a quad per outline edge), size ×
/// size of them meshing on a grid, alternately opaque and clear, on a mirror floor.
pub fn gears(size: u32, width: u32, height: u32) -> Value {
    const TEETH: usize = 16;
    let (outer, inner, thick) = (1.0, 0.82, 0.25);
    let mut objects =
        vec![json!({"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "floor"})];
    let spacing = outer + inner;
    let half = (size as f64 - 1.0) * spacing / 2.0;
    for i in 0..size {
        for j in 0..size {
            let c = DVec3::new(i as f64 * spacing - half, 0.0, j as f64 * spacing - half);
            // Neighbours turn half a tooth apart, so their teeth mesh.
            let phase = if (i + j) % 2 == 0 { 0.0 } else { 0.5 };
            let mut outline = Vec::with_capacity(4 * TEETH);
            for k in 0..TEETH {
                for (f, r) in [(0.0, inner), (0.15, outer), (0.5, outer), (0.65, inner)] {
                    let t = (k as f64 + f + phase) / TEETH as f64 * std::f64::consts::TAU;
                    outline.push((t.cos() * r, t.sin() * r));
                }
            }
            let mat = if (i + j) % 2 == 0 { "gold" } else { "clear" };
            let y0 = 0.3 + (i + j) as f64 % 2.0 * 0.01;
            let ring = |y: f64| -> Vec<[f64; 3]> {
                outline
                    .iter()
                    .map(|&(x, z)| a(c + DVec3::new(x, y, z)))
                    .collect()
            };
            let (bottom, top) = (ring(y0), ring(y0 + thick));
            objects.push(json!({"type": "polygon", "vertices": top, "material": mat}));
            objects.push(json!({"type": "polygon", "vertices": bottom, "material": mat}));
            for k in 0..outline.len() {
                let l = (k + 1) % outline.len();
                objects.push(json!({"type": "polygon", "vertices": [bottom[k], bottom[l], top[l], top[k]], "material": mat}));
            }
        }
    }
    let reach = half + 2.5;
    scene(
        (
            DVec3::new(reach * 0.7, reach * 1.1 + 1.0, -reach * 1.4),
            DVec3::new(0.0, 0.3, 0.0),
            40.0,
        ),
        (width, height),
        [0.078, 0.361, 0.753],
        vec![
            DVec3::new(-reach, reach * 2.5, -reach),
            DVec3::new(reach * 2.0, reach * 1.5, -reach * 0.5),
        ],
        json!({
            "gold": {"color": [1.0, 0.75, 0.33], "diffuse": 0.6, "specular": 0.4, "shininess": 40},
            "clear": {"color": [1, 1, 1], "ambient": 0.0, "diffuse": 0.0, "specular": 0.1, "shininess": 40, "transmission": 0.9, "ior": 1.5},
            "floor": {"color": [0.8, 0.8, 0.9], "diffuse": 0.5, "specular": 0.5, "shininess": 60}
        }),
        objects,
    )
}

/// A tree: a trunk cone that forks into two thinner, shorter, turned branches, `size` times,
/// a sphere at every joint and a leaf sphere at every tip, on a floor: about 2^(size+2)
/// primitives.
pub fn tree(size: u32, width: u32, height: u32) -> Value {
    let mut objects =
        vec![json!({"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "grass"})];
    #[allow(clippy::too_many_arguments)]
    fn grow(
        out: &mut Vec<Value>,
        base: DVec3,
        dir: DVec3,
        len: f64,
        r: f64,
        side: DVec3,
        level: u32,
        turn: f64,
    ) {
        let tip = base + dir * len;
        let r_tip = r * 0.7;
        out.push(json!({"type": "cone", "base": a(base), "base_radius": r, "apex": a(tip), "apex_radius": r_tip, "material": "bark"}));
        if level == 0 {
            out.push(json!({"type": "sphere", "center": a(tip), "radius": len * 0.45, "material": "leaf"}));
            return;
        }
        out.push(json!({"type": "sphere", "center": a(tip), "radius": r_tip, "material": "bark"}));
        // Two children spread 30° either side in the plane of `side`, that plane turned each
        // level so the crown fills out.
        let axis = dir.cross(side).normalize();
        for s in [-1.0, 1.0] {
            let q = glam::DQuat::from_axis_angle(axis, s * 0.52);
            let child = (q * dir).normalize();
            let spin = glam::DQuat::from_axis_angle(child, turn);
            let side2 = (spin * side).normalize();
            grow(out, tip, child, len * 0.78, r_tip, side2, level - 1, turn);
        }
    }
    grow(
        &mut objects,
        DVec3::ZERO,
        DVec3::Y,
        1.0,
        0.12,
        DVec3::X,
        size,
        1.7,
    );
    scene(
        (DVec3::new(2.2, 2.2, -5.5), DVec3::new(0.0, 1.9, 0.0), 45.0),
        (width, height),
        [0.078, 0.361, 0.753],
        vec![DVec3::new(-5.0, 9.0, -6.0), DVec3::new(6.0, 4.0, -3.0)],
        json!({
            "bark": {"color": [0.55, 0.4, 0.2], "diffuse": 0.9, "specular": 0.0},
            "leaf": {"color": [0.2, 0.75, 0.2], "diffuse": 0.8, "specular": 0.1, "shininess": 10},
            "grass": {"color": [0.5, 0.7, 0.35], "diffuse": 0.8, "specular": 0.0}
        }),
        objects,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_generator_makes_a_scene_that_compiles_at_small_sizes() {
        for &(name, _) in SPD_SCENES {
            for size in [0, 1, 2] {
                let s = spd(name, size, 16, 12).unwrap();
                if let Err(e) = crate::Scene::from_json(&s.to_string()) {
                    panic!("{name} at size {size}: {e}");
                }
            }
        }
    }

    #[test]
    fn sizes_grow_the_counts_as_documented() {
        let tris = |v: &Value| v["objects"][0]["triangles"].as_array().unwrap().len();
        assert_eq!(tris(&tetra(3, 8, 8)), 4 * 64);
        assert_eq!(tris(&mount(4, 8, 8)), 2 * 256);
        assert_eq!(
            rings(3, 8, 8)["objects"].as_array().unwrap().len(),
            1 + 9 * 48
        );
        assert_eq!(
            gears(2, 8, 8)["objects"].as_array().unwrap().len(),
            1 + 4 * (2 + 64)
        );
        // Cones and spheres: 2 per joint, 2^(size+1) − 1 joints.
        assert_eq!(
            tree(3, 8, 8)["objects"].as_array().unwrap().len(),
            1 + 2 * 15
        );
    }
}
