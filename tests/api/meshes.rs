//! Meshes from files over HTTP: multipart uploads beside the scene, the `--assets` folder and
//! its confinement, the example models every server carries, and NFF cones and placed
//! objects through the real server.

use crate::helpers::{config, spawn_app, spawn_with};
use raytree::server::ServerConfig;
use serde_json::{Value, json};

fn scene_with(mesh: Value) -> Value {
    json!({
        "camera": {"eye": [0.3, 0.3, -3], "look_at": [0.3, 0.3, 0], "width": 24, "height": 18},
        "lights": [{"type": "point", "position": [0, 1, -5]}],
        "materials": {"m": {"color": [0.9, 0.5, 0.2]}},
        "objects": [mesh]
    })
}

fn triangle_ply() -> Vec<u8> {
    raytree::formats::ply::write_binary(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        None,
        &[[0, 1, 2]],
    )
}

async fn post_form(
    app: &crate::helpers::TestApp,
    path: &str,
    form: reqwest::multipart::Form,
) -> reqwest::Response {
    app.client
        .post(app.url(path))
        .multipart(form)
        .send()
        .await
        .unwrap()
}

async fn refusal(resp: reqwest::Response) -> (u16, Value) {
    let status = resp.status().as_u16();
    let body: Value = resp.json().await.unwrap_or(Value::Null);
    (status, body["error"].clone())
}

#[tokio::test]
async fn a_binary_ply_uploaded_beside_the_scene_renders() {
    let app = spawn_app().await;
    let scene = scene_with(json!({"type": "mesh", "file": "tri.ply", "material": "m"}));
    let form = reqwest::multipart::Form::new()
        .part(
            "scene",
            reqwest::multipart::Part::text(scene.to_string())
                .mime_str("application/json")
                .unwrap(),
        )
        .part(
            "mesh",
            reqwest::multipart::Part::bytes(triangle_ply()).file_name("tri.ply"),
        );
    let r = post_form(&app, "/v1/renders?wait=true", form).await;
    assert_eq!(r.status(), 200);
    let png = r.bytes().await.unwrap();
    let img = image::load_from_memory(&png).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (24, 18));
    assert!(img.pixels().any(|p| p.0[0] > 60), "the triangle is drawn");

    // A broken upload: its byte offset, at the mesh's path.
    let mut bad = triangle_ply();
    bad.truncate(bad.len() - 3);
    let form = reqwest::multipart::Form::new()
        .text("scene", scene.to_string())
        .part(
            "mesh",
            reqwest::multipart::Part::bytes(bad).file_name("tri.ply"),
        );
    let (status, err) = refusal(post_form(&app, "/v1/renders", form).await).await;
    assert_eq!(status, 422, "{err}");
    assert_eq!(err["path"], "objects[0].file");
    assert!(err["message"].as_str().unwrap().contains("byte"), "{err}");

    // No scene part: 400 saying so.
    let form = reqwest::multipart::Form::new().part(
        "mesh",
        reqwest::multipart::Part::bytes(triangle_ply()).file_name("tri.ply"),
    );
    let (status, err) = refusal(post_form(&app, "/v1/renders", form).await).await;
    assert_eq!(status, 400, "{err}");
    assert!(err["message"].as_str().unwrap().contains("scene"), "{err}");
}

