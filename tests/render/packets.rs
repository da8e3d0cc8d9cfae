//! Camera rays traced in packets give the very image, stats and hits that single rays give:
//! every example scene, the SPD scenes, several sample counts, and a mesh whose shared edges
//! the camera rays run through (hits at exactly equal distances on two triangles).

use raytree::cli::load_scene_with;
use raytree::formats::load::Overrides;
use raytree::math::{DVec3, Ray, Rng};
use raytree::render::world::Geometry;
use raytree::{RenderControl, Rendered, Scene, World, render};
use std::path::Path;

fn load(path: &Path, w: u32, h: u32, samples: Option<u32>) -> Scene {
    let o = Overrides {
        width: Some(w),
        height: Some(h),
        samples,
    };
    load_scene_with(path, &o).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn both(world: &World) -> (Rendered, Rendered) {
    let packets = render(world, RenderControl::default()).unwrap();
    let single = render(
        world,
        RenderControl {
            single_rays: true,
            ..Default::default()
        },
    )
    .unwrap();
    (packets, single)
}

fn assert_same(name: &str, (a, b): (Rendered, Rendered)) {
    assert_eq!(a.pixels.len(), b.pixels.len());
    for (i, (p, q)) in a.pixels.iter().zip(&b.pixels).enumerate() {
        let bits = |c: &raytree::math::Rgb| c.0.map(f64::to_bits);
        assert_eq!(bits(p), bits(q), "{name}: pixel {i} differs");
    }
    assert_eq!(a.stats, b.stats, "{name}: stats differ");
    assert_eq!(a.classes, b.classes, "{name}: adaptive classes differ");
}

#[test]
fn every_example_scene_renders_the_same_bytes_with_and_without_packets() {
    let mut paths: Vec<_> = std::fs::read_dir("scenes")
        .unwrap()
        .chain(std::fs::read_dir("scenes/spd").unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("json" | "nff")))
        .collect();
    paths.sort();
    assert!(paths.len() >= 10, "{paths:?}");
    for p in &paths {
        // Sizes that are not multiples of a tile or a band, and 1, 4 (a grid) and 3 samples.
        for (w, h, samples) in [(37, 29, Some(1)), (20, 13, Some(4)), (9, 7, Some(3))] {
            let s = load(p, w, h, samples);
            if s.world.settings.adaptive.is_some() {
                continue;
            }
            assert_same(&format!("{} {w}x{h}", p.display()), both(&s.world));
        }
    }
}

#[test]
fn adaptive_renders_give_the_same_bytes_with_and_without_packets() {
    // The corners of a tile go in packets, and so do the stages of a band's pixels: the
    // probes of many pixels together, then the refinement of those whose probes disagreed
    // (one by one on the reference path).
    // Neither side a multiple of a band (4 rows) or of a strip (8 columns).
    let whitted = load(Path::new("scenes/whitted.json"), 43, 29, Some(1));
    let sphereflake = {
        let v = raytree::bench::sphereflake(3, 48, 40);
        Scene::from_desc(serde_json::from_value(v).unwrap(), &Default::default()).unwrap()
    };
    for (name, scene) in [
        ("whitted", whitted),
        ("sphereflake 3", sphereflake),
        ("opaque", opaque_scene()),
    ] {
        for (threshold, max_samples) in [(0.1, 16), (0.3, 4), (0.02, 40)] {
            let mut world = scene.world.clone();
            world.settings.adaptive = Some(raytree::render::world::Adaptive {
                threshold,
                max_samples,
            });
            let (a, b) = both(&world);
            assert!(a.stats.pixels.refined > 0, "{name}: {:?}", a.stats.pixels);
            assert_same(
                &format!("{name}, adaptive {threshold} {max_samples}"),
                (a, b),
            );
        }
    }
}

#[test]
fn a_sphereflake_renders_the_same_bytes_with_and_without_packets() {
    let v = raytree::bench::sphereflake(3, 64, 48);
    let s = Scene::from_desc(serde_json::from_value(v).unwrap(), &Default::default()).unwrap();
    assert_same("sphereflake 3", both(&s.world));
}

