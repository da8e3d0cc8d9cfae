//! A fuzz driver for the scene reader and compiler that builds on stable Rust: structured
//! mutations of a corpus of scenes (numbers pushed to the edges of f64 and of every bound,
//! wrong types, missing and unknown keys, emptied and grown arrays, swapped object types)
//! and byte-level ones (truncation, stray bytes, deep nesting, huge literals), each case fed
//! to the reader and compiler with a server's limits and, when it compiles, rendered and
//! traced under a small ray budget. Every case must end in a scene or an error naming a
//! path, never a panic, a hang or a NaN.
//!
//! The corpus: `tests/fuzz/corpus/*.json` (hostile inputs, and every case that ever broke a
//! rule, kept as a regression), the example scenes and the differential regressions; all
//! are replayed first. Then mutation runs for RAYTREE_FUZZ_SECS seconds (default 20) from
//! RAYTREE_FUZZ_SEED (default: the clock, printed); a failure is written to
//! `target/fuzz-failures/` with the seed that made it, to be added to the corpus once fixed.
//! The NFF reader joins the targets when it exists.

use raytree::render::{RenderControl, Stopped, trace_pixel_limited};
use raytree::{Limits, Scene, render};
use serde_json::{Value, json};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Limits of a small server: a compiled case renders in milliseconds.
fn limits() -> Limits {
    Limits {
        max_dimension: 48,
        max_pixels: 48 * 36,
        max_samples: 4,
        max_wavelengths: 8,
        max_rays: 200_000,
        max_depth: 8,
        max_objects: 2_000,
        max_triangles: 20_000,
        max_lights: 16,
    }
}

/// The library's SplitMix generator, with the draws a mutator wants.
struct Rng(raytree::math::Rng);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(raytree::math::Rng::new(seed))
    }
    fn next(&mut self) -> u64 {
        self.0.next_u64()
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
}

/// Numbers at the edges: of f64, of u32/u64, of the scene's bounds (1e100, 1e6, 1e3, the ior
/// range, fov 180, angular radius 90), signed zeros, subnormals.
const EDGES: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    1e-320,
    -1e-320,
    1e-300,
    1e-160,
    1e-8,
    1e300,
    -1e300,
    1.7e308,
    -1.7e308,
    1e100,
    1.0000001e100,
    -1e100,
    1e6,
    1e6 + 1.0,
    1e3,
    1000.5,
    0.01,
    0.0099,
    100.0,
    100.5,
    180.0,
    179.999,
    90.0,
    89.9,
    4294967295.0,
    4294967296.0,
    18446744073709551615.0,
    9007199254740993.0,
    3.0,
    4.0,
    128.0,
    129.0,
    1e9,
    -1e9,
    65536.0,
];

/// Strings a scene means something by, besides the object types (`TYPES`), and a few that
/// no reader expects.
const STRINGS: &[&str] = &[
    "",
    "point",
    "directional",
    "checker",
    "cauchy",
    "sellmeier",
    "glass",
    "matte",
    "\u{0}",
    "é\u{202e}",
    "materials",
    "type",
];

const TYPES: &[&str] = raytree::scene::desc::ObjectDesc::TYPES;

fn any_string(r: &mut Rng) -> &'static str {
    if r.chance(0.4) {
        r.pick::<&str>(TYPES)
    } else {
        r.pick::<&str>(STRINGS)
    }
}

fn edge_number(r: &mut Rng) -> Value {
    let v = *r.pick(EDGES);
    let v = if r.chance(0.2) { -v } else { v };
    if v.fract() == 0.0 && v.abs() < 9.0e15 && r.chance(0.5) {
        json!(v as i64)
    } else if v == 18446744073709551615.0 {
        json!(u64::MAX)
    } else {
        json!(v)
    }
}

fn any_value(r: &mut Rng) -> Value {
    match r.below(8) {
        0 => Value::Null,
        1 => json!(r.chance(0.5)),
        2 => edge_number(r),
        3 => json!(any_string(r)),
        4 => json!([]),
        5 => json!({}),
        6 => json!([edge_number(r), edge_number(r), edge_number(r)]),
        _ => json!("x".repeat(r.below(5000))),
    }
}

