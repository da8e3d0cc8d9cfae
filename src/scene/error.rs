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
    /// The other faults found with this one (in the scene's order, at most `MAX_ERRORS` in
    /// all): a scene with several is told all of them at once.
    pub also: Vec<SceneError>,
}

/// The most faults one error reports.
pub const MAX_ERRORS: usize = 20;

impl SceneError {
    pub fn invalid(path: impl Into<String>, message: impl Into<String>) -> Self {
        SceneError {
            kind: SceneErrorKind::Invalid,
            path: path.into(),
            message: message.into(),
            also: Vec::new(),
        }
    }
    pub fn limit(path: impl Into<String>, message: impl Into<String>) -> Self {
        SceneError {
            kind: SceneErrorKind::Limit,
            path: path.into(),
            message: message.into(),
            also: Vec::new(),
        }
    }

    /// One error of several found (None when there are none): the first, with the rest (up
    /// to `MAX_ERRORS` in all) in `also`.
    pub fn gathered(errors: impl IntoIterator<Item = SceneError>) -> Option<SceneError> {
        let mut flat = errors.into_iter().flat_map(|mut e| {
            let also = std::mem::take(&mut e.also);
            std::iter::once(e).chain(also)
        });
        let mut first = flat.next()?;
        first.also = flat.take(MAX_ERRORS - 1).collect();
        Some(first)
    }

    /// This fault and the others found with it.
    pub fn all(&self) -> impl Iterator<Item = &SceneError> {
        std::iter::once(self).chain(self.also.iter())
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
