//! Small renders of every scene in scenes/ against committed PNGs.
//!
//! Tolerance: renders are deterministic, so on the machine that made the goldens they match
//! bit for bit; across machines libm's `pow`/`tan` may differ in the last ulp, which can move
//! a channel across a rounding boundary. So: at most 0.5% of the channels may differ, none by
//! more than 2 levels of 255. `UPDATE_GOLDEN=1 cargo test --release --test render golden` refreshes.

use raytree::film::{BitDepth, encode_png};
use raytree::{Scene, render};
use std::path::{Path, PathBuf};

const WIDTH: u32 = 80;
const HEIGHT: u32 = 60;

fn scene_files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir("scenes")
        .expect("scenes/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    v.sort();
    v
}

pub fn small(path: &Path) -> Scene {
    let text = std::fs::read_to_string(path).unwrap();
    let mut desc = Scene::parse(&text).unwrap();
    // Mesh files are read as the CLI reads them: next to the scene.
    let assets = raytree::formats::assets::Assets::beside(path);
    raytree::formats::assets::resolve(&mut desc, &assets, usize::MAX).unwrap();
    desc.camera.width = WIDTH;
    desc.camera.height = HEIGHT;
    Scene::from_desc(desc, &Default::default()).unwrap()
}

#[test]
fn every_scene_matches_its_golden_image() {
    let update = std::env::var_os("UPDATE_GOLDEN").is_some();
    let files = scene_files();
    assert!(files.len() >= 5, "the example scenes are there");
    let mut failures = Vec::new();
    for f in files {
        let name = f.file_stem().unwrap().to_string_lossy().to_string();
        let scene = small(&f);
        let img = render(&scene.world, Default::default()).unwrap();
        let png = encode_png(&img.pixels, img.width, img.height, BitDepth::Eight).unwrap();
        let golden = Path::new("tests/golden").join(format!("{name}.png"));
        if update {
            std::fs::write(&golden, &png).unwrap();
            continue;
        }
        let want = image::open(&golden)
            .unwrap_or_else(|e| panic!("{}: {e} (run with UPDATE_GOLDEN=1)", golden.display()))
            .to_rgb8();
        let got = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!(want.dimensions(), got.dimensions(), "{name}");
        let mut differing = 0usize;
        let mut worst = 0u8;
        for (a, b) in want.as_raw().iter().zip(got.as_raw()) {
            let d = a.abs_diff(*b);
            if d > 0 {
                differing += 1;
                worst = worst.max(d);
            }
        }
        let allowed = want.as_raw().len() / 200;
        if differing > allowed || worst > 2 {
            let out = std::env::temp_dir().join(format!("golden-{name}.png"));
            std::fs::write(&out, &png).unwrap();
            failures.push(format!("{name}: {differing} channels differ (allowed {allowed}), worst by {worst}; render at {}", out.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
