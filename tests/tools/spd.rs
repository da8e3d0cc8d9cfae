//! The Standard Procedural Databases as Eric Haines' own generators write them (tests/spd/,
//! its README says where they come from): every NFF file reads and renders, and its
//! silhouette (background or not, per pixel) agrees with POV-Ray 3.7's render of the same
//! generator's POV-Ray output on at least 98% of the pixels.
//!
//! The silhouettes: ours is the scene with every surface a flat white (ambient 1, nothing
//! else, no lights, no recursion) on black; POV-Ray's is the alpha channel of its render with
//! `+UA` (the background transparent) at quality 0. Both at `N`×`N`, one sample a pixel.
//!
//! With RAYTREE_SPD_SHEET=1 it also writes docs/images/spd-vs-povray.png: gears, tree, rings
//! and lattice at size 2, fully shaded, raytree on the left and POV-Ray on the right. POV-Ray's
//! side is rendered with `assumed_gamma 1.0` (put before the scene with `+HI`): the SPD's
//! files are legacy scenes, whose colours POV-Ray 3.7 would otherwise write out unencoded,
//! darker than the same linear colours encoded as sRGB, which is what raytree writes.
//!
//! Needs `povray` (3.7) on the PATH for the comparison: ignored by a plain `cargo test`, and
//! failing, saying so, without it when included (`.ci/run` installs POV-Ray). It never
//! passes without having compared.

use raytree::formats::nff::read_scene;
use raytree::scene::desc::MaterialDesc;
use raytree::scene::{Limits, Scene, SceneDesc};
use raytree::{film, render};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The side of the silhouettes compared.
const N: u32 = 128;

/// The files of the corpus whose POV-Ray output is not the same geometry: sombrero's is a
/// height field read from a TGA image whose heights the generator scales to the output's
/// height range, while its polygons (the NFF) are offset by the raw heights, unscaled; the
/// two pictures differ in the generator itself.
const NOT_COMPARED: &[&str] = &["sombrero1", "sombrero2"];

fn corpus() -> Vec<(String, PathBuf)> {
    let mut files: Vec<(String, PathBuf)> = std::fs::read_dir("tests/spd/nff")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "nff"))
        .map(|p| (p.file_stem().unwrap().to_string_lossy().into_owned(), p))
        .collect();
    files.sort();
    files
}

fn desc_of(nff: &Path) -> (SceneDesc, Vec<raytree::scene::Warning>) {
    let text = std::fs::read_to_string(nff).unwrap();
    let n = read_scene(&text).unwrap_or_else(|e| panic!("{}: {e}", nff.display()));
    (n.desc, n.warnings)
}

