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

/// The help text of `raytree ARGS... --help`, as the binary prints it.
fn help_of(args: &[&str]) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(args)
        .arg("--help")
        .output()
        .unwrap_or_else(|e| panic!("raytree {args:?} --help did not run: {e}"));
    assert!(
        out.status.success(),
        "raytree {args:?} --help failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// `--name` from a token such as `--name`, `--name=VALUE` or `--name,`; None for anything else.
fn flag_name(token: &str) -> Option<String> {
    let rest = token.strip_prefix("--")?;
    let name: String = rest
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
        .collect();
    if name.is_empty() {
        None
    } else {
        Some(format!("--{name}"))
    }
}

/// The long flags of a clap help text: an option's line is indented by at most six spaces and
/// starts `-x, --name` or `--name` (descriptions and their wrapped lines are indented further),
/// and its visible aliases are listed as `[alias: --name]` or `[aliases: --a, --b]`.
fn long_flags(help: &str) -> Vec<String> {
    let mut flags = Vec::new();
    for line in help.lines() {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        if indent == 0 || indent > 6 || !trimmed.starts_with('-') {
            continue;
        }
        let mut tokens = trimmed.split_whitespace();
        let mut token = tokens.next().unwrap_or("");
        if !token.starts_with("--") && token.ends_with(',') {
            // `-o, --output <OUTPUT>`: the long form follows the short one.
            token = tokens.next().unwrap_or("");
        }
        flags.extend(flag_name(token));
    }
    for marker in ["[alias: ", "[aliases: "] {
        for (at, _) in help.match_indices(marker) {
            let list = help[at + marker.len()..].split(']').next().unwrap_or("");
            flags.extend(list.split([',', ' ']).filter_map(flag_name));
        }
    }
    flags.sort();
    flags.dedup();
    flags
}

/// The subcommands `raytree --help` lists: the lines under `Commands:` indented by exactly two
/// spaces, up to the next unindented line. `help` is clap's own and takes no `--help`.
fn subcommands(help: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut listing = false;
    for line in help.lines() {
        if line.trim_end() == "Commands:" {
            listing = true;
            continue;
        }
        if !listing {
            continue;
        }
        if !line.starts_with(' ') {
            break;
        }
        if line
            .strip_prefix("  ")
            .is_some_and(|rest| !rest.starts_with(' '))
        {
            let name = line.split_whitespace().next().unwrap_or("");
            if !name.is_empty() && name != "help" {
                names.push(name.to_string());
            }
        }
    }
    names
}

/// The flags each command's section of a Markdown page documents. A command's section starts
/// at a heading that is exactly `` `raytree NAME` `` and runs to the next heading of the same
/// level or above. In it, every code span that begins with `-` documents the flags it names
/// (`--name`, `--name VALUE`); a span that begins with a word (`raytree render --redis`,
/// `cargo run --release`) is a command line, not a flag of this command. Code blocks are
/// examples and are not read.
fn documented_flags(doc: &str) -> std::collections::BTreeMap<String, Vec<String>> {
    let mut sections: std::collections::BTreeMap<String, Vec<String>> = Default::default();
    let mut current: Option<(usize, String)> = None;
    let mut in_block = false;
    for line in doc.lines() {
        if line.trim_start().starts_with("```") {
            in_block = !in_block;
            continue;
        }
        if in_block {
            continue;
        }
        let level = line.chars().take_while(|&c| c == '#').count();
        if level > 0 && line[level..].starts_with(' ') {
            if current.as_ref().is_some_and(|(at, _)| level <= *at) {
                current = None;
            }
            let title = line[level..].trim();
            if let Some(name) = title
                .strip_prefix("`raytree ")
                .and_then(|t| t.strip_suffix('`'))
                .filter(|n| !n.is_empty() && !n.contains([' ', '`']))
            {
                sections.entry(name.to_string()).or_default();
                current = Some((level, name.to_string()));
            }
            continue;
        }
        let Some((_, name)) = &current else {
            continue;
        };
        let flags = sections.entry(name.clone()).or_default();
        // The pieces between backticks at odd positions are the code spans.
        for span in line.split('`').skip(1).step_by(2) {
            if span.trim_start().starts_with('-') {
                flags.extend(span.split([',', ' ']).filter_map(flag_name));
            }
        }
    }
    for flags in sections.values_mut() {
        flags.sort();
        flags.dedup();
    }
    sections
}

#[test]
fn every_flag_of_every_command_is_in_docs_operations() {
    let doc = std::fs::read_to_string("docs/operations.md").expect("docs/operations.md");
    let documented = documented_flags(&doc);
    let top = help_of(&[]);
    let commands = subcommands(&top);
    assert!(
        commands.iter().any(|c| c == "serve") && commands.iter().any(|c| c == "render"),
        "could not read the commands from `raytree --help` (got {commands:?}):\n{top}"
    );
    let mut missing = Vec::new();
    let mut stale = Vec::new();
    let mut no_section = Vec::new();
    // The program's own flags (`--help`, `--version`), and `--help`, which every command
    // takes, are documented once anywhere on the page.
    for flag in long_flags(&top) {
        if !doc.contains(&format!("`{flag}`")) {
            missing.push(format!("raytree {flag}"));
        }
    }
    for command in &commands {
        let help = help_of(&[command.as_str()]);
        let flags = long_flags(&help);
        let Some(in_docs) = documented.get(command) else {
            no_section.push(command.clone());
            continue;
        };
        for flag in &flags {
            if flag.as_str() != "--help" && !in_docs.contains(flag) {
                missing.push(format!("raytree {command} {flag}"));
            }
        }
        for flag in in_docs {
            if !flags.contains(flag) {
                stale.push(format!("raytree {command} {flag}"));
            }
        }
    }
    for name in documented.keys() {
        if !commands.contains(name) {
            stale.push(format!("the section `raytree {name}`: no such command"));
        }
    }
    assert!(
        missing.is_empty() && stale.is_empty() && no_section.is_empty(),
        "docs/operations.md disagrees with the binary's --help:\n\
         - flags not documented (as `--flag` in backticks, under the command's heading): {missing:?}\n\
         - flags documented under a command that does not take them: {stale:?}\n\
         - commands without a section (a heading `raytree NAME`, in backticks): {no_section:?}"
    );
}

/// docs/ray-tree.md's annotated tree is what the renderer answers for that pixel: its
/// counts exactly, its numbers to the four places it rounds them to.
#[test]
fn the_annotated_ray_tree_in_the_docs_is_the_renderers_own() {
    let (_, block) = json_blocks("docs/ray-tree.md")
        .into_iter()
        .find(|(_, b)| b.contains("\"pixel\": [292, 200]"))
        .expect("the annotated tree");
    let doc: serde_json::Value = serde_json::from_str(&block).expect("JSON");
    let scene = Scene::from_json(&std::fs::read_to_string("scenes/whitted.json").unwrap()).unwrap();
    let tree = serde_json::to_value(raytree::trace_pixel(&scene.world, 292, 200)).unwrap();
    assert_eq!(doc["stats"], tree["stats"], "the counts");
    fn close(doc: &serde_json::Value, real: &serde_json::Value, at: &str) {
        match (doc, real) {
            (serde_json::Value::Number(d), serde_json::Value::Number(r)) => {
                let (d, r) = (d.as_f64().unwrap(), r.as_f64().unwrap());
                assert!(
                    (d - r).abs() <= 6e-5 * r.abs().max(1.0),
                    "{at}: {d} in the docs, {r} answered"
                );
            }
            (serde_json::Value::Array(d), serde_json::Value::Array(r)) => {
                for (i, x) in d.iter().enumerate() {
                    close(x, &r[i], &format!("{at}[{i}]"));
                }
            }
            (serde_json::Value::Object(d), serde_json::Value::Object(r)) => {
                for (k, x) in d {
                    // The grandchildren are left out of the docs: only what they show.
                    close(x, &r[k], &format!("{at}.{k}"));
                }
            }
            (d, r) => assert_eq!(d, r, "{at}"),
        }
    }
    close(&doc["samples"], &tree["samples"], "samples");
    close(&doc["color"], &tree["color"], "color");
}
