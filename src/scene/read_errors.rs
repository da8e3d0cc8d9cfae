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
        also: Vec::new(),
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
        let expected = message.split_once(", expected ").map(|(_, x)| x);
        let names: Vec<&str> = expected
            .map(|x| x.split('`').skip(1).step_by(2).collect())
            .unwrap_or_default();
        let hint = match (expected, near(field, &names)) {
            (Some(x), Some(m)) => format!(" (expected {x}; did you mean {m:?}?)"),
            (Some(x), None) => format!(" (expected {x})"),
            (None, _) => String::new(),
        };
        return SceneError::invalid(path, format!("unknown field{hint}"));
    }
    if let Some(field) = message
        .strip_prefix("missing field `")
        .and_then(|r| r.split('`').next())
    {
        push_key(&mut path, field);
        return SceneError::invalid(path, "is required");
    }
    SceneError::invalid(path, in_words(&message))
}

/// serde's message with Rust's type names in the user's words: `expected f64` is "expected a
/// number", `a sequence` "an array".
fn in_words(message: &str) -> String {
    let mut out = message.to_owned();
    for (rust, words) in [
        ("expected f64", "expected a number"),
        ("expected f32", "expected a number"),
        ("expected u64", "expected a whole number >= 0"),
        ("expected u32", "expected a whole number >= 0"),
        ("expected usize", "expected a whole number >= 0"),
        ("expected i64", "expected a whole number"),
        ("expected a sequence", "expected an array"),
        ("expected a map", "expected an object"),
        ("invalid type: sequence", "invalid type: an array"),
        ("invalid type: map", "invalid type: an object"),
        ("invalid type: floating point", "invalid type: the number"),
        ("invalid type: integer", "invalid type: the number"),
    ] {
        out = out.replace(rust, words);
    }
    // `expected struct CameraDesc` and the like.
    while let Some(i) = out.find("expected struct ") {
        let end = out[i + 16..]
            .find(|c: char| !c.is_alphanumeric())
            .map_or(out.len(), |e| i + 16 + e);
        out.replace_range(i..end, "expected an object");
    }
    out
}

/// The one of `names` that `word` is most likely a typo of: at most two edits away (one for
/// short words), or None.
pub(crate) fn near<'a>(word: &str, names: &[&'a str]) -> Option<&'a str> {
    let limit = if word.chars().count() <= 4 { 1 } else { 2 };
    names
        .iter()
        .map(|n| (edits(word, n), *n))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, n)| n)
}

/// Edits from `a` to `b` (a swap of two neighbours counts as one); past any limit `near`
/// uses for words of very different lengths, or long ones, without comparing them.
fn edits(a: &str, b: &str) -> usize {
    let (la, lb) = (a.chars().count(), b.chars().count());
    if la.abs_diff(lb) > 2 || la > 64 {
        return usize::MAX;
    }
    strsim::osa_distance(a, b)
}

/// A name from a scene or a request, quoted for a message: cut to 64 characters.
pub(crate) fn quoted(name: &str) -> String {
    match name.char_indices().nth(64) {
        None => format!("{name:?}"),
        Some((at, _)) => format!("{:?}… ({} bytes)", &name[..at], name.len()),
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_matches_are_typos_not_guesses() {
        assert_eq!(
            near("sclae", &["scale", "rotate", "translate"]),
            Some("scale")
        );
        assert_eq!(near("colour", &["color", "diffuse"]), Some("color"));
        assert_eq!(near("zoom", &["fov_y", "eye"]), None);
        assert_eq!(
            in_words("invalid type: string \"a\", expected f64"),
            "invalid type: string \"a\", expected a number"
        );
        assert_eq!(
            in_words("invalid type: map, expected struct CameraDesc"),
            "invalid type: an object, expected an object"
        );
    }
}
