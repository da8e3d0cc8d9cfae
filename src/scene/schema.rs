//! The JSON Schema of scene v1: the shape comes from the serde types (`desc`), the bounds
//! from the rules the compiler applies (`rules`, and with a server's `Limits` its limits),
//! so that what the schema allows is what the compiler checks number by number. What a
//! schema cannot say — a material name that must exist, a mesh index below the vertex
//! count, a degenerate shape, width × height, the ray budget — the compiler still answers
//! with a 422 naming the path.

use super::Limits;
use super::compile::MAX_POLYHEDRON_PLANES;
use super::rules::{IOR_RANGE, MAX_MAGNITUDE, MAX_RADIANCE, MAX_RECURSIVE, MAX_SHININESS};
use serde_json::{Value, json};

/// The scene schema with every number's bounds; with `limits`, also the limits of a server
/// (largest image side, samples, depth, wavelengths, lights, objects, rays).
pub fn scene_schema(limits: Option<&Limits>) -> Value {
    let mut s = serde_json::to_value(schemars::schema_for!(super::SceneDesc)).unwrap_or_default();
    bound_numbers(&mut s);
    if let Some(l) = limits {
        bound_limits(&mut s, l);
    }
    name_variants(&mut s);
    s
}

/// Each member of a tagged union titled by what it is (`Sphere`, `PointLight`, `Cauchy`):
/// code generators name their classes by titles, not `ObjectDescType0`.
fn name_variants(s: &mut Value) {
    fn pascal(word: &str) -> String {
        word.split('_')
            .map(|w| {
                let mut c = w.chars();
                c.next()
                    .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                    .unwrap_or_default()
            })
            .collect()
    }
    for (def_name, suffix) in [
        ("ObjectDesc", ""),
        ("LightDesc", "Light"),
        ("SpectralIorDesc", ""),
    ] {
        let Some(variants) = def(s, def_name)
            .and_then(|d| d.get_mut("oneOf"))
            .and_then(Value::as_array_mut)
        else {
            continue;
        };
        for v in variants.iter_mut() {
            // Tagged by `type`, or (the spectral models) by their one required key.
            let tag = v
                .pointer("/properties/type/const")
                .and_then(Value::as_str)
                .or_else(|| v.pointer("/required/0").and_then(Value::as_str))
                .map(|t| pascal(t) + suffix);
            if let (Some(title), Some(o)) = (tag, v.as_object_mut()) {
                o.insert("title".into(), json!(title));
            }
        }
    }
}

/// A range on a number: inclusive, or exclusive below.
#[derive(Clone, Copy)]
enum Range {
    Closed(f64, f64),
    /// lo < v <= hi
    OpenBelow(f64, f64),
    /// lo < v < hi
    Open(f64, f64),
    /// lo <= v < hi
    OpenAbove(f64, f64),
}

const COORD: Range = Range::Closed(-MAX_MAGNITUDE, MAX_MAGNITUDE);
const SIZE: Range = Range::OpenBelow(0.0, MAX_MAGNITUDE);
const RADIANCE: Range = Range::Closed(0.0, MAX_RADIANCE);
const REFLECTANCE: Range = Range::Closed(0.0, 1.0);
const IOR: Range = Range::Closed(IOR_RANGE.0, IOR_RANGE.1);

fn apply(node: &mut Value, r: Range) {
    let (lo, hi, lo_key, hi_key) = match r {
        Range::Closed(lo, hi) => (lo, hi, "minimum", "maximum"),
        Range::OpenBelow(lo, hi) => (lo, hi, "exclusiveMinimum", "maximum"),
        Range::Open(lo, hi) => (lo, hi, "exclusiveMinimum", "exclusiveMaximum"),
        Range::OpenAbove(lo, hi) => (lo, hi, "minimum", "exclusiveMaximum"),
    };
    if let Some(o) = node.as_object_mut() {
        o.insert(lo_key.into(), json!(lo));
        o.insert(hi_key.into(), json!(hi));
    }
}

/// The node at `path` (object keys; `*` = the items of an array), if the schema has it.
fn at<'a>(node: &'a mut Value, path: &[&str]) -> Option<&'a mut Value> {
    let mut n = node;
    for key in path {
        n = if *key == "*" {
            n.get_mut("items")?
        } else {
            n.get_mut("properties")?.get_mut(*key)?
        };
    }
    Some(n)
}

fn set(node: &mut Value, path: &[&str], r: Range) {
    if let Some(n) = at(node, path) {
        apply(n, r);
    }
}

fn set_key(node: &mut Value, path: &[&str], key: &str, v: Value) {
    if let Some(o) = at(node, path).and_then(Value::as_object_mut) {
        o.insert(key.into(), v);
    }
}

fn def<'a>(s: &'a mut Value, name: &str) -> Option<&'a mut Value> {
    s.get_mut("$defs")?.get_mut(name)
}

