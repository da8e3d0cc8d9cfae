//! JSON text → `SceneDesc`, with the JSON path of every error. Serde alone loses the path
//! inside internally tagged enums, so tagged lists (lights, objects) are read as raw JSON
//! first and each entry is typed by its `type` afterwards. The JSON itself is read strictly
//! (`strict`): no repeated keys, no arrays standing for objects.

use super::counted::{Bounds, Root};
use super::desc::{LightDesc, ObjectDesc, SceneDesc, SceneOf};
use super::error::{MAX_ERRORS, SceneError};
use super::read_errors::path_error;
use super::read_errors::{near, quoted};
use super::strict::{self, Json, json_kind};
use serde_json::Value;

type RawScene = SceneOf<Json, Json>;

/// Scene text → its description; its lists counted as they are read, refused past `bounds`.
pub fn parse(json: &str, bounds: &Bounds) -> Result<SceneDesc, SceneError> {
    from_json(strict::read(json, bounds, Root::Scene)?)
}

/// A scene already parsed as JSON (by `strict::read_value`, as the trace endpoint's body is).
pub fn from_value(v: Value) -> Result<SceneDesc, SceneError> {
    from_json(Json::from(v))
}

fn from_json(mut v: Json) -> Result<SceneDesc, SceneError> {
    // The two tagged lists are moved out, not copied through serde into the raw scene: typing
    // an array of `Json` as `Vec<Json>` cannot fail, so an empty array in their place leaves
    // every other error where it was.
    let mut take = |key: &str| match &mut v {
        Json::Object(fields) => match fields.iter_mut().find(|(k, _)| k == key) {
            Some((_, Json::Array(items))) => Some(std::mem::take(items)),
            _ => None,
        },
        _ => None,
    };
    let (lights, objects) = (take("lights"), take("objects"));
    let raw: Result<RawScene, _> = strict::typed(&v);
    let lights = lights.map(|l| typed_list(l, "lights", LightDesc::TYPES, LightDesc::from_tagged));
    let objects =
        objects.map(|o| typed_list(o, "objects", ObjectDesc::TYPES, ObjectDesc::from_tagged));
    let mut raw = match raw {
        Ok(raw) => raw,
        Err(e) => {
            // Every section's faults, each read on its own, in the order of the text.
            let first = explained(&v, path_error("", e));
            let mut errors = Vec::new();
            if let Json::Object(fields) = &v {
                for (key, value) in fields {
                    match key.as_str() {
                        "lights" => errors.extend(list_errors(&lights)),
                        "objects" => errors.extend(list_errors(&objects)),
                        _ => errors.extend(section_errors(key, value)),
                    }
                }
            }
            if errors.is_empty() {
                errors.push(first);
            }
            return Err(SceneError::gathered(errors).unwrap_or_else(unreachable_first));
        }
    };
    drop(v);
    // A list not taken above (absent, or read as another kind of array) is typed as read.
    let lights = lights.unwrap_or_else(|| {
        let items = std::mem::take(&mut raw.lights);
        typed_list(items, "lights", LightDesc::TYPES, LightDesc::from_tagged)
    });
    let objects = objects.unwrap_or_else(|| {
        let items = std::mem::take(&mut raw.objects);
        typed_list(items, "objects", ObjectDesc::TYPES, ObjectDesc::from_tagged)
    });
    match (lights, objects) {
        (Ok(lights), Ok(objects)) => Ok(from_raw(raw, lights, objects)),
        (l, o) => {
            let errors = l.err().into_iter().chain(o.err()).flatten();
            Err(SceneError::gathered(errors).unwrap_or_else(unreachable_first))
        }
    }
}

/// Never reached (`gathered` of a list with one error at least); an error all the same.
fn unreachable_first() -> SceneError {
    SceneError::invalid("", "the scene does not read")
}

fn list_errors<T>(
    list: &Option<Result<Vec<T>, Vec<SceneError>>>,
) -> impl Iterator<Item = SceneError> + '_ {
    list.iter()
        .filter_map(|r| r.as_ref().err())
        .flatten()
        .cloned()
}

/// The faults of one top-level section (`camera`, `render`, `materials`, ...), read in a
/// scene of its own; materials and instances entry by entry, so each bad one is named.
fn section_errors(key: &str, value: &Json) -> Vec<SceneError> {
    let probe = |key: &str, value: Json| {
        let mut fields = vec![(key.to_owned(), value)];
        for (k, empty) in [
            ("camera", Json::Object(Vec::new())),
            ("objects", Json::Array(Vec::new())),
        ] {
            if k != key {
                fields.push((k.to_owned(), empty));
            }
        }
        let probe = Json::Object(fields);
        strict::typed::<RawScene>(&probe)
            .err()
            .map(|e| explained(&probe, path_error("", e)))
    };
    match (key, value) {
        ("materials", Json::Object(entries)) => entries
            .iter()
            .filter_map(|(name, m)| probe(key, Json::Object(vec![(name.clone(), m.clone())])))
            .collect(),
        ("instances", Json::Array(items)) => items
            .iter()
            .enumerate()
            .filter_map(|(i, item)| {
                let mut e = probe(key, Json::Array(vec![item.clone()]))?;
                // Read alone it was entry 0.
                if let Some(rest) = e.path.strip_prefix("instances[0]") {
                    e.path = format!("instances[{i}]{rest}");
                }
                Some(e)
            })
            .collect(),
        _ => probe(key, value.clone()).into_iter().collect(),
    }
}

