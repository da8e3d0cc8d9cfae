//! What is wrong with a transform that reads as none of its shapes. serde's untagged enums
//! only say that nothing matched; this names the step, the key and the near miss.

use super::read_errors::near;
use super::strict::{Json, json_kind};

/// The value at `path` (`instances[0].transform`, `objects[2].transform`) in `scene`.
pub(super) fn at_path<'a>(scene: &'a Json, path: &str) -> Option<&'a Json> {
    let mut v = scene;
    for part in path.split('.') {
        let (key, indices) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !key.is_empty() {
            let Json::Object(fields) = v else { return None };
            v = &fields.iter().find(|(k, _)| k == key)?.1;
        }
        for index in indices.split('[').skip(1) {
            let i: usize = index.strip_suffix(']')?.parse().ok()?;
            let Json::Array(items) = v else { return None };
            v = items.get(i)?;
        }
    }
    Some(v)
}

const STEP_KEYS: [&str; 4] = ["scale", "rotate", "translate", "matrix"];
const ROTATE_KEYS: [&str; 2] = ["axis", "degrees"];

/// The fault in transform `t`: the path below it (`[1].sclae`) and what is wrong. None when
/// nothing more precise than serde's message can be said.
pub(super) fn explain(t: &Json) -> Option<(String, String)> {
    match t {
        Json::Array(steps) => steps.iter().enumerate().find_map(|(i, s)| {
            let (rest, message) = step(s)?;
            Some((format!("[{i}]{rest}"), message))
        }),
        Json::Object(_) => step(t),
        other => Some((
            String::new(),
            format!(
                "must be a transform ({{\"scale\", \"rotate\", \"translate\"}} or \
                 {{\"matrix\"}}) or a list of them (got {})",
                json_kind(other)
            ),
        )),
    }
}

fn unknown(key: &str, expected: &[&str]) -> String {
    let list = expected.join(", ");
    match near(key, expected) {
        Some(m) => format!("unknown field (expected one of {list}; did you mean {m:?}?)"),
        None => format!("unknown field (expected one of {list})"),
    }
}

fn numbers(v: &Json, n: usize) -> bool {
    matches!(v, Json::Array(a) if a.len() == n && a.iter().all(|x| matches!(x, Json::Number(_))))
}

/// What is wrong with one transform step, if anything, and where: one check after another
/// in the order a reader fixes them (not an object, an unknown key, each key's value).
fn step(s: &Json) -> Option<(String, String)> {
    let Json::Object(fields) = s else {
        return Some((
            String::new(),
            format!(
                "a transform step must be an object ({{\"scale\", \"rotate\", \"translate\"}} or \
                 {{\"matrix\"}}) (got {})",
                json_kind(s)
            ),
        ));
    };
    if let Some((k, _)) = fields
        .iter()
        .find(|(k, _)| !STEP_KEYS.contains(&k.as_str()))
    {
        return Some((format!(".{k}"), unknown(k, &STEP_KEYS)));
    }
    let has = |k: &str| fields.iter().find(|(f, _)| f == k).map(|(_, v)| v);
    if let Some(m) = has("matrix") {
        if fields.len() > 1 {
            return Some((
                ".matrix".into(),
                "a matrix step stands alone: scale, rotate and translate go in a step of \
                 their own"
                    .into(),
            ));
        }
        let rows_ok =
            matches!(m, Json::Array(rows) if rows.len() == 4 && rows.iter().all(|r| numbers(r, 4)));
        if !rows_ok {
            return Some((
                ".matrix".into(),
                format!("must be 4 rows of 4 numbers (got {})", json_kind(m)),
            ));
        }
        return None;
    }
    if let Some(r) = has("rotate") {
        let shape = "must be {\"axis\": [x, y, z], \"degrees\": angle}";
        let Json::Object(rf) = r else {
            return Some((".rotate".into(), format!("{shape} (got {})", json_kind(r))));
        };
        if let Some((k, _)) = rf.iter().find(|(k, _)| !ROTATE_KEYS.contains(&k.as_str())) {
            let hint = if matches!(k.as_str(), "angle" | "deg" | "degree" | "radians") {
                " (expected axis, degrees; the angle is \"degrees\")".to_owned()
            } else {
                format!(
                    " {}",
                    unknown(k, &ROTATE_KEYS).trim_start_matches("unknown field ")
                )
            };
            return Some((format!(".rotate.{k}"), format!("unknown field{hint}")));
        }
        for k in ROTATE_KEYS {
            if !rf.iter().any(|(f, _)| f == k) {
                return Some((format!(".rotate.{k}"), "is required".into()));
            }
        }
        if let Some((_, a)) = rf.iter().find(|(k, _)| k == "axis")
            && !numbers(a, 3)
        {
            return Some((
                ".rotate.axis".into(),
                "must be an array of 3 numbers".into(),
            ));
        }
        if let Some((_, d)) = rf.iter().find(|(k, _)| k == "degrees")
            && !matches!(d, Json::Number(_))
        {
            return Some((
                ".rotate.degrees".into(),
                format!("must be a number (got {})", json_kind(d)),
            ));
        }
    }
    if let Some(sc) = has("scale")
        && !(matches!(sc, Json::Number(_)) || numbers(sc, 3))
    {
        return Some((
            ".scale".into(),
            format!(
                "must be a number or an array of 3 numbers (got {})",
                json_kind(sc)
            ),
        ));
    }
    if let Some(t) = has("translate")
        && !numbers(t, 3)
    {
        return Some((
            ".translate".into(),
            format!("must be an array of 3 numbers (got {})", json_kind(t)),
        ));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn why(json: &str) -> Option<(String, String)> {
        let v: serde_json::Value = serde_json::from_str(json).unwrap();
        explain(&Json::from(v))
    }

    #[test]
    fn a_typo_names_the_step_the_key_and_the_near_match() {
        let (at, m) = why(r#"[{"translate": [0, 1, 0]}, {"sclae": 2}]"#).unwrap();
        assert_eq!(at, "[1].sclae");
        assert!(m.contains("did you mean \"scale\""), "{m}");
        let (at, m) = why(r#"{"rotate": {"axis": [0, 1, 0], "angle": 45}}"#).unwrap();
        assert_eq!(at, ".rotate.angle");
        assert!(m.contains("\"degrees\""), "{m}");
        let (at, m) = why(r#"{"rotate": 45}"#).unwrap();
        assert_eq!(at, ".rotate");
        assert!(m.contains("\"axis\"") && m.contains("a number"), "{m}");
        assert_eq!(why(r#"{"scale": 2, "translate": [1, 2, 3]}"#), None);
    }
}
