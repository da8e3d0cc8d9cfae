//! A deliberately simple second renderer, written from the contract
//! (`shared/design/scene-format.md`) and nothing else: it reads the scene JSON itself,
//! intersects every object with every ray (no BVH), spawns rays off surfaces by a fixed
//! relative epsilon (not the error bounds of the real tracer), uses the textbook formulas
//! (Möller–Trumbore triangles, the plain quadratic for spheres and quadrics, slab clipping
//! for convex solids), and traces one ray per pixel through its centre. It shares no code
//! with the renderer under test beyond glam's vector type and two inputs: the CIE 1931 table
//! (standard data) and each sample's wavelength jitter (a random number, like a position).
//!
//! Placed objects (a `transform`, an instance) follow the contract's "Placed objects" the
//! textbook way: meshes, polygons and triangles have their vertices moved into the scene (vertex
//! normals by the inverse transpose, made unit), every other shape is met by the ray carried
//! into its own space; a texture is read at the hit's own-space point. An instance is one more
//! object built from the JSON of the one it copies.
//!
//! Where the contract leaves a choice to the implementation, the choice it follows is the
//! one the project documents in docs/scenes.md: a closed mesh with vertex normals takes its
//! outside from them; a thin sheet's checker cells are read behind the orientation of its
//! normal whose largest component is positive.

use glam::{DAffine3, DMat3, DVec3};
use serde_json::Value;

/// How far a spawned ray starts off its surface, relative to the hit point's magnitude (the
/// scenes are of unit scale). `Reference::with_offset` takes another, to tell a pixel whose
/// colour depends on this choice (see `main.rs`).
pub const EPS: f64 = 1e-9;

type Rgb = [f64; 3];

fn v3(v: &Value) -> DVec3 {
    DVec3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

fn rgb(v: &Value) -> Rgb {
    [0, 1, 2].map(|i| v[i].as_f64().unwrap())
}

fn num(v: &Value, key: &str, default: f64) -> f64 {
    v.get(key).and_then(Value::as_f64).unwrap_or(default)
}

fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - 2.0 * d.dot(n) * n
}

/// Snell: the refracted direction of unit `d` through normal `n` (facing the ray) from `n1`
/// into `n2`, and cos θt; None on total internal reflection.
fn refract(d: DVec3, n: DVec3, n1: f64, n2: f64) -> Option<(DVec3, f64)> {
    let eta = n1 / n2;
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        return None;
    }
    let cos_t = k.sqrt();
    Some(((eta * d + (eta * cos_i - cos_t) * n).normalize(), cos_t))
}

/// Fresnel's equations for unpolarised light.
fn fresnel(cos_i: f64, cos_t: f64, n1: f64, n2: f64) -> f64 {
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
    (rs * rs + rp * rp) / 2.0
}

#[derive(Clone, Copy)]
enum Ior {
    One(f64),
    Three([f64; 3]),
    /// n = A + B/λ², λ in µm.
    Cauchy(f64, f64),
    /// n² = 1 + Σ bᵢλ²/(λ² − cᵢ), λ in µm.
    Sellmeier([f64; 3], [f64; 3]),
}

/// What part of the light a ray carries: a channel of a triple's split, a wavelength of a
/// spectral split, both, or neither.
#[derive(Clone, Copy, PartialEq)]
struct Band {
    channel: Option<usize>,
    lambda: Option<f64>,
}

const ALL: Band = Band {
    channel: None,
    lambda: None,
};

impl Ior {
    fn at(self, b: Band) -> f64 {
        match self {
            Ior::One(v) => v,
            Ior::Three(v) => match (b.channel, b.lambda) {
                (Some(c), _) => v[c],
                // A wavelength takes the channel it is strongest in.
                (None, Some(l)) => {
                    let c = rgb_of(l);
                    v[if c[0] >= c[1] && c[0] >= c[2] {
                        0
                    } else if c[1] >= c[2] {
                        1
                    } else {
                        2
                    }]
                }
                (None, None) => v[0],
            },
            Ior::Cauchy(a, bb) => {
                let l = b.lambda.unwrap_or(587.5618) / 1000.0;
                a + bb / (l * l)
            }
            Ior::Sellmeier(bs, cs) => {
                let l = b.lambda.unwrap_or(587.5618) / 1000.0;
                let l2 = l * l;
                (1.0 + (0..3).map(|i| bs[i] * l2 / (l2 - cs[i])).sum::<f64>()).sqrt()
            }
        }
    }
    fn splits(self) -> bool {
        matches!(self, Ior::Three(v) if v[0] != v[1] || v[1] != v[2])
    }
    fn spectral(self) -> bool {
        matches!(self, Ior::Cauchy(..) | Ior::Sellmeier(..))
    }
}

/// XYZ to linear sRGB, IEC 61966-2-1.
const XYZ_TO_SRGB: [[f64; 3]; 3] = [
    [3.2406, -1.5372, -0.4986],
    [-0.9689, 1.8758, 0.0415],
    [0.0557, -0.2040, 1.0570],
];

fn srgb_of_xyz(x: [f64; 3]) -> [f64; 3] {
    XYZ_TO_SRGB.map(|r| r[0] * x[0] + r[1] * x[1] + r[2] * x[2])
}

