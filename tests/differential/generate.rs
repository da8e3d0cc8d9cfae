//! Seeded random scenes: every object type, every kind of material, checker textures on
//! cell boundaries and off them, one to three lights of both kinds, depths 1 to 6, ior
//! triples and spectral (Cauchy, Sellmeier) materials at 1, 3 or 8 wavelengths; objects placed
//! by transforms of every form (non-uniform scales, shears, mirrors, lists), instances of
//! them (planes and placed objects too, in their own material or another), meshes whose
//! groups give them several materials. Small images (the test compares every pixel).

use serde_json::{Value, json};

/// SplitMix64: a seed gives the same scene on every machine.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x5851_F42D_4C95_7F2D)
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [a, b).
    fn f(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// Uniform in a..b.
    fn int(&mut self, a: usize, b: usize) -> usize {
        a + (self.next() % (b - a) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.f(0.0, 1.0) < p
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.int(0, v.len())]
    }
    fn color(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [self.f(lo, hi), self.f(lo, hi), self.f(lo, hi)]
    }
    fn unit(&mut self) -> [f64; 3] {
        loop {
            let v = [self.f(-1.0, 1.0), self.f(-1.0, 1.0), self.f(-1.0, 1.0)];
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if l > 0.2 && l <= 1.0 {
                return v.map(|x| x / l);
            }
        }
    }
    fn point(&mut self) -> [f64; 3] {
        [self.f(-2.0, 2.0), self.f(-0.3, 2.0), self.f(-2.0, 2.0)]
    }
}

pub const WIDTH: u32 = 32;
pub const HEIGHT: u32 = 24;

fn material(r: &mut Rng) -> Value {
    let kind = r.int(0, 7);
    let mut m = match kind {
        // matte
        0 => {
            json!({"color": r.color(0.2, 1.0), "ambient": r.f(0.0, 0.3), "diffuse": r.f(0.3, 0.9), "specular": 0.0})
        }
        // plastic
        1 => json!({"color": r.color(0.2, 1.0), "ambient": r.f(0.0, 0.3), "diffuse": r.f(0.3, 0.8),
                    "specular": r.f(0.1, 0.5), "shininess": r.f(2.0, 200.0)}),
        // mirror
        2 => json!({"color": r.color(0.5, 1.0), "ambient": r.f(0.0, 0.1), "diffuse": r.f(0.0, 0.3),
                    "specular": r.f(0.5, 0.95), "shininess": r.f(20.0, 300.0)}),
        // glass
        3 => json!({"color": r.color(0.7, 1.0), "ambient": 0.0, "diffuse": r.f(0.0, 0.1),
                    "specular": r.f(0.02, 0.2), "shininess": r.f(50.0, 300.0), "transmission": r.f(0.6, 0.95),
                    "ior": r.f(1.1, 2.0), "fresnel": r.chance(0.5)}),
        // dispersive glass
        4 => {
            let n = r.f(1.3, 1.7);
            let (d1, d2) = (r.f(0.01, 0.08), r.f(0.01, 0.08));
            json!({"color": r.color(0.8, 1.0), "ambient": 0.0, "diffuse": 0.0, "specular": r.f(0.02, 0.2),
                   "shininess": 100, "transmission": r.f(0.7, 0.95), "ior": [n, n + d1, n + d1 + d2],
                   "fresnel": r.chance(0.5)})
        }
        // spectral glass: Cauchy or Sellmeier
        6 => {
            let ior = if r.chance(0.5) {
                json!({"cauchy": [r.f(1.3, 1.7), r.f(0.002, 0.03)]})
            } else {
                json!({"sellmeier": {"b": [r.f(0.5, 1.8), r.f(0.1, 0.4), r.f(0.5, 1.5)],
                                     "c": [r.f(0.0, 0.02), r.f(0.02, 0.07), r.f(90.0, 160.0)]}})
            };
            json!({"color": r.color(0.8, 1.0), "ambient": 0.0, "diffuse": r.f(0.0, 0.05), "specular": r.f(0.02, 0.2),
                   "shininess": 100, "transmission": r.f(0.6, 0.95), "ior": ior, "fresnel": r.chance(0.5)})
        }
        // opaque Fresnel
        _ => json!({"color": r.color(0.3, 1.0), "ambient": r.f(0.0, 0.2), "diffuse": r.f(0.0, 0.4),
                    "specular": r.f(0.4, 0.95), "shininess": r.f(10.0, 200.0), "ior": r.f(1.2, 2.6),
                    "fresnel": true}),
    };
    if kind == 5 && r.chance(0.3) {
        // An opaque Fresnel surface with a spectral index: F summed over the wavelengths.
        m["ior"] = json!({"cauchy": [r.f(1.3, 2.0), r.f(0.002, 0.03)]});
    }
    if !matches!(kind, 3 | 4 | 6) && r.chance(0.35) {
        m["texture"] = json!({"type": "checker", "size": r.pick(&[0.25, 0.5, 1.0, 2.0, 3.0]),
                              "colors": [r.color(0.0, 1.0), r.color(0.0, 1.0)]});
    }
    m
}

