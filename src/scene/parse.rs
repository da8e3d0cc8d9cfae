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
pub fn parse(json: &str, bounds: &Bounds) -> Result<SceneDesc, Fault> {
    let v = strict::read(json, bounds, Root::Scene).map_err(Fault::alone)?;
    from_json(v)
}

/// A scene already parsed as JSON (by `strict::read_value`, as the trace endpoint's body is).
pub fn from_value(v: Value) -> Result<SceneDesc, Fault> {
    from_json(Json::from(v))
}

/// Why a scene did not read: its faults, and when they are all in entries of its `lights`
/// and `objects`, the scene with each bad entry stood in for, so that the rest can be
/// compiled and its faults told beside these.
#[derive(Debug)]
pub struct Fault {
    pub error: SceneError,
    pub rest: Option<Box<StoodIn>>,
}

/// A scene whose bad list entries are stood in for by plain ones in their places (each with
/// the bad one's name and material, so that references to it still resolve).
#[derive(Debug)]
pub struct StoodIn {
    pub desc: SceneDesc,
    /// The JSON paths of the entries stood in for (`objects[3]`): what is found there is
    /// the stand-in's, not the scene's.
    pub paths: Vec<String>,
}

impl Fault {
    fn alone(error: SceneError) -> Fault {
        Fault { error, rest: None }
    }
}

fn from_json(v: Json) -> Result<SceneDesc, Fault> {
    read_scene(v).map_err(|(errors, rest)| Fault {
        error: SceneError::gathered(errors).unwrap_or_else(unreachable_first),
        rest,
    })
}

type Faults = (Vec<SceneError>, Option<Box<StoodIn>>);

fn read_scene(mut v: Json) -> Result<SceneDesc, Faults> {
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
    let lights = lights.map(|l| typed_list(l, &LIGHTS));
    let objects = objects.map(|o| typed_list(o, &OBJECTS));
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
            return Err((errors, None));
        }
    };
    drop(v);
    // A list not taken above (absent, or read as another kind of array) is typed as read.
    let lights = lights.unwrap_or_else(|| {
        let items = std::mem::take(&mut raw.lights);
        typed_list(items, &LIGHTS)
    });
    let objects = objects.unwrap_or_else(|| {
        let items = std::mem::take(&mut raw.objects);
        typed_list(items, &OBJECTS)
    });
    match (lights, objects) {
        (Ok(lights), Ok(objects)) => Ok(from_raw(raw, lights, objects)),
        (l, o) => {
            let (l, o) = (ListFaults::of(l), ListFaults::of(o));
            let errors = l.errors.into_iter().chain(o.errors).collect();
            let rest = match (l.stood_in, o.stood_in) {
                (Some(lights), Some(objects)) => Some(Box::new(StoodIn {
                    desc: from_raw(raw, lights, objects),
                    paths: l.paths.into_iter().chain(o.paths).collect(),
                })),
                _ => None,
            };
            Err((errors, rest))
        }
    }
}

/// Never reached (`gathered` of a list with one error at least); an error all the same.
fn unreachable_first() -> SceneError {
    SceneError::invalid("", "the scene does not read")
}

fn list_errors<T>(list: &Option<Listed<T>>) -> impl Iterator<Item = SceneError> + '_ {
    list.iter()
        .filter_map(|r| r.as_ref().err())
        .flat_map(|f| f.errors.iter())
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

type Tagged<T> =
    fn(&str, &Json) -> Option<Result<T, serde_path_to_error::Error<serde_json::Error>>>;

/// How the entries of one tagged list are typed, and stood in for when one is bad.
struct Tagging<T> {
    list: &'static str,
    types: &'static [&'static str],
    from_tagged: Tagged<T>,
    /// A plain entry in place of a bad one, given its name and material.
    stand_in: fn(Option<&str>, Option<&str>) -> Option<T>,
}

const LIGHTS: Tagging<LightDesc> = Tagging {
    list: "lights",
    types: LightDesc::TYPES,
    from_tagged: |tag, rest| LightDesc::from_tagged(tag, rest),
    stand_in: |_, _| {
        serde_json::from_value(serde_json::json!({"type": "point", "position": [0, 0, 0]})).ok()
    },
};

const OBJECTS: Tagging<ObjectDesc> = Tagging {
    list: "objects",
    types: ObjectDesc::TYPES,
    from_tagged: |tag, rest| ObjectDesc::from_tagged(tag, rest),
    stand_in: |name, material| {
        let mut o = serde_json::json!({
            "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": material.unwrap_or("")
        });
        if let Some(name) = name {
            o["name"] = name.into();
        }
        serde_json::from_value(o).ok()
    },
};