/// A transform's fault spelled out (serde only says that none of its shapes matched), where
/// `e` is about the transform in `scene`.
fn explained(scene: &Json, e: SceneError) -> SceneError {
    match super::transform_errors::at_path(scene, &e.path) {
        Some(t) if e.path.ends_with("transform") => {
            let at = e.path.clone();
            explain_transform(t, &at, e)
        }
        _ => e,
    }
}

/// `e` said of the transform `t` at path `at`, spelled out: which step, which key.
fn explain_transform(t: &Json, at: &str, e: SceneError) -> SceneError {
    if e.path != at || !e.message.starts_with("a transform") {
        return e;
    }
    match super::transform_errors::explain(t) {
        Some((rest, message)) => SceneError::invalid(format!("{at}{rest}"), message),
        None => e,
    }
}

fn from_raw(raw: RawScene, lights: Vec<LightDesc>, objects: Vec<ObjectDesc>) -> SceneDesc {
    SceneOf {
        camera: raw.camera,
        render: raw.render,
        background: raw.background,
        ambient: raw.ambient,
        lights,
        materials: raw.materials,
        objects,
        instances: raw.instances,
    }
}

type Tagged<T> = fn(&str, Json) -> Option<Result<T, serde_path_to_error::Error<serde_json::Error>>>;

/// Each entry typed by its `type`; every bad entry's fault (up to `MAX_ERRORS`).
fn typed_list<T>(
    items: Vec<Json>,
    list: &str,
    types: &[&str],
    from_tagged: Tagged<T>,
) -> Result<Vec<T>, Vec<SceneError>> {
    // Collected into a vector of the known length: grown by doubling, a list of large
    // descriptions was copied and its pages touched several times over.
    let mut out = Vec::with_capacity(items.len());
    let mut errors = Vec::new();
    for (i, v) in items.into_iter().enumerate() {
        if errors.len() >= MAX_ERRORS {
            break;
        }
        match typed_entry(v, i, list, types, from_tagged) {
            Ok(t) => out.push(t),
            Err(e) => errors.push(e),
        }
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(errors)
    }
}

