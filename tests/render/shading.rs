//! The tracer against values computed by hand from the contract's Shading section.

use raytree::render::{Node, RayKind, Termination};
use raytree::{Scene, trace_pixel};
use serde_json::{Value, json};

fn scene(v: Value) -> Scene {
    Scene::from_json(&v.to_string()).expect("valid scene")
}

/// One red sphere at the origin seen head-on from z = −5 with a light behind the camera.
fn one_sphere(material: Value, light: [f64; 3]) -> Scene {
    scene(json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 30, "width": 11, "height": 11},
        "background": [0.1, 0.2, 0.3],
        "ambient": [0.5, 0.5, 0.5],
        "lights": [{"type": "point", "position": light, "color": [1, 1, 1]}],
        "materials": {"m": material},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]
    }))
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn centre_pixel_of_a_lit_sphere_matches_the_phong_formula() {
    let light = [3.0, 4.0, -5.0];
    let s = one_sphere(
        json!({"color": [0.8, 0.2, 0.1], "ambient": 0.2, "diffuse": 0.6, "specular": 0.0}),
        light,
    );
    let t = trace_pixel(&s.world, 5, 5);
    // The centre ray hits (0, 0, −1) with N = (0, 0, −1).
    let p = [0.0, 0.0, -1.0];
    let l = [light[0] - p[0], light[1] - p[1], light[2] - p[2]];
    let len = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
    let n_dot_l = -l[2] / len;
    let base = [0.8, 0.2, 0.1];
    let want = base.map(|b| 0.2 * b * 0.5 + 0.6 * b * n_dot_l);
    assert!(close(t.color.0, want, 1e-12), "{:?} vs {want:?}", t.color.0);
    let root = &t.samples[0].ray;
    let hit = root.hit.as_ref().unwrap();
    assert!(close(hit.point, p, 1e-12));
    assert!(close(hit.normal, [0.0, 0.0, -1.0], 1e-12));
    assert_eq!(root.shadow_rays.len(), 1);
    assert_eq!(root.shadow_rays[0].occluded_by, None);
}

#[test]
fn highlight_uses_the_mirrored_light_direction_and_the_shininess() {
    // Light straight behind the eye: R_L = V at the centre, so the highlight is exactly Ks.
    let s = one_sphere(
        json!({"color": [1, 1, 1], "ambient": 0.0, "diffuse": 0.0, "specular": 0.5, "shininess": 10}),
        [0.0, 0.0, -10.0],
    );
    let t = trace_pixel(&s.world, 5, 5);
    let root = &t.samples[0].ray;
    assert!(close(root.local.0, [0.5; 3], 1e-12), "{:?}", root.local.0);
    // The reflected ray goes back to the eye and misses: background × Ks.
    let refl = &root.children[0];
    assert_eq!(refl.kind, RayKind::Reflection);
    assert_eq!(refl.terminated, Some(Termination::Miss));
    assert!(close(t.color.0, [0.5 + 0.05, 0.5 + 0.1, 0.5 + 0.15], 1e-12));
}

#[test]
fn a_light_behind_the_surface_casts_no_shadow_ray_and_adds_nothing() {
    let s = one_sphere(
        json!({"color": [1, 1, 1], "ambient": 1.0, "diffuse": 1.0}),
        [0.0, 0.0, 10.0],
    );
    let t = trace_pixel(&s.world, 5, 5);
    let root = &t.samples[0].ray;
    assert!(root.shadow_rays.is_empty());
    assert!(close(root.local.0, [0.5; 3], 1e-15));
}

/// A floor seen head-on at (1, 0, 0), lit from straight above, with `blocker` in between.
fn shadowed_floor(blocker: Value) -> Scene {
    scene(json!({
        "camera": {"eye": [1, 1, -3], "look_at": [1, 0, 0], "up": [0, 1, 0], "fov_y": 10, "width": 1, "height": 1},
        "ambient": [0, 0, 0],
        "lights": [{"type": "point", "position": [1, 10, 0]}],
        "materials": {"m": {"ambient": 0, "diffuse": 1}, "glass": {"diffuse": 0, "transmission": 0.5, "color": [1, 0.5, 1]}},
        "objects": [{"type": "plane", "normal": [0, 1, 0], "material": "m"}, blocker]
    }))
}

