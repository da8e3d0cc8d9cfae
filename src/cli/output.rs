//! Where the commands write, and how they read a scene file.

use super::CliError;
use crate::formats::load::{Overrides, load_file};
use crate::scene::{Scene, Warning};
use std::io::Write;
use std::path::Path;

/// The compiled scene of a file (mesh files beside it), `o` written in.
pub fn load_scene_with(path: &Path, o: &Overrides) -> Result<Scene, CliError> {
    load_file(path, o).map_err(|e| CliError::load(path, e))
}

pub fn load_scene(path: &Path) -> Result<Scene, CliError> {
    load_scene_with(path, &Overrides::default())
}

/// What the readers of scene file `file` skipped or did not use, one line each on stderr:
/// `scene.nff: warning: line 12: the polygon ... skipped`.
pub fn print_warnings(file: &Path, warnings: &[Warning]) {
    for w in warnings {
        eprintln!("{}: warning: {w}", file.display());
    }
}

/// `text` on standard output. A reader that went away (`raytree trace ... | head`) is a
/// `BrokenPipe` error, which `main` ends on quietly.
pub fn print(text: impl std::fmt::Display) -> Result<(), CliError> {
    let mut stdout = std::io::stdout().lock();
    write!(stdout, "{text}")
        .and_then(|()| stdout.flush())
        .map_err(stdout_error)
}

/// A failed write to standard output.
pub fn stdout_error(source: std::io::Error) -> CliError {
    CliError::Io {
        path: "standard output".into(),
        source,
    }
}

/// Where `render` writes: a file, or standard output for `-o -`.
pub fn write_output(out: &Path, bytes: &[u8]) -> Result<(), CliError> {
    if out == Path::new("-") {
        let mut stdout = std::io::stdout().lock();
        return stdout
            .write_all(bytes)
            .and_then(|()| stdout.flush())
            .map_err(stdout_error);
    }
    std::fs::write(out, bytes).map_err(|source| CliError::Io {
        path: out.display().to_string(),
        source,
    })
}

/// The scene file's text, with `o` written into it: a bad value is then refused like one in
/// the file, at its JSON path (`camera.width: ...`).
pub fn read_scene_text(path: &Path, o: &Overrides) -> Result<String, CliError> {
    let file = path.display().to_string();
    let text = scene_json(path)?;
    if o.width.is_none() && o.height.is_none() && o.samples.is_none() {
        return Ok(text);
    }
    let mut v = Scene::read_json(&text).map_err(|source| CliError::Scene {
        file: file.clone(),
        source,
    })?;
    let Some(top) = v.as_object_mut() else {
        return Ok(text);
    };
    let mut set = |section: &str, key: &str, value: u32| {
        let entry = top
            .entry(section)
            .or_insert_with(|| serde_json::Value::Object(Default::default()));
        if let Some(obj) = entry.as_object_mut() {
            obj.insert(key.to_owned(), value.into());
        }
    };
    if let Some(w) = o.width {
        set("camera", "width", w);
    }
    if let Some(h) = o.height {
        set("camera", "height", h);
    }
    if let Some(n) = o.samples {
        set("render", "samples", n);
    }
    Ok(v.to_string())
}

/// A scene file as scene v1 JSON text: JSON as it is, NFF (`.nff`) converted.
pub fn scene_json(path: &Path) -> Result<String, CliError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Io {
        path: file.clone(),
        source,
    })?;
    if !crate::formats::load::is_nff_file(path) {
        return Ok(text);
    }
    crate::formats::nff::read(&text)
        .map(|c| c.scene.to_string())
        .map_err(|e| CliError::Nff { file, source: e })
}