/// The paths of every node of `v` (object keys and array indices).
fn paths(v: &Value, at: &mut Vec<Vec<Value>>, prefix: &mut Vec<Value>) {
    at.push(prefix.clone());
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                prefix.push(json!(k));
                paths(x, at, prefix);
                prefix.pop();
            }
        }
        Value::Array(a) => {
            // Long arrays (mesh data): a few of their elements are enough.
            for i in [0, 1, 2, a.len() / 2, a.len().saturating_sub(1)] {
                if i < a.len() {
                    prefix.push(json!(i));
                    paths(&a[i], at, prefix);
                    prefix.pop();
                }
            }
        }
        _ => {}
    }
}

fn node<'a>(v: &'a mut Value, path: &[Value]) -> Option<&'a mut Value> {
    let mut n = v;
    for p in path {
        n = match p {
            Value::String(k) => n.get_mut(k.as_str())?,
            Value::Number(i) => n.get_mut(i.as_u64()? as usize)?,
            _ => return None,
        };
    }
    Some(n)
}

/// One structured mutation somewhere in the scene.
fn mutate(v: &mut Value, r: &mut Rng) {
    let mut all = Vec::new();
    paths(v, &mut all, &mut Vec::new());
    let path = r.pick(&all).clone();
    let Some(n) = node(v, &path) else { return };
    match n {
        Value::Number(x) => {
            let x = x.as_f64().unwrap_or(0.0);
            let nudge = (r.below(2001) as f64 - 1000.0) * 1e-3;
            *n = match r.below(10) {
                // Nearby values keep most scenes valid, so that the tracer is reached.
                0..=4 if x.fract() == 0.0 && x.abs() < 1e15 => {
                    json!((x as i64 + r.below(3) as i64 - 1).max(0))
                }
                0..=4 => json!(x * (1.0 + 0.05 * nudge)),
                5..=8 => edge_number(r),
                _ => any_value(r),
            }
        }
        Value::String(s) if TYPES.contains(&s.as_str()) => {
            // Another object's type with this one's fields.
            *n = json!(*r.pick(TYPES));
        }
        Value::String(_) => {
            *n = if r.chance(0.5) {
                json!(any_string(r))
            } else {
                any_value(r)
            }
        }
        Value::Array(a) => match r.below(6) {
            0 => {
                a.clear();
            }
            1 if !a.is_empty() => {
                let i = r.below(a.len());
                a.remove(i);
            }
            2 if !a.is_empty() => {
                let i = r.below(a.len());
                let x = a[i].clone();
                let times = if r.chance(0.1) { 300 } else { 1 };
                for _ in 0..times {
                    a.push(x.clone());
                }
            }
            3 => a.push(any_value(r)),
            4 => {
                let i = r.below(a.len() + 1);
                a.insert(i, edge_number(r));
            }
            _ => *n = any_value(r),
        },
        Value::Object(o) => match r.below(5) {
            0 if !o.is_empty() => {
                let keys: Vec<String> = o.keys().cloned().collect();
                o.remove(r.pick(&keys));
            }
            1 => {
                o.insert(any_string(r).to_owned(), any_value(r));
            }
            2 if !o.is_empty() => {
                let keys: Vec<String> = o.keys().cloned().collect();
                let k = r.pick(&keys).clone();
                o.insert(k, any_value(r));
            }
            _ => *n = any_value(r),
        },
        _ => *n = any_value(r),
    }
}