fn typed_entry<T>(
    v: Json,
    i: usize,
    list: &str,
    types: &[&str],
    from_tagged: Tagged<T>,
) -> Result<T, SceneError> {
    {
        // The path is only spelled out for an error.
        let at = || format!("{list}[{i}]");
        let Json::Object(mut fields) = v else {
            return Err(SceneError::invalid(
                at(),
                format!("must be an object (got {})", json_kind(&v)),
            ));
        };
        let tag = match fields
            .iter()
            .position(|(k, _)| k == "type")
            .map(|at| fields.remove(at).1)
        {
            Some(Json::String(s)) => s,
            Some(other) => {
                return Err(SceneError::invalid(
                    format!("{}.type", at()),
                    format!("must be a string (got {})", json_kind(&other)),
                ));
            }
            None => {
                return Err(SceneError::invalid(
                    format!("{}.type", at()),
                    format!("is required: one of {}", types.join(", ")),
                ));
            }
        };
        // Only the transform is kept aside (small, unlike a mesh's arrays), to explain it.
        let transform = fields
            .iter()
            .find(|(k, _)| k == "transform")
            .map(|(_, t)| t.clone());
        match from_tagged(&tag, Json::Object(fields)) {
            Some(Ok(t)) => Ok(t),
            Some(Err(e)) => {
                let e = path_error(&at(), e);
                Err(match &transform {
                    Some(t) => explain_transform(t, &format!("{}.transform", at()), e),
                    None => e,
                })
            }
            None => Err(SceneError::invalid(
                format!("{}.type", at()),
                format!(
                    "unknown type {}: must be one of {}{}",
                    quoted(&tag),
                    types.join(", "),
                    near(&tag, types)
                        .map(|t| format!(" (did you mean {t:?}?)"))
                        .unwrap_or_default()
                ),
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Limits, SceneErrorKind};

    fn parse(json: &str) -> Result<SceneDesc, SceneError> {
        super::parse(json, &Bounds::of(&Limits::default()))
    }

    fn err(json: &str) -> SceneError {
        parse(json).unwrap_err()
    }

    const MIN: &str = r#""camera": {}, "objects": []"#;

    #[test]
    fn every_bad_entry_and_section_is_reported() {
        let e = err(r#"{"camera": {"zoom": 2}, "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": "big", "material": "m"},
            {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
            {"type": "spehre", "center": [0, 0, 0], "radius": 1, "material": "m"}]}"#);
        let paths: Vec<&str> = e.all().map(|f| f.path.as_str()).collect();
        assert_eq!(
            paths,
            ["camera.zoom", "objects[0].radius", "objects[2].type"],
            "{e:?}"
        );
        assert!(
            e.also[1].message.contains("did you mean \"sphere\""),
            "{e:?}"
        );
        assert!(!e.also[0].message.contains("f64"), "{e:?}");
    }

    #[test]
    fn unknown_field_names_its_path() {
        let e = err(r#"{"camera": {"zoom": 2}, "objects": []}"#);
        assert_eq!(e.path, "camera.zoom");
        assert!(e.message.starts_with("unknown field"), "{e}");
    }

    #[test]
    fn wrong_type_inside_an_object_names_the_field() {
        let e = err(&format!(r#"{{{MIN}, "materials": {{}}}}"#).replace(
            r#""objects": []"#,
            r#""objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}, {"type": "sphere", "center": [0,0,0], "radius": "wide", "material": "m"}]"#,
        ));
        assert_eq!(e.path, "objects[1].radius");
        assert!(e.message.contains("invalid type"), "{e}");
    }

    #[test]
    fn lists_moved_out_before_typing_keep_every_error_where_it_was() {
        let e = err(r#"{"camera": {}, "objects": 5}"#);
        assert_eq!(e.path, "objects");
        let e = err(r#"{"camera": {}, "lights": {"type": "point"}, "objects": []}"#);
        assert_eq!(e.path, "lights");
        let e = err(r#"{"camera": {"fov_y": "x"}, "objects": [{"type": "torus"}]}"#);
        assert_eq!(e.path, "camera.fov_y");
        let e = err(r#"{"camera": {}, "objects": [[1, 2, 3]]}"#);
        assert_eq!(e.path, "objects[0]");
        assert_eq!(err(r#"{"camera": {}}"#).path, "objects");
        let d = parse(r#"{"camera": {}, "objects": []}"#).unwrap();
        assert!(d.objects.is_empty() && d.lights.is_empty());
        let d = parse(
            r#"{"camera": {}, "lights": [{"type": "point", "position": [0, 1, 0]}],
                "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]}"#,
        )
        .unwrap();
        assert_eq!((d.lights.len(), d.objects.len()), (1, 1));
    }

    #[test]
    fn unknown_object_type_is_named() {
        let e = err(r#"{"camera": {}, "objects": [{"type": "torus", "material": "m"}]}"#);
        assert_eq!(e.path, "objects[0].type");
        assert!(e.message.contains("torus"));
    }

    #[test]
    fn omitted_fields_take_the_contract_s_shown_defaults() {
        let d = parse(
            r#"{"camera": {}, "render": {"adaptive": {}},
                "materials": {"m": {"texture": {"type": "checker"}}},
                "objects": [{"type": "polyhedron", "planes": [{"normal": [0, 1, 0]}], "material": "m"}]}"#,
        )
        .unwrap();
        let a = d.render.adaptive.unwrap();
        assert_eq!((a.threshold, a.max_samples), (0.05, 16));
        let t = d.materials["m"].texture.clone().unwrap();
        assert_eq!(
            (t.size, t.colors),
            (1.0, [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]])
        );
        let crate::scene::desc::ObjectDesc::Polyhedron(p) = &d.objects[0] else {
            panic!("{:?}", d.objects[0]);
        };
        assert_eq!(p.planes[0].offset, -1.0);
    }

    #[test]
    fn missing_field_is_named() {
        let e = err(
            r#"{"camera": {}, "objects": [{"type": "sphere", "center": [0,0,0], "material": "m"}]}"#,
        );
        assert_eq!(e.path, "objects[0].radius");
        assert_eq!(e.message, "is required");
    }

    #[test]
    fn wrong_vector_length_names_the_vector() {
        let e = err(r#"{"camera": {"eye": [0, 1]}, "objects": []}"#);
        assert_eq!(e.path, "camera.eye");
    }

    #[test]
    fn malformed_json_is_a_syntax_error_with_position() {
        let e = err("{broken");
        assert_eq!(e.kind, SceneErrorKind::Syntax);
        assert!(e.message.contains("line 1"), "{e}");
    }

    #[test]
    fn huge_numbers_are_refused() {
        let e = err(r#"{"camera": {"fov_y": 1e999}, "objects": []}"#);
        assert_eq!(e.path, "camera.fov_y");
    }

    #[test]
    fn material_names_with_spaces_are_quoted_in_paths() {
        let e = err(r#"{"camera": {}, "objects": [], "materials": {"my glass": {"ior": "x"}}}"#);
        assert_eq!(e.path, r#"materials["my glass"].ior"#);
    }

    #[test]
    fn ior_accepts_a_number_or_a_triple() {
        let s = parse(r#"{"camera": {}, "objects": [], "materials": {"a": {"ior": 1.3}, "b": {"ior": [1.5, 1.52, 1.54]}}}"#).unwrap();
        assert_eq!(
            s.materials["a"].ior,
            super::super::desc::IorDesc::Single(1.3)
        );
    }
}