/// The linear sRGB of unit power at λ nm, equal energy white. The CIE 1931 observer is the
/// standard's table (the library's copy of it: data, not the renderer's logic); the
/// normalisation is computed here, by Simpson's rule on each 5 nm step (exact for the
/// table's linear interpolation).
fn rgb_of(lambda: f64) -> Rgb {
    use std::sync::OnceLock;
    static WHITE: OnceLock<Rgb> = OnceLock::new();
    let white = WHITE.get_or_init(|| {
        let f = |l: f64| srgb_of_xyz(raytree::material::spectrum::cie_xyz(l));
        let mut sum = [0.0; 3];
        for k in 0..80 {
            let a = 380.0 + 5.0 * k as f64;
            let (fa, fm, fb) = (f(a), f(a + 2.5), f(a + 5.0));
            for c in 0..3 {
                sum[c] += (fa[c] + 4.0 * fm[c] + fb[c]) / 6.0 * 5.0;
            }
        }
        sum.map(|s| s / 400.0)
    });
    let c = srgb_of_xyz(raytree::material::spectrum::cie_xyz(lambda));
    [0, 1, 2].map(|i| c[i] / white[i])
}

struct Material {
    color: Rgb,
    ka: f64,
    kd: f64,
    ks: f64,
    shininess: f64,
    kt: f64,
    ior: Ior,
    fresnel: bool,
    checker: Option<(f64, [Rgb; 2])>,
}

enum Light {
    Point(DVec3, Rgb),
    /// Unit vector towards the light, colour, cos of the angular radius (None: invisible).
    Directional(DVec3, Rgb, Option<f64>),
}

enum Shape {
    Sphere(DVec3, f64),
    /// p·n + d = 0, n unit.
    Plane(DVec3, f64),
    Quadric([f64; 10], DVec3, DVec3),
    /// ∩ p·n + d <= 0 (n unit).
    Convex(Vec<(DVec3, f64)>),
    /// Vertices, unit normal of their winding.
    Polygon(Vec<DVec3>, DVec3),
    Triangles(Vec<[DVec3; 3]>, Option<Vec<[DVec3; 3]>>),
    /// An open cone: base, unit axis, height, base radius, slope of the radius along the axis.
    Cone(DVec3, DVec3, f64, f64, f64),
}

struct Object {
    shape: Shape,
    /// The material of each triangle of a mesh with `groups`, else None (all `material`).
    materials: Option<Vec<usize>>,
    material: usize,
    volume: bool,
    /// World from object space and back, for a placed object; `moved` when its geometry was
    /// moved into the scene (else rays are carried into its space).
    place: Option<(DAffine3, DAffine3)>,
    moved: bool,
}

impl Object {
    fn material_of(&self, k: usize) -> usize {
        self.materials.as_ref().map_or(self.material, |m| m[k])
    }
}

/// A hit on one object: t, outward geometric and shading normals in the scene, the triangle
/// (0 for other shapes), and the hit point and outward normal in the object's own space.
struct ObjectHit {
    t: f64,
    ng: DVec3,
    ns: DVec3,
    k: usize,
    p_own: DVec3,
    n_own: DVec3,
}

/// The nearest hit of the ray (o, unit d) on `obj`.
fn intersect_object(obj: &Object, o: DVec3, d: DVec3) -> Option<ObjectHit> {
    match obj.place {
        Some((_, to_object)) if !obj.moved => {
            let (oo, dd) = (
                to_object.transform_point3(o),
                to_object.transform_vector3(d),
            );
            let len = dd.length();
            let (t, ng, ns, k) = intersect(&obj.shape, oo, dd / len)?;
            let out = |n: DVec3| to_object.matrix3.transpose().mul_vec3(n).normalize();
            Some(ObjectHit {
                t: t / len,
                ng: out(ng),
                ns: out(ns),
                k,
                p_own: oo + dd / len * t,
                n_own: ng,
            })
        }
        place => {
            let (t, ng, ns, k) = intersect(&obj.shape, o, d)?;
            let p = o + t * d;
            let (p_own, n_own) = match place {
                Some((to_world, to_object)) => (
                    to_object.transform_point3(p),
                    to_world.matrix3.transpose().mul_vec3(ng).normalize(),
                ),
                None => (p, ng),
            };
            Some(ObjectHit {
                t,
                ng,
                ns,
                k,
                p_own,
                n_own,
            })
        }
    }
}

/// Every t in (0, t_max) where the ray meets `obj`, with the triangle met there: the nearest
/// hit alone for shapes of one material, every triangle for a mesh of several.
fn crossings(obj: &Object, o: DVec3, d: DVec3, t_max: f64) -> Vec<(f64, usize)> {
    if obj.materials.is_none() {
        return intersect_object(obj, o, d)
            .filter(|h| h.t < t_max)
            .map(|h| (h.t, h.k))
            .into_iter()
            .collect();
    }
    let Shape::Triangles(tris, _) = &obj.shape else {
        unreachable!("groups are a mesh's")
    };
    let (o, d, scale) = match obj.place {
        Some((_, to_object)) if !obj.moved => {
            let dd = to_object.transform_vector3(d);
            (to_object.transform_point3(o), dd / dd.length(), dd.length())
        }
        _ => (o, d, 1.0),
    };
    (0..tris.len())
        .filter_map(|k| {
            let one = Shape::Triangles(vec![tris[k]], None);
            intersect(&one, o, d).map(|h| (h.0 / scale, k))
        })
        .filter(|&(t, _)| t < t_max)
        .collect()
}

