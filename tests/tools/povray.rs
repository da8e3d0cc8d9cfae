//! raytree against POV-Ray 3.7 on random scenes where the two follow the same rules: spheres,
//! planes and boxes; opaque Phong materials (Ks is both the highlight and the mirror weight,
//! as POV-Ray's `phong` and `reflection`) and Kt-only transparent ones (`rgbt` and `ior`);
//! point lights; no anti-aliasing. `raytree pov` writes each scene.
//!
//! Where POV-Ray's rules differ from the contract (docs/povray.md), the pixel is left out, by
//! its own ray tree: a branch ended by the depth limit (POV-Ray returns black there) or the
//! weight cutoff (its adc_bailout weighs differently), a shadow feeler through a transparent
//! object (POV-Ray dims per surface crossed, raytree once per object), total internal
//! reflection. Every other pixel must agree within 2 levels of 255 (libm differences between
//! the two programs; on the machine this was written on they agree exactly); at most 0.5% of
//! them (silhouettes, where the two could sample a hair apart) may differ more.
//!
//! Needs `povray` on the PATH: ignored by a plain `cargo test`, failing without it when
//! included (`.ci/run` installs POV-Ray).

use raytree::render::{Node, Termination};
use raytree::{Scene, render, trace_pixel};
use serde_json::{Value, json};
use std::path::Path;
use std::process::Command;

const W: u32 = 64;
const H: u32 = 48;
const SCENES: u64 = 16;

struct Rng(u64);