/// A flat grid of n×n unit squares, two triangles each, in the plane y = 0.
fn grid_mesh(n: u32) -> serde_json::Value {
    let mut v = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            v.push(serde_json::json!([
                i as f64 - n as f64 / 2.0,
                0.0,
                j as f64 - n as f64 / 2.0
            ]));
        }
    }
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            t.push(serde_json::json!([a, a + n + 1, a + 1]));
            t.push(serde_json::json!([a + 1, a + n + 1, a + n + 2]));
        }
    }
    serde_json::json!({"type": "mesh", "positions": v, "triangles": t, "material": "m"})
}

fn grid_scene() -> Scene {
    let desc = serde_json::json!({
        "camera": {"eye": [0.0, 10.0, 0.0], "look_at": [0.0, 0.0, 0.0], "up": [0.0, 0.0, 1.0],
                   "fov_y": 60.0, "width": 32, "height": 32},
        "lights": [{"type": "point", "position": [1.0, 5.0, 2.0], "color": [1.0, 1.0, 1.0]}],
        "materials": {"m": {"color": [0.8, 0.7, 0.6], "diffuse": 0.8}},
        "objects": [grid_mesh(40)]
    });
    Scene::from_desc(serde_json::from_value(desc).unwrap(), &Default::default()).unwrap()
}

/// Rays from above through the grid's vertices and along its edges and diagonals: several
/// triangles meet each of them at exactly the same distance.
fn edge_rays() -> Vec<Ray> {
    let mut rays = Vec::new();
    for j in -8i32..8 {
        for i in -8..8 {
            let (x, z) = (i as f64, j as f64);
            let target = match (i + j).rem_euclid(4) {
                0 => DVec3::new(x, 0.0, z),
                1 => DVec3::new(x + 0.5, 0.0, z),
                2 => DVec3::new(x, 0.0, z + 0.5),
                _ => DVec3::new(x + 0.5, 0.0, z + 0.5),
            };
            let eye = DVec3::new(x * 0.25, 3.0, z * 0.25);
            rays.push(Ray::new(eye, (target - eye).normalize()));
        }
    }
    rays
}

fn assert_packets_match(g: &Geometry, rays: &[Ray], what: &str) {
    let mut reference = g.clone();
    reference.use_bvh = false;
    for chunk in rays.chunks(raytree::accel::PACKET) {
        let mut out = vec![None; chunk.len()];
        g.closest_packet(chunk, &mut out);
        for (r, packet) in chunk.iter().zip(&out) {
            let single = g.closest(r, f64::INFINITY);
            let brute = reference.closest(r, f64::INFINITY);
            let key =
                |h: &Option<raytree::render::world::Hit>| h.map(|h| (h.prim, h.local.t.to_bits()));
            assert_eq!(
                key(packet),
                key(&single),
                "{what}: packet against single ray {r:?}"
            );
            assert_eq!(
                key(&single),
                key(&brute),
                "{what}: tree against every primitive {r:?}"
            );
        }
    }
}

#[test]
fn rays_through_shared_edges_find_the_same_triangle_in_packets_and_alone() {
    let s = grid_scene();
    let rays = edge_rays();
    let g = &s.world.geometry;
    let mut ties = 0;
    for r in &rays {
        let hits = (0..g.prims.len())
            .filter(|&i| {
                g.intersect(g.prims[i], r, f64::INFINITY)
                    .is_some_and(|h| Some(h.t) == g.closest(r, f64::INFINITY).map(|b| b.local.t))
            })
            .count();
        ties += (hits > 1) as usize;
    }
    assert!(
        ties > 20,
        "only {ties} rays meet two triangles at one distance"
    );
    assert_packets_match(g, &rays, "grid");
    assert_same("grid", both(&s.world));
}

