//! The one place a scene arriving as text, as a parsed value or as a file becomes its
//! description: JSON read strictly (its errors at their JSON paths), NFF read into scene v1
//! with the line of each object kept (to name in its errors), a mesh's sources read (beside
//! the scene file, under the server's `--assets`, or from a request's uploads), and the
//! command line's `--width`, `--height` and `--samples` written in. The CLI, the HTTP routes
//! and the explorer's examples all come through here.

use super::assets::{Assets, read_sources};
use super::nff::{self, NffError, NffLines, NffScene};
use crate::scene::{Limits, Scene, SceneDesc, SceneError, Warning};
use std::path::Path;

/// How a scene arrives.
pub enum Source<'a> {
    /// Scene v1 JSON text.
    Json(&'a str),
    /// Scene v1 as a JSON value already parsed (the trace endpoint's `scene` field).
    Value(serde_json::Value),
    /// An NFF scene already read (a request body the extractor read off the async workers).
    Nff(Box<NffScene>),
    /// A file: NFF by its extension (`.nff`), scene v1 JSON otherwise.
    File(&'a Path),
}

/// What a render changes in the scene before it is checked (`--width`, ...): a bad value is
/// then refused like one in the file, at its JSON path (`camera.width: ...`).
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub samples: Option<u32>,
}

/// A scene's description, ready to compile.
#[derive(Debug)]
pub struct Loaded {
    pub desc: SceneDesc,
    /// For an NFF scene, the line of each object, light, fill colour and the viewpoint:
    /// errors name it.
    pub nff_lines: Option<NffLines>,
    /// What its readers skipped or did not use (the NFF reader, the mesh files').
    pub warnings: Vec<Warning>,
    /// A mesh source was read, a value overridden, or the scene was not JSON text: the text
    /// no longer says it all (a kept copy of the scene must be the description written out).
    pub read_in: bool,
}

#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{0}")]
    Nff(NffError),
    #[error("{0}")]
    Scene(SceneError),
}

impl From<SceneError> for LoadError {
    fn from(e: SceneError) -> Self {
        LoadError::Scene(e)
    }
}

/// The description of `source`, its mesh sources read from `assets` (at most the limits'
/// triangles), `overrides` written in. A scene error names its NFF line, where it has one.
pub fn load(
    source: Source<'_>,
    assets: &Assets,
    limits: &Limits,
    overrides: &Overrides,
) -> Result<Loaded, LoadError> {
    let mut warnings = Vec::new();
    let (mut desc, nff_lines, given) = match source {
        Source::Json(text) => (Scene::parse_within(text, limits)?, None, false),
        Source::Value(v) => (Scene::parse_value(v, limits)?, None, true),
        Source::Nff(nff) => {
            let NffScene {
                desc,
                lines,
                warnings: w,
            } = *nff;
            warnings = w;
            (desc, Some(lines), true)
        }
        Source::File(path) => {
            let text = std::fs::read_to_string(path).map_err(|source| LoadError::Io {
                path: path.display().to_string(),
                source,
            })?;
            if is_nff_file(path) {
                // Straight into its description (no JSON text in between: a large SPD scene
                // loads in a fraction of the time).
                let NffScene {
                    desc,
                    lines,
                    warnings: w,
                } = nff::read_scene(&text).map_err(LoadError::Nff)?;
                warnings = w;
                (desc, Some(lines), true)
            } else {
                (Scene::parse_within(&text, limits)?, None, false)
            }
        }
    };
    let explain = |e: SceneError| match &nff_lines {
        Some(lines) => nff::explain(e, lines),
        None => e,
    };
    let (read, mesh_warnings) = match read_sources(&mut desc, assets, limits.max_triangles) {
        Ok(r) => r,
        // A mesh source that could not be read (no `--assets`, a missing file) does not
        // hide the scene's other faults.
        Err(e) => {
            let e = crate::scene::told_with_the_rest(e, desc.clone(), &[], limits);
            return Err(explain(e).into());
        }
    };
    warnings.extend(mesh_warnings);
    let overridden =
        overrides.width.is_some() || overrides.height.is_some() || overrides.samples.is_some();
    if let Some(w) = overrides.width {
        desc.camera.width = w;
    }
    if let Some(h) = overrides.height {
        desc.camera.height = h;
    }
    if let Some(n) = overrides.samples {
        desc.render.samples = n;
    }
    Ok(Loaded {
        desc,
        nff_lines,
        warnings,
        read_in: read || given || overridden,
    })
}

impl Loaded {
    /// A scene error of this scene as the user should see it: at its NFF line too.
    pub fn explain(&self, e: SceneError) -> SceneError {
        match &self.nff_lines {
            Some(lines) => nff::explain(e, lines),
            None => e,
        }
    }

    /// The compiled scene, its errors explained, its warnings kept with it.
    pub fn compile(self, limits: &Limits) -> Result<Scene, SceneError> {
        let lines = self.nff_lines;
        let mut scene = Scene::from_desc(self.desc, limits).map_err(|e| match &lines {
            Some(lines) => nff::explain(e, lines),
            None => e,
        })?;
        scene.warnings = self.warnings;
        Ok(scene)
    }
}

/// Whether a file is NFF: by its extension.
pub fn is_nff_file(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("nff"))
}

/// A scene file read and compiled as the command line reads it: mesh files beside it, the
/// library's default limits.
pub fn load_file(path: &Path, overrides: &Overrides) -> Result<Scene, LoadError> {
    let limits = Limits::default();
    let loaded = load(
        Source::File(path),
        &Assets::beside(path),
        &limits,
        overrides,
    )?;
    Ok(loaded.compile(&limits)?)
}
