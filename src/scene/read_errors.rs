//! serde's errors of reading a scene, as `SceneError`s at their JSON paths, in the user's
//! words.

use super::error::{SceneError, SceneErrorKind};

/// The message of a repeated key; `path_error` turns it into the key's path.
pub(crate) const DUPLICATE_KEY: &str = "duplicate key `";

pub(crate) fn syntax(e: &serde_json::Error) -> SceneError {
    SceneError {
        kind: SceneErrorKind::Syntax,
        path: String::new(),
        message: format!(
            "malformed JSON at line {} column {}: {}",
            e.line(),
            e.column(),
            strip_position(&e.to_string())
        ),
    }
}

fn strip_position(msg: &str) -> String {
    match msg.rfind(" at line ") {
        Some(i) => msg[..i].to_owned(),
        None => msg.to_owned(),
    }
}

/// Join a prefix and serde's path as `a.b[2].c`, and point unknown-field errors at the field.
pub(crate) fn path_error(
    prefix: &str,
    e: serde_path_to_error::Error<serde_json::Error>,
) -> SceneError {
    use serde_path_to_error::Segment;
    let inner = e.inner();
    let out_of_range = inner.to_string().starts_with("number out of range");
    if (inner.is_syntax() || inner.is_eof()) && !out_of_range {
        return syntax(inner);
    }
    let mut path = prefix.to_owned();
    for seg in e.path().iter() {
        match seg {
            Segment::Seq { index } => path.push_str(&format!("[{index}]")),
            Segment::Map { key } | Segment::Enum { variant: key } => push_key(&mut path, key),
            Segment::Unknown => push_key(&mut path, "?"),
        }
    }
    let message = strip_position(&inner.to_string());
    if out_of_range {
        return SceneError::invalid(
            path,
            "must be a finite number (got one beyond the f64 range)",
        );
    }
    if let Some(key) = message
        .strip_prefix(DUPLICATE_KEY)
        .and_then(|r| r.split('`').next())
    {
        push_key(&mut path, key);
        return SceneError::invalid(path, "appears more than once in its object");
    }
    if let Some(field) = message
        .strip_prefix("unknown field `")
        .and_then(|r| r.split('`').next())
    {
        // serde_path_to_error has usually recorded the key already.
        if path != field && !path.ends_with(&format!(".{field}")) {
            push_key(&mut path, field);
        }
        let expected = message
            .split_once(", expected ")
            .map(|(_, x)| format!(" (expected {x})"))
            .unwrap_or_default();
        return SceneError::invalid(path, format!("unknown field{expected}"));
    }
    if let Some(field) = message
        .strip_prefix("missing field `")
        .and_then(|r| r.split('`').next())
    {
        push_key(&mut path, field);
        return SceneError::invalid(path, "is required");
    }
    SceneError::invalid(path, message)
}

fn push_key(path: &mut String, key: &str) {
    let plain = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if plain {
        if !path.is_empty() {
            path.push('.');
        }
        path.push_str(key);
    } else {
        path.push_str(&format!("[{key:?}]"));
    }
}