#[test]
fn incoherent_and_axis_parallel_packets_find_the_single_ray_hits() {
    let v = raytree::bench::sphereflake(3, 16, 16);
    let s = Scene::from_desc(serde_json::from_value(v).unwrap(), &Default::default()).unwrap();
    let g = &s.world.geometry;
    let mut rng = Rng::for_pixel(7, 7, 7);
    let mut rays = Vec::new();
    for k in 0..1000 {
        let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 6.0 - 3.0;
        let d = match k % 5 {
            // Axis-parallel rays take the packet's f64 path.
            0 => DVec3::Y,
            1 => -DVec3::X,
            _ => (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize(),
        };
        rays.push(Ray::new(o, d));
    }
    // An origin beyond f32's range, in the middle of a packet.
    rays[70] = Ray::new(DVec3::new(1e39, 0.1, 0.2), -DVec3::X);
    assert_packets_match(g, &rays, "sphereflake");
    // Packets shorter than a whole one.
    assert_packets_match(g, &rays[..13], "sphereflake, 13 rays");
}

/// Point lights above and one below the floor (every feeler to it from above is blocked by
/// the plane), a directional light, spheres and a mesh that shadow each other.
fn opaque_scene() -> Scene {
    let mut v = raytree::bench::sphereflake(2, 48, 40);
    v["lights"] = serde_json::json!([
        {"type": "point", "position": [3.0, 6.0, -4.0], "color": [0.6, 0.6, 0.6]},
        {"type": "point", "position": [0.0, -8.0, 0.0], "color": [0.5, 0.2, 0.2]},
        {"type": "directional", "direction": [-0.3, -1.0, 0.2], "color": [0.3, 0.3, 0.4]}
    ]);
    let objects = v["objects"].as_array_mut().unwrap();
    objects.push(serde_json::json!({"type": "plane", "normal": [0.0, 1.0, 0.0], "offset": 1.2, "material": objects[0]["material"].clone()}));
    let mut grid = grid_mesh(6);
    grid["material"] = objects[0]["material"].clone();
    grid["transform"] = serde_json::json!({"scale": 0.2, "translate": [0.0, 0.9, 0.0]});
    objects.push(grid);
    Scene::from_desc(serde_json::from_value(v).unwrap(), &Default::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn an_opaque_scene_with_three_kinds_of_light_renders_the_same_bytes_with_and_without_packets() {
    // The primary hits' shadow feelers are cast as packets there (the scene is opaque).
    let s = opaque_scene();
    assert!(!s.world.features.transmissive);
    let (a, b) = both(&s.world);
    assert!(a.stats.rays.shadow > 1000, "{:?}", a.stats);
    assert_same("opaque, three lights", (a, b));
}

#[test]
fn feeler_packets_find_the_blockers_single_feelers_find() {
    let s = opaque_scene();
    let g = &s.world.geometry;
    let mut rng = Rng::for_pixel(3, 1, 4);
    let (mut rays, mut t_max) = (Vec::new(), Vec::new());
    for k in 0..1000 {
        let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 4.0 - 2.0;
        // To one point (a point light's feelers), or anywhere, some of them unbounded.
        let to = if k % 3 == 0 {
            DVec3::new(3.0, 6.0, -4.0)
        } else {
            DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 8.0 - 4.0
        };
        rays.push(Ray::new(o, (to - o).normalize()));
        t_max.push(if k % 5 == 0 {
            f64::INFINITY
        } else {
            (to - o).length()
        });
    }
    let mut blocked_rays = 0;
    for (packet, t) in rays.chunks(64).zip(t_max.chunks(64)) {
        let (got, blocker) = g.occluded_packet(packet, t);
        for (k, (r, &t)) in packet.iter().zip(t).enumerate() {
            let single = g.each_hit(r, t, |_, _| raytree::accel::Visit::Stop);
            assert_eq!(got >> k & 1 == 1, single, "ray {k}: {r:?} to {t}");
        }
        blocked_rays += got.count_ones();
        // The blocker named blocks one of the blocked rays.
        if let Some(b) = blocker {
            assert!(
                packet
                    .iter()
                    .zip(t)
                    .enumerate()
                    .any(|(k, (r, &t))| got >> k & 1 == 1 && g.intersect(b, r, t).is_some())
            );
        } else {
            assert_eq!(got, 0);
        }
    }
    assert!(
        blocked_rays > 100 && blocked_rays < 900,
        "{blocked_rays} of 1000 blocked"
    );
}

/// The traversal's instruction sets (AVX-512 or AVX2 where the processor has it, and the
/// lesser ones `RAYTREE_SIMD=avx2` and `RAYTREE_SIMD=portable` ask for) give the same PNG
/// bytes, packets and single rays both, on scenes of every kind of primitive and on meshes.
#[test]
fn every_instruction_set_of_the_traversal_renders_the_same_bytes() {
    let png = |scene: &str, isa: Option<&str>| {
        let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_raytree"));
        cmd.args([
            "render", scene, "--width", "160", "--height", "120", "-o", "-",
        ]);
        match isa {
            Some(isa) => cmd.env("RAYTREE_SIMD", isa),
            None => cmd.env_remove("RAYTREE_SIMD"),
        };
        let out = cmd.output().unwrap();
        assert!(out.status.success(), "{scene}: {out:?}");
        let said = String::from_utf8_lossy(&out.stderr).into_owned();
        if isa == Some("portable") {
            assert!(said.contains("traversal in portable"), "{said}");
        }
        (out.stdout, said)
    };
    for scene in [
        "scenes/whitted.json",
        "scenes/quadrics.json",
        "scenes/polyhedra.json",
        "scenes/mesh.json",
        "scenes/obj.json",
        "scenes/ply.json",
        "scenes/spd/gears.nff",
    ] {
        let (best, said) = png(scene, None);
        assert!(best.len() > 1000, "{scene}: a PNG");
        for isa in ["avx2", "portable"] {
            let (other, other_said) = png(scene, Some(isa));
            assert!(
                best == other,
                "{scene}: the {isa} traversal's PNG differs ({said} against {other_said})"
            );
        }
    }
}

/// Ambient light only (no lights; nothing reflects, refracts or is textured): balls, a plane,
/// a mesh with vertex colours, an instance of it with a material of its own, and a background
/// the misses show.
fn unlit_scene() -> Scene {
    unlit_scene_of(UnlitScene {
        width: 53,
        height: 38,
        vertex_colours: true,
        one_material: false,
    })
}

struct UnlitScene {
    width: u32,
    height: u32,
    /// The grid mesh with colours at its vertices.
    vertex_colours: bool,
    /// Every object of the same material (the instance too).
    one_material: bool,
}

fn unlit_scene_of(o: UnlitScene) -> Scene {
    let mut v = raytree::bench::sphereflake(2, o.width, o.height);
    v["lights"] = serde_json::json!([]);
    v["background"] = serde_json::json!([0.2, 0.3, 0.4]);
    // Looking up past the balls: sky above them.
    v["camera"]["look_at"] = serde_json::json!([0, 1.4, 0]);
    v["ambient"] = serde_json::json!([0.9, 0.7, 0.5]);
    for (_, m) in v["materials"].as_object_mut().unwrap() {
        m["specular"] = serde_json::json!(0.0);
        m["transmission"] = serde_json::json!(0.0);
        m["ambient"] = serde_json::json!(0.8);
        m.as_object_mut().unwrap().remove("texture");
    }
    let material = v["objects"][0]["material"].clone();
    v["materials"]["other"] = serde_json::json!({"color": [0.3, 0.9, 0.2], "ambient": 0.6});
    let other = if o.one_material {
        material.clone()
    } else {
        serde_json::json!("other")
    };
    let objects = v["objects"].as_array_mut().unwrap();
    if o.one_material {
        for object in objects.iter_mut() {
            object["material"] = material.clone();
        }
    }
    objects.push(serde_json::json!({"type": "plane", "normal": [0.0, 1.0, 0.0], "offset": 1.2, "material": material.clone()}));
    let mut grid = grid_mesh(6);
    let n = grid["positions"].as_array().unwrap().len();
    if o.vertex_colours {
        grid["colors"] = (0..n)
            .map(|i| serde_json::json!([(i % 7) as f64 / 7.0, (i % 3) as f64 / 3.0, 0.5]))
            .collect();
    }
    grid["material"] = material;
    grid["name"] = serde_json::json!("grid");
    grid["transform"] = serde_json::json!({"scale": 0.2, "translate": [0.0, 0.9, 0.0]});
    objects.push(grid);
    v["instances"] = serde_json::json!([
        {"of": "grid", "material": other, "transform": {"rotate": {"axis": [1, 0, 0], "degrees": 70}, "translate": [0.8, 0.3, -0.5]}}
    ]);
    Scene::from_desc(serde_json::from_value(v).unwrap(), &Default::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn an_unlit_scene_renders_the_same_bytes_with_and_without_packets() {
    // Its packets' colours are read from the hits alone, with no surface made
    // (`Features::unlit`); single rays take the whole path.
    let s = unlit_scene();
    assert!(s.world.features.unlit && s.world.features.colored && s.world.features.placed);
    let (a, b) = both(&s.world);
    assert!(a.stats.terminated.miss > 100, "{:?}", a.stats);
    let distinct: std::collections::HashSet<_> =
        a.pixels.iter().map(|c| c.0.map(f64::to_bits)).collect();
    assert!(distinct.len() > 50, "{} colours", distinct.len());
    assert_same("unlit", (a, b));
    // Several samples a pixel, and adaptive sampling, take packets too.
    for samples in [4, 3] {
        let mut w = s.world.clone();
        w.settings.samples = raytree::math::SamplePattern::for_count(samples);
        assert_same(&format!("unlit, {samples} samples"), both(&w));
    }
    let mut w = s.world.clone();
    w.settings.adaptive = Some(raytree::render::world::Adaptive {
        threshold: 0.05,
        max_samples: 16,
    });
    assert_same("unlit, adaptive", both(&w));
}

#[test]
fn an_unlit_scene_without_vertex_colours_renders_the_same_bytes_with_and_without_packets() {
    // Its hits' colours are each object's ambient colour, made once (one for the whole scene
    // where every object has the same). Frames of many tiles too, whose bands are traced one
    // after another, with tiles at the edges narrower than a packet's rows.
    use raytree::render::world::AmbientColours;
    for one_material in [false, true] {
        for (width, height) in [(53, 38), (170, 115)] {
            let s = unlit_scene_of(UnlitScene {
                width,
                height,
                vertex_colours: false,
                one_material,
            });
            assert!(s.world.features.unlit && !s.world.features.colored);
            let uniform = matches!(s.world.ambient_colours, AmbientColours::Uniform(_));
            assert_eq!(uniform, one_material);
            let (a, b) = both(&s.world);
            let distinct: std::collections::HashSet<_> =
                a.pixels.iter().map(|c| c.0.map(f64::to_bits)).collect();
            // The background and the objects' colours.
            assert!(
                distinct.len() >= if one_material { 2 } else { 3 },
                "{distinct:?}"
            );
            assert_same(
                &format!("unlit, one material: {one_material}, {width}×{height}"),
                (a, b),
            );
        }
    }
}

#[test]
fn a_light_or_a_mirror_makes_a_scene_lit() {
    let s = unlit_scene();
    let desc = |f: &dyn Fn(&mut serde_json::Value)| {
        let mut v = raytree::bench::sphereflake(2, 8, 8);
        v["lights"] = serde_json::json!([]);
        for (_, m) in v["materials"].as_object_mut().unwrap() {
            m["specular"] = serde_json::json!(0.0);
            m["transmission"] = serde_json::json!(0.0);
        }
        f(&mut v);
        Scene::from_desc(serde_json::from_value(v).unwrap(), &Default::default())
            .unwrap()
            .world
            .features
            .unlit
    };
    assert!(s.world.features.unlit);
    assert!(desc(&|_| {}));
    assert!(!desc(
        &|v| v["lights"] = serde_json::json!([{"type": "point", "position": [0, 5, 0]}])
    ));
    assert!(!desc(&|v| {
        for (_, m) in v["materials"].as_object_mut().unwrap() {
            m["specular"] = serde_json::json!(0.5);
        }
    }));
    assert!(!desc(&|v| {
        for (_, m) in v["materials"].as_object_mut().unwrap() {
            m["texture"] =
                serde_json::json!({"type": "checker", "size": 1, "colors": [[1, 1, 1], [0, 0, 0]]});
        }
    }));
}