#[tokio::test]
async fn an_obj_and_its_mtl_uploaded_as_parts_validate_with_the_mtls_material_and_warnings() {
    let app = spawn_app().await;
    let scene = scene_with(json!({"type": "mesh", "file": "tri.obj", "material": "m"}));
    let obj = "mtllib tri.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Red\nf 1 2 3\n";
    let mtl = "newmtl Red\nKd 1 0 0\nmap_Kd red.png\n";
    let form = reqwest::multipart::Form::new()
        .text("scene", scene.to_string())
        .part(
            "mesh",
            reqwest::multipart::Part::text(obj).file_name("tri.obj"),
        )
        .part(
            "mtl",
            reqwest::multipart::Part::text(mtl).file_name("tri.mtl"),
        );
    let r = post_form(&app, "/v1/validate", form).await;
    assert_eq!(r.status(), 200);
    let body: Value = r.json().await.unwrap();
    assert_eq!(
        body["warnings"],
        json!([{"path": "objects[0].file", "line": 3,
                "message": "tri.mtl: map_Kd is ignored (a texture map: raytree has no image textures)"}]),
        "{body}"
    );
    // Without the .mtl part: a warning at the mtllib line, the mesh's own material used.
    let form = reqwest::multipart::Form::new()
        .text("scene", scene.to_string())
        .part(
            "mesh",
            reqwest::multipart::Part::text(obj).file_name("tri.obj"),
        );
    let body: Value = post_form(&app, "/v1/validate", form)
        .await
        .json()
        .await
        .unwrap();
    let w = body["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 2, "{body}");
    assert_eq!(w[0]["line"], 1);
    assert!(
        w[0]["message"]
            .as_str()
            .unwrap()
            .starts_with("tri.obj: mtllib tri.mtl: "),
        "{body}"
    );
    assert_eq!(w[1]["line"], 5);
}

#[tokio::test]
async fn without_assets_a_server_reads_no_file_but_its_example_models() {
    let app = spawn_app().await;
    let scene = scene_with(json!({"type": "mesh", "file": "tri.ply", "material": "m"}));
    let (status, err) = refusal(app.post_scene(&scene).await).await;
    assert_eq!(status, 422, "{err}");
    assert_eq!(err["path"], "objects[0].file");
    assert!(
        err["message"].as_str().unwrap().contains("--assets"),
        "{err}"
    );
    // The explorer's PLY example names a model every server carries.
    let (status, mut ply) = app.get_json("/v1/examples/ply").await;
    assert_eq!(status, 200);
    ply["camera"]["width"] = json!(32);
    ply["camera"]["height"] = json!(24);
    let r = app.post_json("/v1/renders?wait=true", &ply).await;
    assert_eq!(r.status(), 200);
}

#[tokio::test]
async fn an_assets_folder_is_read_and_never_left() {
    let root = std::env::temp_dir().join(format!("raytree-assets-http-{}", std::process::id()));
    std::fs::create_dir_all(root.join("assets/sub")).unwrap();
    std::fs::write(root.join("assets/sub/tri.ply"), triangle_ply()).unwrap();
    std::fs::write(root.join("outside.ply"), triangle_ply()).unwrap();
    #[cfg(unix)]
    {
        let _ = std::fs::remove_file(root.join("assets/link.ply"));
        std::os::unix::fs::symlink(root.join("outside.ply"), root.join("assets/link.ply")).unwrap();
    }
    let app = spawn_with(ServerConfig {
        assets: Some(root.join("assets")),
        ..config()
    })
    .await;
    let r = app
        .post_json(
            "/v1/renders?wait=true",
            &scene_with(json!({"type": "mesh", "file": "sub/tri.ply", "material": "m"})),
        )
        .await;
    assert_eq!(r.status(), 200);
    let mut refused = vec![
        "../outside.ply",
        "/etc/hostname",
        "sub/../../outside.ply",
        "missing.ply",
        "sub/tri.stl",
    ];
    if cfg!(unix) {
        refused.push("link.ply");
    }
    for file in refused {
        let (status, err) = refusal(
            app.post_scene(&scene_with(
                json!({"type": "mesh", "file": file, "material": "m"}),
            ))
            .await,
        )
        .await;
        assert_eq!(status, 422, "{file}: {err}");
        assert_eq!(err["path"], "objects[0].file", "{file}");
    }
    std::fs::remove_dir_all(root).unwrap();
}

#[tokio::test]
async fn nff_cones_inline_obj_and_instances_work_through_the_server() {
    let app = spawn_app().await;
    let nff = "v\nfrom 0 1 -6\nat 0 1 0\nup 0 1 0\nangle 40\nhither 1\nresolution 16 12\n\
               b 0 0 0\nl -4 8 -6\nf 0.8 0.3 0.2 0.7 0.3 30 0 1\nc\n0 0 0 1\n0 2 0 0.5\n";
    let r = app
        .client
        .post(app.url("/v1/renders?wait=true"))
        .header("content-type", "application/x-nff")
        .body(nff)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    let obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    let mut scene = scene_with(
        json!({"type": "mesh", "name": "quad", "obj": obj, "material": "m",
                                      "transform": {"rotate": {"axis": [0, 1, 0], "degrees": 20}}}),
    );
    scene["instances"] = json!([{"of": "quad", "transform": {"translate": [-0.5, 0, 0.5]}}]);
    let r = app
        .post_json("/v1/trace", &json!({"scene": scene, "pixel": [12, 9]}))
        .await;
    assert_eq!(r.status(), 200);
    let tree: Value = r.json().await.unwrap();
    let hit = &tree["samples"][0]["ray"]["hit"];
    assert_eq!(hit["object"], 0, "{tree}");
    let bad_obj = scene_with(json!({"type": "mesh", "obj": "v 0 0 0\nf 1 2 3\n", "material": "m"}));
    let (status, err) = refusal(app.post_scene(&bad_obj).await).await;
    assert_eq!(status, 422);
    assert_eq!(err["path"], "objects[0].obj");
    assert!(
        err["message"]
            .as_str()
            .unwrap()
            .contains("line 2, column 5"),
        "{err}"
    );
}
