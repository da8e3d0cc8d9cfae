//! NFF, the Neutral File Format of Eric Haines' Standard Procedural Databases, read into a
//! scene v1 description, which `scene` then validates and compiles like any other; read as
//! the SPD's own generators write it.
//!
//! The mapping onto the contract's shading:
//! - `v` (from, at, up, angle, hither, resolution) → `camera`; `angle` is NFF's field of view
//!   between the centres of the edge rows (and columns, the SPD images being square), taken as
//!   `fov_y`; `hither` has no counterpart (rays start at the eye) and is read and ignored.
//! - `b r g b` → `background`. `l x y z [r g b]` → a point light: of its colour, or without
//!   one of the SPD's suggested intensity sqrt(n)/(2n) for n lights (`spd_intensity`).
//! - `f r g b Kd Ks Shine T ior` → a material: `color` [r, g, b], `diffuse` Kd, `specular` Ks
//!   (which in NFF, as in the contract, weighs both the highlight and the mirror ray),
//!   `shininess` Shine, `transmission` T, `ior` where T > 0 (where T = 0 it is not read: the
//!   generators write 0). NFF has no ambient term; the SPD suggests one of the lights'
//!   intensity, in every surface's fill colour: the scene's `ambient` is that intensity and
//!   each material's `ambient` (Ka) its Kd (ambient light reflected as diffuse light is).
//! - `s x y z r` → a sphere, `inside_only` for a negative radius; `p n` + n vertices → a
//!   polygon; `pp n` + n vertices with normals → a mesh of the polygon's triangle fan with
//!   those normals (smooth shading). A polygon or patch of no area is skipped with a warning.
//! - `c` + base `x y z r` + apex `x y z r` → a `cone` (open, no caps, as NFF defines it; equal
//!   radii make a cylinder), `inside_only` for negative radii.
//! - `#` starts a comment to the end of the line.
//!
//! Every error names its line (and column); an error found later, when the scene is
//! compiled, names the line of what it is about through `NffLines` and `explain`.

use crate::scene::desc::{
    CameraDesc, ConeDesc, IorDesc, LightDesc, MaterialDesc, MeshDesc, ObjectDesc, PointLightDesc,
    PolygonDesc, SceneDesc, SphereDesc,
};
use crate::scene::{SceneError, Warning, zero_area_polygon, zero_area_triangle};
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

/// Where each part of a scene came from in its NFF file (1-based lines), so that an error
/// found later, when the scene is compiled, names the line it is about.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NffLines {
    /// The `v` block.
    pub camera: Option<usize>,
    /// The `b` line.
    pub background: Option<usize>,
    /// Each light's `l` line (`lights[i]`).
    pub lights: Vec<usize>,
    /// Each `f` line (`materials.f0`, `materials.f1`, ...).
    pub materials: Vec<usize>,
    /// Each object's first line (`objects[i]`).
    pub objects: Vec<usize>,
}

impl NffLines {
    /// The NFF line of what the JSON path `path` names, and what that is.
    pub fn of(&self, path: &str) -> Option<(usize, &'static str)> {
        let index = |rest: &str| rest.split(']').next().and_then(|i| i.parse::<usize>().ok());
        if let Some(rest) = path.strip_prefix("objects[") {
            return Some((*self.objects.get(index(rest)?)?, "object"));
        }
        if let Some(rest) = path.strip_prefix("lights[") {
            return Some((*self.lights.get(index(rest)?)?, "light"));
        }
        if let Some(rest) = path.strip_prefix("materials.f") {
            let k = rest
                .split(['.', '['])
                .next()
                .and_then(|i| i.parse::<usize>().ok())?;
            return Some((*self.materials.get(k)?, "`f` fill colour"));
        }
        if path == "camera" || path.starts_with("camera.") {
            return Some((self.camera?, "viewpoint"));
        }
        if path == "background" || path.starts_with("background[") {
            return Some((self.background?, "background"));
        }
        None
    }
}

/// The scene of an NFF file, as scene v1 JSON, with where each part came from and what was
/// skipped.
#[derive(Debug)]
pub struct Converted {
    pub scene: Value,
    pub lines: NffLines,
    pub warnings: Vec<Warning>,
}

