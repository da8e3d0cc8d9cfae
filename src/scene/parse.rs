//! JSON text → `SceneDesc`, with the JSON path of every error. Serde alone loses the path
//! inside internally tagged enums, so tagged lists (lights, objects) are read as raw JSON
//! first and each entry is typed by its `type` afterwards. The JSON itself is read strictly
//! (`strict`): no repeated keys, no arrays standing for objects.

use super::desc::{LightDesc, ObjectDesc, SceneDesc, SceneOf};
use super::error::SceneError;
use super::read_errors::path_error;
use super::strict::{self, Json, json_kind};
use serde_json::Value;

type RawScene = SceneOf<Json, Json>;

pub fn parse(json: &str) -> Result<SceneDesc, SceneError> {
    from_json(strict::read(json)?)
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
    let mut raw: RawScene = strict::typed(&v).map_err(|e| path_error("", e))?;
    drop(v);
    if let Some(lights) = lights {
        raw.lights = lights;
    }
    if let Some(objects) = objects {
        raw.objects = objects;
    }
    from_raw(raw)
}

fn from_raw(raw: RawScene) -> Result<SceneDesc, SceneError> {
    let lights = typed_list(
        raw.lights,
        "lights",
        LightDesc::TYPES,
        LightDesc::from_tagged,
    )?;
    let objects = typed_list(
        raw.objects,
        "objects",
        ObjectDesc::TYPES,
        ObjectDesc::from_tagged,
    )?;
    Ok(SceneOf {
        camera: raw.camera,
        render: raw.render,
        background: raw.background,
        ambient: raw.ambient,
        lights,
        materials: raw.materials,
        objects,
        instances: raw.instances,
    })
}

type Tagged<T> = fn(&str, Json) -> Option<Result<T, serde_path_to_error::Error<serde_json::Error>>>;

fn typed_list<T>(
    items: Vec<Json>,
    list: &str,
    types: &[&str],
    from_tagged: Tagged<T>,
) -> Result<Vec<T>, SceneError> {
    // Collected into a vector of the known length: grown by doubling, a list of large
    // descriptions was copied and its pages touched several times over.
    let mut out = Vec::with_capacity(items.len());
    for (i, v) in items.into_iter().enumerate() {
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
        match from_tagged(&tag, Json::Object(fields)) {
            Some(Ok(t)) => out.push(t),
            Some(Err(e)) => return Err(path_error(&at(), e)),
            None => {
                return Err(SceneError::invalid(
                    format!("{}.type", at()),
                    format!("unknown type {tag:?}: must be one of {}", types.join(", ")),
                ));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::SceneErrorKind;

    fn err(json: &str) -> SceneError {
        parse(json).unwrap_err()
    }

    const MIN: &str = r#""camera": {}, "objects": []"#;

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