/// A `transform` of the scene format, as a map from object to world space.
fn transform(v: &Value) -> DAffine3 {
    if let Some(list) = v.as_array() {
        // The first is innermost.
        return list
            .iter()
            .fold(DAffine3::IDENTITY, |m, t| transform(t) * m);
    }
    if let Some(rows) = v.get("matrix") {
        let r = |i: usize, j: usize| rows[i][j].as_f64().unwrap();
        return DAffine3 {
            matrix3: DMat3::from_cols(
                DVec3::new(r(0, 0), r(1, 0), r(2, 0)),
                DVec3::new(r(0, 1), r(1, 1), r(2, 1)),
                DVec3::new(r(0, 2), r(1, 2), r(2, 2)),
            ),
            translation: DVec3::new(r(0, 3), r(1, 3), r(2, 3)),
        };
    }
    let scale = match v.get("scale") {
        None => DVec3::ONE,
        Some(Value::Array(_)) => v3(&v["scale"]),
        Some(s) => DVec3::splat(s.as_f64().unwrap()),
    };
    let rotate = v.get("rotate").map_or(DMat3::IDENTITY, |r| {
        DMat3::from_axis_angle(
            v3(&r["axis"]).normalize(),
            num(r, "degrees", 0.0).to_radians(),
        )
    });
    let translate = v.get("translate").map_or(DVec3::ZERO, v3);
    DAffine3 {
        matrix3: rotate * DMat3::from_diagonal(scale),
        translation: translate,
    }
}

/// The object described by `o`, placed by `m`, in `material` where no group says otherwise.
fn object(o: &Value, m: Option<DAffine3>, material: usize, names: &[String]) -> Object {
    let (shape, volume) = shape(o);
    let index = |name: &Value| {
        names
            .iter()
            .position(|n| n == name.as_str().unwrap())
            .unwrap()
    };
    let materials = o.get("groups").filter(|g| !g.is_null()).map(|groups| {
        let Shape::Triangles(tris, _) = &shape else {
            unreachable!()
        };
        let groups = groups.as_array().unwrap();
        (0..tris.len())
            .map(|k| {
                groups
                    .iter()
                    .rev()
                    .find(|g| g["first"].as_u64().unwrap() as usize <= k)
                    .map_or(material, |g| index(&g["material"]))
            })
            .collect()
    });
    let Some(m) = m else {
        return Object {
            shape,
            materials,
            material,
            volume,
            place: None,
            moved: false,
        };
    };
    let inv = m.inverse();
    let normal = |n: DVec3| inv.matrix3.transpose().mul_vec3(n).normalize();
    let (shape, moved) = match shape {
        Shape::Triangles(tris, normals) => {
            // A mirror turns the winding: a closed mesh keeps its outside by turning it back.
            let flip = volume && m.matrix3.determinant() < 0.0;
            let tris = tris
                .iter()
                .map(|t| {
                    let w = t.map(|v| m.transform_point3(v));
                    if flip { [w[0], w[2], w[1]] } else { w }
                })
                .collect();
            let normals = normals.map(|ns| {
                ns.iter()
                    .map(|n| {
                        let w = n.map(normal);
                        if flip { [w[0], w[2], w[1]] } else { w }
                    })
                    .collect()
            });
            (Shape::Triangles(tris, normals), true)
        }
        Shape::Polygon(v, _) => {
            let w: Vec<DVec3> = v.iter().map(|p| m.transform_point3(*p)).collect();
            let n = newell(&w);
            (Shape::Polygon(w, n), true)
        }
        other => (other, false),
    };
    Object {
        shape,
        materials,
        material,
        volume,
        place: Some((m, inv)),
        moved,
    }
}

fn newell(v: &[DVec3]) -> DVec3 {
    let mut n = DVec3::ZERO;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        n += DVec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    n.normalize()
}

pub struct Reference {
    eye: DVec3,
    f: DVec3,
    r: DVec3,
    u: DVec3,
    tan: f64,
    width: f64,
    height: f64,
    max_depth: u32,
    min_weight: f64,
    pub seed: u64,
    wavelengths: usize,
    background: Rgb,
    ambient: Rgb,
    lights: Vec<Light>,
    materials: Vec<Material>,
    objects: Vec<Object>,
    /// The spawn offset, relative (`EPS`).
    eps: f64,
}

/// A hit: the object met and where.
struct Hit {
    object: usize,
    at: ObjectHit,
}

