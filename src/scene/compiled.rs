//! A scene as the tracer takes it: parsed, checked against the limits, compiled.

use super::counted::Bounds;
use super::desc::{MeshDesc, ObjectDesc};
use super::parse::{Fault, StoodIn};
use super::{Limits, SceneDesc, SceneError, Warning, compile, parse, strict};
use crate::render::World;

/// A validated, compiled scene. The description it came from is not kept: a mesh's arrays
/// live once, in the world.
#[derive(Clone, Debug)]
pub struct Scene {
    pub world: World,
    /// What its readers skipped or did not use (`formats::load`); none for a description
    /// compiled as it is.
    pub warnings: Vec<Warning>,
}

impl Scene {
    /// Parse and compile with the library's default limits.
    pub fn from_json(json: &str) -> Result<Scene, SceneError> {
        Scene::from_json_with_limits(json, &Limits::default())
    }

    pub fn from_json_with_limits(json: &str, limits: &Limits) -> Result<Scene, SceneError> {
        Scene::from_desc(Scene::parse_within(json, limits)?, limits)
    }

    /// A scene inside a larger JSON body read with `read_json`.
    pub fn from_value(v: serde_json::Value, limits: &Limits) -> Result<Scene, SceneError> {
        Scene::from_desc(Scene::parse_value(v, limits)?, limits)
    }

    /// Read JSON text as scenes are read: a repeated key or a number beyond f64 is an error
    /// at its path. For bodies that carry a scene inside (`{"scene": ..., "pixel": ...}`).
    /// Its `scene`'s lists are counted as they are read, refused past `limits`.
    pub fn read_json(json: &str, limits: &Limits) -> Result<serde_json::Value, SceneError> {
        strict::read_value(json, &Bounds::of(limits))
    }

    /// Read scene JSON into its description (every error with its JSON path), unchecked:
    /// `from_desc` checks the rules and compiles. Apart, so that a caller can free the text
    /// before compiling.
    pub fn parse(json: &str) -> Result<SceneDesc, SceneError> {
        Scene::parse_within(json, &Limits::default())
    }

    /// `parse`, its lists counted as the text is read: one past `limits` (more instances than
    /// `max_objects`, say) stops the reading there, so that a body far past the limits never
    /// builds its whole tree.
    /// A scene whose faults are all in entries of its lights and objects is also compiled,
    /// each bad entry stood in for, and the faults of the rest are told with them.
    pub fn parse_within(json: &str, limits: &Limits) -> Result<SceneDesc, SceneError> {
        parse::parse(json, &Bounds::of(limits)).map_err(|f| with_the_rest(f, limits))
    }

    /// A scene inside a larger JSON body, into its description (see `parse`).
    pub fn parse_value(v: serde_json::Value, limits: &Limits) -> Result<SceneDesc, SceneError> {
        parse::from_value(v).map_err(|f| with_the_rest(f, limits))
    }

    /// Rough heap size of the compiled scene.
    pub fn approx_bytes(&self) -> usize {
        self.world.approx_bytes()
    }

    pub fn from_desc(desc: SceneDesc, limits: &Limits) -> Result<Scene, SceneError> {
        let world = compile::compile(&desc, limits)?;
        drop(desc);
        Ok(Scene {
            world,
            warnings: Vec::new(),
        })
    }
}

/// A scene's reading faults, with the compile faults of the rest of it where its bad entries
/// could be stood in for.
fn with_the_rest(fault: Fault, limits: &Limits) -> SceneError {
    match fault.rest {
        Some(rest) => {
            let StoodIn { desc, paths } = *rest;
            told_with_the_rest(fault.error, desc, &paths, limits)
        }
        None => fault.error,
    }
}

/// `first`, with the faults of the rest of `desc` beside it, so that the one does not hide
/// the others: `desc` compiled with each mesh still unread standing in as one triangle in
/// place (the paths stay right), and none of the faults at or under `stood_in` (entries that
/// are stand-ins, whose faults are not the scene's).
pub(crate) fn told_with_the_rest(
    first: SceneError,
    mut desc: SceneDesc,
    stood_in: &[String],
    limits: &Limits,
) -> SceneError {
    stand_in_unread_meshes(&mut desc);
    let under = |path: &str| {
        stood_in.iter().any(|p| {
            path.strip_prefix(p.as_str())
                .is_some_and(|rest| rest.is_empty() || rest.starts_with(['.', '[']))
        })
    };
    let rest = compile::compile(&desc, limits).err();
    let rest = rest.iter().flat_map(SceneError::all).filter(|e| !under(&e.path));
    let rest = rest.map(|e| SceneError {
        also: Vec::new(),
        ..e.clone()
    });
    SceneError::gathered(std::iter::once(first).chain(rest))
        .unwrap_or_else(|| SceneError::invalid("", "the scene does not read"))
}

/// Each mesh whose source is not read yet (a `file` or `obj`, read later beside the scene or
/// under `--assets`) stood in for by one triangle in place.
fn stand_in_unread_meshes(desc: &mut SceneDesc) {
    for o in desc.objects.iter_mut() {
        if let ObjectDesc::Mesh(m) = o
            && m.positions.is_empty()
            && (m.file.is_some() || m.obj.is_some())
        {
            let stand_in = MeshDesc::arrays(
                vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
                vec![[0, 1, 2]],
                &m.material,
            );
            *m = MeshDesc {
                name: m.name.take(),
                transform: m.transform.take(),
                ..stand_in
            };
        }
    }
}