/// A scene error of a scene read from NFF, told in the file's terms: the error of an object,
/// a light, a fill colour or the viewpoint names the NFF line it came from.
pub fn explain(mut e: SceneError, lines: &NffLines) -> SceneError {
    if let Some((line, what)) = lines.of(&e.path) {
        e.message = format!("{} (the {what} on NFF line {line})", e.message);
    }
    e
}

/// An NFF file read straight into its scene description (no JSON in between: the fast path
/// of `render` and the server), with where each part came from and what was skipped.
#[derive(Debug)]
pub struct NffScene {
    pub desc: SceneDesc,
    pub lines: NffLines,
    pub warnings: Vec<Warning>,
}

/// The NFF file as scene v1 JSON (what `raytree convert` writes).
pub fn read(text: &str) -> Result<Converted, NffError> {
    let NffScene {
        desc,
        lines,
        warnings,
    } = read_scene(text)?;
    let scene = serde_json::to_value(&desc).map_err(|e| NffError {
        line: 1,
        column: 1,
        message: format!("the scene does not convert to JSON: {e}"),
    })?;
    Ok(Converted {
        scene,
        lines,
        warnings,
    })
}

/// The SPD's suggested intensity of each light and of the ambient term, for `n` lights:
/// sqrt(n) / (2n) (the SPD's README); for a scene without lights, one light's (0.5).
pub fn spd_intensity(n: usize) -> f64 {
    let n = n.max(1) as f64;
    n.sqrt() / (2.0 * n)
}

/// What the entities read so far make, and where each came from.
#[derive(Default)]
struct Built {
    camera: Option<CameraDesc>,
    background: [f64; 3],
    lights: Vec<LightDesc>,
    /// The lights given without a colour (they take the SPD's intensity once all are counted).
    uncoloured: Vec<usize>,
    materials: BTreeMap<String, MaterialDesc>,
    objects: Vec<ObjectDesc>,
    lines: NffLines,
    warnings: Vec<Warning>,
}

impl Built {
    fn object(&mut self, o: ObjectDesc, line: usize) {
        self.objects.push(o);
        self.lines.objects.push(line);
    }

    fn skipped(&mut self, line: usize, message: String) {
        self.warnings.push(Warning::new("", Some(line), message));
    }
}