impl Reference {
    pub fn new(s: &Value) -> Reference {
        let cam = &s["camera"];
        let eye = v3(&cam["eye"]);
        let f = (v3(&cam["look_at"]) - eye).normalize();
        let r = f.cross(v3(&cam["up"])).normalize();
        let u = r.cross(f);
        let render = &s["render"];
        let mut names = Vec::new();
        let mut materials = Vec::new();
        for (name, m) in s["materials"].as_object().unwrap() {
            names.push(name.clone());
            let ior = match &m.get("ior") {
                None => Ior::One(1.5),
                Some(Value::Array(_)) => Ior::Three(rgb(&m["ior"])),
                Some(Value::Object(f)) => match f.get("cauchy") {
                    Some(c) => Ior::Cauchy(c[0].as_f64().unwrap(), c[1].as_f64().unwrap()),
                    None => Ior::Sellmeier(rgb(&f["sellmeier"]["b"]), rgb(&f["sellmeier"]["c"])),
                },
                Some(v) => Ior::One(v.as_f64().unwrap()),
            };
            let checker = m.get("texture").filter(|t| !t.is_null()).map(|t| {
                let colors = t
                    .get("colors")
                    .map_or([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]], |c| {
                        [rgb(&c[0]), rgb(&c[1])]
                    });
                (num(t, "size", 1.0), colors)
            });
            materials.push(Material {
                color: m.get("color").map_or([1.0; 3], rgb),
                ka: num(m, "ambient", 0.1),
                kd: num(m, "diffuse", 0.7),
                ks: num(m, "specular", 0.0),
                shininess: num(m, "shininess", 50.0),
                kt: num(m, "transmission", 0.0),
                ior,
                fresnel: m.get("fresnel").and_then(Value::as_bool).unwrap_or(false),
                checker,
            });
        }
        let lights = s["lights"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| {
                let color = l.get("color").map_or([1.0; 3], rgb);
                match l["type"].as_str().unwrap() {
                    "point" => Light::Point(v3(&l["position"]), color),
                    _ => {
                        let radius = num(l, "angular_radius", 0.0);
                        Light::Directional(
                            -v3(&l["direction"]).normalize(),
                            color,
                            (radius > 0.0).then(|| radius.to_radians().cos()),
                        )
                    }
                }
            })
            .collect();
        let material_index = |name: &Value| {
            names
                .iter()
                .position(|n| n == name.as_str().unwrap())
                .unwrap()
        };
        let descs = s["objects"].as_array().unwrap();
        let own = |o: &Value| o.get("transform").filter(|t| !t.is_null()).map(transform);
        let mut objects: Vec<Object> = descs
            .iter()
            .map(|o| object(o, own(o), material_index(&o["material"]), &names))
            .collect();
        // Each instance: the object it copies, placed by its own transform after the object's,
        // in its material where the mesh's own would be.
        for inst in s
            .get("instances")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
        {
            let o = descs
                .iter()
                .find(|o| o.get("name") == Some(&inst["of"]))
                .unwrap();
            let m = inst
                .get("transform")
                .filter(|t| !t.is_null())
                .map_or(DAffine3::IDENTITY, transform);
            let placed = own(o).map_or(m, |own| m * own);
            let material = material_index(inst.get("material").unwrap_or(&o["material"]));
            objects.push(object(o, Some(placed), material, &names));
        }
        Reference {
            eye,
            f,
            r,
            u,
            tan: (num(cam, "fov_y", 40.0).to_radians() / 2.0).tan(),
            width: num(cam, "width", 640.0),
            height: num(cam, "height", 480.0),
            max_depth: render.get("max_depth").and_then(Value::as_u64).unwrap_or(5) as u32,
            min_weight: num(render, "min_weight", 0.001),
            seed: render.get("seed").and_then(Value::as_u64).unwrap_or(0),
            wavelengths: render
                .get("wavelengths")
                .and_then(Value::as_u64)
                .unwrap_or(16) as usize,
            background: s.get("background").map_or([0.0; 3], rgb),
            ambient: s.get("ambient").map_or([0.1; 3], rgb),
            lights,
            materials,
            objects,
            eps: EPS,
        }
    }

    /// The same scene, with spawned rays offset by `eps` (relative) instead of `EPS`.
    pub fn with_offset(mut self, eps: f64) -> Reference {
        self.eps = eps;
        self
    }

    /// The colour of the ray through film position (px, py).
    pub fn sample(&self, px: f64, py: f64) -> Rgb {
        // The sample's wavelength jitter is an input, like its position.
        self.sample_with(
            px,
            py,
            raytree::render::wavelength_jitter(self.seed, px, py),
        )
    }

    /// `sample` with the wavelength jitter given: the same wavelengths at a nudged position.
    pub fn sample_with(&self, px: f64, py: f64, xi: f64) -> Rgb {
        let a = self.width / self.height;
        let d = (self.f
            + (2.0 * px / self.width - 1.0) * a * self.tan * self.r
            + (1.0 - 2.0 * py / self.height) * self.tan * self.u)
            .normalize();
        self.trace(self.eye, d, 0, [1.0; 3], ALL, &[], xi)
    }

    fn closest(&self, o: DVec3, d: DVec3) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        for (i, obj) in self.objects.iter().enumerate() {
            if let Some(at) = intersect_object(obj, o, d)
                && best.as_ref().is_none_or(|b| at.t < b.at.t)
            {
                best = Some(Hit { object: i, at });
            }
        }
        best
    }

    #[allow(clippy::too_many_arguments)]
    fn trace(
        &self,
        o: DVec3,
        d: DVec3,
        depth: u32,
        weight: Rgb,
        band: Band,
        media: &[usize],
        xi: f64,
    ) -> Rgb {
        let channel = band.channel;
        if depth > self.max_depth {
            return self.background;
        }
        if weight.iter().fold(0.0f64, |m, w| m.max(w.abs())) < self.min_weight {
            return self.background;
        }
        let Some(hit) = self.closest(o, d) else {
            for l in &self.lights {
                if let Light::Directional(to, color, Some(cos_r)) = l
                    && d.dot(*to) >= *cos_r
                {
                    return *color;
                }
            }
            return self.background;
        };
        let obj = &self.objects[hit.object];
        let material = obj.material_of(hit.at.k);
        let m = &self.materials[material];
        let p = o + hit.at.t * d;
        if std::env::var_os("REF_DEBUG").is_some() {
            eprintln!(
                "{:w$}depth {depth} ch {channel:?} hit {} t {} p {p:?} dir {d:?} w {weight:?}",
                "",
                hit.object,
                hit.at.t,
                w = 2 * depth as usize
            );
        }
        let eps = self.eps * (1.0 + p.abs().max_element());
        let sheet = !obj.volume;
        let behind = d.dot(hit.at.ng) > 0.0;
        let (ng, mut ns) = if behind {
            (-hit.at.ng, -hit.at.ns)
        } else {
            (hit.at.ng, hit.at.ns)
        };
        if d.dot(ns) >= 0.0 {
            ns = ng;
        }
        let inside = behind && !sheet;

        // Base colour: the checker read in the object's own space just inside the surface (a
        // sheet: behind its normal oriented with its largest component positive).
        let base = match m.checker {
            None => m.color,
            Some((size, colors)) => {
                let (p, eps) = (
                    hit.at.p_own,
                    self.eps * (1.0 + hit.at.p_own.abs().max_element()),
                );
                let mut out = hit.at.n_own;
                if sheet {
                    let a = out.abs();
                    let k = if a.x >= a.y && a.x >= a.z {
                        0
                    } else if a.y >= a.z {
                        1
                    } else {
                        2
                    };
                    if out[k] < 0.0 {
                        out = -out;
                    }
                }
                let q = (p - out * eps) / size;
                let k = q.x.floor() + q.y.floor() + q.z.floor();
                let c = colors[(k as i64).rem_euclid(2) as usize];
                [0, 1, 2].map(|i| m.color[i] * c[i])
            }
        };

        // Local: ambient, and per light the diffuse term and the highlight, shadowed.
        let mut color = [0, 1, 2].map(|i| base[i] * self.ambient[i] * m.ka);
        let view = -d;
        for l in &self.lights {
            let (to, dist, lc) = match l {
                Light::Point(pos, c) => {
                    let v = *pos - p;
                    (v.normalize(), v.length(), *c)
                }
                Light::Directional(to, c, _) => (*to, f64::INFINITY, *c),
            };
            let ndl = ns.dot(to);
            if ndl <= 0.0 {
                continue;
            }
            let from = p + if ng.dot(to) > 0.0 { ng } else { -ng } * eps;
            let vis = self.transmittance(from, to, dist);
            let highlight = if m.ks > 0.0 {
                m.ks * reflect(-to, ns).dot(view).max(0.0).powf(m.shininess)
            } else {
                0.0
            };
            for i in 0..3 {
                color[i] += vis[i] * lc[i] * (m.kd * base[i] * ndl + highlight);
            }
        }
        if std::env::var_os("REF_DEBUG").is_some() {
            eprintln!(
                "{:w$}depth {depth} base {base:?} local {color:?}",
                "",
                w = 2 * depth as usize
            );
        }
        if m.ks == 0.0 && m.kt == 0.0 {
            return color;
        }

        // The recursive rays.
        let medium =
            |media: &[usize], b: Band| media.last().map_or(1.0, |&k| self.materials[k].ior.at(b));
        let after: Vec<usize> = if sheet {
            media.to_vec()
        } else if inside {
            let mut v = media.to_vec();
            if let Some(i) = v.iter().rposition(|&k| k == material) {
                v.remove(i);
            }
            v
        } else {
            let mut v = media.to_vec();
            v.push(material);
            v
        };
        let iors = |b: Band| {
            if inside {
                (m.ior.at(b), medium(&after, b))
            } else {
                (medium(media, b), m.ior.at(b))
            }
        };
        let mask = |c: Option<usize>, v: Rgb| -> Rgb {
            match c {
                Some(c) => {
                    let mut o = [0.0; 3];
                    o[c] = v[c];
                    o
                }
                None => v,
            }
        };
        // The rays a refraction makes, with their share of the light: one per wavelength
        // stratum for a spectral material met without a wavelength, one per channel of a
        // splitting triple met with all channels, else the ray itself.
        let subs: Vec<(Band, Rgb)> = if band.lambda.is_none() && m.ior.spectral() {
            let n = self.wavelengths;
            (0..n)
                .map(|i| {
                    let l = 380.0 + 400.0 * (i as f64 + xi) / n as f64;
                    let w = rgb_of(l).map(|x| x / n as f64);
                    (
                        Band {
                            channel,
                            lambda: Some(l),
                        },
                        mask(channel, w),
                    )
                })
                .collect()
        } else if band == ALL && m.ior.splits() {
            (0..3)
                .map(|c| {
                    (
                        Band {
                            channel: Some(c),
                            lambda: None,
                        },
                        mask(Some(c), [1.0; 3]),
                    )
                })
                .collect()
        } else {
            vec![(band, mask(channel, [1.0; 3]))]
        };
        let share = |w: Rgb, k: f64| w.map(|x| x * k);
        // The normal of the recursive rays (the contract's "Shading normals").
        let mut n = ns;
        if ns != ng {
            if reflect(d, ns).dot(ng) <= 0.0 {
                n = ng;
            } else if m.kt > 0.0 && !sheet {
                for &(b, _) in &subs {
                    let (n1, n2) = iors(b);
                    if let Some((t, _)) = refract(d, ns, n1, n2)
                        && t.dot(ng) >= 0.0
                    {
                        n = ng;
                    }
                }
            }
        }
        let total = m.ks + m.kt;
        let cos_i = -d.dot(n);
        let mut refl = if m.fresnel { [0.0; 3] } else { [m.ks; 3] };
        let add = |acc: &mut Rgb, v: Rgb| {
            for i in 0..3 {
                acc[i] += v[i];
            }
        };
        let spawn = |color: &mut Rgb, coef: Rgb, dir: DVec3, b: Band, media: &[usize]| {
            let side = if dir.dot(ng) > 0.0 { ng } else { -ng };
            let w = [0, 1, 2].map(|i| weight[i] * coef[i]);
            let col = self.trace(p + side * eps, dir, depth + 1, w, b, media, xi);
            for i in 0..3 {
                color[i] += coef[i] * col[i];
            }
        };
        if sheet {
            // Thin: F from the lower index to the higher, per channel of a triple; the
            // transmitted ray goes on undeviated in the same medium, not split.
            let f_of = |bd: Band| {
                let (a, b) = (medium(media, bd), m.ior.at(bd));
                let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
                let sin_t = lo / hi * (1.0 - cos_i * cos_i).max(0.0).sqrt();
                fresnel(cos_i, (1.0 - sin_t * sin_t).sqrt(), lo, hi)
            };
            // Per channel (or wavelength) in its share; one undeviated ray.
            let mut f = [0.0; 3];
            for &(b, w) in &subs {
                add(&mut f, share(w, f_of(b)));
            }
            let trans = if m.fresnel {
                refl = f.map(|x| x * total);
                (m.kt > 0.0).then(|| f.map(|x| total * (1.0 - x)))
            } else {
                (m.kt > 0.0).then_some([m.kt; 3])
            };
            if let Some(t) = trans {
                spawn(&mut color, mask(channel, t), d, band, media);
            }
        } else {
            if m.fresnel && m.kt == 0.0 {
                let mut f = [0.0; 3];
                for &(b, w) in &subs {
                    let (n1, n2) = iors(b);
                    let r = match refract(d, n, n1, n2) {
                        Some((_, cos_t)) => fresnel(cos_i, cos_t, n1, n2),
                        None => 1.0,
                    };
                    add(&mut f, share(w, r));
                }
                refl = f.map(|x| x * m.ks);
            }
            if m.kt > 0.0 {
                for &(b, w) in &subs {
                    let (n1, n2) = iors(b);
                    match refract(d, n, n1, n2) {
                        None => add(&mut refl, share(w, if m.fresnel { total } else { m.kt })),
                        Some((t, cos_t)) => {
                            let kt = if m.fresnel {
                                let f = fresnel(cos_i, cos_t, n1, n2);
                                add(&mut refl, share(w, total * f));
                                total * (1.0 - f)
                            } else {
                                m.kt
                            };
                            spawn(&mut color, share(w, kt), t, b, &after);
                        }
                    }
                }
            }
        }
        if refl != [0.0; 3] {
            refl = mask(channel, refl);
            spawn(&mut color, refl, reflect(d, n).normalize(), band, media);
        }
        if std::env::var_os("REF_DEBUG").is_some() {
            eprintln!(
                "{:w$}depth {depth} -> {color:?} (refl coef {refl:?})",
                "",
                w = 2 * depth as usize
            );
        }
        color
    }

    /// Shadow feeler from `o` towards unit `to` over (0, dist): 0 past an opaque object,
    /// else the product of transmission × colour of each transparent object it crosses.
    fn transmittance(&self, o: DVec3, to: DVec3, dist: f64) -> Rgb {
        let mut vis = [1.0; 3];
        for obj in &self.objects {
            // Each material of the object the feeler crosses, once.
            let mut met: Vec<usize> = crossings(obj, o, to, dist)
                .iter()
                .map(|&(_, k)| obj.material_of(k))
                .collect();
            met.sort_unstable();
            met.dedup();
            for material in met {
                let m = &self.materials[material];
                if m.kt == 0.0 {
                    return [0.0; 3];
                }
                for (v, c) in vis.iter_mut().zip(m.color) {
                    *v *= m.kt * c;
                }
            }
        }
        vis
    }
}

