//! The command line's own bounds, through the library functions its commands call.

use std::path::PathBuf;

fn scene_file(name: &str, scene: &serde_json::Value) -> PathBuf {
    let path = std::env::temp_dir().join(format!("raytree-cli-{}-{name}.json", std::process::id()));
    std::fs::write(&path, scene.to_string()).unwrap();
    path
}

#[test]
fn trace_refuses_a_tree_past_max_nodes_before_writing_it() {
    // A mirror facing a mirror: every sample's tree is max_depth deep.
    let scene = serde_json::json!({
        "camera": {"eye": [0, 0, 0], "look_at": [0, 0, 1], "width": 3, "height": 3},
        "render": {"max_depth": 12, "min_weight": 0, "samples": 4},
        "materials": {"mirror": {"specular": 0.9}},
        "objects": [
            {"type": "plane", "normal": [0, 0, 1], "offset": -1, "material": "mirror"},
            {"type": "plane", "normal": [0, 0, 1], "offset": 1, "material": "mirror"}
        ]
    });
    let path = scene_file("mirrors", &scene);
    let err = raytree::cli::trace_command(&path, "1,1", 20).unwrap_err();
    assert_eq!(err.exit_code(), 2);
    assert!(err.to_string().contains("more than 20 nodes"), "{err}");
    raytree::cli::trace_command(&path, "1,1", 100_000).unwrap();
    std::fs::remove_file(path).unwrap();
}

