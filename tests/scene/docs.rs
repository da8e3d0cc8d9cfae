//! The repository's documentation stays true: the README's pictures are what the renderer
//! draws today, and every scene written out in docs/ and the README is one the server takes.

use raytree::film::{BitDepth, encode_png};
use raytree::{Scene, render};

#[test]
fn the_pictures_in_docs_images_are_what_the_renderer_draws() {
    let mut stale = Vec::new();
    let mut files: Vec<(std::path::PathBuf, String)> = Vec::new();
    for (dir, ext, prefix) in [("scenes", "json", ""), ("scenes/spd", "nff", "spd-")] {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|x| x == ext) {
                let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
                files.push((path, format!("{prefix}{stem}")));
            }
        }
    }
    for (path, name) in files {
        let scene = raytree::cli::load_scene(&path).unwrap();
        let img = render(&scene.world, Default::default()).unwrap();
        let png = encode_png(&img.pixels, img.width, img.height, BitDepth::Eight).unwrap();
        let committed = std::fs::read(format!("docs/images/{name}.png")).unwrap_or_default();
        if committed != png {
            stale.push(name);
        }
    }
    assert!(
        stale.is_empty(),
        "docs/images differ from today's renders of {stale:?}: run docs/regenerate-images.sh"
    );
}

/// The ```json blocks of a Markdown file.
fn json_blocks(path: &str) -> Vec<(usize, String)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut out = Vec::new();
    let mut block: Option<(usize, String)> = None;
    for (n, line) in text.lines().enumerate() {
        match (&mut block, line.trim_start()) {
            (None, l) if l.starts_with("```json") => block = Some((n + 1, String::new())),
            (Some(_), l) if l.starts_with("```") => out.extend(block.take()),
            (Some((_, b)), _) => {
                b.push_str(line);
                b.push('\n');
            }
            _ => {}
        }
    }
    out
}

/// A scene around a fragment of the docs, so that the fragment is checked as the server
/// would check it in place: a camera, a render section, a light, a material, an object.
fn scene_around(fragment: &serde_json::Value) -> Option<serde_json::Value> {
    let mut base = serde_json::json!({
        "camera": {"eye": [0, 2, -8], "look_at": [0, 1, 0], "width": 8, "height": 6},
        "lights": [{"type": "point", "position": [5, 10, -5]}],
        "materials": {"m": {}},
        "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "m"}]
    });
    let obj = fragment.as_object()?;
    if obj.contains_key("camera") && obj.contains_key("objects") {
        return Some(fragment.clone());
    }
    for key in [
        "camera",
        "render",
        "lights",
        "materials",
        "objects",
        "background",
        "ambient",
    ] {
        if let Some(v) = obj.get(key) {
            base[key] = v.clone();
            // A fragment's camera keeps its size small once it is known to be valid.
            return Some(base);
        }
    }
    match obj.get("type").and_then(|t| t.as_str()) {
        Some("point" | "directional") => base["lights"] = serde_json::json!([fragment]),
        Some(t) if raytree::scene::desc::ObjectDesc::TYPES.contains(&t) => {
            let mut o = fragment.clone();
            // Its material, whatever its name, defined as the default one.
            if let Some(name) = o.get("material").and_then(|m| m.as_str()) {
                base["materials"][name] = serde_json::json!({});
            } else {
                o["material"] = "m".into();
            }
            base["objects"] = serde_json::json!([o]);
        }
        Some(_) => return None,
        // `"name": {material}`: a material by its name.
        None if obj.len() == 1
            && obj.values().all(|v| {
                v.as_object().is_some_and(|m| {
                    m.keys().all(|k| {
                        [
                            "color",
                            "ambient",
                            "diffuse",
                            "specular",
                            "shininess",
                            "transmission",
                            "ior",
                            "fresnel",
                            "texture",
                        ]
                        .contains(&k.as_str())
                    })
                })
            }) =>
        {
            let name = obj.keys().next().cloned().unwrap_or_default();
            base["materials"] = fragment.clone();
            base["objects"][0]["material"] = name.into();
        }
        None => return None,
    }
    Some(base)
}

#[test]
fn every_scene_and_scene_fragment_in_the_docs_is_one_the_server_takes() {
    let mut checked = 0;
    for file in [
        "README.md",
        "docs/scenes.md",
        "docs/ray-tree.md",
        "docs/api.md",
    ] {
        if !std::path::Path::new(file).exists() {
            continue;
        }
        for (line, block) in json_blocks(file) {
            // A block is a value, a fragment (`"camera": {...}`, JSON once wrapped in braces),
            // or several values one after another.
            let values: Vec<serde_json::Value> = match serde_json::from_str(&block)
                .or_else(|_| serde_json::from_str(&format!("{{{block}}}")))
            {
                Ok(v) => vec![v],
                Err(_) => serde_json::Deserializer::from_str(&block)
                    .into_iter()
                    .collect::<Result<_, _>>()
                    .unwrap_or_else(|e| panic!("{file}:{line}: not JSON: {e}")),
            };
            for value in values {
                let Some(scene) = scene_around(&value) else {
                    continue;
                };
                // Mesh sources read as a server reads them (no folder; its example models).
                let assets = raytree::formats::assets::Assets::none()
                    .with_builtin(raytree::web::examples::MODELS);
                let scene = Scene::parse(&scene.to_string())
                    .and_then(|mut d| {
                        raytree::formats::assets::resolve(&mut d, &assets, usize::MAX)?;
                        Scene::from_desc(d, &Default::default())
                    })
                    .unwrap_or_else(|e| panic!("{file}:{line}: refused: {e}\n{value}"));
                // Rendered small: that it renders is the point, not its picture.
                let mut world = scene.world;
                if world.camera.width * world.camera.height > 64 * 48 {
                    let mut small = serde_json::from_str::<serde_json::Value>(&value.to_string())
                        .unwrap_or_default();
                    small["camera"]["width"] = 8.into();
                    small["camera"]["height"] = 6.into();
                    if let Ok(s) = Scene::from_json(&small.to_string()) {
                        world = s.world;
                    }
                }
                render(&world, Default::default())
                    .unwrap_or_else(|e| panic!("{file}:{line}: does not render: {e}"));
                checked += 1;
            }
        }
    }
    assert!(
        checked >= 6,
        "only {checked} scene blocks found in the docs"
    );
}

#[test]
fn the_readmes_first_scene_is_scenes_first_json() {
    let (_, block) = json_blocks("README.md")
        .into_iter()
        .find(|(_, b)| b.contains("\"camera\""))
        .expect("a scene in the README");
    let readme: serde_json::Value = serde_json::from_str(&block).unwrap();
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("scenes/first.json").unwrap()).unwrap();
    assert_eq!(
        readme, file,
        "the README's scene and scenes/first.json differ"
    );
}