fn shape(o: &Value) -> (Shape, bool) {
    match o["type"].as_str().unwrap() {
        "sphere" => (Shape::Sphere(v3(&o["center"]), num(o, "radius", 1.0)), true),
        "plane" => {
            let n = v3(&o["normal"]);
            let len = n.length();
            (Shape::Plane(n / len, num(o, "offset", 0.0) / len), true)
        }
        "quadric" => {
            let k: Vec<f64> = o["coefficients"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let b = &o["bounds"];
            (
                Shape::Quadric(k.try_into().unwrap(), v3(&b["min"]), v3(&b["max"])),
                true,
            )
        }
        "polyhedron" => {
            let planes = o["planes"]
                .as_array()
                .unwrap()
                .iter()
                .map(|h| {
                    let n = v3(&h["normal"]);
                    let len = n.length();
                    (n / len, num(h, "offset", -1.0) / len)
                })
                .collect();
            (Shape::Convex(planes), true)
        }
        "box" => {
            let (lo, hi) = (v3(&o["min"]), v3(&o["max"]));
            let mut planes = Vec::new();
            for i in 0..3 {
                let mut n = DVec3::ZERO;
                n[i] = 1.0;
                planes.push((n, -hi[i]));
                planes.push((-n, lo[i]));
            }
            (Shape::Convex(planes), true)
        }
        "polygon" => {
            let v: Vec<DVec3> = o["vertices"].as_array().unwrap().iter().map(v3).collect();
            let n = newell(&v);
            (Shape::Polygon(v, n), false)
        }
        "cone" => {
            let (b, a) = (v3(&o["base"]), v3(&o["apex"]));
            let h = (a - b).length();
            let (r0, r1) = (num(o, "base_radius", 1.0), num(o, "apex_radius", 1.0));
            (Shape::Cone(b, (a - b) / h, h, r0, (r1 - r0) / h), false)
        }
        "triangle" => {
            let v: Vec<DVec3> = o["vertices"].as_array().unwrap().iter().map(v3).collect();
            (Shape::Triangles(vec![[v[0], v[1], v[2]]], None), false)
        }
        _ => {
            let pos: Vec<DVec3> = o["positions"].as_array().unwrap().iter().map(v3).collect();
            let tris: Vec<[usize; 3]> = o["triangles"]
                .as_array()
                .unwrap()
                .iter()
                .map(|t| [0, 1, 2].map(|i| t[i].as_u64().unwrap() as usize))
                .collect();
            let mut edges = std::collections::HashMap::new();
            for t in &tris {
                for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                    *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
            let closed = edges.values().all(|&n| n == 2);
            let normals = o.get("normals").filter(|n| !n.is_null()).map(|n| {
                // Directions: each made unit, then interpolated.
                let ns: Vec<DVec3> = n
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v3(v).normalize())
                    .collect();
                tris.iter().map(|t| t.map(|k| ns[k])).collect()
            });
            (
                Shape::Triangles(tris.iter().map(|t| t.map(|k| pos[k])).collect(), normals),
                closed,
            )
        }
    }
}

/// The roots of a t² + b t + c = 0, ascending (one, twice, when a = 0), by the form that
/// loses no digits to cancellation: q = −(b + sign(b)·√disc)/2, roots q/a and c/q.
fn roots(a: f64, b: f64, c: f64) -> Option<[f64; 2]> {
    if a == 0.0 {
        return Some([-c / b; 2]);
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let q = -0.5 * (b + disc.sqrt().copysign(b));
    let (t0, t1) = (q / a, c / q);
    Some(if t0 <= t1 { [t0, t1] } else { [t1, t0] })
}

/// The nearest t > 0 where the ray meets the shape, with the outward geometric and shading
/// normals there.
fn intersect(s: &Shape, o: DVec3, d: DVec3) -> Option<(f64, DVec3, DVec3, usize)> {
    match s {
        Shape::Sphere(c, r) => {
            let oc = o - *c;
            let b = oc.dot(d);
            let disc = b * b - (oc.dot(oc) - r * r);
            if disc < 0.0 {
                return None;
            }
            let sq = disc.sqrt();
            let t = [-b - sq, -b + sq].into_iter().find(|&t| t > 0.0)?;
            let n = (o + t * d - *c).normalize();
            Some((t, n, n, 0))
        }
        Shape::Plane(n, k) => {
            let t = -(o.dot(*n) + k) / d.dot(*n);
            (t > 0.0 && t.is_finite()).then_some((t, *n, *n, 0))
        }
        Shape::Quadric(k, lo, hi) => {
            let q = |p: DVec3| {
                k[0] * p.x * p.x
                    + k[1] * p.y * p.y
                    + k[2] * p.z * p.z
                    + k[3] * p.x * p.y
                    + k[4] * p.x * p.z
                    + k[5] * p.y * p.z
                    + k[6] * p.x
                    + k[7] * p.y
                    + k[8] * p.z
                    + k[9]
            };
            // The ray clipped to the box first (slabs), and the polynomial taken from where it
            // enters: from a far origin its values are huge, and the differences below lose
            // the roots (a feeler 12,000 units long missed a crossing it makes).
            let (mut t_in, mut t_out) = (0.0f64, f64::INFINITY);
            for i in 0..3 {
                if d[i] == 0.0 {
                    if o[i] < lo[i] || o[i] > hi[i] {
                        return None;
                    }
                    continue;
                }
                let (s0, s1) = ((lo[i] - o[i]) / d[i], (hi[i] - o[i]) / d[i]);
                t_in = t_in.max(s0.min(s1));
                t_out = t_out.min(s0.max(s1));
            }
            if t_in > t_out {
                return None;
            }
            let e = o + t_in * d;
            // Q(e + s d) = a s² + b s + c, from three values of the polynomial.
            let c = q(e);
            let q1 = q(e + d);
            let qm = q(e - d);
            let a = (q1 + qm) / 2.0 - c;
            let b = (q1 - qm) / 2.0;
            let t = roots(a, b, c)?.into_iter().map(|s| t_in + s).find(|&t| {
                let p = o + t * d;
                t > 0.0 && (0..3).all(|i| p[i] >= lo[i] && p[i] <= hi[i])
            })?;
            let p = o + t * d;
            let g = DVec3::new(
                2.0 * k[0] * p.x + k[3] * p.y + k[4] * p.z + k[6],
                2.0 * k[1] * p.y + k[3] * p.x + k[5] * p.z + k[7],
                2.0 * k[2] * p.z + k[4] * p.x + k[5] * p.y + k[8],
            )
            .normalize();
            Some((t, g, g, 0))
        }
        Shape::Convex(planes) => {
            let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
            let (mut n0, mut n1) = (DVec3::ZERO, DVec3::ZERO);
            for &(n, k) in planes {
                let den = n.dot(d);
                let dist = n.dot(o) + k;
                if den == 0.0 {
                    if dist > 0.0 {
                        return None;
                    }
                    continue;
                }
                let t = -dist / den;
                if den < 0.0 {
                    if t > t0 {
                        (t0, n0) = (t, n);
                    }
                } else if t < t1 {
                    (t1, n1) = (t, n);
                }
            }
            if t0 > t1 {
                return None;
            }
            if t0 > 0.0 {
                Some((t0, n0, n0, 0))
            } else if t1 > 0.0 {
                Some((t1, n1, n1, 0))
            } else {
                None
            }
        }
        Shape::Polygon(v, n) => {
            let t = -(o - v[0]).dot(*n) / d.dot(*n);
            if !(t > 0.0 && t.is_finite()) {
                return None;
            }
            let p = o + t * d;
            // Even-odd rule in the plane of the two axes the normal is least along.
            let a = n.abs();
            let (i, j) = if a.x >= a.y && a.x >= a.z {
                (1, 2)
            } else if a.y >= a.z {
                (2, 0)
            } else {
                (0, 1)
            };
            let mut inside = false;
            for k in 0..v.len() {
                let (p1, p2) = (v[k], v[(k + 1) % v.len()]);
                if (p1[j] > p[j]) != (p2[j] > p[j]) {
                    let x = p1[i] + (p[j] - p1[j]) / (p2[j] - p1[j]) * (p2[i] - p1[i]);
                    if p[i] < x {
                        inside = !inside;
                    }
                }
            }
            inside.then_some((t, *n, *n, 0))
        }
        Shape::Triangles(tris, normals) => {
            let mut best: Option<(f64, DVec3, DVec3, usize)> = None;
            for (k, [a, b, c]) in tris.iter().enumerate() {
                // Möller–Trumbore.
                let (e1, e2) = (*b - *a, *c - *a);
                let pv = d.cross(e2);
                let det = e1.dot(pv);
                if det == 0.0 {
                    continue;
                }
                let tv = o - *a;
                let u = tv.dot(pv) / det;
                let qv = tv.cross(e1);
                let v = d.dot(qv) / det;
                let t = e2.dot(qv) / det;
                if u < 0.0 || v < 0.0 || u + v > 1.0 || t <= 0.0 {
                    continue;
                }
                if best.as_ref().is_some_and(|h| h.0 <= t) {
                    continue;
                }
                let mut ng = e1.cross(e2).normalize();
                let ns = match normals {
                    Some(ns) => {
                        let [na, nb, nc] = ns[k];
                        let s = (na * (1.0 - u - v) + nb * u + nc * v).normalize();
                        // The vertex normals say which side is out.
                        if s.dot(ng) < 0.0 {
                            ng = -ng;
                        }
                        s
                    }
                    None => ng,
                };
                best = Some((t, ng, ns, k));
            }
            best
        }
        Shape::Cone(b, a, h, r0, k) => {
            // |q|² − (q·a)² = (r0 + k·q·a)² for q = o + t d − b, with 0 <= q·a <= h.
            let q0 = o - *b;
            let (da, qa) = (d.dot(*a), q0.dot(*a));
            let r = r0 + k * qa;
            let aa = 1.0 - da * da - k * k * da * da;
            let bb = 2.0 * (q0.dot(d) - da * qa - k * da * r);
            let cc = q0.dot(q0) - qa * qa - r * r;
            let t = roots(aa, bb, cc)?.into_iter().find(|&t| {
                let z = (o + t * d - *b).dot(*a);
                t > 0.0 && (0.0..=*h).contains(&z)
            })?;
            let q = o + t * d - *b;
            let z = q.dot(*a);
            let n = (q - z * *a - k * (r0 + k * z) * *a).normalize();
            Some((t, n, n, 0))
        }
    }
}