fn raytree(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn render_takes_size_and_sample_overrides_and_writes_to_standard_output() {
    let out = raytree(&[
        "render",
        "scenes/whitted.json",
        "--width",
        "40",
        "--height",
        "30",
        "--samples",
        "4",
        "--threads",
        "1",
        "-o",
        "-",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::load_from_memory(&out.stdout).unwrap();
    assert_eq!((img.width(), img.height()), (40, 30));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(
        said.contains("4800 primary") && said.contains("standard output"),
        "{said}"
    );
    // A bad override is refused at the path it writes.
    let out = raytree(&["render", "scenes/whitted.json", "--width", "0", "-o", "-"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("camera.width"));
}

#[test]
fn validate_prints_each_scene_and_each_error_at_its_path_and_exits_2() {
    let mut bad = serde_json::json!({
        "camera": {"eye": [0, 0, 0], "look_at": [0, 0, 1], "width": 3, "height": 3},
        "objects": [{"type": "sphere", "center": [0, 0, 3], "radius": -1, "material": "m"}],
        "materials": {"m": {}}
    });
    let path = scene_file("invalid", &bad);
    let out = raytree(&["validate", "scenes/whitted.json", path.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(2), "{text}");
    assert!(
        text.contains("scenes/whitted.json: valid, 640x480"),
        "{text}"
    );
    assert!(text.contains("invalid at objects[0].radius"), "{text}");
    bad["objects"][0]["radius"] = 1.into();
    std::fs::write(&path, bad.to_string()).unwrap();
    assert!(
        raytree(&["validate", path.to_str().unwrap()])
            .status
            .success()
    );
    std::fs::remove_file(path).unwrap();
}

#[test]
fn completions_are_printed_for_the_shells_and_a_taken_port_is_named() {
    let out = raytree(&["completions", "bash"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("raytree"));
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = taken.local_addr().unwrap().to_string();
    let out = raytree(&["serve", "--addr", &addr]);
    assert_eq!(out.status.code(), Some(1));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(said.contains(&format!("cannot listen on {addr}")), "{said}");
}

const NFF: &str = "v\nfrom 0 1 -6\nat 0 1 0\nup 0 1 0\nangle 40\nhither 1\nresolution 32 24\n\
b 0.2 0.3 0.5\nl -4 8 -6\nf 0.8 0.3 0.2 0.7 0.3 30 0 1\ns 0 1 0 1\n\
f 0.9 0.9 0.9 0.8 0 1 0 1\np 4\n-9 0 -9\n-9 0 9\n9 0 9\n9 0 -9\n";

#[test]
fn an_nff_scene_renders_converts_and_names_its_lines_in_errors() {
    let dir = std::env::temp_dir().join(format!("raytree-nff-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("small.nff");
    std::fs::write(&file, NFF).unwrap();
    let f = file.to_str().unwrap();
    let out = raytree(&["render", f, "-o", "-"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::load_from_memory(&out.stdout).unwrap();
    assert_eq!((img.width(), img.height()), (32, 24));
    let out = raytree(&["convert", f, "-o", "-"]);
    assert!(out.status.success());
    let scene: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(scene["objects"][0]["type"], "sphere");
    assert_eq!(scene["objects"][1]["type"], "polygon");
    // A token that is not a number: its line and column.
    std::fs::write(&file, NFF.replace("s 0 1 0 1", "s 0 one 0 1")).unwrap();
    let out = raytree(&["render", f, "-o", "-"]);
    assert_eq!(out.status.code(), Some(2));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(said.contains("line 11, column 5"), "{said}");
    // A rule of the scene broken by an object: its JSON path and its NFF line.
    std::fs::write(&file, NFF.replace("s 0 1 0 1", "s 0 1 0 0")).unwrap();
    let out = raytree(&["render", f, "-o", "-"]);
    assert_eq!(out.status.code(), Some(2));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(
        said.contains("objects[0].radius") && said.contains("NFF line 11"),
        "{said}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn what_an_nff_reader_skips_is_printed_by_render_validate_and_convert() {
    let dir = std::env::temp_dir().join(format!("raytree-nff-warn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("flat.nff");
    // Line 13: a polygon whose vertices lie on a line.
    std::fs::write(
        &file,
        NFF.replace("s 0 1 0 1\n", "s 0 1 0 1\np 3\n0 0 0\n1 0 0\n2 0 0\n"),
    )
    .unwrap();
    let f = file.to_str().unwrap();
    for args in [
        vec!["render", f, "-o", "-"],
        vec!["validate", f],
        vec!["convert", f, "-o", "-"],
    ] {
        let out = raytree(&args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let said = String::from_utf8_lossy(&out.stderr);
        assert!(
            said.contains(&format!("{f}: warning: line 12: the polygon"))
                && said.contains("skipped"),
            "{args:?}: {said}"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn every_spd_nff_scene_renders_the_same_bytes_as_its_conversion() {
    let dir = std::env::temp_dir().join(format!("raytree-spd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut seen = 0;
    for e in std::fs::read_dir("scenes/spd").unwrap() {
        let nff = e.unwrap().path();
        if nff.extension().is_none_or(|x| x != "nff") {
            continue;
        }
        seen += 1;
        let n = nff.to_str().unwrap();
        let json = dir.join(nff.file_stem().unwrap()).with_extension("json");
        let j = json.to_str().unwrap();
        let out = raytree(&["convert", n, "-o", j]);
        assert!(
            out.status.success(),
            "{n}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let small = ["--width", "48", "--height", "36"];
        let a = raytree(&[&["render", n, "-o", "-"][..], &small].concat());
        let b = raytree(&[&["render", j, "-o", "-"][..], &small].concat());
        assert!(a.status.success() && b.status.success(), "{n}");
        assert!(
            a.stdout == b.stdout,
            "{n}: the NFF and its conversion render differently"
        );
    }
    assert_eq!(seen, 6, "balls, tetra, mount, rings, gears, tree");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn generate_writes_each_spd_scene_and_refuses_a_size_past_its_bound() {
    let dir = std::env::temp_dir().join(format!("raytree-gen-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in ["balls", "tetra", "mount", "rings", "gears", "tree"] {
        let json = dir.join(format!("{name}.json"));
        let nff = dir.join(format!("{name}.nff"));
        let out = raytree(&[
            "generate",
            "--scene",
            name,
            "--size",
            "1",
            "-o",
            json.to_str().unwrap(),
            "--nff",
            nff.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        raytree::cli::load_scene(&json).unwrap();
        raytree::cli::load_scene(&nff).unwrap();
    }
    let out = raytree(&["generate", "--scene", "tetra", "--size", "40", "-o", "-"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("<= 8"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn mesh_files_are_read_next_to_the_scene_and_their_errors_name_line_and_column() {
    let dir = std::env::temp_dir().join(format!("raytree-meshes-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("models")).unwrap();
    let obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    std::fs::write(dir.join("models/quad.obj"), obj).unwrap();
    let ply = raytree::formats::ply::write_binary(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        None,
        &[[0, 1, 2]],
    );
    std::fs::write(dir.join("models/tri.ply"), ply).unwrap();
    let scene = |file: &str| {
        serde_json::json!({
            "camera": {"eye": [0.5, 0.5, -3], "look_at": [0.5, 0.5, 0], "width": 16, "height": 12},
            "lights": [{"type": "point", "position": [0, 0, -5]}],
            "materials": {"m": {}},
            "objects": [{"type": "mesh", "file": file, "material": "m"}]
        })
    };
    for file in ["models/quad.obj", "models/tri.ply"] {
        let path = dir.join("scene.json");
        std::fs::write(&path, scene(file).to_string()).unwrap();
        let out = raytree(&["render", path.to_str().unwrap(), "-o", "-"]);
        assert!(
            out.status.success(),
            "{file}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    std::fs::write(
        dir.join("models/quad.obj"),
        obj.replace("f 1 2 3 4", "f 1 2 9"),
    )
    .unwrap();
    let path = dir.join("scene.json");
    std::fs::write(&path, scene("models/quad.obj").to_string()).unwrap();
    let out = raytree(&["render", path.to_str().unwrap(), "-o", "-"]);
    assert_eq!(out.status.code(), Some(2));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(said.contains("objects[0].file: line 5, column 7"), "{said}");
    std::fs::write(&path, scene("models/none.ply").to_string()).unwrap();
    let out = raytree(&["render", path.to_str().unwrap(), "-o", "-"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot be read"));
    std::fs::remove_dir_all(dir).unwrap();
}

/// `raytree trace ... | head` (and any reader that stops early) ends the command quietly.
#[test]
fn a_reader_that_goes_away_ends_trace_render_and_validate_quietly() {
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/whitted.json");
    let scene = scene.to_str().expect("path");
    for args in [
        vec!["trace", scene, "--pixel", "320,240"],
        vec![
            "render", scene, "--width", "64", "--height", "48", "-o", "-",
        ],
        vec!["validate", scene],
        vec!["openapi"],
    ] {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_raytree"))
            .args(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("start raytree");
        // The reader closes its end before anything is written, as `head -c 0` would.
        drop(child.stdout.take());
        let out = child.wait_with_output().expect("wait");
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        assert_eq!(
            String::from_utf8_lossy(&out.stderr),
            "",
            "nothing on stderr: {args:?}"
        );
    }
}
