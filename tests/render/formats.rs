//! Meshes read from files as their authors write them, rendered: a concave OBJ face covers
//! exactly its outline, an OBJ's .mtl colours its faces, and what the readers read past is
//! warned of with the file, the line and what.

use raytree::formats::assets::Assets;
use raytree::formats::load::{Overrides, Source, load};
use raytree::render;
use raytree::scene::{Limits, Scene, Warning};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// A folder of its own for a test's files, emptied first.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("raytree-formats-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The scene looking straight down -z at the unit square [0, 2]² of z = 0 (each pixel a
/// 1/16 by 1/16 cell of it, 32×32), every surface flat `m` (ambient only) on black.
fn looking_at_the_square(mesh: Value) -> Value {
    // fov so that the frame spans exactly 2 units at distance 4: tan(fov/2) = 1/4.
    let fov = 2.0 * (0.25f64).atan().to_degrees();
    json!({
        "camera": {"eye": [1, 1, 4], "look_at": [1, 1, 0], "up": [0, 1, 0], "fov_y": fov,
                   "width": 32, "height": 32},
        "background": [0, 0, 0],
        "ambient": [1, 1, 1],
        "materials": {"m": {"color": [1, 1, 1], "ambient": 1, "diffuse": 0}},
        "objects": [mesh],
    })
}