impl Rng {
    fn f(&mut self, a: f64, b: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        a + (b - a) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn color(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [self.f(lo, hi), self.f(lo, hi), self.f(lo, hi)]
    }
}

fn scene(seed: u64) -> Value {
    let r = &mut Rng(seed * 7919 + 1);
    let mut materials = serde_json::Map::new();
    materials.insert(
        "floor".into(),
        json!({"color": [1, 1, 1], "ambient": r.f(0.1, 0.3), "diffuse": r.f(0.5, 0.9),
               "texture": {"type": "checker", "size": if r.f(0.0, 1.0) < 0.5 { 1.0 } else { 2.0 },
                           "colors": [r.color(0.1, 1.0), r.color(0.1, 1.0)]}}),
    );
    for i in 0..4 {
        let m = if i == 3 {
            json!({"color": [1, 1, 1], "ambient": 0, "diffuse": 0, "specular": 0,
                   "transmission": r.f(0.5, 0.95), "ior": r.f(1.1, 1.8)})
        } else {
            json!({"color": r.color(0.2, 1.0), "ambient": r.f(0.0, 0.3), "diffuse": r.f(0.3, 0.9),
                   "specular": if i == 0 { 0.0 } else { r.f(0.1, 0.8) }, "shininess": r.f(5.0, 150.0)})
        };
        materials.insert(format!("m{i}"), m);
    }
    let mut objects =
        vec![json!({"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "floor"})];
    for k in 0..r.f(3.0, 7.0) as usize {
        let m = format!("m{}", k % 4);
        let c = [r.f(-2.0, 2.0), r.f(0.0, 1.5), r.f(-2.0, 2.0)];
        if r.f(0.0, 1.0) < 0.6 {
            let rad = r.f(0.3, 1.0);
            objects.push(json!({"type": "sphere", "center": [c[0], c[1] + rad, c[2]], "radius": rad, "material": m}));
        } else {
            let s = [r.f(0.3, 1.2), r.f(0.3, 1.2), r.f(0.3, 1.2)];
            objects.push(json!({"type": "box", "min": [c[0], c[1], c[2]], "max": [c[0] + s[0], c[1] + s[1], c[2] + s[2]], "material": m}));
        }
    }
    let lights: Vec<Value> = (0..r.f(1.0, 2.99) as usize)
        .map(|_| json!({"type": "point", "position": [r.f(-6.0, 6.0), r.f(3.0, 9.0), r.f(-7.0, 0.0)], "color": r.color(0.5, 1.0)}))
        .collect();
    let ang = r.f(3.6, 5.8);
    json!({
        "camera": {"eye": [6.0 * ang.cos(), r.f(1.5, 3.5), 6.0 * ang.sin()], "look_at": [0, 0.7, 0], "up": [0, 1, 0],
                   "fov_y": r.f(40.0, 55.0), "width": W, "height": H},
        "render": {"max_depth": 6, "min_weight": 0.001},
        "background": r.color(0.1, 0.6),
        "ambient": r.color(0.1, 0.4),
        "lights": lights,
        "materials": materials,
        "objects": objects
    })
}

/// Whether any node of the tree follows a rule POV-Ray does not share.
fn differs_by_rule(n: &Node) -> bool {
    matches!(
        n.terminated,
        Some(Termination::MaxDepth | Termination::MinWeight | Termination::TotalInternalReflection)
    ) || n
        .shadow_rays
        .iter()
        .any(|s| s.transmittance.0.iter().any(|&t| t > 0.0 && t < 1.0))
        || n.children.iter().any(differs_by_rule)
}

fn srgb8(v: f64) -> i32 {
    let v = v.clamp(0.0, 1.0);
    let s = if v <= 0.0031308 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0).round() as i32
}

fn read_png(path: &Path) -> Vec<[i32; 3]> {
    let img = image::open(path).unwrap().to_rgb8();
    img.pixels().map(|p| p.0.map(i32::from)).collect()
}

#[test]
#[ignore = "needs povray: run with --include-ignored"]
fn where_the_rules_agree_raytree_draws_what_povray_draws() {
    crate::needs::program(
        Command::new("povray").arg("--version").output().is_ok(),
        "povray (POV-Ray 3.7)",
        "apt-get install povray",
    );
    let dir = std::env::temp_dir().join(format!("raytree-povray-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (mut compared, mut off, mut left_out, mut sum) = (0usize, 0usize, 0usize, 0i64);
    let mut failures = Vec::new();
    for seed in 0..SCENES {
        let s = scene(seed);
        let json_path = dir.join(format!("s{seed}.json"));
        let pov_path = dir.join(format!("s{seed}.pov"));
        let png_path = dir.join(format!("s{seed}.png"));
        std::fs::write(&json_path, s.to_string()).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_raytree"))
            .args([
                "pov",
                json_path.to_str().unwrap(),
                "-o",
                pov_path.to_str().unwrap(),
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "raytree pov: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let out = Command::new("povray")
            .arg(format!("+I{}", pov_path.display()))
            .arg(format!("+O{}", png_path.display()))
            .args([
                &format!("+W{W}"),
                &format!("+H{H}"),
                "-A",
                "+WT2",
                "-D",
                "-V",
                "-GA",
                "+FN",
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "povray: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let pov = read_png(&png_path);
        let world = Scene::from_json(&s.to_string()).unwrap().world;
        let ours = render(&world, Default::default()).unwrap();
        let mut scene_off = 0;
        for y in 0..H {
            for x in 0..W {
                let i = (y * W + x) as usize;
                if differs_by_rule(&trace_pixel(&world, x, y).samples[0].ray) {
                    left_out += 1;
                    continue;
                }
                compared += 1;
                let d = (0..3)
                    .map(|c| (srgb8(ours.pixels[i].0[c]) - pov[i][c]).abs())
                    .max()
                    .unwrap();
                sum += d as i64;
                if d > 2 {
                    scene_off += 1;
                }
            }
        }
        off += scene_off;
        if scene_off * 50 > (W * H) as usize {
            failures.push(format!(
                "seed {seed}: {scene_off} pixels off by more than 2 (scene {})",
                json_path.display()
            ));
        }
    }
    eprintln!(
        "{SCENES} scenes: {compared} pixels compared, {left_out} left out by rule, {off} off by more than 2 levels, mean difference {:.3} levels",
        sum as f64 / compared.max(1) as f64
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        off * 200 <= compared,
        "{off} of {compared} pixels differ by more than 2 levels"
    );
    assert!(
        compared * 2 >= (left_out + compared),
        "most pixels are compared"
    );
    if std::env::var_os("RAYTREE_KEEP_POVRAY").is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
}
