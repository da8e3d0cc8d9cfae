//! A scene as the tracer takes it: parsed, checked against the limits, compiled.

use super::counted::Bounds;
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
        Scene::from_desc(parse::from_value(v)?, limits)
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
    pub fn parse_within(json: &str, limits: &Limits) -> Result<SceneDesc, SceneError> {
        parse::parse(json, &Bounds::of(limits))
    }

    /// A scene inside a larger JSON body, into its description (see `parse`).
    pub fn parse_value(v: serde_json::Value) -> Result<SceneDesc, SceneError> {
        parse::from_value(v)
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