/// The bad entries of a list: their faults, and the list with each stood in for (none if
/// the reading stopped at `MAX_ERRORS`).
#[derive(Debug)]
struct ListFaults<T> {
    errors: Vec<SceneError>,
    stood_in: Option<Vec<T>>,
    paths: Vec<String>,
}

impl<T> ListFaults<T> {
    /// A list read without fault has nothing stood in.
    fn of(listed: Listed<T>) -> ListFaults<T> {
        match listed {
            Ok(items) => ListFaults {
                errors: Vec::new(),
                stood_in: Some(items),
                paths: Vec::new(),
            },
            Err(f) => f,
        }
    }
}

type Listed<T> = Result<Vec<T>, ListFaults<T>>;

/// Each entry typed by its `type`; every bad entry's fault (up to `MAX_ERRORS`).
fn typed_list<T>(items: Vec<Json>, tagging: &Tagging<T>) -> Listed<T> {
    // Collected into a vector of the known length: grown by doubling, a list of large
    // descriptions was copied and its pages touched several times over.
    let mut out = Some(Vec::with_capacity(items.len()));
    let mut errors = Vec::new();
    let mut paths = Vec::new();
    for (i, v) in items.into_iter().enumerate() {
        if errors.len() >= MAX_ERRORS {
            out = None;
            break;
        }
        match typed_entry(v, i, tagging) {
            Ok(t) => {
                if let Some(o) = &mut out {
                    o.push(t);
                }
            }
            Err((e, stand_in)) => {
                errors.push(e);
                paths.push(format!("{}[{i}]", tagging.list));
                match (&mut out, stand_in) {
                    (Some(o), Some(t)) => o.push(t),
                    _ => out = None,
                }
            }
        }
    }
    match (errors.is_empty(), out) {
        (true, Some(items)) => Ok(items),
        (_, stood_in) => Err(ListFaults {
            errors,
            stood_in,
            paths,
        }),
    }
}

/// One entry typed by its tag; for a bad one, its fault and its stand-in.
fn typed_entry<T>(v: Json, i: usize, tagging: &Tagging<T>) -> Result<T, (SceneError, Option<T>)> {
    let Tagging {
        list,
        types,
        from_tagged,
        stand_in,
    } = *tagging;
    // The path is only spelled out for an error.
    let at = || format!("{list}[{i}]");
    let Json::Object(mut fields) = v else {
        let e = SceneError::invalid(at(), format!("must be an object (got {})", json_kind(&v)));
        return Err((e, stand_in(None, None)));
    };
    let text = |fields: &[(String, Json)], key: &str| {
        fields.iter().find_map(|(k, v)| match v {
            Json::String(s) if k == key => Some(s.clone()),
            _ => None,
        })
    };
    let stood_in = |fields: &[(String, Json)]| {
        let (name, material) = (text(fields, "name"), text(fields, "material"));
        stand_in(name.as_deref(), material.as_deref())
    };
    let tag = match fields
        .iter()
        .position(|(k, _)| k == "type")
        .map(|at| fields.remove(at).1)
    {
        Some(Json::String(s)) => s,
        Some(other) => {
            let e = SceneError::invalid(
                format!("{}.type", at()),
                format!("must be a string (got {})", json_kind(&other)),
            );
            return Err((e, stood_in(&fields)));
        }
        None => {
            let e = SceneError::invalid(
                format!("{}.type", at()),
                format!("is required: one of {}", types.join(", ")),
            );
            return Err((e, stood_in(&fields)));
        }
    };
    let rest = Json::Object(fields);
    let fields = match &rest {
        Json::Object(fields) => &fields[..],
        _ => &[],
    };
    match from_tagged(&tag, &rest) {
        Some(Ok(t)) => Ok(t),
        Some(Err(e)) => {
            let e = path_error(&at(), e);
            let transform = fields.iter().find(|(k, _)| k == "transform");
            let e = match transform {
                Some((_, t)) => explain_transform(t, &format!("{}.transform", at()), e),
                None => e,
            };
            Err((e, stood_in(fields)))
        }
        None => {
            let e = SceneError::invalid(
                format!("{}.type", at()),
                format!(
                    "unknown type {}: must be one of {}{}",
                    quoted(&tag),
                    types.join(", "),
                    near(&tag, types)
                        .map(|t| format!(" (did you mean {t:?}?)"))
                        .unwrap_or_default()
                ),
            );
            Err((e, stood_in(fields)))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Limits, SceneErrorKind};

    fn parse(json: &str) -> Result<SceneDesc, SceneError> {
        super::parse(json, &Bounds::of(&Limits::default())).map_err(|f| f.error)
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
