use thiserror::Error;

/// What kind of rule a scene broke; the server maps each to its HTTP status.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneErrorKind {
    /// Not JSON at all.
    Syntax,
    /// JSON, but not a valid scene: wrong type, unknown field, a rule of the contract.
    Invalid,
    /// Valid, but over a configured limit.
    Limit,
}

/// A scene error: the JSON path of the offending value and the rule it broke, e.g.
/// `objects[3].radius: must be a finite number > 0 (got -1)`.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("{}", if path.is_empty() { message.clone() } else { format!("{path}: {message}") })]
pub struct SceneError {
    pub kind: SceneErrorKind,
    pub path: String,
    pub message: String,
}

impl SceneError {
    pub fn invalid(path: impl Into<String>, message: impl Into<String>) -> Self {
        SceneError {
            kind: SceneErrorKind::Invalid,
            path: path.into(),
            message: message.into(),
        }
    }
    pub fn limit(path: impl Into<String>, message: impl Into<String>) -> Self {
        SceneError {
            kind: SceneErrorKind::Limit,
            path: path.into(),
            message: message.into(),
        }
    }
}
