//! NFF, the Neutral File Format of Eric Haines' Standard Procedural Databases, read into a
//! scene v1 description (JSON), which `scene` then validates and compiles like any other.
//!
//! The mapping onto the contract's shading:
//! - `v` (from, at, up, angle, hither, resolution) → `camera`; `angle` is NFF's field of view
//!   between the centres of the edge rows (and columns, the SPD images being square), taken as
//!   `fov_y`; `hither` has no counterpart (rays start at the eye) and is read and ignored.
//! - `b r g b` → `background`. `l x y z [r g b]` → a point light (white without a colour).
//! - `f r g b Kd Ks Shine T ior` → a material: `color` [r, g, b], `diffuse` Kd, `specular` Ks
//!   (which in NFF, as in the contract, weighs both the highlight and the mirror ray),
//!   `shininess` Shine, `transmission` T, `ior`. NFF has no ambient term: the materials'
//!   `ambient` and the scene's `ambient` are 0.
//! - `s x y z r` → a sphere; `p n` + n vertices → a polygon; `pp n` + n vertices with normals
//!   → a mesh of the polygon's triangle fan with those normals (smooth shading).
//! - `c` + base `x y z r` + apex `x y z r` → a `cone` (open, no caps, as NFF defines it; equal
//!   radii make a cylinder).
//! - `#` starts a comment to the end of the line.

use crate::scene::desc::{
    CameraDesc, ConeDesc, IorDesc, LightDesc, MaterialDesc, MeshDesc, ObjectDesc, PointLightDesc,
    PolygonDesc, SceneDesc, SphereDesc,
};
use serde_json::Value;

mod write;
use std::collections::BTreeMap;
pub use write::write;

/// What went wrong where: 1-based line and column of the token at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}, column {column}: {message}")]
pub struct NffError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

struct Token<'a> {
    text: &'a str,
    line: usize,
    column: usize,
}

/// Whitespace-separated tokens with their positions, comments dropped.
fn tokens(text: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("");
        let mut rest = line;
        let mut offset = 0;
        while let Some(start) = rest.find(|c: char| !c.is_whitespace()) {
            let tail = &rest[start..];
            let len = tail.find(char::is_whitespace).unwrap_or(tail.len());
            out.push(Token {
                text: &tail[..len],
                line: n + 1,
                column: offset + start + 1,
            });
            offset += start + len;
            rest = &tail[len..];
        }
    }
    out
}

/// The most vertices a polygon may list (the scene limits bound the total again).
const MAX_VERTICES: usize = 1 << 20;

struct Reader<'a> {
    toks: Vec<Token<'a>>,
    at: usize,
}

impl<'a> Reader<'a> {
    fn err_at(&self, i: usize, message: String) -> NffError {
        let (line, column) = match self.toks.get(i).or(self.toks.last()) {
            Some(t) => (t.line, t.column),
            None => (1, 1),
        };
        NffError {
            line,
            column,
            message,
        }
    }

    fn next(&mut self, what: &str) -> Result<&'a str, NffError> {
        let t = self.toks.get(self.at).map(|t| t.text).ok_or_else(|| {
            self.err_at(self.at, format!("the file ends where {what} was expected"))
        })?;
        self.at += 1;
        Ok(t)
    }

    fn word(&mut self, want: &str) -> Result<(), NffError> {
        let i = self.at;
        match self.next(want)? {
            w if w == want => Ok(()),
            w => Err(self.err_at(i, format!("expected `{want}`, found `{w}`"))),
        }
    }

    fn number(&mut self, what: &str) -> Result<f64, NffError> {
        let i = self.at;
        let t = self.next(what)?;
        match t.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.err_at(i, format!("{what} must be a finite number (found `{t}`)"))),
        }
    }

    fn vec3(&mut self, what: &str) -> Result<[f64; 3], NffError> {
        Ok([self.number(what)?, self.number(what)?, self.number(what)?])
    }

    fn count(&mut self, what: &str, min: usize) -> Result<usize, NffError> {
        let i = self.at;
        let t = self.next(what)?;
        match t.parse::<usize>() {
            Ok(n) if (min..=MAX_VERTICES).contains(&n) => Ok(n),
            _ => Err(self.err_at(
                i,
                format!("{what} must be a whole number from {min} to {MAX_VERTICES} (found `{t}`)"),
            )),
        }
    }

    /// Whether the token after the current one starts a number (an optional light colour).
    fn number_follows(&self) -> bool {
        self.toks
            .get(self.at)
            .is_some_and(|t| t.text.parse::<f64>().is_ok())
    }
}

/// The scene of an NFF file, as scene v1 JSON. Each object's NFF line is in `lines`
/// (`lines[i]` for `objects[i]`), so that a compile error can name it.
#[derive(Debug)]
pub struct Converted {
    pub scene: Value,
    pub lines: Vec<usize>,
}

/// A scene error of a converted scene, told in the NFF file's terms: an object's error names
/// the line the object came from (`lines` of `Converted`).
pub fn explain(mut e: crate::scene::SceneError, lines: &[usize]) -> crate::scene::SceneError {
    let index = e
        .path
        .strip_prefix("objects[")
        .and_then(|r| r.split(']').next())
        .and_then(|i| i.parse::<usize>().ok());
    if let Some(line) = index.and_then(|i| lines.get(i)) {
        e.message = format!("{} (the object on NFF line {line})", e.message);
    }
    e
}

