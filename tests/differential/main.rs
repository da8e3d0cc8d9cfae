//! Differential testing: the renderer against a second, deliberately simple implementation of
//! the contract (`reference.rs`), pixel by pixel, on seeded random scenes (`generate.rs`) and
//! on the scenes that once disagreed (`regressions/`).
//!
//! Two correct implementations still differ in rounding, so a pixel is compared with a
//! tolerance of 1e-6 (relative to its brightness, at least 1e-6 absolute) on its linear colour.
//! Near a discontinuity of the picture (an edge, a shadow boundary, a critical angle, a
//! weight cutoff) rounding can put the two on different sides; such a pixel is recognised,
//! not excused blindly: the reference is traced again at eight points 1e-6 pixel away, and
//! with its spawn offset (its one approximation, `reference::EPS`) a hundred times larger and
//! smaller; only if one of those jumps by at least half the disagreement is the pixel taken
//! to sit on a discontinuity (or to be ill-conditioned: a ray grazing a plane far away, where
//! a shift of the origin by the offset moves the hit across checker cells). Any other
//! difference is a mismatch, a bug in one of the two. Pixels so excused must stay rare (at
//! most 0.5% of all).
//!
//! Each run checks different scenes: the seeds start at `RAYTREE_DIFF_SEED` (by default, one
//! drawn from the clock, printed) and run for `RAYTREE_DIFF_SCENES` scenes. A scene that
//! disagrees is written out, with the pixel, its seed and a shrunk copy: the fewest objects,
//! instances, lights, transforms, groups, textures and levels that still disagree there.

mod generate;
mod reference;

use rayon::prelude::*;
use raytree::{Scene, render};
use reference::Reference;
use serde_json::Value;
use std::path::Path;

const TOLERANCE: f64 = 1e-6;
const NUDGE: f64 = 1e-6;

/// Random scenes checked per run (`RAYTREE_DIFF_SCENES` overrides).
const SCENES: u64 = 6000;

#[derive(Default)]
struct Outcome {
    pixels: usize,
    on_discontinuity: usize,
    /// Each disagreeing pixel, and what was seen there.
    mismatches: Vec<((u32, u32), String)>,
}

/// How the two renderers' colours at one pixel compare.
enum Verdict {
    Agree,
    /// They differ, and so does the reference near there or with another offset.
    Discontinuity,
    Mismatch(String),
}

/// The largest channel difference of `a` from `b`, relative to `b`'s brightness (at least 1).
fn relative(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3)
        .map(|c| (a[c] - b[c]).abs() / b[c].abs().max(1.0))
        .fold(0.0, f64::max)
}

/// The renderer's colour `got` at pixel (x, y) against the reference's.
fn judge(reference: &Reference, scene: &Value, got: [f64; 3], x: u32, y: u32) -> Verdict {
    let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
    let want = reference.sample(px, py);
    let diff = relative(got, want);
    if diff <= TOLERANCE {
        return Verdict::Agree;
    }
    // Nudged, with the centre's wavelengths (the jitter is a function of position): along
    // the axes and the diagonals. Eight, not four: where a ray meets a far textured plane at a
    // grazing angle, a nudge moves its hit across many cells, and the colour found there is
    // one of two as if at random: four nudges all drew the centre's colour at one pixel of a
    // run of 6000 scenes (regressions/grazing-refraction-onto-a-far-checker.json).
    let xi = raytree::render::wavelength_jitter(reference.seed, px, py);
    let d = NUDGE * std::f64::consts::FRAC_1_SQRT_2;
    let nudged = [
        (NUDGE, 0.0),
        (-NUDGE, 0.0),
        (0.0, NUDGE),
        (0.0, -NUDGE),
        (d, d),
        (-d, d),
        (d, -d),
        (-d, -d),
    ]
    .iter()
    .map(|(dx, dy)| relative(reference.sample_with(px + dx, py + dy, xi), want))
    .fold(0.0, f64::max);
    let offsets = [reference::EPS * 100.0, reference::EPS / 100.0]
        .iter()
        .map(|&eps| relative(Reference::new(scene).with_offset(eps).sample(px, py), want))
        .fold(0.0, f64::max);
    let jump = nudged.max(offsets);
    if jump >= diff / 2.0 {
        Verdict::Discontinuity
    } else {
        Verdict::Mismatch(format!(
            "pixel ({x}, {y}): renderer {got:?}, reference {want:?} (nearby jump {nudged:.1e}, \
             with other offsets {offsets:.1e})"
        ))
    }
}

