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
