//! Differential testing: the renderer against a second, deliberately simple implementation of
//! the contract (`reference.rs`), pixel by pixel, on seeded random scenes (`generate.rs`) and
//! on the scenes that once disagreed (`regressions/`).
//!
//! Two correct implementations still differ in rounding, so a pixel is compared with a
//! tolerance of 1e-6 (relative to its brightness, at least 1e-6 absolute) on its linear colour.
//! Near a discontinuity of the picture (an edge, a shadow boundary, a critical angle, a
//! weight cutoff) rounding can put the two on different sides; such a pixel is recognised,
//! not excused blindly: the reference is traced again at four points 1e-6 pixel away, and
//! only if one of those jumps by at least half the disagreement is the pixel taken to sit on
//! a discontinuity. Any other difference is a mismatch, a bug in one of the two. Pixels on
//! discontinuities must stay rare (at most 0.5% of all).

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
const SCENES: u64 = 1500;

#[derive(Default)]
struct Outcome {
    pixels: usize,
    on_discontinuity: usize,
    mismatches: Vec<String>,
}

fn compare(name: &str, scene: &Value) -> Outcome {
    let text = scene.to_string();
    let real = match Scene::from_json(&text) {
        Ok(s) => s,
        Err(e) => {
            return Outcome {
                mismatches: vec![format!("{name}: the renderer refuses the scene: {e}")],
                ..Default::default()
            };
        }
    };
    let img = render(&real.world, Default::default()).expect("not cancelled");
    let reference = Reference::new(scene);
    let mut out = Outcome::default();
    for y in 0..img.height {
        for x in 0..img.width {
            let got = img.pixels[(y * img.width + x) as usize].0;
            let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
            let want = reference.sample(px, py);
            out.pixels += 1;
            let diff = (0..3)
                .map(|c| (got[c] - want[c]).abs() / want[c].abs().max(1.0))
                .fold(0.0, f64::max);
            if diff <= TOLERANCE {
                continue;
            }
            // Nudged, with the centre's wavelengths (the jitter is a function of position).
            let xi = raytree::render::wavelength_jitter(reference.seed, px, py);
            let jump = [(NUDGE, 0.0), (-NUDGE, 0.0), (0.0, NUDGE), (0.0, -NUDGE)]
                .iter()
                .map(|(dx, dy)| {
                    let near = reference.sample_with(px + dx, py + dy, xi);
                    (0..3)
                        .map(|c| (near[c] - want[c]).abs() / want[c].abs().max(1.0))
                        .fold(0.0, f64::max)
                })
                .fold(0.0, f64::max);
            if jump >= diff / 2.0 {
                out.on_discontinuity += 1;
            } else {
                out.mismatches.push(format!(
                    "{name}: pixel ({x}, {y}): renderer {got:?}, reference {want:?} (nearby jump {jump:.1e})"
                ));
            }
        }
    }
    out
}

fn report(outcomes: Vec<(String, Value, Outcome)>) {
    let pixels: usize = outcomes.iter().map(|o| o.2.pixels).sum();
    let edge: usize = outcomes.iter().map(|o| o.2.on_discontinuity).sum();
    let mut failures = Vec::new();
    for (name, scene, o) in &outcomes {
        if !o.mismatches.is_empty() {
            let file = std::env::temp_dir().join(format!("differential-{name}.json"));
            let _ = std::fs::write(&file, serde_json::to_string_pretty(scene).unwrap());
            failures.push(format!(
                "{} mismatching pixels (scene written to {}), first: {}",
                o.mismatches.len(),
                file.display(),
                o.mismatches[0]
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

#[test]
fn random_scenes_render_as_the_reference_renderer_draws_them() {
    let n = std::env::var("RAYTREE_DIFF_SCENES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(SCENES);
    let outcomes: Vec<_> = (0..n)
        .into_par_iter()
        .map(|seed| {
            let scene = generate::scene(seed);
            let o = compare(&format!("seed-{seed}"), &scene);
            (format!("seed-{seed}"), scene, o)
        })
        .collect();
    report(outcomes);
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
    for seed in 0..SCENES {
        let s = generate::scene(seed);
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
    for t in [
        "sphere",
        "plane",
        "quadric",
        "polyhedron",
        "box",
        "polygon",
        "triangle",
        "mesh flat",
        "mesh smooth",
    ] {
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
    let c = Reference::new(&scene).sample(xy[0] as f64 + 0.5, xy[1] as f64 + 0.5);
    println!("reference {c:?}");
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