/// The renderer's picture of `scene`, or why it refused it.
fn rendered(scene: &Value) -> Result<raytree::render::Rendered, String> {
    let real = Scene::from_json(&scene.to_string()).map_err(|e| e.to_string())?;
    Ok(render(&real.world, Default::default()).expect("not cancelled"))
}

fn compare(name: &str, scene: &Value) -> Outcome {
    let img = match rendered(scene) {
        Ok(img) => img,
        Err(e) => {
            return Outcome {
                mismatches: vec![(
                    (0, 0),
                    format!("{name}: the renderer refuses the scene: {e}"),
                )],
                ..Default::default()
            };
        }
    };
    let reference = Reference::new(scene);
    let mut out = Outcome::default();
    for y in 0..img.height {
        for x in 0..img.width {
            let got = img.pixels[(y * img.width + x) as usize].0;
            out.pixels += 1;
            match judge(&reference, scene, got, x, y) {
                Verdict::Agree => {}
                Verdict::Discontinuity => out.on_discontinuity += 1,
                Verdict::Mismatch(m) => out.mismatches.push(((x, y), format!("{name}: {m}"))),
            }
        }
    }
    out
}

/// Whether the renderer and the reference still disagree on `scene` at pixel (x, y).
fn disagrees_at(scene: &Value, (x, y): (u32, u32)) -> bool {
    let Ok(img) = rendered(scene) else {
        return false;
    };
    if x >= img.width || y >= img.height {
        return false;
    }
    let got = img.pixels[(y * img.width + x) as usize].0;
    matches!(
        judge(&Reference::new(scene), scene, got, x, y),
        Verdict::Mismatch(_)
    )
}

/// The scenes one step simpler than `s`: without one of its instances, objects (and the
/// instances of it), lights, transforms, groups or textures, or one level shallower.
fn simpler(s: &Value) -> Vec<Value> {
    let mut out = Vec::new();
    let list = |s: &Value, k: &str| {
        s.get(k)
            .and_then(Value::as_array)
            .cloned()
            .unwrap_or_default()
    };
    for i in 0..list(s, "instances").len() {
        let mut c = s.clone();
        c["instances"].as_array_mut().unwrap().remove(i);
        out.push(c);
    }
    for (i, o) in list(s, "objects").iter().enumerate() {
        let mut c = s.clone();
        c["objects"].as_array_mut().unwrap().remove(i);
        if let (Some(name), Some(insts)) = (o.get("name"), c["instances"].as_array_mut()) {
            insts.retain(|inst| inst.get("of") != Some(name));
        }
        out.push(c);
    }
    for i in 0..list(s, "lights").len() {
        let mut c = s.clone();
        c["lights"].as_array_mut().unwrap().remove(i);
        out.push(c);
    }
    for key in ["objects", "instances"] {
        for (i, o) in list(s, key).iter().enumerate() {
            for field in ["transform", "groups", "material"] {
                // An object's material is required; an instance's and the rest are not.
                if o.get(field).is_some() && !(key == "objects" && field == "material") {
                    let mut c = s.clone();
                    c[key][i].as_object_mut().unwrap().remove(field);
                    out.push(c);
                }
            }
        }
    }
    for (name, m) in s["materials"].as_object().into_iter().flatten() {
        if m.get("texture").is_some() {
            let mut c = s.clone();
            c["materials"][name]
                .as_object_mut()
                .unwrap()
                .remove("texture");
            out.push(c);
        }
    }
    if let Some(d) = s["render"]["max_depth"].as_u64().filter(|&d| d > 0) {
        let mut c = s.clone();
        c["render"]["max_depth"] = (d - 1).into();
        out.push(c);
    }
    out
}

/// `scene` shrunk while it still disagrees at `pixel`: each step takes the first simpler
/// scene that does, until none does.
fn shrink(scene: &Value, pixel: (u32, u32)) -> Value {
    let mut s = scene.clone();
    while let Some(next) = simpler(&s).into_iter().find(|c| disagrees_at(c, pixel)) {
        s = next;
    }
    s
}

fn report(outcomes: Vec<(String, Value, Outcome)>) {
    let pixels: usize = outcomes.iter().map(|o| o.2.pixels).sum();
    let edge: usize = outcomes.iter().map(|o| o.2.on_discontinuity).sum();
    let mut failures = Vec::new();
    for (name, scene, o) in &outcomes {
        if let Some((pixel, first)) = o.mismatches.first() {
            let dir = std::env::temp_dir();
            let file = dir.join(format!("differential-{name}.json"));
            let _ = std::fs::write(&file, serde_json::to_string_pretty(scene).unwrap());
            let small = dir.join(format!("differential-{name}-shrunk.json"));
            let _ = std::fs::write(
                &small,
                serde_json::to_string_pretty(&shrink(scene, *pixel)).unwrap(),
            );
            failures.push(format!(
                "{} mismatching pixels (scene written to {}, shrunk to {}), first: {first}",
                o.mismatches.len(),
                file.display(),
                small.display(),
            ));
        }
    }
    eprintln!(
        "{} scenes, {pixels} pixels, {edge} on discontinuities ({:.3}%), {} scenes with mismatches",
        outcomes.len(),
        100.0 * edge as f64 / pixels.max(1) as f64,
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        edge * 200 <= pixels,
        "{edge} of {pixels} pixels on discontinuities: the comparison excuses too much"
    );
}

