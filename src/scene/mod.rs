//! Scene v1: the JSON description (`desc`), its parsing with JSON paths (`parse`), and its
//! compilation into the tracer's `World` (`compile`), where every rule is checked.

mod compile;
pub mod desc;
mod error;
mod features;
mod limits;
mod parse;

pub use compile::MAX_POLYHEDRON_PLANES;
pub use desc::SceneDesc;
pub use error::{SceneError, SceneErrorKind};
pub use limits::Limits;

use crate::render::World;

/// A validated, compiled scene.
#[derive(Clone, Debug)]
pub struct Scene {
    pub desc: SceneDesc,
    pub world: World,
}

impl Scene {
    /// Parse and compile with the library's default limits.
    pub fn from_json(json: &str) -> Result<Scene, SceneError> {
        Scene::from_json_with_limits(json, &Limits::default())
    }

    pub fn from_json_with_limits(json: &str, limits: &Limits) -> Result<Scene, SceneError> {
        Scene::from_desc(parse::parse(json)?, limits)
    }

    pub fn from_value(v: serde_json::Value, limits: &Limits) -> Result<Scene, SceneError> {
        Scene::from_desc(parse::from_value(v)?, limits)
    }

    pub fn from_desc(desc: SceneDesc, limits: &Limits) -> Result<Scene, SceneError> {
        let world = compile::compile(&desc, limits)?;
        Ok(Scene { desc, world })
    }
}
