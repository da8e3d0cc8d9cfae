//! `/openapi.json`: `api/openapi.yaml` with the scene and ray-tree schemas inlined, the
//! scene's bounded by this server's limits, and the bearer scheme only on a server that asks
//! for API keys: a client (or a fuzzer) reads the server it will meet.

use crate::scene::Limits;
use serde_json::{Value, json};

/// The document as JSON text; `keys`: the server asks for API keys.
pub fn document(limits: &Limits, keys: bool) -> String {
    let mut spec: Value = match serde_yaml_ng::from_str(include_str!("../../api/openapi.yaml")) {
        Ok(v) => v,
        Err(e) => {
            return json!({"error": format!("api/openapi.yaml does not parse: {e}")}).to_string();
        }
    };
    let scene = crate::scene::schema::scene_schema(Some(limits));
    let tree =
        serde_json::to_value(schemars::schema_for!(crate::render::PixelTree)).unwrap_or_default();
    let job = job_schema();
    if let Some(schemas) = spec
        .pointer_mut("/components/schemas")
        .and_then(Value::as_object_mut)
    {
        for (name, schema) in [("Scene", scene), ("RayTree", tree), ("Job", job)] {
            let (top, defs) = hoisted(schema);
            schemas.insert(name.into(), top);
            // The generated definitions win over any of the same name in the file: they
            // are the types the server writes.
            schemas.extend(defs);
        }
    }
    // A pixel lies inside an image no side of which exceeds the limit.
    if let Some(params) = spec
        .pointer_mut("/paths/~1v1~1renders~1{id}~1trace/parameters")
        .and_then(Value::as_array_mut)
    {
        for p in params.iter_mut() {
            if matches!(p["name"].as_str(), Some("x" | "y")) {
                p["schema"]["maximum"] = json!(limits.max_dimension.saturating_sub(1));
            }
        }
    }
    if let Some(px) = spec.pointer_mut(
        "/paths/~1v1~1trace/post/requestBody/content/application~1json/schema/properties/pixel/items",
    ) {
        px["maximum"] = json!(limits.max_dimension.saturating_sub(1));
    }
    if !keys {
        without_keys(&mut spec);
    }
    spec.to_string()
}

/// A server without `--api-keys` asks for no credentials and never answers 401.
fn without_keys(spec: &mut Value) {
    if let Some(o) = spec.as_object_mut() {
        o.remove("security");
    }
    if let Some(c) = spec
        .pointer_mut("/components")
        .and_then(Value::as_object_mut)
    {
        c.remove("securitySchemes");
        if let Some(r) = c.get_mut("responses").and_then(Value::as_object_mut) {
            r.remove("Unauthorized");
        }
    }
    if let Some(paths) = spec.pointer_mut("/paths").and_then(Value::as_object_mut) {
        for op in paths.values_mut().filter_map(Value::as_object_mut) {
            for o in op.values_mut().filter_map(Value::as_object_mut) {
                o.remove("security");
                if let Some(r) = o.get_mut("responses").and_then(Value::as_object_mut) {
                    r.remove("401");
                }
            }
        }
    }
}

/// The job as the routes answer it: the `JobSnapshot` type, and the links beside it.
fn job_schema() -> Value {
    let mut job =
        serde_json::to_value(schemars::schema_for!(crate::jobs::JobSnapshot)).unwrap_or_default();
    let link = json!({"type": "string"});
    job["properties"]["links"] = json!({
        "type": "object",
        "description": "Where to find the job, its image, a pixel's ray tree (fill in x and y) and its events.",
        "required": ["self", "image", "trace", "events"],
        "properties": {"self": link, "image": link, "trace": link, "events": link},
    });
    if let Some(req) = job["required"].as_array_mut() {
        req.push(json!("links"));
    }
    job
}

/// A standalone schema made a component: its `$defs` become components of their own (code
/// generators look for named schemas there, not inside another) and its references point
/// there.
fn hoisted(mut schema: Value) -> (Value, serde_json::Map<String, Value>) {
    let mut defs = serde_json::Map::new();
    if let Some(o) = schema.as_object_mut() {
        o.remove("$schema");
        if let Some(Value::Object(d)) = o.remove("$defs") {
            defs = d;
        }
    }
    let prefix = "#/components/schemas/";
    rewrite_refs(&mut schema, prefix);
    for v in defs.values_mut() {
        rewrite_refs(v, prefix);
    }
    (schema, defs)
}

fn rewrite_refs(v: &mut Value, prefix: &str) {
    match v {
        Value::Object(o) => {
            for (k, x) in o.iter_mut() {
                if k == "$ref"
                    && let Some(r) = x.as_str().and_then(|r| r.strip_prefix("#/$defs/"))
                {
                    *x = Value::String(format!("{prefix}{r}"));
                } else {
                    rewrite_refs(x, prefix);
                }
            }
        }
        Value::Array(a) => a.iter_mut().for_each(|x| rewrite_refs(x, prefix)),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_served_document_inlines_the_schemas_and_every_reference_resolves() {
        let limits = Limits {
            max_dimension: 1000,
            ..Limits::default()
        };
        let doc: Value = serde_json::from_str(&document(&limits, true)).unwrap();
        assert_eq!(
            doc.pointer("/components/schemas/CameraDesc/properties/width/maximum"),
            Some(&json!(1000))
        );
        fn refs(v: &Value, out: &mut Vec<String>) {
            match v {
                Value::Object(o) => {
                    for (k, x) in o {
                        match (k.as_str(), x.as_str()) {
                            ("$ref", Some(r)) => out.push(r.to_owned()),
                            _ => refs(x, out),
                        }
                    }
                }
                Value::Array(a) => a.iter().for_each(|x| refs(x, out)),
                _ => {}
            }
        }
        let mut all = Vec::new();
        refs(&doc, &mut all);
        assert!(all.len() > 20);
        for r in all {
            let ptr = r
                .strip_prefix('#')
                .unwrap_or_else(|| panic!("external ref {r}"));
            assert!(doc.pointer(ptr).is_some(), "{r} does not resolve");
        }
    }
}
