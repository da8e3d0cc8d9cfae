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

/// Something a scene's reader skipped or did not use, the scene rendering without it (a
/// degenerate NFF polygon, an OBJ's texture coordinates, an .mtl's texture map): returned
/// with the validation and the job, and printed by the command line.
#[derive(
    Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
pub struct Warning {
    /// The JSON path of what it concerns (`objects[3].file`); empty for the scene as a whole.
    pub path: String,
    /// The line (1-based) of the file it concerns (the NFF scene, an OBJ or .mtl file, a
    /// PLY header), where it has one.
    pub line: Option<usize>,
    pub message: String,
}

impl Warning {
    pub fn new(path: impl Into<String>, line: Option<usize>, message: impl Into<String>) -> Self {
        Warning {
            path: path.into(),
            line,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if !self.path.is_empty() {
            write!(f, "{}: ", self.path)?;
        }
        if let Some(line) = self.line {
            write!(f, "line {line}: ")?;
        }
        f.write_str(&self.message)
    }
}