/// The scene file `scene.json` in `dir` (its mesh files beside it) loaded as the CLI loads it.
fn load_beside(dir: &Path, scene: &Value) -> (Scene, Vec<Warning>) {
    let file = dir.join("scene.json");
    std::fs::write(&file, scene.to_string()).unwrap();
    let limits = Limits::default();
    let loaded = load(
        Source::File(&file),
        &Assets::beside(&file),
        &limits,
        &Overrides::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let warnings = loaded.warnings.clone();
    (
        loaded.compile(&limits).unwrap_or_else(|e| panic!("{e}")),
        warnings,
    )
}

#[test]
fn an_l_shaped_obj_face_renders_as_an_l() {
    // From (2, 1), beside the notch: a fan from there would fill half the notch.
    let obj = "v 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\nf 1 2 3 4 5 6\n";
    let dir = folder("l");
    std::fs::write(dir.join("l.obj"), obj).unwrap();
    let (scene, warnings) = load_beside(
        &dir,
        &looking_at_the_square(json!({"type": "mesh", "file": "l.obj", "material": "m"})),
    );
    assert!(warnings.is_empty(), "{warnings:?}");
    let img = render(&scene.world, Default::default()).unwrap();
    let mut wrong = Vec::new();
    for y in 0..32 {
        for x in 0..32 {
            // The pixel's centre on the square: x to the right, y up.
            let (u, v) = ((x as f64 + 0.5) / 16.0, 2.0 - (y as f64 + 0.5) / 16.0);
            let in_l = !(u > 1.0 && v > 1.0);
            let lit = img.pixels[y * 32 + x].0[0] > 0.5;
            if lit != in_l {
                wrong.push((x, y));
            }
        }
    }
    assert!(wrong.is_empty(), "pixels off the L's outline: {wrong:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_objs_mtl_colours_its_faces_and_what_is_read_past_is_warned_of() {
    let dir = folder("mtl");
    std::fs::create_dir_all(dir.join("models")).unwrap();
    // Two quads side by side, each with a material of the .mtl beside the OBJ.
    std::fs::write(
        dir.join("models/two.obj"),
        "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\nv 2 0 0\nv 2 2 0\nvt 0 0\nvt 3 1\n\
         usemtl Red\nf 1/1 2/1 3/2 4/1\nusemtl Green\nf 2 5 6 3\nusemtl Nowhere\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("models/two.mtl"),
        "newmtl Red\nKa 1 1 1\nKd 1 0 0\nKs 0 0 0\nillum 1\nmap_Kd red.png\n\
         newmtl Green\nKa 1 1 1\nKd 0 1 0\nillum 1\n",
    )
    .unwrap();
    let mut scene =
        looking_at_the_square(json!({"type": "mesh", "file": "models/two.obj", "material": "m"}));
    scene["ambient"] = json!([1, 1, 1]);
    let (scene, warnings) = load_beside(&dir, &scene);
    let img = render(&scene.world, Default::default()).unwrap();
    let left = img.pixels[16 * 32 + 8].0;
    let right = img.pixels[16 * 32 + 24].0;
    assert!(
        left[0] > 0.9 && left[1] < 0.05 && left[2] < 0.05,
        "{left:?}"
    );
    assert!(
        right[1] > 0.9 && right[0] < 0.05 && right[2] < 0.05,
        "{right:?}"
    );
    let said: Vec<(Option<usize>, &str)> = warnings
        .iter()
        .map(|w| (w.line, w.message.as_str()))
        .collect();
    assert!(
        warnings.iter().all(|w| w.path == "objects[0].file"),
        "{warnings:?}"
    );
    assert_eq!(
        said,
        vec![
            (
                Some(8),
                "models/two.obj: texture coordinates (vt) are ignored: raytree has no image textures"
            ),
            (
                Some(9),
                "models/two.obj: texture coordinate 3 1 lies outside 0..1 (a texture would repeat there); ignored, as every vt"
            ),
            (
                Some(6),
                "models/two.mtl: map_Kd is ignored (a texture map: raytree has no image textures)"
            ),
            (
                Some(14),
                "models/two.obj: usemtl Nowhere: no material of that name in the scene or its .mtl: the mesh's material \"m\" is used"
            ),
        ]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A binary PLY of the square [0, 2]² of z = 0 as two triangles, its four corners coloured
/// red (0, 0), green (2, 0), blue (2, 2) and white (0, 2), as uchar.
fn coloured_square_ply() -> Vec<u8> {
    let mut out = b"ply\nformat binary_little_endian 1.0\nelement vertex 4\n\
        property float x\nproperty float y\nproperty float z\n\
        property uchar red\nproperty uchar green\nproperty uchar blue\n\
        element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        .to_vec();
    let corners = [
        ([0.0f32, 0.0], [255u8, 0, 0]),
        ([2.0, 0.0], [0, 255, 0]),
        ([2.0, 2.0], [0, 0, 255]),
        ([0.0, 2.0], [255, 255, 255]),
    ];
    for (p, c) in corners {
        for v in [p[0], p[1], 0.0] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&c);
    }
    out.push(4);
    for i in 0..4i32 {
        out.extend_from_slice(&i.to_le_bytes());
    }
    out
}

#[test]
fn a_plys_vertex_colours_are_interpolated_across_its_faces_in_place_of_the_material_colour() {
    let dir = folder("ply");
    std::fs::write(dir.join("square.ply"), coloured_square_ply()).unwrap();
    let mut scene =
        looking_at_the_square(json!({"type": "mesh", "file": "square.ply", "material": "m"}));
    // The material's own colour would paint it grey: the vertex colours take its place.
    scene["materials"]["m"]["color"] = json!([0.5, 0.5, 0.5]);
    let (s, warnings) = load_beside(&dir, &scene);
    assert!(warnings.is_empty(), "{warnings:?}");
    let img = render(&s.world, Default::default()).unwrap();
    let at = |x: usize, y: usize| img.pixels[y * 32 + x].0;
    // Near each corner, nearly its colour (the pixel centres are 1/32 of the way in).
    let near = |c: [f64; 3], want: [f64; 3]| c.iter().zip(want).all(|(a, b)| (a - b).abs() < 0.1);
    assert!(near(at(0, 31), [1.0, 0.0, 0.0]), "{:?}", at(0, 31));
    assert!(near(at(31, 31), [0.0, 1.0, 0.0]), "{:?}", at(31, 31));
    assert!(near(at(31, 0), [0.0, 0.0, 1.0]), "{:?}", at(31, 0));
    assert!(near(at(0, 0), [1.0, 1.0, 1.0]), "{:?}", at(0, 0));
    // Halfway along the bottom edge, the mean of red and green (linear).
    let mid = at(16, 31);
    assert!(
        (mid[0] - mid[1]).abs() < 0.07 && mid[0] > 0.4 && mid[2] < 0.05,
        "{mid:?}"
    );

    // The same colours given as arrays, and an instance of that mesh (the mesh itself
    // moved out of sight): the same picture as the file's.
    let mesh = json!({"type": "mesh", "name": "square",
        "positions": [[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0]],
        "triangles": [[0, 1, 2], [0, 2, 3]],
        "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]],
        "material": "m"});
    let mut arrays = scene.clone();
    arrays["objects"] = json!([mesh]);
    let direct = render(
        &Scene::from_json(&arrays.to_string()).unwrap().world,
        Default::default(),
    )
    .unwrap();
    assert_eq!(direct.pixels, img.pixels);
    let mut away = mesh.clone();
    away["transform"] = json!({"translate": [1000, 0, 0]});
    arrays["objects"] = json!([away]);
    arrays["instances"] = json!([{"of": "square", "transform": {"translate": [-1000, 0, 0]}}]);
    let placed = render(
        &Scene::from_json(&arrays.to_string()).unwrap().world,
        Default::default(),
    )
    .unwrap();
    let most = placed
        .pixels
        .iter()
        .zip(&img.pixels)
        .map(|(a, b)| (0..3).map(|k| (a.0[k] - b.0[k]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(most < 1e-9, "an instance differs by {most}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mesh_colors_are_checked_at_their_path() {
    let mut scene = looking_at_the_square(json!({"type": "mesh",
        "positions": [[0, 0, 0], [2, 0, 0], [0, 2, 0]], "triangles": [[0, 1, 2]],
        "colors": [[1, 0, 0], [0, 1, 0]], "material": "m"}));
    let e = Scene::from_json(&scene.to_string())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("objects[0].colors: must have one colour per position (3 positions, got 2)"),
        "{e}"
    );
    scene["objects"][0]["colors"] = json!([[1, 0, 0], [0, 1, 0], [0, 0, 2]]);
    let e = Scene::from_json(&scene.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("objects[0].colors[2][2]"), "{e}");
}