#[test]
fn an_opaque_object_between_point_and_light_shadows_it() {
    let s = shadowed_floor(
        json!({"type": "sphere", "center": [1, 2, 0], "radius": 0.5, "material": "m"}),
    );
    let t = trace_pixel(&s.world, 0, 0);
    let root = &t.samples[0].ray;
    assert_eq!(root.hit.as_ref().unwrap().object, 0);
    assert_eq!(root.shadow_rays[0].occluded_by, Some(1));
    assert_eq!(root.shadow_rays[0].transmittance.0, [0.0; 3]);
    assert_eq!(t.color.0, [0.0; 3]);
}

#[test]
fn a_transparent_object_filters_the_shadow_ray_once_by_transmission_times_colour() {
    let s = shadowed_floor(
        json!({"type": "box", "min": [-3, 3, -3], "max": [3, 3.5, 3], "material": "glass"}),
    );
    let t = trace_pixel(&s.world, 0, 0);
    let sh = &t.samples[0].ray.shadow_rays[0];
    assert_eq!(sh.occluded_by, None);
    assert!(
        close(sh.transmittance.0, [0.5, 0.25, 0.5], 1e-15),
        "{:?}",
        sh.transmittance
    );
    assert!(close(t.color.0, [0.5, 0.25, 0.5], 1e-12), "{:?}", t.color);
}

#[test]
fn total_internal_reflection_gives_the_refracted_weight_to_reflection() {
    // Looking from inside a glass sphere at its wall at 60° incidence (> 41.8°, the critical angle).
    let s = scene(json!({
        "camera": {"eye": [0, 0, 0], "look_at": [0.8660254037844386, 0, 0.5], "up": [0, 1, 0], "fov_y": 1, "width": 1, "height": 1},
        "materials": {"glass": {"diffuse": 0, "ambient": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.5}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]
    }));
    let t = trace_pixel(&s.world, 0, 0);
    let root = &t.samples[0].ray;
    assert!(root.hit.as_ref().unwrap().inside);
    // Head-on from inside: refracts out (no TIR) from ior 1.5 into 1.
    let refr = root
        .children
        .iter()
        .find(|c| c.kind == RayKind::Refraction)
        .unwrap();
    let ior = refr.ior.as_ref().unwrap();
    assert_eq!((ior.from, ior.to), (1.5, 1.0));

    let off = scene(json!({
        "camera": {"eye": [0, 0, 0.8], "look_at": [1, 0, 0.8], "up": [0, 1, 0], "fov_y": 1, "width": 1, "height": 1},
        "materials": {"glass": {"diffuse": 0, "ambient": 0, "specular": 0.1, "transmission": 0.9, "ior": 1.5}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]
    }));
    // The ray along x at z = 0.8 meets the wall where sin θ = 0.8 > 1/1.5.
    let t = trace_pixel(&off.world, 0, 0);
    let root = &t.samples[0].ray;
    let tir = root
        .children
        .iter()
        .find(|c| c.kind == RayKind::Refraction)
        .unwrap();
    assert_eq!(tir.terminated, Some(Termination::TotalInternalReflection));
    let refl = root
        .children
        .iter()
        .find(|c| c.kind == RayKind::Reflection)
        .unwrap();
    assert!(
        close(refl.coefficient.0, [1.0; 3], 1e-15),
        "{:?}",
        refl.coefficient
    );
}