/// The first seed of this run: `RAYTREE_DIFF_SEED`, or one from the clock.
fn first_seed() -> u64 {
    std::env::var("RAYTREE_DIFF_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| {
            let t = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos() as u64);
            // A seed of at most nine digits, easy to pass back.
            t % 1_000_000_000
        })
}

#[test]
fn random_scenes_render_as_the_reference_renderer_draws_them() {
    let n = std::env::var("RAYTREE_DIFF_SCENES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(SCENES);
    let first = first_seed();
    eprintln!(
        "differential: seeds {first}..{} (repeat with RAYTREE_DIFF_SEED={first} \
         RAYTREE_DIFF_SCENES={n})",
        first + n
    );
    let outcomes: Vec<_> = (first..first + n)
        .into_par_iter()
        .map(|seed| {
            let scene = generate::scene(seed);
            let o = compare(&format!("seed-{seed}"), &scene);
            (format!("seed-{seed}"), scene, o)
        })
        .collect();
    report(outcomes);
}

/// One step simpler is one thing fewer (an object, instance or light, or a field of one), and
/// a scene on which the two agree is never shrunk.
#[test]
fn a_simpler_scene_has_one_thing_fewer() {
    let s = generate::scene(7);
    let things = |s: &Value| {
        ["objects", "instances", "lights"]
            .iter()
            .map(|k| s.get(*k).and_then(Value::as_array).map_or(0, Vec::len))
            .sum::<usize>()
    };
    let n = things(&s);
    let candidates = simpler(&s);
    assert!(!candidates.is_empty());
    for c in &candidates {
        assert!(things(c) <= n);
        assert_ne!(c, &s);
    }
    // A scene that agrees everywhere is not shrunk at any pixel.
    assert!(!disagrees_at(&s, (3, 3)));
    assert_eq!(shrink(&s, (3, 3)), s);
}

#[test]
fn the_scenes_that_once_disagreed_agree() {
    let dir = Path::new("tests/differential/regressions");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("the regression folder")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    let outcomes: Vec<_> = files
        .par_iter()
        .map(|f| {
            let name = f.file_stem().unwrap().to_string_lossy().to_string();
            let scene: Value = serde_json::from_str(&std::fs::read_to_string(f).unwrap()).unwrap();
            let o = compare(&name, &scene);
            (name, scene, o)
        })
        .collect();
    report(outcomes);
}

#[test]
fn the_generator_covers_every_object_and_material_kind() {
    let mut types = std::collections::BTreeSet::new();
    let mut kinds = std::collections::BTreeSet::new();
    let mut placed = std::collections::BTreeSet::new();
    for seed in 0..SCENES {
        let s = generate::scene(seed);
        let objects = s["objects"].as_array().unwrap();
        for inst in s["instances"].as_array().unwrap() {
            let of = objects.iter().find(|o| o["name"] == inst["of"]).unwrap();
            placed.insert(format!("instance of {}", of["type"].as_str().unwrap()));
            if of.get("transform").is_some() {
                placed.insert("instance of a placed object".into());
            }
            if of.get("groups").is_some() {
                placed.insert("instance of a mesh with groups".into());
            }
            if inst.get("material").is_some() {
                placed.insert("instance in another material".into());
            }
        }
        for o in objects {
            if let Some(t) = o.get("transform") {
                placed.insert(format!("placed {}", o["type"].as_str().unwrap()));
                let forms = t.as_array().cloned().unwrap_or_else(|| vec![t.clone()]);
                for f in forms {
                    for k in f.as_object().unwrap().keys() {
                        placed.insert(format!("transform by {k}"));
                    }
                }
                if t.is_array() {
                    placed.insert("transform by a list".into());
                }
                let textured = s["materials"][o["material"].as_str().unwrap()]
                    .get("texture")
                    .is_some();
                if textured {
                    placed.insert("textured and placed".into());
                }
            }
            if o.get("groups").is_some() {
                placed.insert("mesh with groups".into());
            }
        }
        for l in s["lights"].as_array().unwrap() {
            placed.insert(format!("{} light", l["type"].as_str().unwrap()));
        }
        for o in s["objects"].as_array().unwrap() {
            let mut t = o["type"].as_str().unwrap().to_string();
            if t == "mesh" {
                t += if o.get("normals").is_some() {
                    " smooth"
                } else {
                    " flat"
                };
            }
            types.insert(t);
        }
        for m in s["materials"].as_object().unwrap().values() {
            let num = |k: &str| m.get(k).and_then(Value::as_f64).unwrap_or(0.0);
            let fresnel = m.get("fresnel").and_then(Value::as_bool).unwrap_or(false);
            kinds.insert(match () {
                _ if m["ior"].is_object() && num("transmission") > 0.0 => "spectral",
                _ if m["ior"].is_object() => "spectral opaque fresnel",
                _ if m["ior"].is_array() => "dispersive",
                _ if num("transmission") > 0.0 && fresnel => "fresnel glass",
                _ if num("transmission") > 0.0 => "glass",
                _ if fresnel => "opaque fresnel",
                _ if num("specular") > 0.0 => "specular",
                _ => "matte",
            });
            if m.get("texture").is_some() {
                kinds.insert("textured");
            }
        }
    }
    let mut wanted: Vec<String> = [
        "instance of a placed object",
        "instance of a mesh with groups",
        "instance in another material",
        "transform by matrix",
        "transform by scale",
        "transform by rotate",
        "transform by translate",
        "transform by a list",
        "textured and placed",
        "mesh with groups",
        "point light",
        "directional light",
    ]
    .map(String::from)
    .to_vec();
    const TYPES: [&str; 9] = [
        "sphere",
        "plane",
        "quadric",
        "polyhedron",
        "box",
        "polygon",
        "triangle",
        "mesh",
        "cone",
    ];
    for t in TYPES {
        wanted.push(format!("placed {t}"));
        wanted.push(format!("instance of {t}"));
    }
    for w in wanted {
        assert!(
            placed.contains(&w),
            "no {w} in the generated scenes: {placed:?}"
        );
    }
    let shaded = ["mesh flat", "mesh smooth"];
    for &t in TYPES.iter().filter(|&&t| t != "mesh").chain(&shaded) {
        assert!(
            types.contains(t),
            "no {t} in the generated scenes: {types:?}"
        );
    }
    for k in [
        "matte",
        "specular",
        "glass",
        "fresnel glass",
        "dispersive",
        "spectral",
        "spectral opaque fresnel",
        "opaque fresnel",
        "textured",
    ] {
        assert!(kinds.contains(k), "no {k} material: {kinds:?}");
    }
}

/// `REF_DEBUG=1 DIFF_SCENE=file.json DIFF_PIXEL=x,y cargo test --release --test differential
/// -- debug_one_pixel --nocapture`: both renderers' view of one pixel.
#[test]
fn debug_one_pixel() {
    let (Ok(file), Ok(pixel)) = (std::env::var("DIFF_SCENE"), std::env::var("DIFF_PIXEL")) else {
        return;
    };
    let scene: Value = serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
    let xy: Vec<u32> = pixel.split(',').map(|v| v.parse().unwrap()).collect();
    let real = Scene::from_json(&scene.to_string()).unwrap();
    let tree = raytree::trace_pixel(&real.world, xy[0], xy[1]);
    println!("{}", serde_json::to_string_pretty(&tree).unwrap());
    let reference = Reference::new(&scene);
    let (px, py) = (xy[0] as f64 + 0.5, xy[1] as f64 + 0.5);
    let c = reference.sample(px, py);
    println!("reference {c:?}");
    // And nudged, as the comparison does (DIFF_NUDGE=1 prints their traces too).
    if std::env::var_os("DIFF_NUDGE").is_some() {
        let xi = raytree::render::wavelength_jitter(reference.seed, px, py);
        for (dx, dy) in [(NUDGE, 0.0), (-NUDGE, 0.0), (0.0, NUDGE), (0.0, -NUDGE)] {
            let c = reference.sample_with(px + dx, py + dy, xi);
            println!("reference nudged by ({dx}, {dy}): {c:?}");
        }
    }
}

/// `DIFF_SHEET=dir cargo test --release --test differential -- contact_sheet`: writes the
/// first scenes of the generator as JSON, to look at (render them with the CLI).
#[test]
fn contact_sheet() {
    let Ok(dir) = std::env::var("DIFF_SHEET") else {
        return;
    };
    for seed in 0..16 {
        let mut s = generate::scene(seed);
        s["camera"]["width"] = 160.into();
        s["camera"]["height"] = 120.into();
        std::fs::write(format!("{dir}/seed-{seed}.json"), s.to_string()).unwrap();
    }
}