/// One loop over the NFF entities, an arm each (as the format lists them): the reader's state
/// (the current material, what was built) is shared by all.
pub fn read_scene(text: &str) -> Result<NffScene, NffError> {
    let mut r = Reader {
        toks: tokens(text),
        at: 0,
    };
    let mut b = Built::default();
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
                b.camera = Some(CameraDesc {
                    eye: from,
                    look_at: at,
                    up,
                    fov_y: angle,
                    width: dim(w),
                    height: dim(h),
                });
                b.lines.camera = Some(line);
            }
            "b" => {
                b.background = r.vec3("the background colour")?;
                b.lines.background = Some(line);
            }
            "l" => {
                let position = r.vec3("the light's position")?;
                let color = if r.number_follows() {
                    r.vec3("the light's colour")?
                } else {
                    b.uncoloured.push(b.lights.len());
                    [1.0; 3]
                };
                b.lights
                    .push(LightDesc::Point(PointLightDesc { position, color }));
                b.lines.lights.push(line);
            }
            "f" => {
                let color = r.vec3("the fill colour")?;
                let kd = r.number("Kd")?;
                let ks = r.number("Ks")?;
                let shine = r.number("Shine")?;
                let t = r.number("T")?;
                let ior = r.number("the index of refraction")?;
                let name = format!("f{}", b.materials.len());
                b.materials.insert(
                    name.clone(),
                    MaterialDesc {
                        color,
                        // The ambient light (the SPD's intensity, the scene's `ambient`,
                        // set below) lights the surface in its fill colour, reflected as
                        // diffuse light is: Ka = Kd. (Ka = 1 would light a clear surface,
                        // Kd 0.1, as much as a matte one at every surface a ray crosses
                        // inside a glass: mount's spheres turn white.)
                        ambient: kd,
                        diffuse: kd,
                        specular: ks,
                        shininess: shine,
                        transmission: t,
                        // No refraction, no index: the SPD's generators write 0 here.
                        ior: if t == 0.0 {
                            MaterialDesc::default().ior
                        } else {
                            IorDesc::Single(ior)
                        },
                        ..MaterialDesc::default()
                    },
                );
                b.lines.materials.push(line);
                material = Some(name);
            }
            "s" => {
                let m = need_material(&material, &r)?;
                let center = r.vec3("the sphere's centre")?;
                let radius = r.number("the sphere's radius")?;
                b.object(
                    ObjectDesc::Sphere(SphereDesc {
                        center,
                        radius: radius.abs(),
                        // A negative radius: only the inside is seen.
                        inside_only: radius < 0.0,
                        material: m,
                        name: None,
                        transform: None,
                    }),
                    line,
                );
            }
            "p" => {
                let m = need_material(&material, &r)?;
                let n = r.count("the polygon's vertex count", 3)?;
                let vertices = (0..n)
                    .map(|_| r.vec3("a vertex"))
                    .collect::<Result<Vec<_>, _>>()?;
                if zero_area_polygon(&vertices) {
                    b.skipped(
                        line,
                        format!(
                            "the polygon (`p`, {n} vertices) encloses no area (its vertices are \
                             collinear or coincide): skipped"
                        ),
                    );
                    continue;
                }
                b.object(
                    ObjectDesc::Polygon(PolygonDesc {
                        vertices,
                        material: m,
                        name: None,
                        transform: None,
                    }),
                    line,
                );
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
                patch(&mut b, positions, normals, &m, line);
            }
            "c" => {
                let m = need_material(&material, &r)?;
                let base = r.vec3("the cone's base point")?;
                let base_radius = r.number("the cone's base radius")?;
                let apex = r.vec3("the cone's apex point")?;
                let apex_at = r.at;
                let apex_radius = r.number("the cone's apex radius")?;
                // Negative radii: only the inside is seen. Both, or neither.
                let inside_only = base_radius < 0.0 || apex_radius < 0.0;
                if inside_only && (base_radius > 0.0 || apex_radius > 0.0) {
                    return Err(r.err_at(
                        apex_at,
                        format!(
                            "a cone's radii are both negative (only its inside is seen) or \
                             neither (found {base_radius} and {apex_radius})"
                        ),
                    ));
                }
                b.object(
                    ObjectDesc::Cone(ConeDesc {
                        base,
                        base_radius: base_radius.abs(),
                        apex,
                        apex_radius: apex_radius.abs(),
                        inside_only,
                        material: m,
                        name: None,
                        transform: None,
                    }),
                    line,
                );
            }
            other => {
                return Err(r.err_at(
                    start,
                    format!("unknown entity `{other}` (NFF has v, b, l, f, s, p, pp, c)"),
                ));
            }
        }
    }
    let camera = b.camera.ok_or_else(|| NffError {
        line: 1,
        column: 1,
        message: "no viewpoint: an NFF scene needs a `v` block".into(),
    })?;
    // The SPD's intensity for the lights without a colour, and for the ambient term.
    let level = spd_intensity(b.lights.len());
    for &i in &b.uncoloured {
        if let Some(LightDesc::Point(l)) = b.lights.get_mut(i) {
            l.color = [level; 3];
        }
    }
    Ok(NffScene {
        desc: SceneDesc {
            camera,
            render: Default::default(),
            background: b.background,
            ambient: [level; 3],
            lights: b.lights,
            materials: b.materials,
            objects: b.objects,
            instances: Vec::new(),
        },
        lines: b.lines,
        warnings: b.warnings,
    })
}

