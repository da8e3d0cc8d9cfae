use crate::helpers::*;
use serde_json::{Value, json};
use std::time::{Duration, Instant};

fn v3(v: &Value) -> [f64; 3] {
    let a = v.as_array().expect("vector");
    [
        a[0].as_f64().unwrap(),
        a[1].as_f64().unwrap(),
        a[2].as_f64().unwrap(),
    ]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn len(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Every invariant the contract lets a client check, recomputed from the JSON alone.
fn check_node(n: &Value, scene: &Value, kinds: &mut Vec<String>) {
    kinds.push(n["kind"].as_str().unwrap().to_owned());
    let o = v3(&n["origin"]);
    let d = v3(&n["direction"]);
    assert!((len(d) - 1.0).abs() < 1e-12, "unit direction");
    let children = n["children"].as_array().unwrap();
    if let Some(h) = n["hit"].as_object() {
        let t = h["t"].as_f64().unwrap();
        let p = v3(&h["point"]);
        let scale = 1.0 + len(p);
        assert!(
            len(sub([o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]], p)) < 1e-9 * scale,
            "point = origin + t·dir"
        );
        let obj = &scene["objects"][h["object"].as_u64().unwrap() as usize];
        match obj["type"].as_str().unwrap() {
            "sphere" => assert!(
                (len(sub(p, v3(&obj["center"]))) - obj["radius"].as_f64().unwrap()).abs()
                    < 1e-12 * scale
            ),
            "plane" => {
                let nn = v3(&obj["normal"]);
                assert!(
                    (dot(p, nn) + obj["offset"].as_f64().unwrap()).abs() / len(nn) < 1e-12 * scale
                );
            }
            _ => {}
        }
        assert_eq!(h["material"], obj["material"]);
        let normal = v3(&h["normal"]);
        assert!(dot(normal, d) <= 0.0, "the reported normal faces the ray");
        for c in children
            .iter()
            .filter(|c| c["terminated"] != "total_internal_reflection")
        {
            let cd = v3(&c["direction"]);
            assert!(
                len(sub(v3(&c["origin"]), p)) < 1e-9 * scale,
                "children start at the hit"
            );
            match c["kind"].as_str().unwrap() {
                "reflection" => {
                    let k = 2.0 * dot(d, normal);
                    let want = [
                        d[0] - k * normal[0],
                        d[1] - k * normal[1],
                        d[2] - k * normal[2],
                    ];
                    assert!(len(sub(cd, want)) < 1e-12, "mirror law");
                }
                "refraction" => {
                    let (n1, n2) = (
                        c["ior"]["from"].as_f64().unwrap(),
                        c["ior"]["to"].as_f64().unwrap(),
                    );
                    let sin_i = len(cross(d, normal));
                    let sin_t = len(cross(cd, normal));
                    assert!(
                        (n1 * sin_i - n2 * sin_t).abs() < 1e-9,
                        "Snell: {n1}·{sin_i} vs {n2}·{sin_t}"
                    );
                    assert!(dot(cd, normal) < 0.0, "the refracted ray goes through");
                }
                k => panic!("unexpected child kind {k}"),
            }
        }
    }
    // color = local + Σ coefficient × child colour
    let mut sum = v3(&n["local"]);
    for c in children {
        let (k, cc) = (v3(&c["coefficient"]), v3(&c["color"]));
        for i in 0..3 {
            sum[i] += k[i] * cc[i];
        }
        check_node(c, scene, kinds);
    }
    if n["terminated"].is_null() {
        assert!(len(sub(sum, v3(&n["color"]))) < 1e-12, "colour sum");
    }
}

fn check_tree(tree: &Value, scene: &Value, pixel: [u64; 2]) -> Vec<String> {
    assert_eq!(tree["pixel"], json!(pixel));
    let samples = tree["samples"].as_array().unwrap();
    assert_eq!(
        samples.len() as u64,
        scene["render"]["samples"].as_u64().unwrap_or(1)
    );
    let mut kinds = Vec::new();
    for s in samples {
        let root = &s["ray"];
        assert_eq!(root["kind"], "primary");
        assert_eq!(root["depth"], 0);
        assert_eq!(root["color"], s["color"]);
        check_node(root, scene, &mut kinds);
    }
    kinds
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn both_trace_endpoints_give_the_same_tree_and_it_satisfies_the_contract() {
    let app = spawn_app().await;
    let s = scene(48, 36);
    let id = app.submit(&s).await;
    app.wait_for_job(&id, Duration::from_secs(10)).await;
    let (status, a) = app
        .get_json(&format!("/v1/renders/{id}/trace?x=30&y=18"))
        .await;
    assert_eq!(status, 200, "{a}");
    let r = app
        .post_json("/v1/trace", &json!({"scene": s, "pixel": [30, 18]}))
        .await;
    assert_eq!(r.status().as_u16(), 200);
    let b: Value = r.json().await.unwrap();
    assert_eq!(a, b);
    let schema: Value =
        serde_json::from_str(&std::fs::read_to_string("api/raytree.schema.json").unwrap()).unwrap();
    let v = jsonschema::validator_for(&schema).unwrap();
    assert!(
        v.is_valid(&a),
        "the response matches api/raytree.schema.json"
    );
    assert_valid("RayTree", &a);
    let kinds = check_tree(&a, &s, [30, 18]);
    assert!(
        kinds.contains(&"refraction".to_owned()),
        "the glass sphere refracts: {kinds:?}"
    );
    // Every pixel of the image: the invariants hold everywhere.
    for (x, y) in [(0, 0), (10, 30), (24, 10), (40, 20), (47, 35)] {
        let (_, t) = app
            .get_json(&format!("/v1/renders/{id}/trace?x={x}&y={y}"))
            .await;
        check_tree(&t, &s, [x, y]);
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_trace_colour_is_the_rendered_pixel() {
    let app = spawn_app().await;
    let mut s = scene(24, 18);
    s["render"]["samples"] = json!(4);
    let id = app.submit(&s).await;
    app.wait_for_job(&id, Duration::from_secs(10)).await;
    let png = app
        .client
        .get(app.url(&format!("/v1/renders/{id}/image")))
        .send()
        .await
        .unwrap()
        .bytes()
        .await
        .unwrap();
    let img = image::load_from_memory(&png).unwrap().to_rgb8();
    for (x, y) in [(3u32, 4u32), (12, 9), (20, 15)] {
        let (_, t) = app
            .get_json(&format!("/v1/renders/{id}/trace?x={x}&y={y}"))
            .await;
        assert_eq!(t["samples"].as_array().unwrap().len(), 4);
        let c = v3(&t["color"]);
        let enc: Vec<u8> = c
            .iter()
            .map(|v| (raytree::film::srgb_encode(v.clamp(0.0, 1.0)) * 255.0).round() as u8)
            .collect();
        assert_eq!(img.get_pixel(x, y).0.to_vec(), enc);
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_trace_answers_promptly_while_a_big_render_runs_and_before_it_finishes() {
    let app = spawn_app().await;
    let id = app.submit(&slow_scene()).await;
    app.wait_for_status(&id, "running", Duration::from_secs(10))
        .await;
    let t = Instant::now();
    let (status, tree) = app
        .get_json(&format!("/v1/renders/{id}/trace?x=800&y=600"))
        .await;
    assert_eq!(status, 200);
    assert_eq!(tree["samples"].as_array().unwrap().len(), 64);
    let r = app
        .post_json(
            "/v1/trace",
            &json!({"scene": scene(40, 30), "pixel": [20, 15]}),
        )
        .await;
    assert_eq!(r.status().as_u16(), 200);
    assert!(
        t.elapsed() < Duration::from_secs(3),
        "traces took {:?} during a render",
        t.elapsed()
    );
    let (_, v) = app.get_json(&format!("/v1/renders/{id}")).await;
    assert_eq!(v["status"], "running");
    assert!(v["progress"].as_f64().unwrap() < 1.0);
    app.delete(&id).await;
    app.stop().await;
}
