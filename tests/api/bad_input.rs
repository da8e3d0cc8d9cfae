use crate::helpers::*;
use serde_json::json;
use std::time::Duration;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn invalid_scene_returns_422_with_json_path() {
    let app = spawn_app().await;
    let mut s = scene(8, 6);
    s["objects"][2]["radius"] = json!(-1);
    let (status, err) = error_of(app.post_scene(&s).await).await;
    assert_eq!(status, 422);
    assert_eq!(err["code"], "invalid_scene");
    assert_eq!(err["path"], "objects[2].radius");
    assert_eq!(
        err["message"],
        "objects[2].radius: must be a finite number > 0 (got -1)"
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn each_class_of_bad_scene_gets_its_path() {
    let app = spawn_app().await;
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|s| s["objects"][1]["radius"] = json!("wide")),
            "objects[1].radius",
        ),
        (Box::new(|s| s["camera"]["zoom"] = json!(2)), "camera.zoom"),
        (
            Box::new(|s| s["camera"]["up"] = json!([0, 0, 0])),
            "camera.up",
        ),
        (
            Box::new(|s| s["objects"][0]["material"] = json!("nope")),
            "objects[0].material",
        ),
        (
            Box::new(|s| s["objects"][0]["type"] = json!("torus")),
            "objects[0].type",
        ),
        (
            Box::new(|s| s["lights"][0]["position"] = json!([1, 2])),
            "lights[0].position",
        ),
        (
            Box::new(|s| s["materials"]["glass"]["ior"] = json!(-1)),
            "materials.glass.ior",
        ),
        (
            Box::new(
                |s| s["objects"] = json!([{"type": "mesh", "positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,7]], "material": "glass"}]),
            ),
            "objects[0].triangles[0][2]",
        ),
    ];
    for (edit, path) in cases {
        let mut s = scene(8, 6);
        edit(&mut s);
        let (status, err) = error_of(app.post_scene(&s).await).await;
        assert_eq!(status, 422, "{path}: {err}");
        assert_eq!(err["path"], path, "{err}");
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn malformed_json_is_400_and_a_non_json_body_is_415() {
    let app = spawn_app().await;
    // Both endpoints that take a JSON body.
    for (path, body) in [("/v1/renders", "{broken"), ("/v1/trace", "{\"scene\": ")] {
        let r = app
            .client
            .post(app.url(path))
            .header("content-type", "application/json")
            .body(body)
            .send()
            .await
            .unwrap();
        let (status, err) = error_of(r).await;
        assert_eq!(
            (status, err["code"].as_str()),
            (400, Some("malformed_json")),
            "{path}: {err}"
        );
    }
    let r = app
        .client
        .post(app.url("/v1/renders"))
        .header("content-type", "application/xml")
        .body("<scene/>")
        .send()
        .await
        .unwrap();
    let (status, _) = error_of(r).await;
    assert_eq!(status, 415);
    // text/plain is NFF: "hello" does not read as one.
    let r = app
        .client
        .post(app.url("/v1/renders"))
        .header("content-type", "text/plain")
        .body("hello")
        .send()
        .await
        .unwrap();
    let (status, err) = error_of(r).await;
    assert_eq!(
        (status, err["code"].as_str()),
        (400, Some("malformed_nff")),
        "{err}"
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn unknown_and_expired_jobs_are_404_and_410() {
    let app = spawn_with(raytree::server::ServerConfig {
        result_ttl_secs: 0.2,
        ..config()
    })
    .await;
    let (status, err) = error_of(
        app.client
            .get(app.url("/v1/renders/00000000-0000-0000-0000-000000000000"))
            .send()
            .await
            .unwrap(),
    )
    .await;
    assert_eq!((status, err["code"].as_str()), (404, Some("not_found")));
    let (status, _) = error_of(
        app.client
            .get(app.url("/v1/renders/not-a-uuid/image"))
            .send()
            .await
            .unwrap(),
    )
    .await;
    assert_eq!(status, 404);
    let (status, _) = error_of(app.client.get(app.url("/v1/nothing")).send().await.unwrap()).await;
    assert_eq!(status, 404);
    let id = app.submit(&scene(8, 6)).await;
    app.wait_for_job(&id, Duration::from_secs(10)).await;
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let (status, err) = error_of(
        app.client
            .get(app.url(&format!("/v1/renders/{id}/image")))
            .send()
            .await
            .unwrap(),
    )
    .await;
    assert_eq!((status, err["code"].as_str()), (410, Some("expired")));
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_trace_requests_name_what_is_wrong() {
    let app = spawn_app().await;
    let id = app.submit(&scene(8, 6)).await;
    let cases = [
        (format!("/v1/renders/{id}/trace?x=8&y=0"), 422, "x"),
        (format!("/v1/renders/{id}/trace?x=0&y=6"), 422, "y"),
        (format!("/v1/renders/{id}/trace?y=0"), 400, "x"),
        (format!("/v1/renders/{id}/trace?x=-1&y=0"), 400, "x"),
    ];
    for (url, want, path) in cases {
        let (status, err) = error_of(app.client.get(app.url(&url)).send().await.unwrap()).await;
        assert_eq!(
            (status, err["path"].as_str()),
            (want, Some(path)),
            "{url}: {err}"
        );
    }
    let post = |body: serde_json::Value| app.client.post(app.url("/v1/trace")).json(&body).send();
    let (status, err) = error_of(
        post(json!({"scene": scene(8, 6), "pixel": [9, 0]}))
            .await
            .unwrap(),
    )
    .await;
    assert_eq!((status, err["path"].as_str()), (422, Some("pixel[0]")));
    let (status, err) = error_of(
        post(json!({"scene": scene(8, 6), "pixel": [1]}))
            .await
            .unwrap(),
    )
    .await;
    assert_eq!((status, err["path"].as_str()), (422, Some("pixel")));
    let (status, err) = error_of(post(json!({"scene": scene(8, 6)})).await.unwrap()).await;
    assert_eq!((status, err["path"].as_str()), (422, Some("pixel")));
    let mut bad = scene(8, 6);
    bad["objects"][1]["radius"] = json!(0);
    let (status, err) = error_of(post(json!({"scene": bad, "pixel": [1, 1]})).await.unwrap()).await;
    assert_eq!(
        (status, err["path"].as_str()),
        (422, Some("scene.objects[1].radius"))
    );
    let (status, err) = error_of(
        post(json!({"scene": scene(8, 6), "pixel": [1, 1], "extra": 1}))
            .await
            .unwrap(),
    )
    .await;
    assert_eq!((status, err["path"].as_str()), (422, Some("extra")));
    app.stop().await;
}

/// POST raw text as JSON to `path`.
async fn post_text(app: &TestApp, path: &str, body: &str) -> (u16, serde_json::Value) {
    let r = app
        .client
        .post(app.url(path))
        .header("content-type", "application/json")
        .body(body.to_owned())
        .send()
        .await
        .unwrap();
    error_of(r).await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn repeated_keys_arrays_for_objects_and_huge_numbers_are_422_at_their_path() {
    let app = spawn_app().await;
    let base = scene(8, 6).to_string();
    let sphere = r#"{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "glass"}"#;
    let with_object = |o: &str| base.replacen(r#""objects":["#, &format!(r#""objects":[{o},"#), 1);
    assert!(
        with_object(sphere).contains(sphere),
        "the scene's text changed shape"
    );
    let cases = [
        (
            with_object(&sphere.replace(r#""radius": 1"#, r#""radius": -1, "radius": 1"#)),
            "objects[0].radius",
            "more than once",
        ),
        (
            with_object(&sphere.replace(
                r#""type": "sphere""#,
                r#""type": "sphere", "type": "plane""#,
            )),
            "objects[0].type",
            "more than once",
        ),
        (
            with_object(&sphere.replace(r#""radius": 1"#, r#""radius": 1e400"#)),
            "objects[0].radius",
            "finite",
        ),
        (
            base.replacen(
                r#""camera":{"#,
                r#""camera":[[0,0,5],[0,0,0],[0,1,0],45,8,6],"unused":{"#,
                1,
            ),
            "camera",
            "must be an object",
        ),
        (
            base.replacen(r#""render":{"#, r#""render":null,"unused":{"#, 1),
            "render",
            "must be an object",
        ),
    ];
    for (body, path, words) in cases {
        let (status, err) = post_text(&app, "/v1/renders", &body).await;
        assert_eq!((status, err["path"].as_str()), (422, Some(path)), "{err}");
        assert!(err["message"].as_str().unwrap().contains(words), "{err}");
        // The trace endpoint reads its body the same way; paths start at its "scene".
        let (status, err) = post_text(
            &app,
            "/v1/trace",
            &format!(r#"{{"scene": {body}, "pixel": [0, 0]}}"#),
        )
        .await;
        let scene_path = format!("scene.{path}");
        assert_eq!(
            (status, err["path"].as_str()),
            (422, Some(&*scene_path)),
            "{err}"
        );
    }
    let (status, err) = post_text(&app, "/v1/renders", "[1, 2]").await;
    assert_eq!((status, err["path"].as_str()), (422, Some("")), "{err}");
    let (status, err) = post_text(&app, "/v1/renders", "{broken").await;
    assert_eq!(status, 400);
    assert!(
        err["path"].is_null(),
        "no path for text that is not JSON: {err}"
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_wrong_method_is_405_in_the_error_shape_with_allow() {
    let app = spawn_app().await;
    for (method, path) in [
        (reqwest::Method::GET, "/v1/renders"),
        (
            reqwest::Method::PUT,
            "/v1/renders/00000000-0000-4000-8000-000000000000",
        ),
        (reqwest::Method::GET, "/v1/trace"),
        (reqwest::Method::POST, "/healthz"),
    ] {
        let r = app
            .client
            .request(method.clone(), app.url(path))
            .send()
            .await
            .unwrap();
        let allow = r
            .headers()
            .get("allow")
            .map(|v| v.to_str().unwrap().to_owned());
        let (status, err) = error_of(r).await;
        assert_eq!(
            (status, err["code"].as_str()),
            (405, Some("method_not_allowed")),
            "{method} {path}"
        );
        assert!(
            allow.is_some_and(|a| !a.is_empty()),
            "{method} {path}: no Allow header"
        );
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_content_type_that_only_starts_like_json_is_415() {
    let app = spawn_app().await;
    for (ct, want) in [
        ("application/jsonx", 415),
        ("application/json; charset=utf-8", 202),
        ("application/vnd.scene+json", 202),
    ] {
        let r = app
            .client
            .post(app.url("/v1/renders"))
            .header("content-type", ct)
            .body(scene(8, 6).to_string())
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), want, "{ct}");
    }
    app.stop().await;
}

const NFF: &str = "v\nfrom 0 1 -6\nat 0 1 0\nup 0 1 0\nangle 40\nhither 1\nresolution 16 12\n\
l -4 8 -6\nf 0.8 0.3 0.2 0.7 0.3 30 0 1\ns 0 1 0 1\n";

async fn post_nff(
    app: &crate::helpers::TestApp,
    ct: &str,
    body: &str,
    path: &str,
) -> reqwest::Response {
    app.client
        .post(app.url(path))
        .header("content-type", ct)
        .body(body.to_owned())
        .send()
        .await
        .unwrap()
}

#[tokio::test]
async fn nff_bodies_render_and_their_errors_name_lines_with_the_json_scene_rules() {
    let app = crate::helpers::spawn_app().await;
    for ct in ["application/x-nff", "text/plain; charset=utf-8"] {
        let r = post_nff(&app, ct, NFF, "/v1/renders?wait=true").await;
        assert_eq!(r.status(), 200, "{ct}");
        let img = image::load_from_memory(&r.bytes().await.unwrap()).unwrap();
        assert_eq!((img.width(), img.height()), (16, 12));
    }
    let r = post_nff(
        &app,
        "application/x-nff",
        &NFF.replace("angle 40", "angle wide"),
        "/v1/renders",
    )
    .await;
    assert_eq!(r.status(), 400);
    let e: serde_json::Value = r.json().await.unwrap();
    assert_eq!(e["error"]["code"], "malformed_nff");
    assert!(
        e["error"]["message"]
            .as_str()
            .unwrap()
            .contains("line 5, column 7"),
        "{e}"
    );
    let r = post_nff(
        &app,
        "application/x-nff",
        &NFF.replace("s 0 1 0 1", "s 0 1 0 0"),
        "/v1/validate",
    )
    .await;
    assert_eq!(r.status(), 422);
    let e: serde_json::Value = r.json().await.unwrap();
    assert_eq!(e["error"]["path"], "objects[0].radius");
    assert!(
        e["error"]["message"]
            .as_str()
            .unwrap()
            .contains("NFF line 10"),
        "{e}"
    );
}

#[tokio::test]
async fn what_a_reader_skips_is_a_warning_on_the_validation_and_the_job() {
    let app = crate::helpers::spawn_app().await;
    // Line 11: a polygon whose vertices lie on a line, skipped.
    let nff = NFF.replace("s 0 1 0 1\n", "s 0 1 0 1\np 3\n0 0 0\n1 0 0\n2 0 0\n");
    let r = post_nff(&app, "application/x-nff", &nff, "/v1/validate").await;
    assert_eq!(r.status(), 200);
    let v: serde_json::Value = r.json().await.unwrap();
    let w = &v["warnings"];
    assert_eq!(w.as_array().map(Vec::len), Some(1), "{v}");
    assert_eq!(w[0]["line"], 11);
    assert_eq!(w[0]["path"], "");
    assert!(w[0]["message"].as_str().unwrap().contains("skipped"), "{v}");
    let r = post_nff(&app, "application/x-nff", &nff, "/v1/renders").await;
    assert_eq!(r.status(), 202);
    let job: serde_json::Value = r.json().await.unwrap();
    assert_eq!(&job["warnings"], w, "{job}");
    let id = job["id"].as_str().unwrap();
    let status: serde_json::Value = app
        .client
        .get(app.url(&format!("/v1/renders/{id}")))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(&status["warnings"], w, "{status}");
    // A scene without any: an empty list.
    let r = post_nff(&app, "application/x-nff", NFF, "/v1/validate").await;
    let v: serde_json::Value = r.json().await.unwrap();
    assert_eq!(v["warnings"], serde_json::json!([]));
    app.stop().await;
}

/// Faults of the request itself, each in the error JSON naming what is wrong.
#[tokio::test]
async fn undecodable_paths_repeated_parameters_and_two_scene_parts_are_refused_in_json() {
    let app = spawn_app().await;
    let r = app
        .client
        .get(app.url("/v1/renders/%ff%fe"))
        .send()
        .await
        .unwrap();
    let (status, e) = error_of(r).await;
    assert_eq!(status, 400, "{e}");
    assert!(e["message"].as_str().unwrap().contains("UTF-8"), "{e}");

    let r = app
        .client
        .post(app.url("/v1/renders?wait=false&wait=true"))
        .json(&tiny_scene())
        .send()
        .await
        .unwrap();
    let (status, e) = error_of(r).await;
    assert_eq!(status, 400, "{e}");
    assert!(e["message"].as_str().unwrap().contains("\"wait\""), "{e}");
    let id = app.submit(&tiny_scene()).await;
    app.wait_for_job(&id, Duration::from_secs(20)).await;
    let r = app
        .client
        .get(app.url(&format!("/v1/renders/{id}/trace?x=1&y=1&x=2")))
        .send()
        .await
        .unwrap();
    let (status, e) = error_of(r).await;
    assert_eq!(status, 400, "{e}");
    assert!(e["message"].as_str().unwrap().contains("\"x\""), "{e}");

    let form = reqwest::multipart::Form::new()
        .part(
            "scene",
            reqwest::multipart::Part::text(tiny_scene().to_string()),
        )
        .part(
            "scene",
            reqwest::multipart::Part::text(scene(4, 3).to_string()),
        );
    let r = app
        .client
        .post(app.url("/v1/renders"))
        .multipart(form)
        .send()
        .await
        .unwrap();
    let (status, e) = error_of(r).await;
    assert_eq!(status, 400, "{e}");
    assert!(
        e["message"]
            .as_str()
            .unwrap()
            .contains("two parts named \"scene\""),
        "{e}"
    );
    app.stop().await;
}

/// A huge name sent by the client is not echoed whole in the error.
#[tokio::test]
async fn an_unknown_material_of_a_megabyte_is_named_in_a_bounded_message() {
    let app = spawn_app().await;
    let mut s = tiny_scene();
    s["objects"][0]["material"] = serde_json::json!("m".repeat(1 << 20));
    let (status, e) = error_of(app.post_scene(&s).await).await;
    assert_eq!(
        (status, e["path"].as_str()),
        (422, Some("objects[0].material")),
        "{}",
        &e.to_string()[..200]
    );
    let message = e["message"].as_str().unwrap();
    assert!(message.len() < 4096, "{} bytes", message.len());
    assert!(
        message.contains("no material named") && message.contains("bytes in all"),
        "{}",
        &message[..200]
    );
    app.stop().await;
}

/// A scene with several faults is told all of them at once, each at its path, and a typo
/// inside a transform is named by its step and key with the near match.
#[tokio::test]
async fn a_scene_with_three_faults_gets_three_errors_and_a_transform_typo_its_key() {
    let app = spawn_app().await;
    let mut s = scene(8, 6);
    s["camera"]["fov_y"] = json!(200);
    s["materials"]["mirror"]["diffuse"] = json!(-2);
    s["objects"][2]["radius"] = json!(-1);
    let (status, e) = error_of(app.post_scene(&s).await).await;
    assert_eq!(status, 422, "{e}");
    let paths = error_paths(&e);
    assert_eq!(
        paths,
        [
            "camera.fov_y",
            "materials.mirror.diffuse",
            "objects[2].radius"
        ],
        "{e}"
    );
    assert_eq!(e["path"], "camera.fov_y", "the first is the error's own");

    let mut s = scene(8, 6);
    s["objects"][1]["name"] = json!("ball");
    s["instances"] = json!([{"of": "ball", "transform": [{"translate": [1, 0, 0]}, {"sclae": 2}]}]);
    let (status, e) = error_of(app.post_scene(&s).await).await;
    assert_eq!(
        (status, e["path"].as_str()),
        (422, Some("instances[0].transform[1].sclae")),
        "{e}"
    );
    assert!(
        e["message"]
            .as_str()
            .unwrap()
            .contains("did you mean \"scale\""),
        "{e}"
    );
    app.stop().await;
}

/// A mesh file a server without --assets cannot read does not hide the scene's other
/// faults.
#[tokio::test]
async fn an_unreadable_mesh_file_is_reported_beside_the_scenes_other_faults() {
    let app = spawn_app().await;
    let mut s = scene(8, 6);
    s["camera"]["fov_y"] = json!(200);
    s["objects"]
        .as_array_mut()
        .unwrap()
        .push(json!({"type": "mesh", "file": "bunny.ply", "material": "mirror"}));
    let (status, e) = error_of(app.post_scene(&s).await).await;
    assert_eq!(status, 422, "{e}");
    let paths = error_paths(&e);
    assert_eq!(paths, ["objects[3].file", "camera.fov_y"], "{e}");
    app.stop().await;
}

/// Faults found while reading (an unknown type, a short vector) do not hide those the
/// compile finds in the rest of the scene, nor do an instance's hide its objects'; a bad
/// entry's stand-in adds none of its own, and instances of it by name still resolve.
#[tokio::test]
async fn reading_faults_and_the_rest_of_the_scenes_faults_are_told_together() {
    let app = spawn_app().await;
    let mut s = scene(8, 6);
    s["camera"]["fov_y"] = json!(200);
    s["lights"][0]["position"] = json!([1, 2]);
    s["objects"][0]["type"] = json!("shpere");
    s["objects"][0]["name"] = json!("ball");
    s["objects"][2]["radius"] = json!(-1);
    s["instances"] = json!([{"of": "ball"}, {"of": "missing"}]);
    for path in ["/v1/validate", "/v1/renders"] {
        let (status, e) = error_of(app.post_json(path, &s).await).await;
        assert_eq!(status, 422, "{e}");
        let mut paths = error_paths(&e);
        paths.sort_unstable();
        assert_eq!(
            paths,
            [
                "camera.fov_y",
                "instances[1].of",
                "lights[0].position",
                "objects[0].type",
                "objects[2].radius"
            ],
            "{path}: {e}"
        );
    }
    app.stop().await;
}