/// An NFF file read straight into its scene description (no JSON in between: the fast path
/// of `render` and the server), with each object's line.
#[derive(Debug)]
pub struct NffScene {
    pub desc: SceneDesc,
    pub lines: Vec<usize>,
}

/// The NFF file as scene v1 JSON (what `raytree convert` writes).
pub fn read(text: &str) -> Result<Converted, NffError> {
    let NffScene { desc, lines } = read_scene(text)?;
    let scene = serde_json::to_value(&desc).map_err(|e| NffError {
        line: 1,
        column: 1,
        message: format!("the scene does not convert to JSON: {e}"),
    })?;
    Ok(Converted { scene, lines })
}

/// One loop over the NFF entities, an arm each (as the format lists them): the reader's state
/// (the current material, the counts) is shared by all.
pub fn read_scene(text: &str) -> Result<NffScene, NffError> {
    let mut r = Reader {
        toks: tokens(text),
        at: 0,
    };
    let mut camera: Option<CameraDesc> = None;
    let mut background = [0.0; 3];
    let mut lights = Vec::new();
    let mut materials = BTreeMap::new();
    let mut objects = Vec::new();
    let mut lines = Vec::new();
    let mut material: Option<String> = None;
    while r.at < r.toks.len() {
        let start = r.at;
        let line = r.toks[start].line;
        let need_material = |m: &Option<String>, r: &Reader| {
            m.clone().ok_or_else(|| {
                r.err_at(
                    start,
                    "an object before any `f` line: NFF objects take the last fill colour".into(),
                )
            })
        };
        match r.next("an entity")? {
            "v" => {
                r.word("from")?;
                let from = r.vec3("from")?;
                r.word("at")?;
                let at = r.vec3("at")?;
                r.word("up")?;
                let up = r.vec3("up")?;
                r.word("angle")?;
                let angle = r.number("angle")?;
                r.word("hither")?;
                let _hither = r.number("hither")?;
                r.word("resolution")?;
                let w = r.count("the resolution's width", 1)?;
                let h = r.count("the resolution's height", 1)?;
                let dim = |v: usize| u32::try_from(v).unwrap_or(u32::MAX);
                camera = Some(CameraDesc {
                    eye: from,
                    look_at: at,
                    up,
                    fov_y: angle,
                    width: dim(w),
                    height: dim(h),
                });
            }
            "b" => background = r.vec3("the background colour")?,
            "l" => {
                let position = r.vec3("the light's position")?;
                let color = if r.number_follows() {
                    r.vec3("the light's colour")?
                } else {
                    [1.0; 3]
                };
                lights.push(LightDesc::Point(PointLightDesc { position, color }));
            }
            "f" => {
                let color = r.vec3("the fill colour")?;
                let kd = r.number("Kd")?;
                let ks = r.number("Ks")?;
                let shine = r.number("Shine")?;
                let t = r.number("T")?;
                let ior = r.number("the index of refraction")?;
                let name = format!("f{}", materials.len());
                materials.insert(
                    name.clone(),
                    MaterialDesc {
                        color,
                        ambient: 0.0,
                        diffuse: kd,
                        specular: ks,
                        shininess: shine,
                        transmission: t,
                        ior: IorDesc::Single(ior),
                        ..MaterialDesc::default()
                    },
                );
                material = Some(name);
            }
            "s" => {
                let m = need_material(&material, &r)?;
                let center = r.vec3("the sphere's centre")?;
                let radius = r.number("the sphere's radius")?;
                objects.push(ObjectDesc::Sphere(SphereDesc {
                    center,
                    radius,
                    inside_only: false,
                    material: m,
                    name: None,
                    transform: None,
                }));
                lines.push(line);
            }
            "p" => {
                let m = need_material(&material, &r)?;
                let n = r.count("the polygon's vertex count", 3)?;
                let vertices = (0..n)
                    .map(|_| r.vec3("a vertex"))
                    .collect::<Result<Vec<_>, _>>()?;
                objects.push(ObjectDesc::Polygon(PolygonDesc {
                    vertices,
                    material: m,
                    name: None,
                    transform: None,
                }));
                lines.push(line);
            }
            "pp" => {
                let m = need_material(&material, &r)?;
                let n = r.count("the patch's vertex count", 3)?;
                let mut positions = Vec::with_capacity(n);
                let mut normals = Vec::with_capacity(n);
                for _ in 0..n {
                    positions.push(r.vec3("a vertex")?);
                    normals.push(r.vec3("a vertex normal")?);
                }
                let triangles: Vec<[u32; 3]> = (1..n as u32 - 1).map(|i| [0, i, i + 1]).collect();
                let mut mesh = MeshDesc::arrays(positions, triangles, &m);
                mesh.normals = Some(normals);
                objects.push(ObjectDesc::Mesh(mesh));
                lines.push(line);
            }
            "c" => {
                let m = need_material(&material, &r)?;
                let base = r.vec3("the cone's base point")?;
                let base_radius = r.number("the cone's base radius")?;
                let apex = r.vec3("the cone's apex point")?;
                let apex_radius = r.number("the cone's apex radius")?;
                objects.push(ObjectDesc::Cone(ConeDesc {
                    base,
                    base_radius,
                    apex,
                    apex_radius,
                    inside_only: false,
                    material: m,
                    name: None,
                    transform: None,
                }));
                lines.push(line);
            }
            other => {
                return Err(r.err_at(
                    start,
                    format!("unknown entity `{other}` (NFF has v, b, l, f, s, p, pp, c)"),
                ));
            }
        }
    }
    let camera = camera.ok_or_else(|| NffError {
        line: 1,
        column: 1,
        message: "no viewpoint: an NFF scene needs a `v` block".into(),
    })?;
    Ok(NffScene {
        desc: SceneDesc {
            camera,
            render: Default::default(),
            background,
            ambient: [0.0; 3],
            lights,
            materials,
            objects,
            instances: Vec::new(),
        },
        lines,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    const SMALL: &str = "# a small scene\n\
        v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 32 24\n\
        b 0.1 0.2 0.3\n\
        l 5 5 -5\n\
        l -5 5 -5 0.5 0.5 0.5\n\
        f 1 0 0 0.7 0.3 20 0 1\n\
        s 0 0 0 1\n\
        f 0 1 0 0.8 0 1 0.5 1.5\n\
        p 3\n-1 -1 1\n1 -1 1\n0 1 1\n\
        pp 4\n-2 -2 2 0 0 -1\n2 -2 2 0 0 -1\n2 2 2 0 0 -1\n-2 2 2 0 0 -1\n";

    #[test]
    fn every_entity_maps_onto_scene_v1_and_the_scene_compiles() {
        let c = read(SMALL).unwrap();
        let s = &c.scene;
        assert_eq!(s["camera"]["fov_y"], json!(45.0));
        assert_eq!(s["camera"]["width"], json!(32));
        assert_eq!(s["lights"][0]["color"], json!([1.0, 1.0, 1.0]));
        assert_eq!(s["lights"][1]["color"], json!([0.5, 0.5, 0.5]));
        assert_eq!(s["materials"]["f1"]["transmission"], json!(0.5));
        assert_eq!(s["objects"][2]["type"], "mesh");
        assert_eq!(s["objects"][2]["triangles"], json!([[0, 1, 2], [0, 2, 3]]));
        assert_eq!(c.lines, vec![13, 15, 19]);
        let scene = crate::Scene::from_json(&s.to_string()).unwrap();
        crate::render::render(&scene.world, Default::default()).unwrap();
    }

    #[test]
    fn a_written_scene_reads_back_to_the_same_spheres_lights_and_camera() {
        // Numbers compared as f64 (1 and 1.0 alike).
        fn floats(v: &Value) -> Value {
            match v {
                Value::Number(n) => json!(n.as_f64()),
                Value::Array(a) => Value::Array(a.iter().map(floats).collect()),
                Value::Object(o) => o.iter().map(|(k, v)| (k.clone(), floats(v))).collect(),
                other => other.clone(),
            }
        }
        let original = crate::bench::sphereflake(1, 32, 24);
        let text = write(&original, 10.0).unwrap();
        let scene = floats(&original);
        let read_back = read(&text).unwrap().scene;
        let back = floats(&read_back);
        assert_eq!(back["camera"]["eye"], scene["camera"]["eye"]);
        assert_eq!(back["lights"], scene["lights"]);
        let n = scene["objects"].as_array().unwrap().len();
        assert_eq!(back["objects"].as_array().unwrap().len(), n);
        assert_eq!(back["objects"][1]["center"], scene["objects"][1]["center"]);
        assert_eq!(
            back["objects"][0]["type"], "polygon",
            "the plane, as a square"
        );
        crate::Scene::from_json(&read_back.to_string()).unwrap();
    }

    #[test]
    fn errors_name_the_line_and_column_of_the_token_at_fault() {
        let e = read("v\nfrom 0 0 -5\nat 0 0 x\n").unwrap_err();
        assert_eq!((e.line, e.column), (3, 8), "{e}");
        assert!(e.message.contains("`x`"), "{e}");
        let e = read(&SMALL.replace("s 0 0 0 1", "c 0 0 0 1 0 1 0 x")).unwrap_err();
        assert_eq!((e.line, e.column), (13, 17), "{e}");
        assert!(e.message.contains("apex radius"), "{e}");
        let e = read(
            "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\ns 0 0 0 1\n",
        )
        .unwrap_err();
        assert_eq!(e.line, 8);
        assert!(e.message.contains("before any `f`"), "{e}");
        let e = read("b 0 0 0\n").unwrap_err();
        assert!(e.message.contains("`v` block"), "{e}");
        let e = read("v\nfrom 0 0").unwrap_err();
        assert!(e.message.contains("the file ends"), "{e}");
        assert!(read("f 1 1 1 1 0 1 0 1\np 99999999999\n").is_err());
    }
}