#[test]
fn an_ior_triple_splits_the_refracted_ray_into_three_channels() {
    let s = scene(json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0.3, 0.2, 0], "up": [0, 1, 0], "fov_y": 10, "width": 1, "height": 1},
        "materials": {"flint": {"diffuse": 0, "transmission": 1, "ior": [1.5, 1.6, 1.7]}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "flint"}]
    }));
    let t = trace_pixel(&s.world, 0, 0);
    let root = &t.samples[0].ray;
    let refr: Vec<&Node> = root
        .children
        .iter()
        .filter(|c| c.kind == RayKind::Refraction)
        .collect();
    assert_eq!(refr.len(), 3);
    for (c, n) in refr.iter().enumerate() {
        assert_eq!(n.channel, Some(c as u8));
        let mut w = [0.0; 3];
        w[c] = 1.0;
        assert_eq!(n.weight.0, w);
        assert_eq!(n.ior.as_ref().unwrap().to, [1.5, 1.6, 1.7][c]);
        // Descendants stay on their channel and do not split again.
        for g in &n.children {
            assert_eq!(g.channel, Some(c as u8));
        }
        assert!(
            n.children
                .iter()
                .filter(|g| g.kind == RayKind::Refraction)
                .count()
                <= 1
        );
    }
    // Different iors bend differently.
    assert_ne!(refr[0].direction, refr[2].direction);
}

#[test]
fn equal_iors_in_a_triple_do_not_split() {
    let s = scene(json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0.3, 0.2, 0], "up": [0, 1, 0], "fov_y": 10, "width": 1, "height": 1},
        "materials": {"glass": {"diffuse": 0, "transmission": 1, "ior": [1.5, 1.5, 1.5]}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]
    }));
    let t = trace_pixel(&s.world, 0, 0);
    let refr = t.samples[0]
        .ray
        .children
        .iter()
        .filter(|c| c.kind == RayKind::Refraction)
        .count();
    assert_eq!(refr, 1);
}

#[test]
fn fresnel_splits_reflection_and_transmission_by_the_exact_reflectance() {
    let s = scene(json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 10, "width": 1, "height": 1},
        "materials": {"glass": {"diffuse": 0, "specular": 0.2, "transmission": 0.8, "ior": 1.5, "fresnel": true}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]
    }));
    let t = trace_pixel(&s.world, 0, 0);
    let root = &t.samples[0].ray;
    let refl = root
        .children
        .iter()
        .find(|c| c.kind == RayKind::Reflection)
        .unwrap();
    let refr = root
        .children
        .iter()
        .find(|c| c.kind == RayKind::Refraction)
        .unwrap();
    // Normal incidence: F = ((1.5 − 1)/(1.5 + 1))² = 0.04.
    assert!(
        (refl.coefficient.0[0] - 0.04).abs() < 1e-12,
        "{:?}",
        refl.coefficient
    );
    assert!((refr.coefficient.0[0] - 0.96).abs() < 1e-12);
}

#[test]
fn a_shadow_ray_through_many_glass_spheres_counts_each_once() {
    // Ten spheres between the lit point and the light: each crossed twice, counted once.
    let spheres: Vec<_> = (1..=10)
        .map(
            |k| json!({"type": "sphere", "center": [0, k, -k], "radius": 0.3, "material": "glass"}),
        )
        .chain([json!({"type": "plane", "normal": [0, 0, -1], "offset": 0, "material": "wall"})])
        .collect();
    let s = scene(json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 1, "width": 1, "height": 1},
        "lights": [{"type": "point", "position": [0, 15, -15]}],
        "materials": {"glass": {"diffuse": 0, "transmission": 0.9}, "wall": {}},
        "objects": spheres
    }));
    let t = trace_pixel(&s.world, 0, 0);
    let root = &t.samples[0].ray;
    assert_eq!(root.hit.as_ref().unwrap().object, 10);
    let v = root.shadow_rays[0].transmittance.0[0];
    assert!((v - 0.9f64.powi(10)).abs() < 1e-12, "{v}");
}

