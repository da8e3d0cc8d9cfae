//! The committed JSON Schemas in api/ are generated from the serde types and must not go
//! stale; every example scene validates against the scene schema; the OpenAPI spec parses.
//! `UPDATE_SCHEMA=1 cargo test --release --test scene schema` rewrites the files.

use std::path::Path;

#[test]
fn committed_schemas_match_the_serde_types() {
    let update = std::env::var_os("UPDATE_SCHEMA").is_some();
    for (name, fresh) in raytree::schemas() {
        let path = Path::new("api").join(name);
        if update {
            std::fs::write(&path, &fresh).unwrap();
            continue;
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == fresh,
            "api/{name} is stale: run UPDATE_SCHEMA=1 cargo test --release --test scene schema"
        );
    }
}

fn scene_schema() -> jsonschema::Validator {
    let schema: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("api/scene.schema.json").unwrap()).unwrap();
    jsonschema::validator_for(&schema).expect("the scene schema is a valid JSON Schema")
}

#[test]
fn every_example_scene_validates_against_the_scene_schema() {
    let v = scene_schema();
    let mut n = 0;
    for e in std::fs::read_dir("scenes").unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "json") {
            let scene: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
            let errors: Vec<String> = v
                .iter_errors(&scene)
                .map(|e| format!("{} at {}", e, e.instance_path))
                .take(5)
                .collect();
            assert!(errors.is_empty(), "{}: {errors:?}", p.display());
            n += 1;
        }
    }
    assert!(n >= 5);
}

#[test]
fn the_scene_schema_refuses_what_the_parser_refuses() {
    let v = scene_schema();
    let bad = serde_json::json!({"camera": {"zoom": 2}, "objects": []});
    assert!(!v.is_valid(&bad));
    let bad = serde_json::json!({"camera": {}, "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}]});
    assert!(!v.is_valid(&bad), "material is required");
}

#[test]
fn the_openapi_spec_parses_and_names_every_endpoint() {
    let spec: serde_json::Value =
        serde_yaml_ng::from_str(&std::fs::read_to_string("api/openapi.yaml").unwrap()).unwrap();
    assert_eq!(spec["openapi"], "3.1.0");
    for p in [
        "/v1/renders",
        "/v1/renders/{id}",
        "/v1/renders/{id}/image",
        "/v1/renders/{id}/trace",
        "/v1/renders/{id}/events",
        "/v1/trace",
        "/healthz",
        "/metrics",
        "/openapi.json",
    ] {
        assert!(spec["paths"].get(p).is_some(), "{p} is documented");
    }
    for (name, _) in spec["components"]["schemas"].as_object().unwrap() {
        let mut doc = spec.clone();
        doc["$ref"] = serde_json::json!(format!("#/components/schemas/{name}"));
        jsonschema::validator_for(&doc)
            .unwrap_or_else(|e| panic!("components.schemas.{name}: {e}"));
    }
}

#[test]
fn api_openapi_json_is_the_document_a_server_with_keys_and_the_default_limits_serves() {
    let served: serde_json::Value =
        serde_json::from_str(&raytree::server::reference_openapi_document()).unwrap();
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("api/openapi.json").unwrap()).unwrap();
    assert!(
        served == file,
        "api/openapi.json is stale: run `cargo run --release -- openapi > api/openapi.json` \
         (then clients/python/generate.sh)"
    );
}