/// A byte-level mutation of the text.
fn mangle(text: &str, r: &mut Rng) -> String {
    let b = text.as_bytes();
    let at = r.below(b.len() + 1);
    let (head, tail) = b.split_at(at);
    let mut out: Vec<u8> = match r.below(7) {
        0 => head.to_vec(),
        1 => [head, &[r.next() as u8], tail].concat(),
        2 => [head, tail.get(1..).unwrap_or_default()].concat(),
        3 => [head, b"1e999".as_slice(), tail].concat(),
        4 => [head, b"99999999999999999999999999".as_slice(), tail].concat(),
        5 => {
            let depth = *r.pick(&[64, 200, 5000, 100_000]);
            [
                head,
                "[".repeat(depth).as_bytes(),
                "]".repeat(depth).as_bytes(),
                tail,
            ]
            .concat()
        }
        _ => [head, b",\"camera\":{}".as_slice(), tail].concat(),
    };
    if r.chance(0.05) {
        out.extend_from_slice(b"\xff\xfe");
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// What went wrong with one case, if anything.
fn exercise(text: &str, limits: &Limits) -> Result<(), String> {
    let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
        let scene = match Scene::from_json_with_limits(text, limits) {
            Ok(s) => s,
            Err(e) => {
                return if e.message.trim().is_empty() {
                    Err(format!("an error without a message at {:?}", e.path))
                } else {
                    Ok(())
                };
            }
        };
        let world = &scene.world;
        let img = match render(world, RenderControl::default()) {
            Ok(img) => Some(img),
            Err(Stopped::BudgetExceeded { .. }) => None,
            Err(e) => return Err(format!("render stopped: {e}")),
        };
        // Finite, not necessarily >= 0: a spectral colour outside the sRGB gamut has a
        // negative channel until the final clamp (docs/scenes.md).
        if let Some(p) = img.as_ref().and_then(|img| {
            img.pixels
                .iter()
                .find(|p| !p.0.iter().all(|c| c.is_finite()))
        }) {
            return Err(format!("a pixel is {:?}", p.0));
        }
        let (w, h) = (world.camera.width, world.camera.height);
        for (x, y) in [(0, 0), (w / 2, h / 2), (w - 1, h - 1)] {
            if let Ok(tree) = trace_pixel_limited(world, x, y, 20_000) {
                if !tree.color.0.iter().all(|c| c.is_finite()) {
                    return Err(format!(
                        "the ray tree of ({x}, {y}) has colour {:?}",
                        tree.color.0
                    ));
                }
                let json = serde_json::to_string(&tree).map_err(|e| e.to_string())?;
                if json.contains("null,")
                    && has_null_number(&serde_json::from_str(&json).unwrap_or_default())
                {
                    return Err(format!(
                        "the ray tree of ({x}, {y}) has a NaN (null) number"
                    ));
                }
            }
        }
        Ok(())
    }));
    match outcome {
        Ok(r) => r,
        Err(p) => Err(format!(
            "panicked: {}",
            p.downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default()
        )),
    }
}

/// A null where the ray-tree JSON has numbers (colours, points, distances): how serde
/// writes a NaN or an infinity.
fn has_null_number(v: &Value) -> bool {
    match v {
        Value::Array(a) => {
            let numeric = a.iter().any(Value::is_number);
            (numeric && a.iter().any(Value::is_null)) || a.iter().any(has_null_number)
        }
        Value::Object(o) => o.iter().any(|(k, x)| {
            (x.is_null()
                && matches!(
                    k.as_str(),
                    "t" | "color" | "weight" | "point" | "normal" | "contribution"
                ))
                || has_null_number(x)
        }),
        _ => false,
    }
}

fn corpus() -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    for dir in [
        "tests/fuzz/corpus",
        "scenes",
        "tests/differential/regressions",
    ] {
        let Ok(entries) = std::fs::read_dir(dir) else {
            continue;
        };
        let mut files: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        files.sort();
        for f in files {
            if f.extension().is_some_and(|e| e == "json")
                && let Ok(t) = std::fs::read_to_string(&f)
            {
                out.push((f, t));
            }
        }
    }
    out
}

fn save_failure(text: &str, why: &str, seed: u64, case: u64) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("../fuzz-failures");
    let _ = std::fs::create_dir_all(&dir);
    let path = dir.join(format!("seed-{seed}-case-{case}.json"));
    let _ = std::fs::write(&path, text);
    let _ = std::fs::write(path.with_extension("txt"), why);
    path
}