fn compile(desc: SceneDesc, name: &str) -> Scene {
    Scene::from_desc(desc, &Limits::default()).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn every_spd_file_reads_and_renders_and_only_teapot_1_skips_anything() {
    let files = corpus();
    assert_eq!(
        files.len(),
        24,
        "11 generators at sizes 1 and 2, nurbtst and sample once"
    );
    for (name, path) in files {
        let (mut desc, warnings) = desc_of(&path);
        // The generators write only teapot 1's four flat patches: triangles whose three
        // corners lie on one line (y = 0, z = 2.4) at that coarse a mesh.
        let want = if name == "teapot1" { 4 } else { 0 };
        assert_eq!(warnings.len(), want, "{name}: {warnings:?}");
        desc.camera.width = 48;
        desc.camera.height = 48;
        let scene = compile(desc, &name);
        let img = render(&scene.world, Default::default()).unwrap();
        assert_eq!(img.pixels.len(), 48 * 48, "{name}");
    }
}

/// The scene's silhouette: true where a camera ray meets a surface.
fn our_silhouette(nff: &Path, name: &str) -> Vec<bool> {
    let (mut d, _) = desc_of(nff);
    d.camera.width = N;
    d.camera.height = N;
    d.render.max_depth = 0;
    d.lights.clear();
    d.ambient = [1.0; 3];
    d.background = [0.0; 3];
    for m in d.materials.values_mut() {
        *m = MaterialDesc {
            color: [1.0; 3],
            ambient: 1.0,
            diffuse: 0.0,
            specular: 0.0,
            transmission: 0.0,
            ..MaterialDesc::default()
        };
    }
    let img = render(&compile(d, name).world, Default::default()).unwrap();
    img.pixels.iter().map(|p| p.0[0] > 0.5).collect()
}

/// POV-Ray's render of `pov` (in `dir`, beside the height field it reads, if any) at
/// `size`×`size`: its PNG file. `header`: a file POV-Ray reads before the scene.
fn povray(
    pov: &Path,
    dir: &Path,
    size: u32,
    quality: &str,
    alpha: bool,
    header: Option<&Path>,
) -> PathBuf {
    let stem = pov.file_stem().unwrap().to_string_lossy().into_owned();
    let tga = pov.with_extension("tga");
    if tga.exists() {
        // The generator names its height field hf000.tga, whatever the size.
        std::fs::copy(&tga, dir.join("hf000.tga")).unwrap();
    }
    let png = dir.join(format!(
        "{stem}-{size}{}.png",
        if alpha { "-alpha" } else { "" }
    ));
    let out = Command::new("povray")
        .current_dir(dir)
        .arg(format!(
            "+I{}",
            std::fs::canonicalize(pov).unwrap().display()
        ))
        .arg(format!("+O{}", png.display()))
        .args([
            &format!("+W{size}"),
            &format!("+H{size}"),
            quality,
            "-A",
            "+WT2",
            "-D",
            "-V",
            "-GA",
            "+FN",
        ])
        .args(alpha.then_some("+UA".to_owned()))
        .args(header.map(|h| format!("+HI{}", h.display())))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "povray {}: {}",
        pov.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    png
}

/// Fails the test, by name, where POV-Ray cannot be run: the comparison is the test.
fn require_povray() {
    crate::needs::program(
        Command::new("povray").arg("--version").output().is_ok(),
        "povray (POV-Ray 3.7)",
        "apt-get install povray",
    );
}

#[test]
#[ignore = "needs povray: run with --include-ignored"]
fn each_spd_silhouette_agrees_with_povray_rendering_the_generators_own_povray_output() {
    require_povray();
    let dir = std::env::temp_dir().join(format!("raytree-spd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    let mut compared = 0;
    // POV-Ray's background pixels over the whole corpus: the comparison means something
    // only if its alpha channel does mark the background.
    let (mut background, mut pixels) = (0, 0);
    for (name, nff) in corpus() {
        if NOT_COMPARED.contains(&name.as_str()) {
            continue;
        }
        let ours = our_silhouette(&nff, &name);
        let pov = Path::new("tests/spd/pov").join(format!("{name}.pov"));
        let png = povray(&pov, &dir, N, "+Q0", true, None);
        let theirs: Vec<bool> = image::open(&png)
            .unwrap()
            .to_rgba8()
            .pixels()
            .map(|p| p.0[3] > 0)
            .collect();
        assert_eq!(theirs.len(), ours.len(), "{name}");
        background += theirs.iter().filter(|s| !**s).count();
        pixels += theirs.len();
        let same = ours.iter().zip(&theirs).filter(|(a, b)| a == b).count();
        let share = same as f64 / ours.len() as f64;
        let only_ours = ours
            .iter()
            .zip(&theirs)
            .filter(|(a, b)| **a && !**b)
            .count();
        let only_theirs = ours
            .iter()
            .zip(&theirs)
            .filter(|(a, b)| !**a && **b)
            .count();
        eprintln!(
            "{name:<10} {:6.2}% agree (a surface in ours alone: {only_ours}, in POV-Ray's alone: {only_theirs})",
            100.0 * share
        );
        if share < 0.98 {
            failures.push(format!("{name}: {:.2}% of pixels agree", 100.0 * share));
        }
        compared += 1;
    }
    assert_eq!(compared, 22);
    let share = background as f64 / pixels as f64;
    assert!(
        (0.05..0.95).contains(&share),
        "POV-Ray's renders are {:.1}% background: its alpha channel is not the silhouette",
        100.0 * share
    );
    if std::env::var_os("RAYTREE_SPD_SHEET").is_some() {
        sheet(&dir);
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// docs/images/spd-vs-povray.png: a row per database, raytree left, POV-Ray right.
fn sheet(dir: &Path) {
    const SIDE: u32 = 256;
    const GAP: u32 = 4;
    let rows = ["gears2", "tree2", "rings2", "lattice2"];
    let header = dir.join("linear.inc");
    std::fs::write(
        &header,
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n",
    )
    .unwrap();
    let mut out =
        image::RgbImage::from_pixel(2 * SIDE + GAP, 4 * SIDE + 3 * GAP, image::Rgb([255; 3]));
    for (r, name) in rows.iter().enumerate() {
        let (mut d, _) = desc_of(&Path::new("tests/spd/nff").join(format!("{name}.nff")));
        d.camera.width = SIDE;
        d.camera.height = SIDE;
        let img = render(&compile(d, name).world, Default::default()).unwrap();
        let png = film::encode_png(&img.pixels, SIDE, SIDE, film::BitDepth::Eight).unwrap();
        let ours = image::load_from_memory(&png).unwrap().to_rgb8();
        let pov = Path::new("tests/spd/pov").join(format!("{name}.pov"));
        let theirs = image::open(povray(&pov, dir, SIDE, "+Q9", false, Some(&header)))
            .unwrap()
            .to_rgb8();
        let y = r as u32 * (SIDE + GAP);
        image::imageops::replace(&mut out, &ours, 0, i64::from(y));
        image::imageops::replace(&mut out, &theirs, i64::from(SIDE + GAP), i64::from(y));
    }
    out.save("docs/images/spd-vs-povray.png").unwrap();
    eprintln!("wrote docs/images/spd-vs-povray.png");
}