/// The member of a `oneOf` of tagged objects whose `type` is `tag`.
fn variant<'a>(s: &'a mut Value, def_name: &str, tag: &str) -> Option<&'a mut Value> {
    def(s, def_name)?
        .get_mut("oneOf")?
        .as_array_mut()?
        .iter_mut()
        .find(|v| v.pointer("/properties/type/const").and_then(Value::as_str) == Some(tag))
}

/// A path of property names (`*`: an array's items).
type Path<'a> = &'a [&'a str];

/// The schema's bounds, written where each field is: long as the list of fields.
fn bound_numbers(s: &mut Value) {
    set(s, &["background", "*"], RADIANCE);
    set(s, &["ambient", "*"], RADIANCE);
    if let Some(c) = def(s, "CameraDesc") {
        for v in ["eye", "look_at", "up"] {
            set(c, &[v, "*"], COORD);
        }
        set(c, &["fov_y"], Range::Open(0.0, 180.0));
        set_key(c, &["width"], "minimum", json!(1));
        set_key(c, &["height"], "minimum", json!(1));
    }
    if let Some(r) = def(s, "RenderDesc") {
        set(r, &["min_weight"], Range::Closed(0.0, MAX_MAGNITUDE));
        for k in ["samples", "wavelengths", "max_rays"] {
            set_key(r, &[k], "minimum", json!(1));
        }
    }
    if let Some(a) = def(s, "AdaptiveDesc") {
        set(a, &["threshold"], SIZE);
        set_key(a, &["max_samples"], "minimum", json!(1));
    }
    if let Some(p) = variant(s, "LightDesc", "point") {
        set(p, &["position", "*"], COORD);
        set(p, &["color", "*"], RADIANCE);
    }
    if let Some(d) = variant(s, "LightDesc", "directional") {
        set(d, &["direction", "*"], COORD);
        set(d, &["color", "*"], RADIANCE);
        set(d, &["angular_radius"], Range::OpenAbove(0.0, 90.0));
    }
    if let Some(m) = def(s, "MaterialDesc") {
        set(m, &["color", "*"], REFLECTANCE);
        set(m, &["ambient"], RADIANCE);
        set(m, &["diffuse"], RADIANCE);
        set(m, &["specular"], Range::Closed(0.0, MAX_RECURSIVE));
        set(m, &["transmission"], Range::Closed(0.0, MAX_RECURSIVE));
        set(m, &["shininess"], Range::Closed(0.0, MAX_SHININESS));
    }
    if let Some(any) = def(s, "IorDesc")
        .and_then(|i| i.get_mut("anyOf"))
        .and_then(Value::as_array_mut)
    {
        for alt in any.iter_mut() {
            match alt.get("type").and_then(Value::as_str) {
                Some("number") => apply(alt, IOR),
                Some("array") => set(alt, &["*"], IOR),
                _ => {}
            }
        }
    }
    if let Some(alts) = def(s, "SpectralIorDesc")
        .and_then(|i| i.get_mut("oneOf"))
        .and_then(Value::as_array_mut)
    {
        for alt in alts.iter_mut() {
            set(
                alt,
                &["cauchy", "*"],
                Range::Closed(-MAX_RECURSIVE, MAX_RECURSIVE),
            );
        }
    }
    if let Some(sm) = def(s, "SellmeierDesc") {
        set(sm, &["b", "*"], Range::Closed(0.0, MAX_RECURSIVE));
        set(sm, &["c", "*"], Range::Closed(0.0, MAX_RADIANCE));
    }
    if let Some(t) = def(s, "TextureDesc") {
        set(t, &["size"], SIZE);
        set(t, &["colors", "*", "*"], REFLECTANCE);
    }
    if let Some(b) = def(s, "BoundsDesc") {
        set(b, &["min", "*"], COORD);
        set(b, &["max", "*"], COORD);
    }
    if let Some(h) = def(s, "HalfSpaceDesc") {
        set(h, &["normal", "*"], COORD);
        set(h, &["offset"], COORD);
    }
    let objects: [(&str, &[Path], &[Path]); 8] = [
        ("sphere", &[&["center", "*"]], &[&["radius"]]),
        ("plane", &[&["normal", "*"], &["offset"]], &[]),
        ("quadric", &[&["coefficients", "*"]], &[]),
        ("polyhedron", &[], &[]),
        ("box", &[&["min", "*"], &["max", "*"]], &[]),
        ("polygon", &[&["vertices", "*", "*"]], &[]),
        ("triangle", &[&["vertices", "*", "*"]], &[]),
        (
            "mesh",
            &[&["positions", "*", "*"], &["normals", "*", "*"]],
            &[],
        ),
    ];
    if let Some(m) = variant(s, "ObjectDesc", "mesh") {
        set(m, &["colors", "*", "*"], REFLECTANCE);
    }
    for (tag, coords, sizes) in objects {
        if let Some(o) = variant(s, "ObjectDesc", tag) {
            for p in coords {
                set(o, p, COORD);
            }
            for p in sizes {
                set(o, p, SIZE);
            }
        }
    }
    if let Some(p) = variant(s, "ObjectDesc", "polyhedron") {
        set_key(p, &["planes"], "minItems", json!(4));
        set_key(p, &["planes"], "maxItems", json!(MAX_POLYHEDRON_PLANES));
    }
    if let Some(p) = variant(s, "ObjectDesc", "polygon") {
        set_key(p, &["vertices"], "minItems", json!(3));
    }
}

fn bound_limits(s: &mut Value, l: &Limits) {
    if let Some(c) = def(s, "CameraDesc") {
        limit(c, "width", l.max_dimension);
        limit(c, "height", l.max_dimension);
    }
    if let Some(r) = def(s, "RenderDesc") {
        limit(r, "max_depth", l.max_depth);
        limit(r, "samples", l.max_samples);
        limit(r, "wavelengths", l.max_wavelengths);
        limit(r, "max_rays", l.max_rays);
    }
    if let Some(a) = def(s, "AdaptiveDesc") {
        limit(a, "max_samples", l.max_samples);
    }
    set_key(s, &["lights"], "maxItems", json!(l.max_lights));
    set_key(s, &["objects"], "maxItems", json!(l.max_objects));
}

/// Object schema `o`'s number property `key` bounded by a server limit. Where the contract's
/// default is past it (a 640-pixel width on a server of 256), a scene that leaves the field
/// out is refused there: the served schema says so, with no default and the field required.
fn limit(o: &mut Value, key: &str, max: impl Into<u64>) {
    let max: u64 = max.into();
    set_key(o, &[key], "maximum", json!(max));
    let past = o
        .pointer(&format!("/properties/{key}/default"))
        .and_then(Value::as_f64)
        .is_some_and(|d| d > max as f64);
    if !past {
        return;
    }
    if let Some(p) = o
        .pointer_mut(&format!("/properties/{key}"))
        .and_then(Value::as_object_mut)
    {
        let default = p.remove("default").unwrap_or_default();
        let said = p
            .get("description")
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_owned();
        let note =
            format!("Required here: the default, {default}, is past this server's limit of {max}.");
        let text = if said.is_empty() {
            note
        } else {
            format!("{said} {note}")
        };
        p.insert("description".into(), json!(text));
    }
    if let Some(o) = o.as_object_mut() {
        let required = o.entry("required").or_insert_with(|| json!([]));
        if let Some(r) = required.as_array_mut()
            && !r.iter().any(|k| k == key)
        {
            r.push(json!(key));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_default_past_a_lower_limit_is_dropped_and_the_field_required() {
        let limits = Limits {
            max_dimension: 256,
            max_samples: 4,
            ..Limits::default()
        };
        let s = scene_schema(Some(&limits));
        let cam = &s["$defs"]["CameraDesc"];
        assert_eq!(cam["properties"]["width"]["maximum"], json!(256));
        assert!(cam["properties"]["width"].get("default").is_none(), "{cam}");
        assert!(
            cam["required"]
                .as_array()
                .is_some_and(|r| r.contains(&json!("width")))
        );
        let adaptive = &s["$defs"]["AdaptiveDesc"];
        assert!(
            adaptive["properties"]["max_samples"]
                .get("default")
                .is_none()
        );
        // Defaults within the limits stay, and nothing more is required.
        let render = &s["$defs"]["RenderDesc"];
        assert_eq!(render["properties"]["samples"]["default"], json!(1));
        assert!(render.get("required").is_none(), "{render}");
        let full = scene_schema(Some(&Limits::default()));
        assert_eq!(
            full["$defs"]["CameraDesc"]["properties"]["width"]["default"],
            json!(640)
        );
    }

    #[test]
    fn bounds_reach_the_nested_numbers() {
        let s = scene_schema(Some(&Limits::default()));
        let p = |ptr: &str| s.pointer(ptr).cloned().unwrap_or(Value::Null);
        assert_eq!(
            p("/$defs/CameraDesc/properties/eye/items/maximum"),
            json!(1e100)
        );
        assert_eq!(
            p("/$defs/CameraDesc/properties/fov_y/exclusiveMaximum"),
            json!(180.0)
        );
        assert_eq!(
            p("/$defs/MaterialDesc/properties/specular/maximum"),
            json!(1000.0)
        );
        assert_eq!(p("/$defs/IorDesc/anyOf/0/minimum"), json!(0.01));
        let mesh = s["$defs"]["ObjectDesc"]["oneOf"]
            .as_array()
            .and_then(|a| {
                a.iter()
                    .find(|v| v["properties"]["type"]["const"] == "mesh")
            })
            .cloned()
            .unwrap_or_default();
        assert_eq!(
            mesh.pointer("/properties/positions/items/items/minimum"),
            Some(&json!(-1e100))
        );
        assert_eq!(
            p("/properties/objects/maxItems"),
            json!(Limits::default().max_objects)
        );
    }
}