#[test]
fn a_thin_glass_pane_passes_the_ray_on_undeviated_in_air() {
    // A polygon encloses no volume: past it the ray is in air still, so the sphere behind
    // refracts from 1 to 1.5 (it used to stay "inside" the pane's glass: 1.5 to 1.5).
    let pane = json!({"type": "polygon", "vertices": [[-3, -3, -2], [3, -3, -2], [3, 3, -2], [-3, 3, -2]], "material": "glass"});
    let s = scene(json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 1, "width": 1, "height": 1},
        "materials": {"glass": {"diffuse": 0, "transmission": 1, "ior": 1.5}},
        "objects": [pane, {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]
    }));
    let t = trace_pixel(&s.world, 0, 0);
    let refracted = |n: &raytree::render::Node| {
        n.children
            .iter()
            .find(|c| c.kind == RayKind::Refraction)
            .cloned()
            .unwrap()
    };
    let into_pane = refracted(&t.samples[0].ray);
    assert_eq!(
        into_pane.hit.as_ref().unwrap().object,
        1,
        "the sphere is hit next"
    );
    assert_eq!(
        into_pane.direction, t.samples[0].ray.direction,
        "undeviated"
    );
    let ior = into_pane.ior.as_ref().unwrap();
    assert_eq!(
        (ior.from, ior.to),
        (1.0, 1.0),
        "a sheet does not change the medium"
    );
    let into_sphere = refracted(&into_pane);
    let ior = into_sphere.ior.unwrap();
    assert_eq!((ior.from, ior.to), (1.0, 1.5));
}

#[test]
fn an_opaque_fresnel_surface_reflects_ks_times_the_reflectance() {
    // Kt = 0: Ks + Kt = Ks, reflected by F; nothing is refracted. An ior triple gives F per
    // channel.
    for (ior, f) in [
        (json!(1.5), [0.04; 3]),
        (json!([1.5, 2.0, 3.0]), [0.04, 1.0 / 9.0, 0.25]),
    ] {
        let s = scene(json!({
            "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 10, "width": 1, "height": 1},
            "materials": {"m": {"diffuse": 0.5, "specular": 0.5, "ior": ior, "fresnel": true}},
            "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]
        }));
        let t = trace_pixel(&s.world, 0, 0);
        let root = &t.samples[0].ray;
        assert_eq!(
            root.children.len(),
            1,
            "{ior}: one reflected ray, no refraction"
        );
        let refl = &root.children[0];
        assert_eq!(refl.kind, RayKind::Reflection);
        for (k, f) in refl.coefficient.0.iter().zip(f) {
            assert!((k - 0.5 * f).abs() < 1e-12, "{ior}: {:?}", refl.coefficient);
        }
    }
}

#[test]
fn depth_limit_and_weight_cutoff_terminate_with_the_background() {
    let mirror = |depth: u32, min_weight: f64| {
        scene(json!({
            "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 10, "width": 1, "height": 1},
            "render": {"max_depth": depth, "min_weight": min_weight},
            "background": [0.2, 0.2, 0.2],
            "materials": {"m": {"diffuse": 0, "ambient": 0, "specular": 0.5}},
            "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
                        {"type": "plane", "normal": [0, 0, 1], "offset": 10, "material": "m"}]
        }))
    };
    let t = trace_pixel(&mirror(1, 0.0).world, 0, 0);
    let mut n = &t.samples[0].ray;
    while let Some(c) = n.children.first() {
        n = c;
    }
    assert_eq!(n.depth, 2);
    assert_eq!(n.terminated, Some(Termination::MaxDepth));
    assert_eq!(n.color.0, [0.2; 3]);

    let t = trace_pixel(&mirror(20, 0.1).world, 0, 0);
    let mut n = &t.samples[0].ray;
    while let Some(c) = n.children.first() {
        n = c;
    }
    // Weights 1, 0.5, 0.25, 0.125, then 0.0625 < 0.1.
    assert_eq!(n.depth, 4);
    assert_eq!(n.terminated, Some(Termination::MinWeight));
}

#[test]
fn the_colour_of_every_node_is_its_local_term_plus_its_weighted_children() {
    let s = Scene::from_json(&std::fs::read_to_string("scenes/whitted.json").unwrap()).unwrap();
    fn check(n: &Node) {
        let mut sum = n.local.0;
        for c in &n.children {
            for (k, v) in sum.iter_mut().enumerate() {
                *v += c.coefficient.0[k] * c.color.0[k];
            }
            check(c);
        }
        if n.terminated.is_none() {
            assert!(close(sum, n.color.0, 1e-12), "{sum:?} vs {:?}", n.color);
        }
    }
    for (x, y) in [(320, 240), (250, 200), (400, 300), (100, 400)] {
        check(&trace_pixel(&s.world, x, y).samples[0].ray);
    }
}