#[test]
fn the_corpus_replays_clean() {
    let limits = limits();
    let corpus = corpus();
    assert!(
        corpus.len() >= 20,
        "the corpus is missing ({} files)",
        corpus.len()
    );
    let mut failures = Vec::new();
    for (path, text) in &corpus {
        let t = Instant::now();
        if let Err(why) = exercise(text, &limits) {
            failures.push(format!("{}: {why}", path.display()));
        }
        assert!(
            t.elapsed() < Duration::from_secs(20),
            "{} took {:?}",
            path.display(),
            t.elapsed()
        );
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn mutated_scenes_are_refused_with_a_path_or_render_clean() {
    let secs: f64 = std::env::var("RAYTREE_FUZZ_SECS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20.0);
    let seed = fuzz_seed();
    eprintln!("fuzzing for {secs} s from RAYTREE_FUZZ_SEED={seed}");
    let limits = limits();
    // Seeds to mutate: the small ones (the big mesh is replayed, not mutated).
    let seeds: Vec<Value> = corpus()
        .into_iter()
        .filter(|(_, t)| t.len() < 20_000)
        .filter_map(|(_, t)| serde_json::from_str::<Value>(&t).ok())
        .filter(|v| v.is_object())
        .collect();
    assert!(!seeds.is_empty());
    let deadline = Instant::now() + Duration::from_secs_f64(secs);
    let (mut cases, mut compiled, mut slowest) = (0u64, 0u64, Duration::ZERO);
    let mut failures = Vec::new();
    while Instant::now() < deadline && failures.len() < 5 {
        let mut r = Rng::new(seed ^ cases.wrapping_mul(0xA24B_AED4_963E_E407));
        let mut v = r.pick(&seeds).clone();
        // Keep most cases small enough to render.
        if let Some(c) = v.get_mut("camera").and_then(Value::as_object_mut) {
            c.insert("width".into(), json!(1 + r.below(24)));
            c.insert("height".into(), json!(1 + r.below(18)));
        }
        for _ in 0..1 + r.below(3) {
            mutate(&mut v, &mut r);
        }
        let mut text = v.to_string();
        if r.chance(0.15) {
            text = mangle(&text, &mut r);
        }
        let t = Instant::now();
        let result = exercise(&text, &limits);
        let took = t.elapsed();
        slowest = slowest.max(took);
        if took > Duration::from_secs(10) {
            failures.push(format!(
                "{}: took {took:?}",
                save_failure(&text, "slow", seed, cases).display()
            ));
        }
        match result {
            Ok(()) => {
                if Scene::from_json_with_limits(&text, &limits).is_ok() {
                    compiled += 1;
                }
            }
            Err(why) => failures.push(format!(
                "{}: {why}",
                save_failure(&text, &why, seed, cases).display()
            )),
        }
        cases += 1;
    }
    eprintln!("{cases} cases, {compiled} compiled and rendered, slowest {slowest:?}");
    assert!(failures.is_empty(), "seed {seed}: {failures:#?}");
    assert!(cases > 100, "only {cases} cases ran");
}

/// RAYTREE_FUZZ_SEED, or one from the clock (printed, so a failing run can be repeated).
fn fuzz_seed() -> u64 {
    std::env::var("RAYTREE_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_nanos() as u64)
                .unwrap_or(1)
        })
}

/// NFF seeds: every entity the reader takes, small images.
const NFF_SEEDS: &[&str] = &[
    "v\nfrom 0 1 -6\nat 0 1 0\nup 0 1 0\nangle 40\nhither 1\nresolution 12 9\nb 0.2 0.3 0.5\n\
     l -4 8 -6\nl 4 8 -6 0.5 0.5 0.5\nf 0.8 0.3 0.2 0.7 0.3 30 0 1\ns 0 1 0 1\n\
     f 1 1 1 0 0.1 100 0.9 1.5\ns 1 1 -1 0.5\n\
     f 0.9 0.9 0.9 0.8 0 1 0 1\np 4\n-9 0 -9\n-9 0 9\n9 0 9\n9 0 -9\n\
     pp 3\n-1 0 2 0 0 -1\n1 0 2 0 0 -1\n0 2 2 0 0 -1\n",
    "# comment\nv\nfrom 1 2 -3\nat 0 0 0\nup 0 0 1\nangle 60\nhither 0.01\nresolution 8 8\n\
     f 0.5 0.5 0.5 1 0 1 0 1\np 3\n0 0 0\n1 0 0\n0 1 0\n",
];

const NFF_WORDS: &[&str] = &[
    "v",
    "b",
    "l",
    "f",
    "s",
    "p",
    "pp",
    "c",
    "from",
    "at",
    "up",
    "angle",
    "hither",
    "resolution",
    "nan",
    "inf",
    "-inf",
    "1e999",
    "-0",
    "0",
    "1e-320",
    "99999999999",
    "3",
    "#",
    "",
];

#[test]
fn mutated_nff_is_refused_with_a_line_or_renders_clean() {
    let secs: f64 = std::env::var("RAYTREE_FUZZ_SECS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20.0)
        / 4.0;
    let seed = fuzz_seed();
    eprintln!("fuzzing NFF for {secs} s from RAYTREE_FUZZ_SEED={seed}");
    let limits = limits();
    let deadline = Instant::now() + Duration::from_secs_f64(secs);
    let (mut cases, mut read) = (0u64, 0u64);
    let mut failures = Vec::new();
    while Instant::now() < deadline && failures.len() < 5 {
        let mut r = Rng::new(seed ^ cases.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let mut toks: Vec<String> = r
            .pick(NFF_SEEDS)
            .split(' ')
            .flat_map(|l| l.split_inclusive('\n'))
            .map(str::to_owned)
            .collect();
        for _ in 0..1 + r.below(4) {
            let at = r.below(toks.len());
            match r.below(4) {
                0 => {
                    toks.remove(at);
                }
                1 => toks.insert(at, format!("{} ", r.pick(NFF_WORDS))),
                2 => toks[at] = format!("{} ", r.pick(NFF_WORDS)),
                _ => {
                    let t = toks[at].clone();
                    toks.insert(at, t);
                }
            }
            if toks.is_empty() {
                toks.push("v".into());
            }
        }
        let text = toks.join(" ");
        let outcome = catch_unwind(AssertUnwindSafe(|| raytree::formats::nff::read(&text)));
        match outcome {
            Err(_) => failures.push(format!(
                "{}: the NFF reader panicked",
                save_failure(&text, "nff panic", seed, cases).display()
            )),
            Ok(Err(e)) if e.message.is_empty() || e.line == 0 || e.column == 0 => {
                failures.push(format!(
                    "{}: an error without place or message: {e:?}",
                    save_failure(&text, "nff error", seed, cases).display()
                ))
            }
            Ok(Err(_)) => {}
            Ok(Ok(converted)) => {
                read += 1;
                // What it read goes the way of any scene: refused at a path, or rendered clean.
                let mut scene = converted.scene;
                if let Some(c) = scene.get_mut("camera").and_then(Value::as_object_mut) {
                    for (k, most) in [("width", 24), ("height", 18)] {
                        let small = c.get(k).and_then(Value::as_u64).map(|v| v.min(most));
                        if let Some(v) = small {
                            c.insert(k.into(), json!(v));
                        }
                    }
                }
                let json = scene.to_string();
                if let Err(why) = exercise(&json, &limits) {
                    failures.push(format!(
                        "{}: {why}",
                        save_failure(&json, &why, seed, cases).display()
                    ));
                }
            }
        }
        cases += 1;
    }
    eprintln!("{cases} NFF cases, {read} read");
    assert!(cases > 0 && read > 0, "{cases} cases, {read} read");
    assert!(failures.is_empty(), "seed {seed}: {failures:#?}");
}