/// A `pp` patch: a mesh of its triangle fan with its vertex normals, the fan's triangles of
/// no area left out (with a warning), the whole patch skipped when nothing is left.
fn patch(b: &mut Built, positions: Vec<[f64; 3]>, normals: Vec<[f64; 3]>, m: &str, line: usize) {
    let n = positions.len() as u32;
    let mut triangles = Vec::with_capacity(positions.len() - 2);
    let mut dropped = Vec::new();
    for i in 1..n - 1 {
        let t = [0, i, i + 1];
        if zero_area_triangle(t.map(|k| positions[k as usize])) {
            dropped.push(i - 1);
        } else {
            triangles.push(t);
        }
    }
    if triangles.is_empty() {
        b.skipped(
            line,
            format!(
                "the patch (`pp`, {n} vertices) encloses no area (its vertices are collinear or \
                 coincide): skipped"
            ),
        );
        return;
    }
    if !dropped.is_empty() {
        let list: Vec<String> = dropped.iter().map(u32::to_string).collect();
        b.warnings.push(Warning::new(
            format!("objects[{}]", b.objects.len()),
            Some(line),
            format!(
                "the patch's (`pp`, {n} vertices) fan triangle{} {} (from vertex 0) enclose{} no \
                 area: left out",
                if dropped.len() == 1 { "" } else { "s" },
                list.join(", "),
                if dropped.len() == 1 { "s" } else { "" }
            ),
        ));
    }
    let mut mesh = MeshDesc::arrays(positions, triangles, m);
    mesh.normals = Some(normals);
    b.object(ObjectDesc::Mesh(mesh), line);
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
        // Two lights: sqrt(2)/4 for the one without a colour and for the ambient term.
        let level = 2f64.sqrt() / 4.0;
        assert_eq!(s["lights"][0]["color"], json!([level, level, level]));
        assert_eq!(s["lights"][1]["color"], json!([0.5, 0.5, 0.5]));
        assert_eq!(s["ambient"], json!([level, level, level]));
        assert_eq!(s["materials"]["f0"]["ambient"], json!(0.7), "Kd");
        assert_eq!(s["materials"]["f1"]["transmission"], json!(0.5));
        assert_eq!(s["objects"][2]["type"], "mesh");
        assert_eq!(s["objects"][2]["triangles"], json!([[0, 1, 2], [0, 2, 3]]));
        assert_eq!(c.lines.objects, vec![13, 15, 19]);
        assert_eq!(c.lines.materials, vec![12, 14]);
        assert_eq!(c.lines.lights, vec![10, 11]);
        assert_eq!((c.lines.camera, c.lines.background), (Some(2), Some(9)));
        assert!(c.warnings.is_empty());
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
        // One radius negative, the other positive: which side is seen is not said.
        let e = read(&SMALL.replace("s 0 0 0 1", "c 0 0 0 -1 0 1 0 0.5")).unwrap_err();
        assert_eq!((e.line, e.column), (13, 18), "{e}");
        assert!(e.message.contains("both negative"), "{e}");
    }

    /// A scene error found when compiling, told at the NFF line of what it is about.
    fn compiled(text: &str) -> Result<crate::Scene, crate::scene::SceneError> {
        let n = read_scene(text).unwrap();
        crate::Scene::from_desc(n.desc, &Default::default()).map_err(|e| explain(e, &n.lines))
    }

    #[test]
    fn an_index_of_refraction_is_read_only_where_light_passes() {
        // The SPD's generators write `ior 0` for every opaque surface.
        let opaque = SMALL.replace("f 1 0 0 0.7 0.3 20 0 1", "f 1 0 0 0.7 0.3 20 0 0");
        let c = read(&opaque).unwrap();
        assert_eq!(c.scene["materials"]["f0"]["ior"], json!(1.5), "the default");
        compiled(&opaque).unwrap();
        // Where T > 0 it is the refraction's index, and a bad one is refused at its line.
        let e = compiled(&SMALL.replace("0.5 1.5", "0.5 0")).unwrap_err();
        assert_eq!(e.path, "materials.f1.ior");
        assert!(
            e.message.contains("(the `f` fill colour on NFF line 14)"),
            "{e}"
        );
    }

    #[test]
    fn errors_found_when_compiling_name_the_line_of_the_light_or_the_viewpoint() {
        let e = compiled(&SMALL.replace("angle 45", "angle 0")).unwrap_err();
        assert_eq!(e.path, "camera.fov_y");
        assert!(e.message.contains("viewpoint on NFF line 2"), "{e}");
        let e = compiled(&SMALL.replace("l -5 5 -5 0.5", "l -5 5 -5 -0.5")).unwrap_err();
        assert!(e.path.starts_with("lights[1].color"), "{e}");
        assert!(e.message.contains("light on NFF line 11"), "{e}");
        let e = compiled(&SMALL.replace("s 0 0 0 1", "s 0 0 0 0")).unwrap_err();
        assert_eq!(e.path, "objects[0].radius");
        assert!(e.message.contains("object on NFF line 13"), "{e}");
    }

    #[test]
    fn lights_and_the_ambient_term_take_the_spds_intensity() {
        for (n, want) in [
            (0, 0.5),
            (1, 0.5),
            (3, 3f64.sqrt() / 6.0),
            (7, 7f64.sqrt() / 14.0),
        ] {
            assert!((spd_intensity(n) - want).abs() < 1e-15, "{n}");
        }
        let mut text = SMALL.replace("l -5 5 -5 0.5 0.5 0.5\n", "");
        text = text.replace("l 5 5 -5\n", "l 5 5 -5\nl 1 2 3\nl 4 5 6\n");
        let s = read(&text).unwrap().scene;
        let level = 3f64.sqrt() / 6.0;
        for i in 0..3 {
            assert_eq!(s["lights"][i]["color"], json!([level, level, level]), "{i}");
        }
        assert_eq!(s["ambient"], json!([level, level, level]));
    }

    #[test]
    fn negative_radii_show_only_the_inside() {
        let c = read(&SMALL.replace("s 0 0 0 1", "s 0 0 0 -2")).unwrap();
        let o = &c.scene["objects"][0];
        assert_eq!(
            (o["radius"].clone(), o["inside_only"].clone()),
            (json!(2.0), json!(true))
        );
        let c = read(&SMALL.replace("s 0 0 0 1", "c 0 0 0 -1 0 1 0 -0.5")).unwrap();
        let o = &c.scene["objects"][0];
        assert_eq!(o["base_radius"], json!(1.0));
        assert_eq!(o["apex_radius"], json!(0.5));
        assert_eq!(o["inside_only"], json!(true));
        // A cone to a point: its other radius 0.
        let c = read(&SMALL.replace("s 0 0 0 1", "c 0 0 0 -1 0 1 0 0")).unwrap();
        assert_eq!(c.scene["objects"][0]["inside_only"], json!(true));
        let c = read(SMALL).unwrap();
        assert!(c.scene["objects"][0].get("inside_only").is_none());
    }

    #[test]
    fn degenerate_polygons_and_patches_are_skipped_with_a_warning_at_their_line() {
        let text = SMALL.replace(
            "p 3\n-1 -1 1\n1 -1 1\n0 1 1\n",
            "p 3\n0 0 1\n1 0 1\n2 0 1\npp 3\n0 0 1 0 0 1\n0 0 1 0 0 1\n0 0 1 0 0 1\n",
        );
        let c = read(&text).unwrap();
        let types: Vec<&Value> = c.scene["objects"]
            .as_array()
            .unwrap()
            .iter()
            .map(|o| &o["type"])
            .collect();
        assert_eq!(types, [&json!("sphere"), &json!("mesh")]);
        assert_eq!(c.lines.objects, vec![13, 23]);
        let lines: Vec<Option<usize>> = c.warnings.iter().map(|w| w.line).collect();
        assert_eq!(lines, [Some(15), Some(19)]);
        assert!(
            c.warnings[0].message.contains("polygon"),
            "{:?}",
            c.warnings
        );
        assert!(c.warnings[1].message.contains("patch"), "{:?}", c.warnings);
        crate::Scene::from_json(&c.scene.to_string()).unwrap();
        // A patch with one flat fan triangle keeps the others, and says which it left out.
        let text = SMALL.replace(
            "pp 4\n-2 -2 2 0 0 -1\n2 -2 2 0 0 -1\n2 2 2 0 0 -1\n-2 2 2 0 0 -1\n",
            "pp 4\n-2 -2 2 0 0 -1\n2 -2 2 0 0 -1\n2 -2 2 0 0 -1\n-2 2 2 0 0 -1\n",
        );
        let c = read(&text).unwrap();
        assert_eq!(c.scene["objects"][2]["triangles"], json!([[0, 2, 3]]));
        assert_eq!(c.warnings.len(), 1);
        assert_eq!(
            (c.warnings[0].path.as_str(), c.warnings[0].line),
            ("objects[2]", Some(19))
        );
        assert!(
            c.warnings[0].message.contains("triangle 0"),
            "{}",
            c.warnings[0]
        );
    }
}