fn frame(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let a = if n[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let u = cross(n, a);
    let l = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let u = u.map(|x| x / l);
    (u, cross(n, u))
}

fn add(a: [f64; 3], b: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s]
}

const ICOSAHEDRON_FACES: [[u32; 3]; 20] = [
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

fn icosahedron() -> Vec<[f64; 3]> {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let l = (1.0 + t * t).sqrt();
    [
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
    .iter()
    .map(|p| p.map(|x| x / l))
    .collect()
}

fn object(r: &mut Rng, material: &str) -> Value {
    match r.int(0, 10) {
        0 | 1 => {
            json!({"type": "sphere", "center": r.point(), "radius": r.f(0.3, 1.2), "material": material})
        }
        2 => {
            // Ellipsoid inside its bounds, or a cylinder or cone clipped to them.
            let c = r.point();
            let (a, b, cc) = (r.f(0.3, 1.0), r.f(0.3, 1.0), r.f(0.3, 1.0));
            let (ka, kb, kc) = (1.0 / (a * a), 1.0 / (b * b), 1.0 / (cc * cc));
            let (kb, pad) = match r.int(0, 3) {
                0 => (kb, 1.2),
                1 => (0.0, 0.8),
                _ => (-kb, 0.8),
            };
            let j = ka * c[0] * c[0] + kb * c[1] * c[1] + kc * c[2] * c[2]
                - if kb < 0.0 { 0.0 } else { 1.0 };
            json!({"type": "quadric",
                   "coefficients": [ka, kb, kc, 0, 0, 0, -2.0 * ka * c[0], -2.0 * kb * c[1], -2.0 * kc * c[2], j],
                   "bounds": {"min": [c[0] - a * pad, c[1] - b * pad, c[2] - cc * pad],
                              "max": [c[0] + a * pad, c[1] + b * pad, c[2] + cc * pad]},
                   "material": material})
        }
        3 => {
            // A random convex solid: half-spaces tangent to a sphere, enough to close it.
            let c = r.point();
            let rad = r.f(0.4, 1.0);
            let mut normals: Vec<[f64; 3]> = vec![
                [1.0, 1.0, 1.0],
                [1.0, -1.0, -1.0],
                [-1.0, 1.0, -1.0],
                [-1.0, -1.0, 1.0],
            ];
            for _ in 0..r.int(0, 6) {
                normals.push(r.unit());
            }
            let planes: Vec<Value> = normals
                .iter()
                .map(|n| {
                    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                    let u = n.map(|x| x / l);
                    let off = -(u[0] * c[0] + u[1] * c[1] + u[2] * c[2]) - rad * r.f(0.8, 1.2);
                    json!({"normal": n, "offset": off * l})
                })
                .collect();
            json!({"type": "polyhedron", "planes": planes, "material": material})
        }
        4 => {
            let lo = r.point();
            json!({"type": "box", "min": lo, "max": add(lo, [r.f(0.3, 1.5), r.f(0.3, 1.5), r.f(0.3, 1.5)], 1.0), "material": material})
        }
        5 => {
            // Star-shaped about its centre, so simple; concave when the radii vary.
            let (c, n) = (r.point(), r.unit());
            let (u, v) = frame(n);
            let k = r.int(3, 8);
            let concave = r.chance(0.5);
            let verts: Vec<[f64; 3]> = (0..k)
                .map(|i| {
                    let a = std::f64::consts::TAU * (i as f64 + r.f(0.0, 0.5)) / k as f64;
                    let rad = if concave { r.f(0.4, 1.3) } else { 1.0 };
                    add(add(c, u, rad * a.cos()), v, rad * a.sin())
                })
                .collect();
            json!({"type": "polygon", "vertices": verts, "material": material})
        }
        6 => {
            let c = r.point();
            let v = [0, 1, 2].map(|_| add(c, r.unit(), r.f(0.5, 1.3)));
            json!({"type": "triangle", "vertices": v, "material": material})
        }
        7 => {
            // An open height-field patch, flat or smooth shaded.
            let c = r.point();
            let n = 4;
            let s = r.f(0.4, 0.8);
            let h: Vec<f64> = (0..n * n).map(|_| r.f(-0.3, 0.3)).collect();
            let pos: Vec<[f64; 3]> = (0..n * n)
                .map(|k| {
                    [
                        c[0] + s * ((k % n) as f64 - 1.5),
                        c[1] + h[k],
                        c[2] + s * ((k / n) as f64 - 1.5),
                    ]
                })
                .collect();
            let mut tris = Vec::new();
            for j in 0..n - 1 {
                for i in 0..n - 1 {
                    let k = (j * n + i) as u32;
                    tris.push([k, k + n as u32, k + 1]);
                    tris.push([k + 1, k + n as u32, k + n as u32 + 1]);
                }
            }
            let mut m =
                json!({"type": "mesh", "positions": pos, "triangles": tris, "material": material});
            if r.chance(0.5) {
                let normals: Vec<[f64; 3]> = (0..n * n)
                    .map(|_| {
                        let t = r.unit();
                        [t[0] * 0.4, 1.0, t[2] * 0.4]
                    })
                    .collect();
                m["normals"] = json!(normals);
            }
            m
        }
        9 => {
            // An open cone or cylinder.
            let base = r.point();
            let apex = add(base, r.unit(), r.f(0.6, 1.6));
            let r0 = r.f(0.0, 0.8);
            let r1 = if r.chance(0.3) { r0 } else { r.f(0.05, 0.8) };
            json!({"type": "cone", "base": base, "base_radius": r0, "apex": apex, "apex_radius": r1, "material": material})
        }
        _ => {
            // A closed icosahedron, wound outward, flat or with (perturbed) radial normals.
            let (c, rad) = (r.point(), r.f(0.4, 1.0));
            let unit = icosahedron();
            let pos: Vec<[f64; 3]> = unit.iter().map(|p| add(c, *p, rad)).collect();
            let mut m = json!({"type": "mesh", "positions": pos, "triangles": ICOSAHEDRON_FACES, "material": material});
            if r.chance(0.5) {
                let normals: Vec<[f64; 3]> = unit.iter().map(|p| add(*p, r.unit(), 0.3)).collect();
                m["normals"] = json!(normals);
            }
            m
        }
    }
}

/// A placement of one of the scene format's forms, keeping an object near where it was: a
/// similarity, a non-uniform scale (now and then a mirror), a shear by matrix, or a list.
fn transform(r: &mut Rng) -> Value {
    let one = |r: &mut Rng| match r.int(0, 4) {
        0 => json!({"translate": [r.f(-0.8, 0.8), r.f(-0.3, 0.5), r.f(-0.8, 0.8)]}),
        1 => {
            json!({"scale": r.f(0.6, 1.4), "rotate": {"axis": r.unit(), "degrees": r.f(-180.0, 180.0)}})
        }
        2 => {
            let mut s = [r.f(0.5, 1.5), r.f(0.5, 1.5), r.f(0.5, 1.5)];
            if r.chance(0.15) {
                s[r.int(0, 3)] *= -1.0;
            }
            json!({"scale": s, "rotate": {"axis": r.unit(), "degrees": r.f(-90.0, 90.0)},
                   "translate": [r.f(-0.5, 0.5), r.f(-0.2, 0.4), r.f(-0.5, 0.5)]})
        }
        _ => {
            // Diagonally dominant (off-diagonal sums below the diagonal): well conditioned.
            let mut rows = vec![];
            for i in 0..3 {
                let mut row: Vec<f64> = (0..3).map(|_| r.f(-0.25, 0.25)).collect();
                row[i] = r.f(0.7, 1.3);
                row.push(r.f(-0.5, 0.5));
                rows.push(row);
            }
            rows.push(vec![0.0, 0.0, 0.0, 1.0]);
            json!({"matrix": rows})
        }
    };
    if r.chance(0.2) {
        json!([one(r), one(r)])
    } else {
        one(r)
    }
}

/// Runs of materials over a mesh's `n` triangles: one to three groups from increasing firsts.
fn groups(r: &mut Rng, n: usize, n_materials: usize) -> Value {
    let mut first = r.int(0, n / 2 + 1);
    let mut out = Vec::new();
    for _ in 0..r.int(1, 4) {
        if first >= n {
            break;
        }
        out.push(json!({"first": first, "material": format!("m{}", r.int(0, n_materials))}));
        first += r.int(1, n / 2 + 1);
    }
    json!(out)
}

/// The scene of `seed`.
pub fn scene(seed: u64) -> Value {
    let r = &mut Rng::new(seed);
    let n_materials = r.int(3, 7);
    let mut materials = serde_json::Map::new();
    for i in 0..n_materials {
        materials.insert(format!("m{i}"), material(r));
    }
    materials.insert(
        "floor".into(),
        json!({"color": [1, 1, 1], "ambient": r.f(0.0, 0.3), "diffuse": r.f(0.4, 0.9), "specular": r.pick(&[0.0, 0.0, 0.3]),
               "texture": {"type": "checker", "size": r.pick(&[0.5, 1.0, 2.0, 3.0]), "colors": [r.color(0.0, 1.0), r.color(0.0, 1.0)]}}),
    );
    let mut objects = Vec::new();
    if r.chance(0.8) {
        // On a cell boundary of its checker (y = 0, −1, −2 for these sizes) or off it.
        let y = r.pick(&[0.0, -1.0, -2.0, -0.7]);
        let scale = r.pick(&[1.0, 2.0, 0.5]);
        objects.push(json!({"type": "plane", "normal": [0, scale, 0], "offset": -y * scale, "material": "floor"}));
    }
    if r.chance(0.3) {
        let n = [r.f(-0.3, 0.3), r.f(-0.2, 0.2), -1.0];
        objects.push(json!({"type": "plane", "normal": n, "offset": r.f(4.0, 7.0), "material": format!("m{}", r.int(0, n_materials))}));
    }
    for _ in 0..r.int(3, 9) {
        let m = format!("m{}", r.int(0, n_materials));
        let mut o = object(r, &m);
        if o["type"] == "mesh" && r.chance(0.35) {
            let n = o["triangles"].as_array().unwrap().len();
            o["groups"] = groups(r, n, n_materials);
        }
        if r.chance(0.35) {
            o["transform"] = transform(r);
        }
        objects.push(o);
    }
    // Transforms on the planes too, now and then (a plane slid along itself moves its checker).
    for o in objects.iter_mut().filter(|o| o["type"] == "plane") {
        if r.chance(0.2) {
            o["transform"] = if r.chance(0.5) {
                json!({"translate": [r.f(-1.0, 1.0), 0.0, r.f(-1.0, 1.0)]})
            } else {
                json!({"rotate": {"axis": r.unit(), "degrees": r.f(-15.0, 15.0)}})
            };
        }
    }
    for (i, o) in objects.iter_mut().enumerate() {
        o["name"] = json!(format!("o{i}"));
    }
    let mut instances = Vec::new();
    if r.chance(0.4) {
        for _ in 0..r.int(1, 4) {
            let of = r.int(0, objects.len());
            let mut inst = json!({"of": format!("o{of}"), "transform": transform(r)});
            if r.chance(0.5) {
                inst["material"] = json!(format!("m{}", r.int(0, n_materials)));
            }
            if r.chance(0.3) {
                inst["name"] = json!(format!("copy of o{of}"));
            }
            instances.push(inst);
        }
    }
    let lights: Vec<Value> = (0..r.int(1, 4))
        .map(|_| {
            if r.chance(0.6) {
                json!({"type": "point", "position": [r.f(-8.0, 8.0), r.f(3.0, 10.0), r.f(-8.0, 4.0)], "color": r.color(0.4, 1.0)})
            } else {
                let d = [r.f(-1.0, 1.0), r.f(-1.0, -0.2), r.f(-0.5, 1.0)];
                json!({"type": "directional", "direction": d, "color": r.color(0.2, 0.8),
                       "angular_radius": r.pick(&[0.0, 0.0, 5.0, 20.0])})
            }
        })
        .collect();
    let ang = r.f(0.0, std::f64::consts::TAU);
    let dist = r.f(4.5, 7.0);
    json!({
        "camera": {"eye": [dist * ang.cos(), r.f(1.0, 4.0), dist * ang.sin()],
                   "look_at": [r.f(-0.3, 0.3), r.f(0.3, 0.9), r.f(-0.3, 0.3)], "up": [0, 1, 0],
                   "fov_y": r.f(35.0, 55.0), "width": WIDTH, "height": HEIGHT},
        "render": {"max_depth": r.int(1, 7), "min_weight": r.pick(&[0.0, 0.001, 0.01, 0.03]), "samples": 1,
                   "wavelengths": r.pick(&[1, 3, 8]), "seed": r.int(0, 1000)},
        "background": r.color(0.0, 0.6),
        "ambient": r.color(0.0, 0.3),
        "lights": lights,
        "materials": materials,
        "objects": objects,
        "instances": instances
    })
}
